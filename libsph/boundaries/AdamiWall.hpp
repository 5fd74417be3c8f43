#pragma once
// Description
//     Generalised wall boundary of Adami, Hu & Adams (2012, J. Comput. Phys. 231, 7057):
//     before each force evaluation, every wall (or body) particle w takes the pressure
//     extrapolated from the fluid around it, including the hydrostatic and the wall
//     acceleration terms,
//       p_w = ( sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ) / sum_f W_wf,
//     and its density from the equation of state, rho_w = rho(p_w). A wall particle with no
//     fluid in its support takes p = backgroundPressure, rho = rho0. The liquid's pressure
//     floor (minimumPressure, cavitation) holds for p_w too. In the force pass the
//     walls then act on the fluid through the same pressure-gradient term as fluid
//     neighbours. For no-slip the viscous terms see the extrapolated velocity
//       v_w = 2 v_wall - sum_f v_f W_wf / sum_f W_wf,
//     which mirrors the fluid's velocity about the wall (Adami et al., eq. 22); without it a
//     channel flow's wall sits half a layer too far out (the Poiseuille flow too fast;
//     etc/doc/validation.md). Free-slip switches the viscous terms with walls off.
//     Near a symmetry plane the sums also run over the fluid's mirror image (image), as the
//     fluid's own sums and the loads on the wall do.

#include "core/Types.hpp"
#include "kernels/Kernels.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleViews.hpp"
#include "physics/EquationOfState.hpp"

namespace sph {

template <int D, class Kernel>
void extrapolateWallPressure(const CellGrid<D>& grid, const std::vector<Label>& fluidStart, const FluidArrays<D>& fluid,
                             const std::vector<long>& wallCells, SolidArrays<D> wall, const Vec<D>& gravity, Real h,
                             const EquationOfState& eos, const FluidNeighbours<D>* image = nullptr) {
    const KernelAt<Kernel, D> kernel(h);
    const Real support2 = kernel.support2;
#pragma omp parallel for schedule(static)
    for (std::size_t w = 0; w < wall.n; ++w) {
        const Eigen::Map<const Vec<D>> xw(wall.x + w * D);
        const Vec<D> g =
            gravity - (wall.particleAcceleration ? Vec<D>(Eigen::Map<const Vec<D>>(wall.particleAcceleration + w * D))
                                                 : wall.acceleration);
        Real sumW = 0, sumPW = 0;
        Vec<D> sumRhoRW = Vec<D>::Zero(), sumVW = Vec<D>::Zero();
        auto gather = [&](const std::vector<Label>& start, const FluidArrays<D>& from) {
            NeighbourRanges ranges;
            gatherNeighbourRanges<D>(grid, start, wallCells[w], ranges);
            for (int k = 0; k < ranges.count; ++k)
                for (Label f = ranges.begin(k); f < ranges.end(k); ++f) {
                    Vec<D> r = xw - Eigen::Map<const Vec<D>>(from.x + f * D);
                    grid.minimumImage(r);
                    const Real r2 = r.squaredNorm();
                    if (r2 >= support2) continue;
                    const Real W = kernel.W(std::sqrt(r2));
                    sumW += W;
                    sumPW += from.p[f] * W;
                    sumRhoRW += (from.rho[f] * W) * r;
                    sumVW += W * Eigen::Map<const Vec<D>>(from.v + f * D);
                }
        };
        gather(fluidStart, fluid);
        if (image) gather(*image->start, image->arrays);
        const Eigen::Map<const Vec<D>> vw(wall.v + w * D);
        Eigen::Map<Vec<D>> viscous(wall.viscousVelocity + w * D);
        if (sumW > 0) {
            wall.p[w] = eos.floored((sumPW + g.dot(sumRhoRW)) / sumW);
            wall.rho[w] = eos.density(wall.p[w]);
            viscous = 2 * vw - sumVW / sumW;
        } else {
            wall.p[w] = eos.backgroundPressure;
            wall.rho[w] = eos.rho0;
            viscous = vw;
        }
    }
}

}  // namespace sph
