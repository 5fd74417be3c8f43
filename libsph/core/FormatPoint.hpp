#pragma once
// Description
//     A point as "(x, y)" and a number as "1e-06" (six significant digits) for messages.

#include "core/Types.hpp"

#include <sstream>
#include <string>

namespace sph {

inline std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

template <int D>
std::string formatPoint(const Real* p) {
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < D; ++d) s << (d ? ", " : "") << p[d];
    s << ")";
    return s.str();
}

template <int D>
std::string formatPoint(const Vec<D>& p) {
    return formatPoint<D>(p.data());
}

}  // namespace sph
