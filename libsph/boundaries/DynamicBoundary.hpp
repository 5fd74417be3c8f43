#pragma once
// Description
//     Dynamic boundary particles (DBC; Crespo, Gomez-Gesteira & Dalrymple 2007), the wall
//     treatment of DualSPHysics: wall and body particles carry a density that evolves with
//     the continuity equation from their fluid neighbours,
//       d rho_w / dt = rho_w sum_f (m_f / rho_f) (v_w - v_f) . grad_w W_wf,
//     never below rho0 (as DualSPHysics does, so that walls do not attract the fluid), and
//     the pressure of the equation of state; the fluid then sees them as particles with that
//     pressure. Simple and robust, but the fluid stays about h away from the wall.
//     (sphSchemes: wallBoundary {type: dynamic})

#include "boundaries/AdamiWall.hpp"
#include "physics/ContinuityDensity.hpp"

namespace sph {

//- Advance the density of the solid particles by dt and set their pressure
template <int D, class Kernel>
void advanceDynamicBoundary(const CellGrid<D>& grid, const std::vector<Label>& fluidStart, const FluidArrays<D>& fluid,
                            const std::vector<long>& wallCells, SolidArrays<D> wall, Real h, const EquationOfState& eos,
                            Real dt) {
    const KernelAt<Kernel, D> kernel(h);
#pragma omp parallel for schedule(static)
    for (std::size_t w = 0; w < wall.n; ++w) {
        const Eigen::Map<const Vec<D>> xw(wall.x + w * D), vw(wall.v + w * D);
        Real rate = 0;
        forNeighbourRanges<D>(grid, fluidStart, wallCells[w], [&](Label begin, Label end) {
            for (Label f = begin; f < end; ++f) {
                Vec<D> r = xw - Eigen::Map<const Vec<D>>(fluid.x + f * D);
                grid.minimumImage(r);
                const Real r2 = r.squaredNorm();
                if (r2 >= kernel.support2) continue;
                const Vec<D> gradW = kernel.gradientFactor(std::sqrt(r2)) * r;
                rate += ContinuityDensity::rate<D>(wall.rho[w], fluid.m[f] / fluid.rho[f],
                                                   (vw - Eigen::Map<const Vec<D>>(fluid.v + f * D)).eval(), gradW);
            }
        });
        wall.rho[w] = std::max(eos.rho0, wall.rho[w] + dt * rate);
        wall.p[w] = eos.pressure(wall.rho[w]);
        Eigen::Map<Vec<D>>(wall.viscousVelocity + w * D) = vw;
    }
}

}  // namespace sph
