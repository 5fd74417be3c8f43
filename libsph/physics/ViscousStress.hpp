#pragma once
// Description
//     The viscous stress of a Newtonian fluid written with the shear-rate tensor, as Liu & Liu
//     (2003, Smoothed Particle Hydrodynamics, ch. 4) write it:
//       eps_i^ab = sum_j V_j (v_ji^b d_a W_ij + v_ji^a d_b W_ij) - 2/3 delta^ab sum_j V_j v_ji . grad_i W_ij
//       dv_i^a/dt += sum_j m_j (mu_i eps_i^ab / rho_i^2 + mu_j eps_j^ab / rho_j^2) d_b W_ij
//     (V_j = m_j / rho_j, v_ji = v_j - v_i, d_a W_ij the derivative with respect to x_i^a,
//     mu = rho nu). eps_i is the SPH estimate of grad v + grad v^T - 2/3 div v I (exact for a
//     linear velocity on a full lattice), and the second sum its divergence: nu Laplacian(v)
//     for a divergence-free flow; on a regular lattice it carries the square of the lattice's
//     gradient moment M (sum_j V_j x_ji d_x W_ij, 1.0105 for the cubic spline at h = 1.3 dx),
//     so a Poiseuille flow comes out slower than with Morris's term (figures:
//     etc/doc/validation.md). It needs eps of every particle before the acceleration pass (a pass over
//     the recorded neighbours). A no-slip wall enters eps_i with its extrapolated velocity,
//     and the acceleration through Morris's pair term with that velocity (LaminarViscosity.hpp):
//     with eps_j = eps_i for the wall particles instead, the wall's shear gradient is lost and
//     the Poiseuille flow came out 12% off. (sphSchemes: viscosity {type: stress})

#include "core/Types.hpp"

namespace sph {

template <int D>
using Mat = Eigen::Matrix<Real, D, D>;

struct ViscousStress {
    Real nu = 0;

    //- Add neighbour j's part to the shear rate eps_i
    template <int D>
    static void addShearRate(Mat<D>& eps, Real Vj, const Vec<D>& vJI, const Vec<D>& gradW) {
        const Mat<D> g = Vj * (gradW * vJI.transpose());  // g(a, b) = V_j v_ji^b d_a W
        eps += g + g.transpose();
        eps.diagonal().array() -= (2.0 / 3.0) * g.trace();
    }
    //- The vector added to dv_i/dt by neighbour j; epsIOverRhoI = eps_i / rho_i, once per particle
    template <int D>
    Vec<D> acceleration(Real mJ, const Mat<D>& epsIOverRhoI, Real rhoJ, const Mat<D>& epsJ, const Vec<D>& gradW) const {
        return (mJ * nu) * ((epsIOverRhoI + epsJ / rhoJ) * gradW);
    }
};

}  // namespace sph
