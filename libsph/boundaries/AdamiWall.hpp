#pragma once
// Description
//     Generalised wall boundary of Adami, Hu & Adams (2012, J. Comput. Phys. 231, 7057):
//     before each force evaluation, every wall (or body) particle w takes the pressure
//     extrapolated from the fluid around it, including the hydrostatic and the wall
//     acceleration terms,
//       p_w = ( sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ) / sum_f W_wf,
//     and its density from the equation of state, rho_w = rho(p_w). A wall particle with no
//     fluid in its support takes p = backgroundPressure, rho = rho0. In the force pass the
//     walls then act on the fluid through the same pressure-gradient term as fluid
//     neighbours; the viscous term sees the wall's velocity (no-slip) or is off (free-slip).

#include "core/Types.hpp"
#include "kernels/Kernels.hpp"
#include "neighbours/CellList.hpp"
#include "physics/EquationOfState.hpp"

namespace sph {

template <int D>
struct FluidArrays {
    const Real *x, *v, *rho, *p, *m;
    std::size_t n;
};

template <int D>
struct SolidArrays {
    const Real* x;
    Real *rho, *p;
    std::size_t n;
    Vec<D> acceleration = Vec<D>::Zero();  // of the solid (moving bodies)
};

template <int D, class Kernel>
void extrapolateWallPressure(const CellGrid<D>& grid, const std::vector<Label>& fluidStart, const FluidArrays<D>& fluid,
                             const std::vector<long>& wallCells, SolidArrays<D> wall, const Vec<D>& gravity, Real h,
                             const EquationOfState& eos) {
    const KernelAt<Kernel, D> kernel(h);
    const Real support2 = kernel.support2;
    const Vec<D> g = gravity - wall.acceleration;
#pragma omp parallel for schedule(static)
    for (std::size_t w = 0; w < wall.n; ++w) {
        const Eigen::Map<const Vec<D>> xw(wall.x + w * D);
        Real sumW = 0, sumPW = 0;
        Vec<D> sumRhoRW = Vec<D>::Zero();
        forNeighbourRanges<D>(grid, fluidStart, wallCells[w], [&](Label begin, Label end) {
            for (Label f = begin; f < end; ++f) {
                const Vec<D> r = xw - Eigen::Map<const Vec<D>>(fluid.x + f * D);
                const Real r2 = r.squaredNorm();
                if (r2 >= support2) continue;
                const Real W = kernel.W(std::sqrt(r2));
                sumW += W;
                sumPW += fluid.p[f] * W;
                sumRhoRW += (fluid.rho[f] * W) * r;
            }
        });
        if (sumW > 0) {
            wall.p[w] = (sumPW + g.dot(sumRhoRW)) / sumW;
            wall.rho[w] = eos.density(wall.p[w]);
        } else {
            wall.p[w] = eos.backgroundPressure;
            wall.rho[w] = eos.rho0;
        }
    }
}

}  // namespace sph
