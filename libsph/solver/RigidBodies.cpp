// Description
//     The rigid bodies of a run (RigidBodies.hpp).

#include "solver/RigidBodies.hpp"

#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"
#include "io/TableFile.hpp"
#include "solver/MethodCompatibility.hpp"

#include <filesystem>

namespace sph {

template <int D>
void RigidBodies<D>::read(const Case& c, FluidSystem<D>& sys, const SymmetryPlaneBoundary<D>& symmetry,
                          const Vec<D>& gravity, const SchemeSettings& scheme) {
    motions_.clear();
    motions_.resize(sys.solidCount());
    freeBodies_.assign(sys.solidCount(), nullptr);
    particleAcceleration_.assign(sys.solidCount(), {});
    bodyAcceleration_.assign(sys.solidCount(), Vec<D>::Zero());
    if (!std::filesystem::exists(c.constant("bodies"))) return;
    const Dictionary dict = Dictionary::read(c.constant("bodies"), "bodies");
    for (const Dictionary& body : dict.list("bodies")) {
        const std::string name = body.word("name");
        std::size_t k = 0;
        while (k < sys.solidCount() && !(sys.solid(k).name() == name && sys.solid(k).kind() == SetKind::body)) ++k;
        if (k == sys.solidCount()) {
            std::vector<std::string> names;
            for (std::size_t s = 0; s < sys.solidCount(); ++s)
                if (sys.solid(s).kind() == SetKind::body) names.push_back(sys.solid(s).name());
            body.error("name", "no body '" + name + "' in the start time folder" +
                                   (names.empty() ? std::string(" (it has none)")
                                                  : "; did you mean '" + closestMatch(name, names) + "'?") +
                                   " (bodies are made by sphGenerate from the bodies of system/sphGenerateDict)");
        }
        const Dictionary motion = body.subDict("motion");
        motions_[k] = makeBodyMotion<D>(motion, {&sys.solid(k), gravity, halvedAxis(sys.solid(k), symmetry, sys.dx())});
        freeBodies_[k] = dynamic_cast<FreeBody<D>*>(motions_[k].get());
        checkBodyMotion(scheme, motion, freeBodies_[k] != nullptr, motions_[k] != nullptr);
        if (motions_[k] && motions_[k]->turns()) {
            ParticleSet& solid = sys.solid(k);
            if (!solid.has(attributes::referencePoint) || !solid.has(attributes::displacement))
                motion.error(
                    freeBodies_[k] ? "freeMotion" : "rotation",
                    "body '" + name + "' has no referencePoint or displacement: regenerate the case with sphGenerate");
            if (!solid.has(attributes::orientation))  // turned since generation (RigidRotation.hpp)
                solid.setAttribute(attributes::orientation, unturnedOrientation<D>());
        }
        setVelocity(sys, k, sys.time());
    }
}

template <int D>
int RigidBodies<D>::halvedAxis(const ParticleSet& body, const SymmetryPlaneBoundary<D>& symmetry, Real dx) {
    const Real* x = body.data(fields::position);
    int axis = -1, cuts = 0;
    for (const auto& plane : symmetry.planes())
        for (std::size_t i = 0; i < body.size(); ++i)
            if (x[i * D + plane.axis] - plane.position < dx) {
                axis = plane.axis, ++cuts;
                break;
            }
    return cuts > 1 ? -2 : axis;
}

template <int D>
void RigidBodies<D>::setVelocity(FluidSystem<D>& sys, std::size_t k, Real t) {
    if (!motions_[k]) return;
    ParticleSet& set = sys.solid(k);
    const Vec<D> v = motions_[k]->velocity(t);
    bodyAcceleration_[k] = motions_[k]->acceleration(t);
    const auto x = set.vectors<D>(fields::position);
    const auto velocity = set.vectors<D>(fields::velocity);
    if (!motions_[k]->turns()) {
        for (std::size_t i = 0; i < set.size(); ++i) velocity[i] = motions_[k]->velocityAt(x[i], t);
        particleAcceleration_[k].clear();
        return;
    }
    // v_i = V + omega x r_i,  a_i = A + alpha x r_i + omega x (omega x r_i)  (r_i from the reference point)
    const Vec<D> ref = set.vectorAttribute<D>(attributes::referencePoint);
    const AxialVector<D> omega = motions_[k]->angularVelocity(t), alpha = motions_[k]->angularAcceleration(t);
    particleAcceleration_[k].resize(set.size() * D);
    for (std::size_t i = 0; i < set.size(); ++i) {
        const Vec<D> r = x[i] - ref;
        velocity[i] = v + cross<D>(omega, r);
        Eigen::Map<Vec<D>>(particleAcceleration_[k].data() + i * D) =
            bodyAcceleration_[k] + turningAcceleration<D>(omega, alpha, r);
    }
}

template <int D>
void RigidBodies<D>::move(FluidSystem<D>& sys, Real dt) {
    for (std::size_t k = 0; k < sys.solidCount(); ++k) {
        if (!motions_[k] || !motions_[k]->translates()) continue;
        ParticleSet& set = sys.solid(k);
        Real* x = set.data(fields::position);
        if (freeBodies_[k]) freeBodies_[k]->advance(sys.time(), sys.time() + dt);
        const Vec<D> moved = motions_[k]->displacement(sys.time(), sys.time() + dt);
        for (std::size_t i = 0; i < set.size(); ++i)
            for (int d = 0; d < D; ++d) x[i * D + d] += moved[d];
        // a rigid translation of the reference point and of the body as a whole
        for (const AttributeName& point : {attributes::referencePoint, attributes::displacement})
            if (set.has(point) && set.size() > 0)
                for (int d = 0; d < D; ++d) set.attribute(point)[d] += moved[d];
        if (motions_[k]->turns()) {  // then the turn about the moved reference point
            const Rotation<D> R = motions_[k]->turn(sys.time(), sys.time() + dt);
            const Vec<D> ref = set.vectorAttribute<D>(attributes::referencePoint);
            Real* n = set.data(fields::normal);
            for (std::size_t i = 0; i < set.size(); ++i) {
                const Vec<D> r = Eigen::Map<const Vec<D>>(x + i * D) - ref, m = Eigen::Map<const Vec<D>>(n + i * D);
                Eigen::Map<Vec<D>>(x + i * D) = ref + R * r;
                Eigen::Map<Vec<D>>(n + i * D) = R * m;
            }
            set.setAttribute(attributes::orientation, turnedOrientation<D>(set.attribute(attributes::orientation), R));
        }
        const long outside = sys.solidCells(k).build(sys.grid(), x, set.size());
        if (outside >= 0)
            fail("body '" + set.name() + "' left the domain at t = " + std::to_string(sys.time()) +
                 " s: enlarge domain in system/controlDict");
        set.reorder(sys.solidCells(k).order());
        setVelocity(sys, k, sys.time() + dt);
    }
}

template <int D>
void RigidBodies<D>::updateFreeBodyLoads(std::size_t k, const Loads& loadsOn) {
    FreeBody<D>& body = *freeBodies_[k];
    const SolidLoads<D> loads = loadsOn(k, body.centreOfMass());
    body.setFluidLoads(loads.pressureForce + loads.viscousForce, loads.moment);
}

template <int D>
void RigidBodies<D>::updateFreeBodyLoads(const FluidSystem<D>& sys, const Loads& loadsOn) {
    for (std::size_t k = 0; k < sys.solidCount(); ++k)
        if (freeBodies_[k]) updateFreeBodyLoads(k, loadsOn);
}

template <int D>
void RigidBodies<D>::record(FluidSystem<D>& sys) {
    for (std::size_t k = 0; k < sys.solidCount(); ++k)
        if (FreeBody<D>* body = freeBodies_[k]) {
            body->storeState(sys.solid(k));
            body->record(sys.time());
        }
}

template <int D>
void RigidBodies<D>::startRecords(const Case& c, FluidSystem<D>& sys, const Loads& loadsOn) {
    for (std::size_t k = 0; k < sys.solidCount(); ++k)
        if (FreeBody<D>* body = freeBodies_[k]) {
            if (!sys.solid(k).has(attributes::fluidForce))
                updateFreeBodyLoads(k, loadsOn);  // a fresh start; a restart has them
            body->storeState(sys.solid(k));
            body->openRecord(openTable(
                c, c.root() / "postProcessing" / "bodies" / sys.startName() / (sys.solid(k).name() + ".dat")));
            body->record(sys.time());
        }
}

template class RigidBodies<1>;
template class RigidBodies<2>;
template class RigidBodies<3>;

}  // namespace sph
