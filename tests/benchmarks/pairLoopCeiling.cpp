// Description
//     The pair-loop ceiling of this machine: the dam break's pair terms (Wendland C2,
//     continuity with Fourtakas's diffusion, the symmetric pressure gradient and Monaghan's
//     viscosity) over a fixed lattice of fluid particles (jittered by up to 0.1 dx), each
//     particle's neighbours found once, in lattice order. Each step runs the solver's two
//     passes over them: the density pass (distance, kernel gradient and Monaghan's mu kept in
//     the row, the density rate) and the acceleration pass (from the kept gradients and mu, a
//     neighbour's p, 1/rho, rho and m side by side), in vectorised loops as the solver's
//     (sixteen pairs wide, a row's last eight eight wide), and nothing else: no cell search or compaction, no sort, no walls, no
//     integration. Its pairs/s is what the solver's pair loops could reach at best;
//     damBreakBench's pairs/s over it is the fraction the solver reaches (etc/doc/performance.md).
// Usage
//     pairLoopCeiling [-dimension 2|3] [-hdx 1.3] [-particles N] [-steps N] [-threads 1,2]

#include "kernels/Kernels.hpp"
#include "kernels/WendlandC2.hpp"
#include "neighbours/PaddedRow.hpp"
#include "physics/ArtificialViscosity.hpp"
#include "physics/ContinuityDensity.hpp"
#include "physics/DensityDiffusion.hpp"
#include "physics/PressureGradient.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using sph::Real;

namespace {

constexpr std::size_t lanes = 8;  // rows padded to whole vectors, as the solver's

template <int D>
struct Lattice {
    std::size_t n = 0, capacity = 0;
    std::vector<Real> x, v, rho, p, m, volume, inverseRho, pairData;
    std::vector<std::int32_t> count, row;
    std::vector<float> gradW, mu;
};

// n^(1/D) particles a side at spacing dx, jittered; rows of the neighbours within the support
template <int D>
Lattice<D> makeLattice(std::size_t particles, Real dx, Real support) {
    Lattice<D> L;
    const int side = static_cast<int>(std::lround(std::pow(double(particles), 1.0 / D)));
    L.n = 1;
    for (int d = 0; d < D; ++d) L.n *= static_cast<std::size_t>(side);
    std::mt19937 random(1);
    std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx), unit(-1, 1);
    L.x.resize(L.n * D), L.v.resize(L.n * D);
    L.rho.resize(L.n), L.p.resize(L.n), L.m.assign(L.n, 1000 * std::pow(dx, D));
    for (std::size_t i = 0; i < L.n; ++i) {
        std::size_t k = i;
        for (int d = 0; d < D; ++d, k /= static_cast<std::size_t>(side)) {
            L.x[i * D + d] = static_cast<Real>(k % static_cast<std::size_t>(side)) * dx + jitter(random);
            L.v[i * D + d] = unit(random);
        }
        L.rho[i] = 1000 * (1 + 0.01 * unit(random));
        L.p[i] = 1e4 * (1 + unit(random));
    }
    const int reach = static_cast<int>(std::ceil(support / dx)) + 1;
    int offsets = 1;
    for (int d = 0; d < D; ++d) offsets *= 2 * reach + 1;
    L.capacity = (static_cast<std::size_t>(offsets) + lanes - 1) / lanes * lanes;
    L.count.assign(L.n, 0), L.row.resize(L.n * L.capacity), L.gradW.assign(L.n * L.capacity * D, 0);
    L.mu.assign(L.n * L.capacity, 0);
    for (std::size_t i = 0; i < L.n; ++i) {
        int c[3] = {0, 0, 0};
        std::size_t k = i;
        for (int d = 0; d < D; ++d, k /= static_cast<std::size_t>(side)) c[d] = static_cast<int>(k % side);
        std::size_t found = 0;
        for (int o = 0; o < offsets; ++o) {
            int q = o;
            std::size_t j = 0, stride = 1;
            bool inside = true;
            for (int d = 0; d < D; ++d, q /= 2 * reach + 1, stride *= static_cast<std::size_t>(side)) {
                const int cj = c[d] + q % (2 * reach + 1) - reach;
                inside &= cj >= 0 && cj < side;
                j += static_cast<std::size_t>(cj) * stride;
            }
            if (!inside || j == i) continue;
            Real r2 = 0;
            for (int d = 0; d < D; ++d) r2 += std::pow(L.x[i * D + d] - L.x[j * D + d], 2);
            if (r2 < support * support) L.row[i * L.capacity + found++] = static_cast<std::int32_t>(j);
        }
        L.count[i] = static_cast<std::int32_t>(found);
        for (std::size_t k2 = found; k2 < (found + lanes - 1) / lanes * lanes; ++k2)
            L.row[i * L.capacity + k2] = static_cast<std::int32_t>(i);  // the padding: itself, zero gradient
    }
    return L;
}

// One step's two passes; returns the pairs visited (each fluid particle's neighbours)
template <int D>
std::size_t step(Lattice<D>& L, const sph::KernelAt<sph::WendlandC2, D>& kernel,
                 const sph::DensityDiffusion<sph::DensityDiffusionType::fourtakas>& diffusion,
                 const sph::ArtificialViscosity& artificial, std::vector<Real>& drhoOut, std::vector<Real>& aOut) {
    const std::size_t C = L.capacity;
    const Real *x = L.x.data(), *v = L.v.data(), *rho = L.rho.data(), *p = L.p.data(), *m = L.m.data();
    Real *volume = L.volume.data(), *inverseRho = L.inverseRho.data(), *pairData = L.pairData.data();
    std::size_t pairs = 0;
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < L.n; ++i) {
            volume[i] = m[i] / rho[i], inverseRho[i] = 1 / rho[i];
            pairData[4 * i] = p[i], pairData[4 * i + 1] = inverseRho[i], pairData[4 * i + 2] = rho[i];
            pairData[4 * i + 3] = m[i];
        }
#pragma omp for schedule(static) reduction(+ : pairs)
        for (std::size_t i = 0; i < L.n; ++i) {  // the density pass
            const std::size_t nf = static_cast<std::size_t>(L.count[i]), padded = (nf + lanes - 1) / lanes * lanes;
            const std::int32_t* row = L.row.data() + i * C;
            float* gradW = L.gradW.data() + i * C * D;
            float* mu = L.mu.data() + i * C;
            const Real *xi = x + i * D, *vi = v + i * D, rhoI = rho[i];
            const auto hydrostatic = diffusion.local(rhoI);
            const auto pair = [&](std::size_t k) __attribute__((always_inline))->Real {
                const std::size_t j = static_cast<std::size_t>(row[k]);
                Real r[D], r2 = 0;
                for (int d = 0; d < D; ++d) r[d] = xi[d] - x[j * D + d], r2 += r[d] * r[d];
                const Real F = k < nf ? kernel.gradientFactor(std::sqrt(r2)) : Real(0);
                Real vDotGradW = 0, zIJ = r[D - 1], vr = 0;
                for (int d = 0; d < D; ++d) {
                    const Real g = F * r[d];
                    gradW[k * D + d] = static_cast<float>(g);
                    vDotGradW += (vi[d] - v[j * D + d]) * g;
                    vr += (vi[d] - v[j * D + d]) * r[d];
                }
                mu[k] = static_cast<float>(artificial.mu(vr, r2));
                return sph::ContinuityDensity::rate(rhoI, volume[j], vDotGradW) +
                       diffusion.rate(rhoI, rho[j], volume[j], F, zIJ, hydrostatic);
            };
            drhoOut[i] = sph::sumOverPaddedRow(padded, pair);
            pairs += nf;
        }
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < L.n; ++i) {  // the acceleration pass
            const std::size_t padded = (static_cast<std::size_t>(L.count[i]) + lanes - 1) / lanes * lanes;
            const std::int32_t* row = L.row.data() + i * C;
            const float* gradW = L.gradW.data() + i * C * D;
            const float* mu = L.mu.data() + i * C;
            const Real pI = p[i], rhoI = rho[i], inverseRhoI = inverseRho[i], c = artificial.c;
            const auto pair = [&](std::size_t k, Real & a0, Real & a1, Real & a2) __attribute__((always_inline)) {
                const Real* q = pairData + 4 * static_cast<std::size_t>(row[k]);  // p, 1/rho, rho, m
                const Real s = sph::PressureGradient<sph::PressureGradientForm::symmetric>::factorOfInverse(
                                   pI, inverseRhoI, q[0], q[1]) +
                               artificial.piOfMu(mu[k], rhoI, q[2], c);
                const Real ms = q[3] * s;
                a0 -= ms * gradW[k * D];
                if constexpr (D > 1) a1 -= ms * gradW[k * D + 1];
                if constexpr (D > 2) a2 -= ms * gradW[k * D + 2];
            };
            const std::size_t n16 = padded / 16 * 16;
            Real a0 = 0, a1 = 0, a2 = 0;
#pragma omp simd simdlen(16) reduction(+ : a0, a1, a2)
            for (std::size_t k = 0; k < n16; ++k) pair(k, a0, a1, a2);
#pragma omp simd simdlen(8) reduction(+ : a0, a1, a2)
            for (std::size_t k = n16; k < padded; ++k) pair(k, a0, a1, a2);
            aOut[i * D] = a0;
            if constexpr (D > 1) aOut[i * D + 1] = a1;
            if constexpr (D > 2) aOut[i * D + 2] = a2;
        }
    }
    return pairs;
}

template <int D>
void run(std::size_t particles, Real hdx, int steps, const std::vector<int>& threads) {
    const Real dx = 0.01, h = hdx * dx, c0 = 34.31;
    const sph::KernelAt<sph::WendlandC2, D> kernel(h);
    Lattice<D> L = makeLattice<D>(particles, dx, kernel.support);
    L.volume.resize(L.n), L.inverseRho.resize(L.n), L.pairData.resize(4 * L.n);
    sph::DensityDiffusion<sph::DensityDiffusionType::fourtakas> diffusion;
    diffusion.coefficient = 0.1 * h * c0, diffusion.g = 9.81, diffusion.B = 1000 * c0 * c0 / 7;
    sph::ArtificialViscosity artificial;
    artificial.c = c0, artificial.h = h;
    std::vector<Real> drho(L.n), a(L.n * D);
    for (const int t : threads) {
        omp_set_num_threads(t);
        step(L, kernel, diffusion, artificial, drho, a);  // (first touch, warm caches)
        std::size_t pairs = 0;
        const auto start = std::chrono::steady_clock::now();
        for (int k = 0; k < steps; ++k) pairs += step(L, kernel, diffusion, artificial, drho, a);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        Real check = 0;  // (a sum of the results, so that the passes are not optimised away)
        for (std::size_t i = 0; i < L.n; ++i) check += std::fabs(drho[i]) + std::fabs(a[i * D]);
        std::printf("%4d %6.2f %9zu %8d %9.2f %12.3g %16.3g %18.3g %12.4g\n", D, hdx, L.n, t, wall,
                    double(pairs) / double(L.n * steps), double(L.n) * steps / wall, double(pairs) / wall, check);
        std::fflush(stdout);
    }
}

}  // namespace

int main(int argc, char** argv) {
    int dimension = 2, steps = 200;
    double hdx = 1.3, particles = 0;
    std::vector<int> threads{1, 2};
    bool bad = argc % 2 == 0;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string o = argv[i];
        if (o == "-dimension")
            dimension = std::atoi(argv[i + 1]);
        else if (o == "-hdx")
            hdx = std::atof(argv[i + 1]);
        else if (o == "-particles")
            particles = std::atof(argv[i + 1]);
        else if (o == "-steps")
            steps = std::atoi(argv[i + 1]);
        else if (o == "-threads") {
            threads.clear();
            std::stringstream s(argv[i + 1]);
            for (std::string item; std::getline(s, item, ',');) threads.push_back(std::stoi(item));
        } else
            bad = true;
    }
    if (bad || (dimension != 2 && dimension != 3) || hdx <= 0 || steps <= 0) {
        std::fprintf(stderr,
                     "usage: pairLoopCeiling [-dimension 2|3] [-hdx 1.3] [-particles N] [-steps N] "
                     "[-threads 1,2]\n");
        return 1;
    }
    if (particles <= 0) particles = dimension == 2 ? 20000 : 108000;
    std::printf("pair-loop ceiling: the dam break's pair terms on a fixed lattice, %d steps\n\n", steps);
    std::printf("%4s %6s %9s %8s %9s %12s %16s %18s %12s\n", "D", "h/dx", "fluid", "threads", "wall [s]", "pairs/fluid",
                "particle-steps/s", "pairs/s", "(check)");
    if (dimension == 2)
        run<2>(static_cast<std::size_t>(particles), hdx, steps, threads);
    else
        run<3>(static_cast<std::size_t>(particles), hdx, steps, threads);
}
