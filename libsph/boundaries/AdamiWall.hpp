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
#include "neighbours/CompactWithin.hpp"
#include "particles/ParticleViews.hpp"
#include "physics/EquationOfState.hpp"

namespace sph {

//- Per wall particle, the fluid within the support compacted first (compactWithin), then
//  the sums in a loop the compiler vectorises, as the density pass does
template <int D, class Kernel, bool Periodic>
void extrapolateWallPressureOf(const CellGrid<D>& grid, const std::vector<Label>& fluidStart,
                               const FluidArrays<D>& fluid, const std::vector<long>& wallCells, SolidArrays<D> wall,
                               const Vec<D>& gravity, Real h, const EquationOfState& eos,
                               const FluidNeighbours<D>* image) {
    const KernelAt<Kernel, D> kernel(h);
    ThreadSplit equal;  // (where the run keeps no split of the set: equal counts)
    ThreadSplit& split = wall.split ? *wall.split : equal;
#pragma omp parallel
    {
        // the fluid's and the image's cell ranges, kept while the wall particles (in cell
        // order) share a cell
        NeighbourRanges fluidRanges, imageRanges;
        long rangesCell = -1;
        std::vector<std::int32_t> row;  // the fluid within the support of a wall particle (grown, never shrunk)
        // (the wall particles far from the fluid cost little: the split by last time's cost)
        split.forEach(wall.n, [&](std::size_t w) {
            const Real* xw = wall.x + w * D;
            const Vec<D> g = gravity - (wall.particleAcceleration
                                            ? Vec<D>(Eigen::Map<const Vec<D>>(wall.particleAcceleration + w * D))
                                            : wall.acceleration);
            Real sumW = 0, sumPW = 0, sumRhoRW[3] = {0, 0, 0}, sumVW[3] = {0, 0, 0};
            if (wallCells[w] != rangesCell) {
                gatherNeighbourRanges<D>(grid, fluidStart, wallCells[w], fluidRanges);
                if (image) gatherNeighbourRanges<D>(grid, *image->start, wallCells[w], imageRanges);
                rangesCell = wallCells[w];
            }
            auto gather = [&](const NeighbourRanges& ranges, const FluidArrays<D>& from) {
                std::size_t candidates = 0;
                for (int k = 0; k < ranges.count; ++k)
                    candidates += static_cast<std::size_t>(ranges.end(k) - ranges.begin(k));
                if (row.size() < candidates + 8) row.resize(candidates + 8);
                const std::size_t n = compactWithin<D, Periodic>(grid, ranges, xw, from.x, kernel.support2, -1, 1, 0,
                                                                 row.data(), 0, row.size());
                if (n == 0) return;  // (most wall particles: no vector loop set up and reduced for nothing)
                const Real *x = from.x, *v = from.v, *p = from.p, *rho = from.rho;
                const std::int32_t* js = row.data();
                Real sW = 0, sP = 0, r0 = 0, r1 = 0, r2 = 0, v0 = 0, v1 = 0, v2 = 0;
#pragma omp simd reduction(+ : sW, sP, r0, r1, r2, v0, v1, v2)
                for (std::size_t k = 0; k < n; ++k) {
                    const std::size_t j = static_cast<std::size_t>(js[k]);
                    Real r[D], rr = 0;
                    for (int d = 0; d < D; ++d) {
                        r[d] = xw[d] - x[j * D + d];
                        if constexpr (Periodic) r[d] = grid.nearestImage(d, r[d]);
                        rr += r[d] * r[d];
                    }
                    const Real W = kernel.W(std::sqrt(rr)), rhoW = rho[j] * W;
                    sW += W;
                    sP += p[j] * W;
                    r0 += rhoW * r[0], v0 += W * v[j * D];
                    if constexpr (D > 1) r1 += rhoW * r[1], v1 += W * v[j * D + 1];
                    if constexpr (D > 2) r2 += rhoW * r[2], v2 += W * v[j * D + 2];
                }
                sumW += sW, sumPW += sP;
                sumRhoRW[0] += r0, sumRhoRW[1] += r1, sumRhoRW[2] += r2;
                sumVW[0] += v0, sumVW[1] += v1, sumVW[2] += v2;
            };
            gather(fluidRanges, fluid);
            if (image) gather(imageRanges, image->arrays);
            const Eigen::Map<const Vec<D>> vw(wall.v + w * D), rhoRW(sumRhoRW), vW(sumVW);
            Eigen::Map<Vec<D>> viscous(wall.viscousVelocity + w * D);
            if (sumW > 0) {
                wall.p[w] = eos.floored((sumPW + g.dot(rhoRW)) / sumW);
                wall.rho[w] = eos.density(wall.p[w]);
                viscous = 2 * vw - vW / sumW;
            } else {
                wall.p[w] = eos.backgroundPressure;
                wall.rho[w] = eos.rho0;
                viscous = vw;
            }
        });
    }
}

template <int D, class Kernel>
void extrapolateWallPressure(const CellGrid<D>& grid, const std::vector<Label>& fluidStart, const FluidArrays<D>& fluid,
                             const std::vector<long>& wallCells, SolidArrays<D> wall, const Vec<D>& gravity, Real h,
                             const EquationOfState& eos, const FluidNeighbours<D>* image = nullptr) {
    if (grid.anyPeriodic)
        extrapolateWallPressureOf<D, Kernel, true>(grid, fluidStart, fluid, wallCells, wall, gravity, h, eos, image);
    else
        extrapolateWallPressureOf<D, Kernel, false>(grid, fluidStart, fluid, wallCells, wall, gravity, h, eos, image);
}

}  // namespace sph
