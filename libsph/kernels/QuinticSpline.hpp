#pragma once
// Description
//     Quintic spline kernel (Morris, Fox & Zhu 1997), support radius 3h.
//     W = sigma [(3-q)^5 - 6(2-q)^5 + 15(1-q)^5] (terms where positive),
//     sigma = 1/(120h), 7/(478 pi h^2), 1/(120 pi h^3) in 1D, 2D, 3D (the 3D value
//     3/(359 pi h^3) quoted in some texts integrates to 1.0028, not 1).

#include "core/Types.hpp"

#include <cmath>

namespace sph {

struct QuinticSpline {
    static constexpr const char* name = "quinticSpline";
    static constexpr Real support = 3;

    template <int D>
    static Real sigma(Real h) {
        if constexpr (D == 1) return 1.0 / (120.0 * h);
        if constexpr (D == 2) return 7.0 / (478.0 * M_PI * h * h);
        return 1.0 / (120.0 * M_PI * h * h * h);
    }
    //- Shape f(q) and its derivative: W = sigma f(r/h), dW/dr = sigma f'(r/h) / h
    template <int D>
    static Real f(Real q) {
        return pow5(3 - q) - 6 * pow5(2 - q) + 15 * pow5(1 - q);
    }
    template <int D>
    static Real df(Real q) {
        return -5 * (pow4(3 - q) - 6 * pow4(2 - q) + 15 * pow4(1 - q));
    }
    template <int D>
    static Real dfOverQ(Real q) {
        return df<D>(q) / q;
    }
    template <int D>
    static Real W(Real r, Real h) {
        return sigma<D>(h) * f<D>(r / h);
    }
    template <int D>
    static Real dWdr(Real r, Real h) {
        return sigma<D>(h) * df<D>(r / h) / h;
    }

private:
    static Real pow4(Real x) { return x > 0 ? x * x * x * x : 0; }
    static Real pow5(Real x) { return x > 0 ? x * x * x * x * x : 0; }
};

}  // namespace sph
