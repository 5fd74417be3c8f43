#pragma once
// Description
//     An absorbing layer along the tank's walls, so that pressure waves sent out by a body
//     entering the water (the weak compressibility's acoustic waves) die there instead of
//     coming back to it. In the fluid within `width` of a wall, after every step, the
//     velocity and the density's departure from the hydrostatic density decay as
//       v <- v f,   rho <- rho_h + (rho - rho_h) f,   f = exp(-rate w dt),
//       w = (1 - d / width)^2, d the distance to the nearest damped wall,
//     rising smoothly from 0 at the layer's inner edge to 1 at the wall (a sponge layer; the
//     gradual rise keeps the layer's own edge from reflecting). rho_h is the equation of
//     state's inverse of pb + rho0 g (z_s - z) (z the height against gravity, z_s the water's
//     top at the start; rho(pb) with gravity off). A plane wave crossing the layer and back
//     loses a factor exp(-2 rate width / (3 c0)) of its amplitude; the default rate
//     9 c0 / width makes that e^-6. The walls are the sides of the water's bounding box at the
//     run's first start (grown by dx / 2, where the wall boundary lies), all but its top (the
//     free surface), a symmetry plane's side and periodic axes; they are kept in the fluid
//     set's attributes, so a restart damps the same layer.
//     (sphSchemes: damping {type: none | walls, width, rate})

#include "core/Error.hpp"
#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"
#include "physics/EquationOfState.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace sph {

template <int D>
struct DampingZone {
    Vec<D> low = Vec<D>::Zero(), high = Vec<D>::Zero();  // the walls' positions
    std::array<bool, D> lowDamped{}, highDamped{};
    Real width = 0, rate = 0;
    Real surface = 0;  // height of the water's top at the first start (the hydrostatic reference)

    //- The layer of a run on this fluid: its walls from the fluid set's attributes, or at the
    //  first start from the water's box now (then kept there); not on periodic axes, the
    //  symmetry planes' sides (the axes in mirrored) or the top. where: the dictionary
    //  (system/sphSchemes) for messages
    static DampingZone setUp(ParticleSet& fluid, const Vec<D>& gravity, Real dx, const std::array<bool, D>& periodic,
                             const std::array<bool, D>& mirrored, Real width, Real rate, const std::string& where) {
        DampingZone z;
        const Real g = gravity.norm();
        auto height = [&](const Vec<D>& x) { return g > 0 ? -gravity.dot(x) / g : Real(0); };
        using namespace attributes;
        if (!fluid.has(dampingWallsMin)) {  // the first start: the water's box, grown to the walls
            if (fluid.size() == 0) fail(where + ": 'damping': no fluid to damp");
            const auto x = fluid.vectors<D>(fields::position);
            Vec<D> lo = x[0], hi = lo;
            Real top = -HUGE_VAL;
            for (std::size_t i = 0; i < fluid.size(); ++i) {
                lo = lo.cwiseMin(x[i]);
                hi = hi.cwiseMax(x[i]);
                top = std::max(top, height(x[i]));
            }
            lo -= Vec<D>::Constant(0.5 * dx);
            hi += Vec<D>::Constant(0.5 * dx);
            fluid.setAttribute(dampingWallsMin, std::vector<Real>(lo.data(), lo.data() + D));
            fluid.setAttribute(dampingWallsMax, std::vector<Real>(hi.data(), hi.data() + D));
            fluid.setAttribute(dampingSurface, {top + 0.5 * dx});
        }
        z.low = fluid.vectorAttribute<D>(dampingWallsMin);
        z.high = fluid.vectorAttribute<D>(dampingWallsMax);
        for (int a = 0; a < D; ++a) {
            z.lowDamped[a] = !periodic[a] && !mirrored[a];
            z.highDamped[a] = !periodic[a] && (a != D - 1 || D == 1);  // not the free surface on top
        }
        z.surface = fluid.attribute(dampingSurface)[0];
        z.width = width;
        z.rate = rate;
        for (int a = 0; a < D; ++a)
            if ((z.lowDamped[a] || z.highDamped[a]) && z.width >= 0.5 * (z.high[a] - z.low[a]))
                fail(where + ": 'damping': width " + std::to_string(z.width) + " m fills the water (" +
                     std::to_string(z.high[a] - z.low[a]) + " m across along axis " + std::to_string(a) +
                     "): expected a layer along the walls, less than half of it");
        return z;
    }

    //- Damp the fluid over a step dt towards the hydrostatic density of eos under gravity
    void damp(Real dt, ParticleSet& fluid, const EquationOfState& eos, const Vec<D>& gravity) const {
        const Real g = gravity.norm();
        const Real rhoStill = eos.density(eos.backgroundPressure);
        apply(dt, fluid.size(), fluid.data(fields::position), fluid.data(fields::velocity), fluid.data(fields::density),
              [&](const Eigen::Map<const Vec<D>>& x) {
                  if (g == 0) return rhoStill;
                  const Real depth = surface + gravity.dot(Vec<D>(x)) / g;
                  return depth > 0 ? eos.density(eos.backgroundPressure + eos.rho0 * g * depth) : rhoStill;
              });
    }

    //- w: (1 - d / width)^2 within width of a damped wall, else 0
    Real weight(const Vec<D>& x) const {
        Real d = HUGE_VAL;
        for (int a = 0; a < D; ++a) {
            if (lowDamped[a]) d = std::min(d, x[a] - low[a]);
            if (highDamped[a]) d = std::min(d, high[a] - x[a]);
        }
        if (!(d < width)) return 0;
        const Real s = 1 - std::max<Real>(d, 0) / width;
        return s * s;
    }

    //- Damp n particles over a step dt; referenceDensity(x) is rho_h
    template <class ReferenceDensity>
    void apply(Real dt, std::size_t n, const Real* x, Real* v, Real* rho, ReferenceDensity&& referenceDensity) const {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Map<const Vec<D>> xi(x + i * D);
            const Real w = weight(xi);
            if (w == 0) continue;
            const Real f = std::exp(-rate * w * dt);
            for (int d = 0; d < D; ++d) v[i * D + d] *= f;
            const Real rhoH = referenceDensity(xi);
            rho[i] = rhoH + (rho[i] - rhoH) * f;
        }
    }
};

}  // namespace sph
