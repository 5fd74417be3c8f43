#pragma once
// Description
//     Continuity equation for the density (Monaghan 1992; Liu & Liu 2003, eq. 4.31 form):
//       d rho_i / dt = rho_i sum_j (m_j / rho_j) (v_i - v_j) . grad_i W_ij

#include "core/Types.hpp"

namespace sph {

struct ContinuityDensity {
    //- Contribution of neighbour j of volume V_j = m_j / rho_j to d rho_i / dt
    template <int D>
    static Real rate(Real rhoI, Real volumeJ, const Vec<D>& vIJ, const Vec<D>& gradW) {
        return rhoI * volumeJ * vIJ.dot(gradW);
    }
    //- The same from v_ij . grad_i W_ij (the pair loops' scalar form)
    static Real rate(Real rhoI, Real volumeJ, Real vIJDotGradW) { return rhoI * volumeJ * vIJDotGradW; }
};

}  // namespace sph
