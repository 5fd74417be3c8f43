#pragma once
// Description
//     Pressure gradient term of the momentum equation, both forms of the SPH literature:
//       symmetric:   dv_i/dt = - sum_j m_j (p_i + p_j) / (rho_i rho_j) grad_i W_ij
//       squared:     dv_i/dt = - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij
//     (sphSchemes: pressureGradient symmetric | squared). Both conserve linear momentum.

#include "core/Types.hpp"

namespace sph {

enum class PressureGradientForm { symmetric, squared };

template <PressureGradientForm form>
struct PressureGradient {
    //- The scalar s with dv_i/dt += -m_j s grad_i W_ij
    static Real factor(Real pI, Real rhoI, Real pJ, Real rhoJ) {
        if constexpr (form == PressureGradientForm::symmetric) return (pI + pJ) / (rhoI * rhoJ);
        return pI / (rhoI * rhoI) + pJ / (rhoJ * rhoJ);
    }
    //- The same from the inverse densities 1/rho, which the pair loops compute once per
    //  particle (no division per pair)
    static Real factorOfInverse(Real pI, Real inverseRhoI, Real pJ, Real inverseRhoJ) {
        if constexpr (form == PressureGradientForm::symmetric) return (pI + pJ) * inverseRhoI * inverseRhoJ;
        return pI * inverseRhoI * inverseRhoI + pJ * inverseRhoJ * inverseRhoJ;
    }
};

}  // namespace sph
