#pragma once
// Description
//     Density by summation instead of the continuity equation (Liu & Liu 2003, eqs. 4.26/4.27):
//       summation:            rho_i = sum_j m_j W_ij                     (j = i included)
//       normalisedSummation:  rho_i = sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij
//     The normalised form (Randles & Libersky 1996) keeps rho = rho0 in a uniform fluid up to
//     a free surface, where plain summation drops to 0.76 rho0 (a truncated kernel). But it
//     is a weighted mean of the neighbours' densities: compressing the particles raises
//     numerator and denominator alike, so used alone as the density it never responds to
//     compression (a still tank collapsed through its floor in 0.45 s). It is therefore not
//     offered as a density method; it serves as a Shepard filter of a continuity density.
//     Walls and bodies enter both sums with their mass and density.
//     (sphSchemes: density summation | continuity)

#include "core/Types.hpp"

namespace sph {

struct SummationDensity {
    Real mass = 0, volume = 0;  // sum_j m_j W_ij, sum_j (m_j / rho_j) W_ij

    void add(Real mJ, Real rhoJ, Real W) {
        mass += mJ * W;
        volume += mJ / rhoJ * W;
    }
    Real density(bool normalised) const { return normalised ? mass / volume : mass; }
};

}  // namespace sph
