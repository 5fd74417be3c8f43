// Kernels: unit integral (the normalisation of each dimension), compact support, and dW/dr
// equal to the derivative of W; the pair loops' (dW/dr) / r equal to dW/dr over r.

#include "kernels/Kernels.hpp"

#include <gtest/gtest.h>

using namespace sph;

namespace {

// Integral of W over space by the midpoint rule on a lattice of spacing s = h/n
template <class K, int D>
double integral(double h, int n) {
    const double s = h / n, R = K::support * h;
    const int m = static_cast<int>(std::ceil(R / s));
    double sum = 0;
    int i[3] = {0, 0, 0};
    for (i[0] = -m; i[0] < m; ++i[0])
        for (i[1] = (D > 1 ? -m : 0); i[1] < (D > 1 ? m : 1); ++i[1])
            for (i[2] = (D > 2 ? -m : 0); i[2] < (D > 2 ? m : 1); ++i[2]) {
                double r2 = 0;
                for (int d = 0; d < D; ++d) r2 += (i[d] + 0.5) * s * (i[d] + 0.5) * s;
                sum += K::template W<D>(std::sqrt(r2), h);
            }
    return sum * std::pow(s, D);
}

template <class K>
void checkKernel() {
    const double h = 0.37;
    EXPECT_NEAR((integral<K, 1>(h, 400)), 1.0, 1e-6) << K::name << " 1D";
    EXPECT_NEAR((integral<K, 2>(h, 100)), 1.0, 1e-5) << K::name << " 2D";
    EXPECT_NEAR((integral<K, 3>(h, 20)), 1.0, 2e-4) << K::name << " 3D";
    EXPECT_EQ(K::template W<2>(1.000001 * K::support * h, h), 0.0);
    EXPECT_EQ(K::template dWdr<2>(1.000001 * K::support * h, h), 0.0);
    EXPECT_GT(K::template W<2>(0.99 * K::support * h, h), 0.0);
    for (double q : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9, 2.5}) {
        if (q >= K::support) continue;
        const double r = q * h, e = 1e-6 * h;
        const double numeric = (K::template W<2>(r + e, h) - K::template W<2>(r - e, h)) / (2 * e);
        EXPECT_NEAR(K::template dWdr<2>(r, h), numeric, 1e-6 * std::fabs(K::template W<2>(0, h)) / h)
            << K::name << " q = " << q;
    }
    // the pair loops' factor (dW/dr) / r, computed from f'(q)/q, in every dimension
    for (double q : {0.05, 0.5, 0.99, 1.01, 1.5, 1.9, 2.5}) {
        if (q >= K::support) continue;
        const double r = q * h, tolerance = 1e-13 * std::fabs(K::template dWdr<2>(0.5 * h, h)) / h;
        EXPECT_NEAR((KernelAt<K, 1>(h).gradientFactor(r)), K::template dWdr<1>(r, h) / r, tolerance) << K::name;
        EXPECT_NEAR((KernelAt<K, 2>(h).gradientFactor(r)), K::template dWdr<2>(r, h) / r, tolerance) << K::name;
        EXPECT_NEAR((KernelAt<K, 3>(h).gradientFactor(r)), K::template dWdr<3>(r, h) / r, tolerance) << K::name;
    }
    EXPECT_EQ((KernelAt<K, 2>(h).gradientFactor(1.000001 * K::support * h)), 0.0);
}

}  // namespace

TEST(kernel, cubicSpline) { checkKernel<CubicSpline>(); }
TEST(kernel, wendlandC2) { checkKernel<WendlandC2>(); }
TEST(kernel, quinticSpline) { checkKernel<QuinticSpline>(); }

TEST(kernel, supportByName) {
    EXPECT_EQ(kernelSupport("cubicSpline"), 2.0);
    EXPECT_EQ(kernelSupport("wendlandC2"), 2.0);
    EXPECT_EQ(kernelSupport("quinticSpline"), 3.0);
    EXPECT_THROW(kernelSupport("gaussian"), Error);
}
