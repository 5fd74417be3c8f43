#pragma once
// Description
//     The force and moment the fluid exerts on a wall or body set: minus the force the set
//     exerts on the fluid through the same pair terms the fluid's momentum equation uses,
//       F = sum_b sum_f m_f m_b (s_fb + Pi_fb) grad_f W_fb,
//     s the pressure-gradient factor (pressure part) and Pi the artificial viscosity (viscous
//     part, with no-slip walls; or the laminar term), so that fluid and body exchange
//     momentum exactly (the wall's pressure in s_fb raised by WallImpact where it is on, with
//     the fluid particles' q n and v . n of the acceleration pass). The moment
//     is taken about a reference point: M = sum_b (x_b - x_ref) x F_b (a scalar in 2D).

#include "boundaries/AdamiWall.hpp"
#include "boundaries/WallImpact.hpp"
#include "kernels/Kernels.hpp"
#include "physics/ArtificialViscosity.hpp"
#include "physics/LaminarViscosity.hpp"
#include "physics/PressureGradient.hpp"

#include <Eigen/Geometry>

namespace sph {

template <int D>
struct SolidLoads {
    Vec<D> pressureForce = Vec<D>::Zero(), viscousForce = Vec<D>::Zero();
    Eigen::Matrix<Real, D == 3 ? 3 : 1, 1> moment = Eigen::Matrix < Real, D == 3 ? 3 : 1, 1 > ::Zero();
};

template <int D, class Kernel, PressureGradientForm PG>
SolidLoads<D> computeSolidLoads(const CellGrid<D>& grid, const std::vector<Label>& fluidStart,
                                const FluidArrays<D>& fluid, const std::vector<long>& solidCells,
                                const SolidArrays<D>& solid, const Real* solidMass, Real h,
                                const ArtificialViscosity* viscosity, const LaminarViscosity* laminar,
                                const Vec<D>& referencePoint, const WallImpact& impact = {},
                                const Real* fluidNormal = nullptr, const Real* fluidNormalVelocity = nullptr) {
    const KernelAt<Kernel, D> kernel(h);
    SolidLoads<D> total;
    const bool impacts = impact.on() && solid.normal && fluidNormal && fluidNormalVelocity;
    for (std::size_t b = 0; b < solid.n; ++b) {
        const Eigen::Map<const Vec<D>> xb(solid.x + b * D), vb(solid.viscousVelocity + b * D), ub(solid.v + b * D);
        Vec<D> fp = Vec<D>::Zero(), fv = Vec<D>::Zero();
        forNeighbourRanges<D>(grid, fluidStart, solidCells[b], [&](Label begin, Label end) {
            for (Label f = begin; f < end; ++f) {
                Vec<D> r = Eigen::Map<const Vec<D>>(fluid.x + f * D) - xb;  // r_fb
                grid.minimumImage(r);
                const Real r2 = r.squaredNorm();
                if (r2 >= kernel.support2) continue;
                const Vec<D> gradW = kernel.gradientFactor(std::sqrt(r2)) * r;  // grad_f W_fb
                const Real mm = fluid.m[f] * solidMass[b];
                // the contact of the acceleration pass (WallImpact.hpp), q n of each fluid particle
                const Real q = impacts ? Eigen::Map<const Vec<D>>(fluidNormal + f * D).norm() : Real(0);
                const Real sp =
                    q > 0 ? impact.template factor<PG>(fluid.p[f], fluid.rho[f], solid.p[b], solid.rho[b], q,
                                                       fluidNormalVelocity[f],
                                                       ub.dot(Eigen::Map<const Vec<D>>(fluidNormal + f * D)) / q)
                          : PressureGradient<PG>::factor(fluid.p[f], fluid.rho[f], solid.p[b], solid.rho[b]);
                fp += (mm * sp) * gradW;
                const Vec<D> vfb = Eigen::Map<const Vec<D>>(fluid.v + f * D) - vb;
                if (viscosity) fv += (mm * viscosity->template pi<D>(vfb, r, r2, fluid.rho[f], solid.rho[b])) * gradW;
                // the laminar term's acceleration of f, times m_f, is minus the force on the body
                if (laminar)
                    fv -= fluid.m[f] * laminar->template acceleration<D>(solidMass[b], fluid.rho[f], solid.rho[b], r,
                                                                         r2, gradW, vfb);
            }
        });
        total.pressureForce += fp;
        total.viscousForce += fv;
        const Vec<D> arm = xb - referencePoint, F = fp + fv;
        if constexpr (D == 2) total.moment[0] += arm.x() * F.y() - arm.y() * F.x();
        if constexpr (D == 3) total.moment += arm.cross(F);
    }
    return total;
}

}  // namespace sph
