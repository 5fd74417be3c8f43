// Description
//     What the run says and answers about its bodies (Simulation.hpp): the warning of
//     pressure waves reflected back to a moving body before endTime, and the body frames
//     (displacement, orientation, reference point) the function objects see. The motions
//     themselves are RigidBodies.hpp's.

#include "solver/Simulation.hpp"

#include "bodies/BodyMotion.hpp"
#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"
#include "kernels/Kernels.hpp"
#include "particles/ParticleBounds.hpp"

#include <cmath>
#include <cstdio>

namespace sph {

template <int D>
void Simulation<D>::warnOfReflections(const std::array<bool, D>& periodic, bool log) const {
    // a pressure wave leaves a moving body at c0, and comes back from the far side of the
    // water (the walls: every side of the fluid's bounding box but the free surface on top,
    // the symmetry plane and periodic axes) after twice the distance over c0. The source is
    // the body's part below the water's top at the start (a kernel support above it; for a
    // body still above the water, its lowest part): an entering body's wetted part spreads
    // more slowly than sound, so waves it sends later come back later still
    const ParticleSet& fluid = sys_.fluid();
    if (fluid.size() == 0 || eos_.gas()) return;
    const BoundBox<D> water = positionBounds<D>(fluid);
    for (std::size_t k = 0; k < sys_.solidCount(); ++k) {
        const ParticleSet& body = sys_.solid(k);
        if (!bodies_.motion(k) || !bodies_.motion(k)->translates() || body.size() == 0) continue;
        // the source: the body's part in the water, or its lowest part when it is above it
        const Real lowest = positionBounds<D>(body).min[D - 1];
        const Real level = std::max(lowest, water.max[D - 1]) + kernelSupport(scheme_.kernel) * sys_.h();
        const BoundBox<D> box = positionBounds<D>(body, [&](const Vec<D>& x) { return x[D - 1] <= level; });
        Real nearest = HUGE_VAL;
        for (int a = 0; a < D; ++a) {
            if (periodic[a]) continue;
            if (!symmetry_.mirrors(a)) nearest = std::min(nearest, box.min[a] - water.min[a]);
            if (a != D - 1 || D == 1) nearest = std::min(nearest, water.max[a] - box.max[a]);
        }
        if (!std::isfinite(nearest)) continue;
        nearest = std::max<Real>(nearest, 0);
        const Real back = sys_.time() + 2 * nearest / eos_.c0;
        if (!log || back >= control_.endTime) continue;
        if (scheme_.damping)
            std::printf(
                "Note: a pressure wave from body '%s' reaches the wall %.3g m away and could come back at "
                "t = %.4g s, before endTime %.4g s (c0 = %g m/s); the damping zone (%.3g m) keeps about "
                "%.2g of its amplitude\n",
                body.name().c_str(), nearest, back, control_.endTime, eos_.c0, damping_.width,
                std::exp(-2 * damping_.rate * damping_.width / (3 * eos_.c0)));
        else
            std::printf(
                "Warning: a pressure wave from body '%s' reflected by the wall %.3g m away comes back at "
                "t = %.4g s, before endTime %.4g s (c0 = %g m/s): enlarge the tank, damp the waves "
                "(sphSchemes damping) or end the run earlier if the body's loads matter after it\n",
                body.name().c_str(), nearest, back, control_.endTime, eos_.c0);
    }
}

template <int D>
std::vector<Real> Simulation<D>::orientation(const std::string& set) const {
    const ParticleSet& solid = sys_.solid(solidIndex(set));
    return solid.has(attributes::orientation) ? solid.attribute(attributes::orientation) : unturnedOrientation<D>();
}

template <int D>
Vec<D> Simulation<D>::referencePoint(const std::string& set) const {
    const ParticleSet& solid = sys_.solid(solidIndex(set));
    return solid.has(attributes::referencePoint) ? solid.vectorAttribute<D>(attributes::referencePoint)
                                                 : Vec<D>::Zero();
}

template <int D>
Vec<D> Simulation<D>::displacement(const std::string& set) const {
    const ParticleSet& solid = sys_.solid(solidIndex(set));
    if (solid.kind() != SetKind::body) return Vec<D>::Zero();
    return solid.vectorAttribute<D>(attributes::displacement);
}

template <int D>
SolidArrays<D> Simulation<D>::solidArrays(std::size_t k) {
    ParticleSet& solid = sys_.solid(k);
    return SolidArrays<D>{solid.data(fields::position), solid.data(fields::velocity),
                          solid.data(fields::density),  solid.data(fields::pressure),
                          viscousVelocity_[k].data(),   solid.size(),
                          bodies_.acceleration(k),      bodies_.particleAcceleration(k),
                          solid.data(fields::normal),   &solidSplits_[k]};
}

template <int D>
WallFluid<D> Simulation<D>::wallFluid(const FluidArrays<D>& f) const {
    WallFluid<D> w{&sys_.grid(), &sys_.fluidCells().start(), f, Vec<D>(gravity_ + bodyForce_), sys_.h(), &eos_};
    // with the fluid's mirror image across the symmetry plane (its state refreshed first)
    if (const Mirror* mirror = fluidImage()) w.imageView = mirror->fluid(), w.hasImage = true;
    return w;
}

template <int D>
SolidLoads<D> Simulation<D>::loadsOn(std::size_t k, const Vec<D>& reference) const {
    const ParticleSet& fluid = sys_.fluid();
    const ParticleSet& solid = sys_.solid(k);
    const FluidArrays<D> f{fluid.data(fields::position), fluid.data(fields::velocity), fluid.data(fields::density),
                           fluid.data(fields::pressure), fluid.data(fields::mass),     fluid.size()};
    // (with arkode the fluid is not in cell order: Simulation::solidLoads refuses)
    const SolidArrays<D> s = const_cast<Simulation*>(this)->solidArrays(k);  // (the loads only read it)
    const WallImpact impact = wallImpact();
    // the fluid particles' wall normals of the last acceleration pass (WallImpact.hpp)
    const bool normals = impact.on() && wallNormal_.size() == fluid.size() * D;
    SolidLoads<D> loads = passes_.solidLoads(
        {sys_.grid(), sys_.fluidCells().start(), f, sys_.solidCells(k).cellOfParticle(), s, solid.data(fields::mass),
         reference, impact, normals ? wallNormal_.data() : nullptr, normals ? wallNormalVelocity_.data() : nullptr});
    // a set the symmetry plane cuts also feels the fluid's mirror image across it
    // (the image's pressure and density are those of the step's acceleration pass)
    if (const Mirror* mirror = fluidImage()) {
        const FluidNeighbours<D> image = mirror->fluid();
        // the image's contact: its particles' q n mirrored, v . n as theirs
        std::vector<Real> imageNormal, imageNormalVelocity;
        if (normals) {
            imageNormal.resize(mirror->of.size() * D);
            imageNormalVelocity.resize(mirror->of.size());
            for (std::size_t q = 0; q < mirror->of.size(); ++q) {
                for (int d = 0; d < D; ++d)
                    imageNormal[q * D + d] = symmetry_.sign(mirror->mask[q], d) * wallNormal_[mirror->of[q] * D + d];
                imageNormalVelocity[q] = wallNormalVelocity_[mirror->of[q]];
            }
        }
        const SolidLoads<D> fromImage =
            passes_.solidLoads({sys_.grid(), *image.start, image.arrays, sys_.solidCells(k).cellOfParticle(), s,
                                solid.data(fields::mass), reference, impact, normals ? imageNormal.data() : nullptr,
                                normals ? imageNormalVelocity.data() : nullptr});
        loads.pressureForce += fromImage.pressureForce;
        loads.viscousForce += fromImage.viscousForce;
        loads.moment += fromImage.moment;
    }
    backstop_.addLoads(k, reference, loads);  // the impulses of the step's backstop, over the step
    return loads;
}

// members defined here, for the dimensions Simulation.cpp instantiates the class for
#define SPH_SIMULATION_BODIES(D)                                                            \
    template void Simulation<D>::warnOfReflections(const std::array<bool, D>&, bool) const; \
    template std::vector<Real> Simulation<D>::orientation(const std::string&) const;        \
    template Vec<D> Simulation<D>::referencePoint(const std::string&) const;                \
    template Vec<D> Simulation<D>::displacement(const std::string&) const;                  \
    template SolidArrays<D> Simulation<D>::solidArrays(std::size_t);                        \
    template WallFluid<D> Simulation<D>::wallFluid(const FluidArrays<D>&) const;            \
    template SolidLoads<D> Simulation<D>::loadsOn(std::size_t, const Vec<D>&) const;
SPH_SIMULATION_BODIES(1)
SPH_SIMULATION_BODIES(2)
SPH_SIMULATION_BODIES(3)
#undef SPH_SIMULATION_BODIES

}  // namespace sph
