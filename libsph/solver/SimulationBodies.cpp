// Description
//     The bodies' part of the simulation (Simulation.hpp): reading their motions from
//     constant/bodies, moving their particles rigidly each step (translation, then the
//     turn about the moved reference point; bodies/RigidRotation.hpp), the particles'
//     velocity and acceleration V + omega x r and A + alpha x r + omega x (omega x r),
//     the fluid loads handed to free bodies and their records, the warning of reflected
//     pressure waves, and the body frames the function objects see.

#include "solver/Simulation.hpp"

#include "bodies/BodyMotion.hpp"
#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"
#include "kernels/Kernels.hpp"

#include <cmath>
#include <cstdio>

namespace sph {

template <int D>
void Simulation<D>::readBodyMotions(const Case& c) {
    motions_.clear();
    motions_.resize(solids_.size());
    freeBodies_.assign(solids_.size(), nullptr);
    particleAcceleration_.assign(solids_.size(), {});
    bodyAcceleration_.assign(solids_.size(), Vec<D>::Zero());
    if (!std::filesystem::exists(c.constant("bodies"))) return;
    const Dictionary dict = Dictionary::read(c.constant("bodies"), "bodies");
    for (const Dictionary& body : dict.list("bodies")) {
        const std::string name = body.word("name");
        std::size_t k = 0;
        while (k < solids_.size() && !(sets_[solids_[k]].name() == name && sets_[solids_[k]].kind() == SetKind::body)) ++k;
        if (k == solids_.size()) {
            std::vector<std::string> names;
            for (const std::size_t s : solids_)
                if (sets_[s].kind() == SetKind::body) names.push_back(sets_[s].name());
            body.error("name", "no body '" + name + "' in the start time folder" +
                                   (names.empty() ? std::string(" (it has none)") : "; did you mean '" + closestMatch(name, names) + "'?") +
                                   " (bodies are made by sphGenerate from the bodies of system/sphGenerateDict)");
        }
        const Dictionary motion = body.subDict("motion");
        motions_[k] = makeBodyMotion<D>(motion, {&sets_[solids_[k]], gravity_, halvedAxis(sets_[solids_[k]])});
        freeBodies_[k] = dynamic_cast<FreeBody<D>*>(motions_[k].get());
        if (freeBodies_[k] && scheme_.predictorCorrector)
            motion.error("type", "free bodies need the kickDriftKick integrator (system/sphSchemes integrator)");
        if (motions_[k] && scheme_.arkode) motion.error("type", "moving bodies need the kickDriftKick integrator");
        if (motions_[k] && motions_[k]->turns()) {
            auto& attributes = sets_[solids_[k]].attributes();
            if (!attributes.count("referencePoint") || !attributes.count("displacement"))
                motion.error(freeBodies_[k] ? "freeMotion" : "rotation",
                             "body '" + name + "' has no referencePoint or displacement: regenerate the case with sphGenerate");
            attributes.emplace("orientation", unturnedOrientation<D>());  // turned since generation (RigidRotation.hpp)
        }
        setBodyVelocity(k, time_);
    }
}

template <int D>
int Simulation<D>::halvedAxis(const ParticleSet& body) const {
    if (symmetry_.axis() < 0) return -1;
    const Real* x = body.data("position");
    for (std::size_t i = 0; i < body.size(); ++i)
        if (x[i * D + symmetry_.axis()] - symmetry_.position() < dx_) return symmetry_.axis();
    return -1;
}

template <int D>
void Simulation<D>::setBodyVelocity(std::size_t k, Real t) {
    if (!motions_[k]) return;
    ParticleSet& set = sets_[solids_[k]];
    const Vec<D> v = motions_[k]->velocity(t);
    bodyAcceleration_[k] = motions_[k]->acceleration(t);
    if (!motions_[k]->turns()) {
        for (std::size_t i = 0; i < set.size(); ++i) set.vec<D>("velocity", i) = motions_[k]->velocityAt(set.vec<D>("position", i), t);
        particleAcceleration_[k].clear();
        return;
    }
    // v_i = V + omega x r_i,  a_i = A + alpha x r_i + omega x (omega x r_i)  (r_i from the reference point)
    const Vec<D> ref = Eigen::Map<const Vec<D>>(set.attributes().at("referencePoint").data());
    const AxialVector<D> omega = motions_[k]->angularVelocity(t), alpha = motions_[k]->angularAcceleration(t);
    particleAcceleration_[k].resize(set.size() * D);
    for (std::size_t i = 0; i < set.size(); ++i) {
        const Vec<D> r = set.vec<D>("position", i) - ref;
        set.vec<D>("velocity", i) = v + cross<D>(omega, r);
        Eigen::Map<Vec<D>>(particleAcceleration_[k].data() + i * D) = bodyAcceleration_[k] + turningAcceleration<D>(omega, alpha, r);
    }
}

template <int D>
void Simulation<D>::warnOfReflections(const std::array<bool, D>& periodic, bool log) const {
    // a pressure wave leaves a moving body at c0, and comes back from the far side of the
    // water (the walls: every side of the fluid's bounding box but the free surface on top,
    // the symmetry plane and periodic axes) after twice the distance over c0. The source is
    // the body's part below the water's top at the start (a kernel support above it; for a
    // body still above the water, its lowest part): an entering body's wetted part spreads
    // more slowly than sound, so waves it sends later come back later still
    const ParticleSet& fluid = sets_[fluid_];
    if (fluid.size() == 0 || eos_.gas()) return;
    BoundBox<D> water{fluid.vec<D>("position", 0), fluid.vec<D>("position", 0)};
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        water.min = water.min.cwiseMin(fluid.vec<D>("position", i));
        water.max = water.max.cwiseMax(fluid.vec<D>("position", i));
    }
    for (std::size_t k = 0; k < solids_.size(); ++k) {
        const ParticleSet& body = sets_[solids_[k]];
        if (!motions_[k] || !motions_[k]->translates() || body.size() == 0) continue;
        // the source: the body's part in the water, or its lowest part when it is above it
        Real lowest = HUGE_VAL;
        for (std::size_t i = 0; i < body.size(); ++i) lowest = std::min(lowest, body.vec<D>("position", i)[D - 1]);
        const Real level = std::max(lowest, water.max[D - 1]) + kernelSupport(scheme_.kernel) * h_;
        BoundBox<D> box{Vec<D>::Constant(HUGE_VAL), Vec<D>::Constant(-HUGE_VAL)};
        for (std::size_t i = 0; i < body.size(); ++i)
            if (body.vec<D>("position", i)[D - 1] <= level) {
                box.min = box.min.cwiseMin(body.vec<D>("position", i));
                box.max = box.max.cwiseMax(body.vec<D>("position", i));
            }
        Real nearest = HUGE_VAL;
        for (int a = 0; a < D; ++a) {
            if (periodic[a]) continue;
            if (a != symmetry_.axis()) nearest = std::min(nearest, box.min[a] - water.min[a]);
            if (a != D - 1 || D == 1) nearest = std::min(nearest, water.max[a] - box.max[a]);
        }
        if (!std::isfinite(nearest)) continue;
        nearest = std::max<Real>(nearest, 0);
        const Real back = time_ + 2 * nearest / eos_.c0;
        if (!log || back >= control_.endTime) continue;
        if (scheme_.damping)
            std::printf("Note: a pressure wave from body '%s' reaches the wall %.3g m away and could come back at "
                        "t = %.4g s, before endTime %.4g s (c0 = %g m/s); the damping zone (%.3g m) keeps about "
                        "%.2g of its amplitude\n",
                        body.name().c_str(), nearest, back, control_.endTime, eos_.c0, damping_.width,
                        std::exp(-2 * damping_.rate * damping_.width / (3 * eos_.c0)));
        else
            std::printf("Warning: a pressure wave from body '%s' reflected by the wall %.3g m away comes back at "
                        "t = %.4g s, before endTime %.4g s (c0 = %g m/s): enlarge the tank, damp the waves "
                        "(sphSchemes damping) or end the run earlier if the body's loads matter after it\n",
                        body.name().c_str(), nearest, back, control_.endTime, eos_.c0);
    }
}

template <int D>
void Simulation<D>::moveBodies(Real dt) {
    for (std::size_t k = 0; k < solids_.size(); ++k) {
        if (!motions_[k] || !motions_[k]->translates()) continue;
        ParticleSet& set = sets_[solids_[k]];
        Real* x = set.data("position");
        if (freeBodies_[k]) freeBodies_[k]->advance(time_, time_ + dt);
        const Vec<D> moved = motions_[k]->displacement(time_, time_ + dt);
        for (std::size_t i = 0; i < set.size(); ++i)
            for (int d = 0; d < D; ++d) x[i * D + d] += moved[d];
        // a rigid translation of the reference point and of the body as a whole
        for (const char* point : {"referencePoint", "displacement"})
            if (auto ref = set.attributes().find(point); ref != set.attributes().end() && set.size() > 0)
                for (int d = 0; d < D; ++d) ref->second[d] += moved[d];
        if (motions_[k]->turns()) {  // then the turn about the moved reference point
            const Rotation<D> R = motions_[k]->turn(time_, time_ + dt);
            const Vec<D> ref = Eigen::Map<const Vec<D>>(set.attributes().at("referencePoint").data());
            Real* n = set.data("normal");
            for (std::size_t i = 0; i < set.size(); ++i) {
                const Vec<D> r = Eigen::Map<const Vec<D>>(x + i * D) - ref, m = Eigen::Map<const Vec<D>>(n + i * D);
                Eigen::Map<Vec<D>>(x + i * D) = ref + R * r;
                Eigen::Map<Vec<D>>(n + i * D) = R * m;
            }
            auto& orientation = set.attributes()["orientation"];
            orientation = turnedOrientation<D>(orientation, R);
        }
        const long outside = solidCells_[k].build(grid_, x, set.size());
        if (outside >= 0)
            fail("body '" + set.name() + "' left the domain at t = " + std::to_string(time_) + " s: enlarge domain in system/controlDict");
        set.reorder(solidCells_[k].order());
        setBodyVelocity(k, time_ + dt);
    }
}

template <int D>
void Simulation<D>::updateFreeBodyLoads(std::size_t k) {
    FreeBody<D>& body = *freeBodies_[k];
    const SolidLoads<D> loads = solidLoads_(k, body.centreOfMass());
    body.setFluidLoads(loads.pressureForce + loads.viscousForce, loads.moment);
}

template <int D>
void Simulation<D>::updateFreeBodyLoads() {
    for (std::size_t k = 0; k < solids_.size(); ++k)
        if (freeBodies_[k]) updateFreeBodyLoads(k);
}

template <int D>
void Simulation<D>::recordFreeBodies() {
    for (std::size_t k = 0; k < solids_.size(); ++k)
        if (FreeBody<D>* body = freeBodies_[k]) {
            body->storeState(sets_[solids_[k]]);
            body->record(time_);
        }
}

template <int D>
std::vector<Real> Simulation<D>::orientation(const std::string& set) const {
    const ParticleSet& solid = sets_[solids_[solidIndex(set)]];
    const auto turned = solid.attributes().find("orientation");
    return turned == solid.attributes().end() ? unturnedOrientation<D>() : turned->second;
}

template <int D>
Vec<D> Simulation<D>::referencePoint(const std::string& set) const {
    const ParticleSet& solid = sets_[solids_[solidIndex(set)]];
    const auto ref = solid.attributes().find("referencePoint");
    if (ref == solid.attributes().end() || ref->second.size() != D) return Vec<D>::Zero();
    return Eigen::Map<const Vec<D>>(ref->second.data());
}

template <int D>
Vec<D> Simulation<D>::displacement(const std::string& set) const {
    const ParticleSet& solid = sets_[solids_[solidIndex(set)]];
    if (solid.kind() != SetKind::body) return Vec<D>::Zero();
    const auto moved = solid.attributes().find("displacement");
    if (moved == solid.attributes().end() || moved->second.size() != D)
        fail("body '" + set + "' has no displacement attribute: regenerate the case with sphGenerate");
    return Eigen::Map<const Vec<D>>(moved->second.data());
}

// members defined here, for the dimensions Simulation.cpp instantiates the class for
#define SPH_SIMULATION_BODIES(D)                                                              \
    template void Simulation<D>::readBodyMotions(const Case&);                                \
    template int Simulation<D>::halvedAxis(const ParticleSet&) const;                         \
    template void Simulation<D>::setBodyVelocity(std::size_t, Real);                          \
    template void Simulation<D>::warnOfReflections(const std::array<bool, D>&, bool) const;   \
    template void Simulation<D>::moveBodies(Real);                                            \
    template void Simulation<D>::updateFreeBodyLoads(std::size_t);                            \
    template void Simulation<D>::updateFreeBodyLoads();                                       \
    template void Simulation<D>::recordFreeBodies();                                          \
    template std::vector<Real> Simulation<D>::orientation(const std::string&) const;          \
    template Vec<D> Simulation<D>::referencePoint(const std::string&) const;                  \
    template Vec<D> Simulation<D>::displacement(const std::string&) const;
SPH_SIMULATION_BODIES(1)
SPH_SIMULATION_BODIES(2)
SPH_SIMULATION_BODIES(3)
#undef SPH_SIMULATION_BODIES

}  // namespace sph
