#pragma once
// Description
//     Cubic B-spline kernel (Monaghan & Lattanzio 1985), support radius 2h.
//     W = sigma_D f(q), q = r/h; sigma = 2/(3h), 10/(7 pi h^2), 1/(pi h^3) in 1D, 2D, 3D.

#include "core/Types.hpp"

#include <algorithm>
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
    //- Shape f(q) and its derivative: W = sigma f(r/h), dW/dr = sigma f'(r/h) / h; written
    //  with positive parts, f = (2 - q)+^3 / 4 - (1 - q)+^3 (= 1 - 3/2 q^2 + 3/4 q^3 below
    //  q = 1), so that the pair loops take no branch on which piece a neighbour is in (half
    //  the neighbours are in each: the branch was mispredicted half the time)
    template <int D>
    static Real f(Real q) {
        const Real a = std::max<Real>(2 - q, 0), b = std::max<Real>(1 - q, 0);
        return 0.25 * a * a * a - b * b * b;
    }
    template <int D>
    static Real df(Real q) {
        const Real a = std::max<Real>(2 - q, 0), b = std::max<Real>(1 - q, 0);
        return -0.75 * a * a + 3 * b * b;
    }
    template <int D>
    static Real dfOverQ(Real q) {
        return df<D>(q) / q;
    }
    template <int D>
    static Real W(Real r, Real h) {
        return sigma<D>(h) * f<D>(r / h);
    }
    //- dW/dr
    template <int D>
    static Real dWdr(Real r, Real h) {
        return sigma<D>(h) * df<D>(r / h) / h;
    }
};

}  // namespace sph
