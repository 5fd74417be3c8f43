#pragma once
// Description
//     Density diffusion of delta-SPH, added to the continuity equation between fluid particles:
//       d rho_i / dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,   V_j = m_j / rho_j
//     molteniColagrossi (Molteni & Colagrossi 2009): psi_ij = 2 (rho_j - rho_i) r_ji / |r_ij|^2
//     fourtakas (Fourtakas et al. 2019): the same with the hydrostatic part of the density
//       difference removed, rho_j - rho_i - rho^H_ji, so that a fluid at rest under gravity
//       is not diffused away from hydrostatic equilibrium. Fourtakas et al. write rho^H_ji
//       about the free surface, rho0 ((1 + rho0 g z_ij / B)^(1/gamma) - 1); here it is the
//       same hydrostatic difference taken about particle i's own state,
//         rho^H_ji = rho(p_i + rho_i g z_ij) - rho_i   (z_ij = z_i - z_j, height difference),
//       expanded to second order in z_ij. Both agree at the free surface; at depth the
//       surface form leaves a spurious density source (a still column's pressure creeps up),
//       the local form far less (tests/unit/physics/pairTermsTest.cpp, densityDiffusion).
//     antuono (Antuono et al. 2010, Marrone et al. 2011): psi_ij = 2 (rho_j - rho_i) r_ji / |r_ij|^2
//       - (<grad rho>_i + <grad rho>_j), with the renormalised density gradient
//       <grad rho>_i = sum_j (rho_j - rho_i) L_i grad_i W_ij V_j, L_i = [sum_j r_ji (x) grad_i W_ij V_j]^-1,
//       computed in a pass of its own before the density pass; the term vanishes for any
//       linear density field, so the hydrostatic one is left (almost) alone too.
//     (sphSchemes: densityDiffusion {type: none | molteniColagrossi | fourtakas | antuono, delta})

#include "core/Types.hpp"

#include <cmath>

namespace sph {

enum class DensityDiffusionType { none, molteniColagrossi, fourtakas, antuono };

template <DensityDiffusionType type>
struct DensityDiffusion {
    Real coefficient = 0;  // delta h c0
    Real g = 0;  // |gravity|
    Real rho0 = 1000, B = 1, inverseGamma = 1.0 / 7.0, backgroundPressure = 0;
    bool linearEquationOfState = false;  // then B is c0^2

    //- Hydrostatic density difference rho^H_ji = c1 z + c2 z^2 about particle i's density
    struct Local {
        Real c1 = 0, c2 = 0;
    };
    Local local(Real rhoI) const {
        if constexpr (type != DensityDiffusionType::fourtakas) {
            return {};
        } else {
            if (linearEquationOfState) return {rhoI * g / B, 0};
            // rho(p) = rho0 X^(1/gamma), X = (p - pb)/B + 1 = (rho/rho0)^gamma; u = rho_i g z / (B X_i)
            const Real x = rhoI / rho0, x2 = x * x;
            const Real X = inverseGamma == 1.0 / 7.0 ? x2 * x2 * x2 * x : std::pow(x, 1 / inverseGamma);
            const Real k = rhoI * g / (B * X);
            return {rhoI * inverseGamma * k, rhoI * inverseGamma * (inverseGamma - 1) * 0.5 * k * k};
        }
    }

    //- Contribution of neighbour j of volume V_j = m_j / rho_j; gradientFactor F is
    //  (dW/dr) / r, so that grad_i W_ij = F r_ij and psi_ij . grad_i W_ij = -2 (rho_j - rho_i) F;
    //  zIJ = height difference z_i - z_j
    Real rate(Real rhoI, Real rhoJ, Real volumeJ, Real gradientFactor, Real zIJ, const Local& hydrostatic) const {
        if constexpr (type == DensityDiffusionType::none) {
            return 0;
        } else {
            Real difference = rhoJ - rhoI;
            if constexpr (type == DensityDiffusionType::fourtakas)
                difference -= (hydrostatic.c1 + hydrostatic.c2 * zIJ) * zIJ;
            return -2 * coefficient * difference * gradientFactor * volumeJ;
        }
    }

    //- antuono: the correction -(<grad rho>_i + <grad rho>_j) . grad_i W_ij V_j, to add to rate()
    template <int D>
    Real gradientCorrection(const Real* gradRhoI, const Real* gradRhoJ, const Vec<D>& gradW, Real volumeJ) const {
        const Eigen::Map<const Vec<D>> gi(gradRhoI), gj(gradRhoJ);
        return -coefficient * (gi + gj).dot(gradW) * volumeJ;
    }
};

}  // namespace sph
