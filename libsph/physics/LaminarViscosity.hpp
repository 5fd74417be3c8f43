#pragma once
// Description
//     Laminar viscosity of Morris, Fox & Zhu (1997, J. Comput. Phys. 136), the viscous term
//     of a Newtonian fluid of kinematic viscosity nu (mu = rho nu):
//       dv_i/dt += sum_j m_j (mu_i + mu_j) (r_ij . grad_i W_ij) / (rho_i rho_j (r_ij^2 + 0.01 h^2)) v_ij
//     It approximates nu Laplacian(v) (tested against the lattice Laplacian of a quadratic
//     velocity). (sphSchemes: viscosity {type: laminar}; nu in constant/fluidProperties)

#include "core/Types.hpp"

namespace sph {

struct LaminarViscosity {
    Real nu = 0, h = 1;

    //- The vector added to dv_i/dt by neighbour j
    template <int D>
    Vec<D> acceleration(Real mJ, Real rhoI, Real rhoJ, const Vec<D>& rIJ, Real r2, const Vec<D>& gradW,
                        const Vec<D>& vIJ) const {
        const Real muSum = nu * (rhoI + rhoJ);
        return (mJ * muSum * rIJ.dot(gradW) / (rhoI * rhoJ * (r2 + 0.01 * h * h))) * vIJ;
    }
};

}  // namespace sph
