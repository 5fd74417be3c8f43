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
    BoundBox<D> water{fluid.vec<D>("position", 0), fluid.vec<D>("position", 0)};
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        water.min = water.min.cwiseMin(fluid.vec<D>("position", i));
        water.max = water.max.cwiseMax(fluid.vec<D>("position", i));
    }
    for (std::size_t k = 0; k < sys_.solidCount(); ++k) {
        const ParticleSet& body = sys_.solid(k);
        if (!bodies_.motion(k) || !bodies_.motion(k)->translates() || body.size() == 0) continue;
        // the source: the body's part in the water, or its lowest part when it is above it
        Real lowest = HUGE_VAL;
        for (std::size_t i = 0; i < body.size(); ++i) lowest = std::min(lowest, body.vec<D>("position", i)[D - 1]);
        const Real level = std::max(lowest, water.max[D - 1]) + kernelSupport(scheme_.kernel) * sys_.h();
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
    const auto turned = solid.attributes().find("orientation");
    return turned == solid.attributes().end() ? unturnedOrientation<D>() : turned->second;
}

template <int D>
Vec<D> Simulation<D>::referencePoint(const std::string& set) const {
    const ParticleSet& solid = sys_.solid(solidIndex(set));
    const auto ref = solid.attributes().find("referencePoint");
    if (ref == solid.attributes().end() || ref->second.size() != D) return Vec<D>::Zero();
    return Eigen::Map<const Vec<D>>(ref->second.data());
}

template <int D>
Vec<D> Simulation<D>::displacement(const std::string& set) const {
    const ParticleSet& solid = sys_.solid(solidIndex(set));
    if (solid.kind() != SetKind::body) return Vec<D>::Zero();
    const auto moved = solid.attributes().find("displacement");
    if (moved == solid.attributes().end() || moved->second.size() != D)
        fail("body '" + set + "' has no displacement attribute: regenerate the case with sphGenerate");
    return Eigen::Map<const Vec<D>>(moved->second.data());
}

// members defined here, for the dimensions Simulation.cpp instantiates the class for
#define SPH_SIMULATION_BODIES(D)                                                            \
    template void Simulation<D>::warnOfReflections(const std::array<bool, D>&, bool) const; \
    template std::vector<Real> Simulation<D>::orientation(const std::string&) const;        \
    template Vec<D> Simulation<D>::referencePoint(const std::string&) const;                \
    template Vec<D> Simulation<D>::displacement(const std::string&) const;
SPH_SIMULATION_BODIES(1)
SPH_SIMULATION_BODIES(2)
SPH_SIMULATION_BODIES(3)
#undef SPH_SIMULATION_BODIES

}  // namespace sph
