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

//- A kernel at a fixed smoothing length, its constants computed once (for the particle loops)
template <class K, int D>
struct KernelAt {
    Real h, invH, sigma, support, support2, gradientScale;
    explicit KernelAt(Real h_)
        : h(h_),
          invH(1 / h_),
          sigma(K::template sigma<D>(h_)),
          support(K::support * h_),
          support2(support * support),
          gradientScale(sigma * invH * invH) {}
    Real W(Real r) const { return sigma * K::template f<D>(r * invH); }
    //- (dW/dr) / r: the factor that turns r_ij into grad_i W_ij, sigma/h^2 f'(q)/q (a kernel
    //  whose f'(q)/q has a closed form spares the pair loops a division)
    Real gradientFactor(Real r) const { return gradientScale * K::template dfOverQ<D>(r * invH); }
};

//- Support radius of the named kernel in units of h
inline Real kernelSupport(const std::string& name) {
    return withKernel(name, [](auto kernel) { return decltype(kernel)::support; });
}

}  // namespace sph
