#pragma once
// Description
//     Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012), support radius 2h.
//     2D/3D: W = alpha (1 - q/2)^4 (2q + 1), alpha = 7/(4 pi h^2), 21/(16 pi h^3);
//     1D:    W = alpha (1 - q/2)^3 (1.5q + 1), alpha = 5/(8h).

#include "core/Types.hpp"

#include <cmath>

namespace sph {

struct WendlandC2 {
    static constexpr const char* name = "wendlandC2";
    static constexpr Real support = 2;

    template <int D>
    static Real sigma(Real h) {
        if constexpr (D == 1) return 5.0 / (8.0 * h);
        if constexpr (D == 2) return 7.0 / (4.0 * M_PI * h * h);
        return 21.0 / (16.0 * M_PI * h * h * h);
    }
    //- Shape f(q) and its derivative: W = sigma f(r/h), dW/dr = sigma f'(r/h) / h
    template <int D>
    static Real f(Real q) {
        if (q >= 2) return 0;
        const Real s = 1 - 0.5 * q;
        if constexpr (D == 1) return s * s * s * (1.5 * q + 1);
        return s * s * s * s * (2 * q + 1);
    }
    template <int D>
    static Real df(Real q) {
        if (q >= 2) return 0;
        const Real s = 1 - 0.5 * q;
        if constexpr (D == 1) return -3 * q * s * s;
        return -5 * q * s * s * s;
    }
    //- f'(q) / q without the division (finite at q = 0)
    template <int D>
    static Real dfOverQ(Real q) {
        if (q >= 2) return 0;
        const Real s = 1 - 0.5 * q;
        if constexpr (D == 1) return -3 * s * s;
        return -5 * s * s * s;
    }
    template <int D>
    static Real W(Real r, Real h) {
        return sigma<D>(h) * f<D>(r / h);
    }
    template <int D>
    static Real dWdr(Real r, Real h) {
        return sigma<D>(h) * df<D>(r / h) / h;
    }
};

}  // namespace sph
