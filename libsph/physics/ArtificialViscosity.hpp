#pragma once
// Description
//     Monaghan's artificial viscosity (Monaghan 1992), acting on approaching pairs only:
//       Pi_ij = (-alpha c mu_ij + beta mu_ij^2) / rho_ij   when v_ij . r_ij < 0, else 0
//       mu_ij = h v_ij . r_ij / (r_ij^2 + 0.01 h^2)
//     with c the speed of sound (c0, or the pair's mean for a gas) and rho_ij the mean density; dv_i/dt += -m_j Pi_ij grad_i W_ij.
//     (sphSchemes: viscosity {type: artificial, alpha, beta})

#include "core/Types.hpp"

#include <algorithm>

namespace sph {

struct ArtificialViscosity {
    Real alpha = 0.02, beta = 0, c = 1, h = 1;

    template <int D>
    Real pi(const Vec<D>& vIJ, const Vec<D>& rIJ, Real r2, Real rhoI, Real rhoJ) const {
        return pi<D>(vIJ, rIJ, r2, rhoI, rhoJ, c);
    }
    //- With the pair's mean speed of sound cIJ (a gas, whose speed of sound varies)
    template <int D>
    Real pi(const Vec<D>& vIJ, const Vec<D>& rIJ, Real r2, Real rhoI, Real rhoJ, Real cIJ) const {
        return pi(vIJ.dot(rIJ), r2, rhoI, rhoJ, cIJ);
    }
    //- mu_ij from v_ij . r_ij and r_ij^2 (0 for a pair that does not approach)
    Real mu(Real vIJDotRIJ, Real r2) const { return h * std::min<Real>(vIJDotRIJ, 0) / (r2 + 0.01 * h * h); }
    //- From mu_ij (the neighbour list's, computed by the density pass)
    Real piOfMu(Real mu, Real rhoI, Real rhoJ, Real cIJ) const {
        return 2 * mu * (-alpha * cIJ + beta * mu) / (rhoI + rhoJ);
    }
    //- From v_ij . r_ij (the pair loops' scalar form)
    Real pi(Real vIJDotRIJ, Real r2, Real rhoI, Real rhoJ, Real cIJ) const {
        // without a branch on the sign (half the pairs approach: the branch was mispredicted
        // half the time) and with one division: mu / rho_ij and mu from 1 / ((r^2 + eps) rho_ij)
        const Real vr = std::min<Real>(vIJDotRIJ, 0), rhoSum = rhoI + rhoJ;
        const Real muOverRhoSum = h * vr / ((r2 + 0.01 * h * h) * rhoSum);
        return 2 * muOverRhoSum * (-alpha * cIJ + beta * muOverRhoSum * rhoSum);
    }
};

}  // namespace sph
