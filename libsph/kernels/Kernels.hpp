#pragma once
// Description
//     The registered smoothing kernels, chosen by name in system/sphSchemes (kernel:) and
//     dispatched once, outside the particle loops, by withKernel.

#include "core/Error.hpp"
#include "kernels/CubicSpline.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"

#include <string>

namespace sph {

//- Call f(Kernel{}) with the kernel type named name
template <class F>
decltype(auto) withKernel(const std::string& name, F&& f) {
    if (name == CubicSpline::name) return f(CubicSpline{});
    if (name == WendlandC2::name) return f(WendlandC2{});
    if (name == QuinticSpline::name) return f(QuinticSpline{});
    fail("unknown kernel '" + name + "' (expected cubicSpline, wendlandC2 or quinticSpline)");
}

//- Support radius of the named kernel in units of h
inline Real kernelSupport(const std::string& name) {
    return withKernel(name, [](auto kernel) { return decltype(kernel)::support; });
}

}  // namespace sph
