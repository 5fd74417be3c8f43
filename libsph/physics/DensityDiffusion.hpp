#pragma once
// Description
//     Density diffusion of delta-SPH, added to the continuity equation between fluid particles:
//       d rho_i / dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,   V_j = m_j / rho_j
//     molteniColagrossi (Molteni & Colagrossi 2009): psi_ij = 2 (rho_j - rho_i) r_ji / |r_ij|^2
//     fourtakas (Fourtakas et al. 2019): the same with the hydrostatic part of the density
//       difference removed, rho_j - rho_i - rho^H_ji, rho^H_ji = rho0 ((1 + rho0 g z_ij / B)^(1/gamma) - 1),
//       z_ij = z_i - z_j the height difference, B = rho0 c0^2 / gamma; without it a column at
//       rest is diffused away from hydrostatic equilibrium.
//     (sphSchemes: densityDiffusion {type: none | molteniColagrossi | fourtakas, delta})

#include "core/Types.hpp"

#include <cmath>

namespace sph {

enum class DensityDiffusionType { none, molteniColagrossi, fourtakas };

template <DensityDiffusionType type>
struct DensityDiffusion {
    Real coefficient = 0;   // delta h c0
    Real rho0 = 1000, rho0gOverB = 0, inverseGamma = 1.0 / 7.0;

    //- Contribution of neighbour j; rIJ = x_i - x_j, zIJ = height difference z_i - z_j
    template <int D>
    Real rate(Real rhoI, Real rhoJ, Real mJ, const Vec<D>& rIJ, Real r2, Real zIJ, const Vec<D>& gradW) const {
        if constexpr (type == DensityDiffusionType::none) {
            return 0;
        } else {
            Real difference = rhoJ - rhoI;
            if constexpr (type == DensityDiffusionType::fourtakas)
                difference -= rho0 * (std::pow(1 + rho0gOverB * zIJ, inverseGamma) - 1);
            // psi_ij . grad W with r_ji = -r_ij
            return coefficient * 2 * difference * (-rIJ.dot(gradW)) / r2 * mJ / rhoJ;
        }
    }
};

}  // namespace sph
