#pragma once
// Description
//     Cubic B-spline kernel (Monaghan & Lattanzio 1985), support radius 2h.
//     W = sigma_D f(q), q = r/h; sigma = 2/(3h), 10/(7 pi h^2), 1/(pi h^3) in 1D, 2D, 3D.

#include "core/Types.hpp"

#include <cmath>

namespace sph {

struct CubicSpline {
    static constexpr const char* name = "cubicSpline";
    static constexpr Real support = 2;  // in units of h

    template <int D>
    static Real sigma(Real h) {
        if constexpr (D == 1) return 2.0 / (3.0 * h);
        if constexpr (D == 2) return 10.0 / (7.0 * M_PI * h * h);
        return 1.0 / (M_PI * h * h * h);
    }
    //- Shape f(q) and its derivative: W = sigma f(r/h), dW/dr = sigma f'(r/h) / h
    template <int D>
    static Real f(Real q) {
        if (q >= 2) return 0;
        return q < 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2 - q) * (2 - q) * (2 - q);
    }
    template <int D>
    static Real df(Real q) {
        if (q >= 2) return 0;
        return q < 1 ? -3 * q + 2.25 * q * q : -0.75 * (2 - q) * (2 - q);
    }
    template <int D>
    static Real W(Real r, Real h) { return sigma<D>(h) * f<D>(r / h); }
    //- dW/dr
    template <int D>
    static Real dWdr(Real r, Real h) { return sigma<D>(h) * df<D>(r / h) / h; }
};

}  // namespace sph
