// Each pair term against an analytic field on a regular lattice (interior particles):
// pressure gradient of a linear pressure, continuity of a linear velocity, density
// diffusion of a quadratic density and of a hydrostatic one, artificial viscosity.

#include "LatticeFluid.hpp"

#include <gtest/gtest.h>

using namespace sph;
using sph::test::LatticeFluid;

namespace {

// The acceleration pass and the terms after it read the kernel gradients the density pass
// kept in single precision (NeighbourList::Stored, 6e-8 relative): what the lattice sums
// below carry beyond double round-off (measured 1.1e-8)
constexpr Real listRoundOff = 1e-7;

// sum_j V_j (x_j - x_i)_x dW_ij/dx_i over the lattice: the discrete first moment that an exact
// gradient would have as 1 (a regular lattice gives it direction-independent)
template <class K>
Real latticeGradientMoment(Real hdx) {
    const Real dx = 1, h = hdx;
    Real m = 0;
    const int R = static_cast<int>(std::ceil(K::support * hdx)) + 1;
    for (int i = -R; i <= R; ++i)
        for (int j = -R; j <= R; ++j) {
            const Real r = std::hypot(i * dx, j * dx);
            if (r == 0 || r >= K::support * h) continue;
            m += (K::template dWdr<2>(r, h) * (-i * dx) / r) * (i * dx) * dx * dx;
        }
    return m;
}

// The pressure-gradient pass on p = p0 + G.x reproduces -M G / rho0 to round-off, where M is
// the lattice moment; M itself is within `consistency` of 1 for the kernel at this h.
template <class K>
void checkPressureGradient(Real hdx, Real consistency) {
    LatticeFluid L(40, 0.01, hdx, K::support);
    const Vec<2> G(3000, -5000);  // Pa/m
    for (std::size_t i = 0; i < L.set.size(); ++i) L.set.field("pressure").values[i] = 1e4 + G.dot(L.x(i));
    const Real M = latticeGradientMoment<K>(hdx);
    EXPECT_NEAR(M, 1.0, consistency) << K::name << " at h = " << hdx << " dx";
    for (auto form : {PressureGradientForm::symmetric, PressureGradientForm::squared}) {
        std::vector<Real> a(L.set.size() * 2);
        if (form == PressureGradientForm::symmetric)
            test::acceleration<K, PressureGradientForm::symmetric>(L.input(), a.data());
        else
            test::acceleration<K, PressureGradientForm::squared>(L.input(), a.data());
        int checked = 0;
        for (std::size_t i = 0; i < L.set.size(); ++i) {
            if (!L.interior(i, K::support)) continue;
            const Vec<2> expected = -M * G / L.rho0;
            EXPECT_NEAR((Eigen::Map<Vec<2>>(a.data() + 2 * i) - expected).norm() / expected.norm(), 0, listRoundOff)
                << K::name;
            ++checked;
        }
        EXPECT_GT(checked, 100);
    }
}

}  // namespace

TEST(pressureGradient, linearPressureGivesMinusGradientOverRho) {
    // lattice moments measured: cubic 1.3 dx 0.9895, Wendland C2 1.3 dx 0.9739, quintic 1.0 dx see below
    checkPressureGradient<CubicSpline>(1.3, 0.011);
    checkPressureGradient<WendlandC2>(1.3, 0.027);
    checkPressureGradient<QuinticSpline>(1.0, 0.03);
    checkPressureGradient<WendlandC2>(2.0, 0.002);
}

TEST(continuityDensity, linearVelocityGivesMinusRhoDivergence) {
    LatticeFluid L(40, 0.01, 1.3, CubicSpline::support);
    Eigen::Matrix2d A;
    A << 2.0, 0.5, -1.0, 0.7;  // divergence 2.7 1/s
    for (std::size_t i = 0; i < L.set.size(); ++i) L.set.vectors<2>(fields::velocity)[i] = A * L.x(i);
    std::vector<Real> drho(L.set.size());
    test::densityRate<CubicSpline, DensityDiffusionType::none>(L.input(), {}, drho.data());
    const Real M = latticeGradientMoment<CubicSpline>(1.3);
    for (std::size_t i = 0; i < L.set.size(); ++i)
        if (L.interior(i, 2)) EXPECT_NEAR(drho[i], -L.rho0 * 2.7 * M, 2.7 * L.rho0 * 1e-10);
}

TEST(densityDiffusion, quadraticDensityDiffusesAtItsLaplacian) {
    const DensityDiffusion<DensityDiffusionType::molteniColagrossi>::Local none{};
    LatticeFluid L(40, 0.01, 1.3, CubicSpline::support);
    const Real c = 0.5;  // rho = rho0 + c y^2: Laplacian 2c (and volumes equal to 1e-6)
    for (std::size_t i = 0; i < L.set.size(); ++i)
        L.set.field("density").values[i] = L.rho0 + c * L.x(i).y() * L.x(i).y();
    // the lattice's Laplacian moment: sum_j V_j dy^2 (-dW/dr) / r, 1 for an exact Laplacian
    Real moment = 0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j) {
            const Real r = std::hypot(i, j) * L.dx;
            if (r > 0) moment += L.dx * L.dx * (j * L.dx) * (j * L.dx) * -CubicSpline::dWdr<2>(r, L.h) / r;
        }
    EXPECT_NEAR(moment, 1.0, 0.02);
    const Real delta = 0.1, c0 = 20;
    DensityDiffusion<DensityDiffusionType::molteniColagrossi> mc{delta * L.h * c0};
    (void)none;
    std::vector<Real> drho(L.set.size());
    test::densityRate<CubicSpline, DensityDiffusionType::molteniColagrossi>(L.input(), mc, drho.data());
    const Real expected = delta * L.h * c0 * 2 * c * moment;
    for (std::size_t i = 0; i < L.set.size(); ++i)
        if (L.interior(i, 2)) EXPECT_NEAR(drho[i], expected, 1e-3 * expected);  // V_j = m / rho_j varies by 1e-4
}

TEST(densityDiffusion, fourtakasLeavesHydrostaticDensityAlone) {
    LatticeFluid L(40, 0.01, 1.3, CubicSpline::support);
    const Real g = 9.81, c0 = 20, gamma = 7, H = 0.5, B = L.rho0 * c0 * c0 / gamma;
    for (std::size_t i = 0; i < L.set.size(); ++i)
        L.set.field("density").values[i] = L.rho0 * std::pow(1 + L.rho0 * g * (H - L.x(i).y()) / B, 1 / gamma);
    const Real coefficient = 0.1 * L.h * c0;
    DensityDiffusion<DensityDiffusionType::fourtakas> f{coefficient, g, L.rho0, B, 1 / gamma};
    DensityDiffusion<DensityDiffusionType::molteniColagrossi> mc{coefficient};
    std::vector<Real> rateF(L.set.size()), rateMC(L.set.size());
    test::densityRate<CubicSpline, DensityDiffusionType::fourtakas>(L.input(Vec<2>(0, -g)), f, rateF.data());
    test::densityRate<CubicSpline, DensityDiffusionType::molteniColagrossi>(L.input(Vec<2>(0, -g)), mc, rateMC.data());
    Real largestF = 0, largestMC = 0;
    for (std::size_t i = 0; i < L.set.size(); ++i)
        if (L.interior(i, 2))
            largestF = std::max(largestF, std::fabs(rateF[i])), largestMC = std::max(largestMC, std::fabs(rateMC[i]));
    // Molteni-Colagrossi diffuses the Tait curvature of the hydrostatic density (about
    // rho'' = -3.6 kg/m^5 here: rates up to 0.12 kg/m^3/s). Fourtakas et al.'s correction
    // about the free surface leaves 3-12% of it at depth (0.003-0.013, computed aside); taken
    // about each particle's state, as implemented, under 2% (0.0005-0.002). A wrong sign of
    // the correction would double the diffusion instead.
    EXPECT_GT(largestMC, 0.1);
    EXPECT_LT(largestF, 0.02 * largestMC);
}

TEST(artificialViscosity, actsOnApproachingPairsOnly) {
    const ArtificialViscosity av{0.1, 0.2, 30, 0.013};
    const Vec<2> r(0.01, 0), approaching(-1, 0), receding(1, 0);
    EXPECT_EQ(av.pi<2>(receding, r, r.squaredNorm(), 1000, 1000), 0.0);
    const Real mu = 0.013 * -0.01 / (1e-4 + 0.01 * 0.013 * 0.013);
    EXPECT_NEAR(av.pi<2>(approaching, r, r.squaredNorm(), 1000, 1000), (-0.1 * 30 * mu + 0.2 * mu * mu) / 1000, 1e-15);
    // uniform translation leaves no viscous force
    LatticeFluid L(20, 0.01, 1.3, 2);
    for (std::size_t i = 0; i < L.set.size(); ++i) L.set.vectors<2>(fields::velocity)[i] = Vec<2>(3, -1);
    RatesInput<2> in = L.input();
    in.viscosity = true;
    in.artificial = av;
    std::vector<Real> a(L.set.size() * 2);
    test::acceleration<CubicSpline, PressureGradientForm::symmetric>(in, a.data());
    for (Real v : a) EXPECT_EQ(v, 0.0);
}

TEST(laminarViscosity, quadraticVelocityGivesNuLaplacian) {
    LatticeFluid L(40, 0.01, 1.3, CubicSpline::support);
    const Real c = 3, nu = 1e-3;  // u = c y^2: nu Laplacian(u) = 2 c nu
    for (std::size_t i = 0; i < L.set.size(); ++i)
        L.set.vectors<2>(fields::velocity)[i] = Vec<2>(c * L.x(i).y() * L.x(i).y(), 0);
    RatesInput<2> in = L.input();
    in.laminar = LaminarViscosity{nu, L.h};
    std::vector<Real> a(2 * L.set.size());
    test::acceleration<CubicSpline, PressureGradientForm::symmetric, ViscosityType::laminar>(in, a.data());
    // the lattice's moment of the Morris operator, 1 for an exact Laplacian
    Real moment = 0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j) {
            const Real r = std::hypot(i, j) * L.dx, dy = j * L.dx;
            if (r == 0) continue;
            const Real F = CubicSpline::dWdr<2>(r, L.h) / r;
            moment += L.dx * L.dx * -F * dy * dy * r * r / (r * r + 0.01 * L.h * L.h);
        }
    EXPECT_NEAR(moment, 1.0, 0.03);
    for (std::size_t i = 0; i < L.set.size(); ++i)
        if (L.interior(i, 2)) {
            EXPECT_NEAR(a[2 * i], 2 * c * nu * moment, listRoundOff * 2 * c * nu);
            EXPECT_NEAR(a[2 * i + 1], 0, 1e-12);
        }
}

TEST(viscousStress, shearRateOfALinearVelocityIsExactToTheLatticeMoment) {
    LatticeFluid L(40, 0.01, 1.3, CubicSpline::support);
    const Real a = 2, b = -0.5;  // v = (a y, b x): eps_xy = a + b, no normal part, div v = 0
    for (std::size_t i = 0; i < L.set.size(); ++i)
        L.set.vectors<2>(fields::velocity)[i] = Vec<2>(a * L.x(i).y(), b * L.x(i).x());
    std::vector<Real> eps, unused;
    test::stressViscosity<CubicSpline>(L.input(), eps, unused);
    const Real M = latticeGradientMoment<CubicSpline>(1.3);
    int checked = 0;
    for (std::size_t i = 0; i < L.set.size(); ++i)
        if (L.interior(i, CubicSpline::support)) {
            EXPECT_NEAR(eps[4 * i + 1], (a + b) * M, listRoundOff);  // column-major: (1, 0)
            EXPECT_NEAR(eps[4 * i + 2], (a + b) * M, listRoundOff);
            EXPECT_NEAR(eps[4 * i], 0, 1e-9);
            EXPECT_NEAR(eps[4 * i + 3], 0, 1e-9);
            ++checked;
        }
    EXPECT_GT(checked, 100);
}

TEST(viscousStress, quadraticVelocityGivesNuLaplacian) {
    // u = c y^2: eps_xy = 2 c y M exactly on the lattice, and its divergence 2 c M^2, so the
    // stress form gives nu Laplacian(u) = 2 c nu to the square of the lattice moment
    LatticeFluid L(40, 0.01, 1.3, CubicSpline::support);
    const Real c = 3, nu = 1e-3;
    for (std::size_t i = 0; i < L.set.size(); ++i)
        L.set.vectors<2>(fields::velocity)[i] = Vec<2>(c * L.x(i).y() * L.x(i).y(), 0);
    RatesInput<2> in = L.input();
    in.stress = ViscousStress{nu};
    std::vector<Real> eps, acc;
    test::stressViscosity<CubicSpline>(in, eps, acc);
    const Real M = latticeGradientMoment<CubicSpline>(1.3);
    EXPECT_NEAR(M, 1.0, 0.02);
    int checked = 0;
    for (std::size_t i = 0; i < L.set.size(); ++i)
        if (L.interior(i, 2 * CubicSpline::support)) {
            EXPECT_NEAR(acc[2 * i], 2 * c * nu * M * M, listRoundOff * 2 * c * nu);
            EXPECT_NEAR(acc[2 * i + 1], 0, 1e-12);
            ++checked;
        }
    EXPECT_GT(checked, 50);
}

TEST(summationDensity, plainAndNormalisedOnALatticeAndAtItsEdge) {
    LatticeFluid L(30, 0.01, 1.3, CubicSpline::support);
    NeighbourList<2> list;
    list.resize(L.set.size(), 128);
    std::vector<Real> plain(L.set.size()), normalised(L.set.size());
    computeDensitySum<2, CubicSpline>(L.input(), false, plain.data(), list);
    computeDensitySum<2, CubicSpline>(L.input(), true, normalised.data(), list);
    // the lattice sum of the kernel, dx^2 sum_j W(r_ij), 1 for an exact integral
    Real latticeSum = 0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j) latticeSum += L.dx * L.dx * CubicSpline::W<2>(std::hypot(i, j) * L.dx, L.h);
    EXPECT_NEAR(latticeSum, 1.0, 0.01);
    for (std::size_t i = 0; i < L.set.size(); ++i) {
        if (L.interior(i, 2)) EXPECT_NEAR(plain[i], L.rho0 * latticeSum, 1e-9);
        EXPECT_NEAR(normalised[i], L.rho0, 1e-9);  // everywhere, the edges included
        const Vec<2> p = L.x(i);
        if (p.x() < L.dx && p.y() > 0.1 && p.y() < 0.2)
            EXPECT_LT(plain[i], 0.8 * L.rho0);  // truncated at the edge: 0.763 rho0
    }
}

TEST(densityDiffusion, antuonoVanishesForAnyLinearDensity) {
    // rho = rho0 + G.x over the whole lattice, edges included: the renormalised gradient is
    // G exactly, and the diffusion vanishes; Molteni-Colagrossi's does not near the edges
    LatticeFluid L(30, 0.01, 1.3, CubicSpline::support);
    const Vec<2> G(40, -25);
    for (std::size_t i = 0; i < L.set.size(); ++i) L.set.field("density").values[i] = L.rho0 + G.dot(L.x(i));
    RatesInput<2> in = L.input();
    std::vector<Real> gradient(2 * L.set.size());
    computeRenormalisedDensityGradient<2, CubicSpline>(in, gradient.data());
    for (std::size_t i = 0; i < L.set.size(); ++i)
        EXPECT_NEAR((Eigen::Map<Vec<2>>(gradient.data() + 2 * i) - G).norm(), 0, 1e-9 * G.norm());
    in.densityGradient = gradient.data();
    DensityDiffusion<DensityDiffusionType::antuono> antuono;
    antuono.coefficient = 0.1 * L.h * 20;
    DensityDiffusion<DensityDiffusionType::molteniColagrossi> mc;
    mc.coefficient = antuono.coefficient;
    std::vector<Real> rateA(L.set.size()), rateMC(L.set.size());
    test::densityRate<CubicSpline, DensityDiffusionType::antuono>(in, antuono, rateA.data());
    test::densityRate<CubicSpline, DensityDiffusionType::molteniColagrossi>(in, mc, rateMC.data());
    Real largestA = 0, largestMC = 0;
    for (std::size_t i = 0; i < L.set.size(); ++i) {
        largestA = std::max(largestA, std::fabs(rateA[i]));
        largestMC = std::max(largestMC, std::fabs(rateMC[i]));
    }
    EXPECT_GT(largestMC, 1.0);
    EXPECT_LT(largestA, listRoundOff * largestMC);
}

namespace {

// The shift of every particle of L (neighbours from a density pass), coefficient 1 and
// The acceleration pass's viscous term, whose mu_ij the density pass stored (in single
// precision), against Monaghan's Pi_ij summed directly over the pairs: a compressing shear on
// a jittered lattice, pressure zero so that the viscosity is all there is
TEST(artificialViscosity, thePassSumsMonaghansTermOverThePairs) {
    LatticeFluid L(24, 0.01, 1.3, WendlandC2::support);
    std::vector<Real> jitter{0.13, -0.27, 0.31, -0.05, 0.22, -0.18, 0.07};
    Real *px = L.set.data("position"), *pv = L.set.data("velocity");
    for (std::size_t i = 0; i < L.set.size(); ++i) {
        px[2 * i] += 0.2 * L.dx * jitter[i % 7], px[2 * i + 1] += 0.2 * L.dx * jitter[(3 * i + 1) % 7];
        pv[2 * i] = -40 * px[2 * i] + 15 * px[2 * i + 1], pv[2 * i + 1] = 25 * px[2 * i] - 30 * px[2 * i + 1];
        L.set.field("density").values[i] = 1000 + 7 * jitter[(5 * i + 2) % 7];
    }
    L.cells.build(L.grid, L.set.data("position"), L.set.size());  // (the cells of the moved particles)
    L.set.reorder(L.cells.order());
    const ArtificialViscosity av{0.1, 0.2, 30, L.h};
    RatesInput<2> in = L.input();
    in.viscosity = true;
    in.artificial = av;
    std::vector<Real> a(L.set.size() * 2);
    test::acceleration<WendlandC2, PressureGradientForm::symmetric>(in, a.data());
    const KernelAt<WendlandC2, 2> kernel(L.h);
    const auto x = L.set.vectors<2>(fields::position), v = L.set.vectors<2>(fields::velocity);
    const Real *m = L.set.data("mass"), *rho = L.set.data("density");
    Real largest = 0, worst = 0;
    for (std::size_t i = 0; i < L.set.size(); ++i) {
        Vec<2> expected = Vec<2>::Zero();
        for (std::size_t j = 0; j < L.set.size(); ++j) {
            const Vec<2> r = x[i] - x[j];
            if (j == i || r.squaredNorm() >= kernel.support2) continue;
            const Vec<2> gradW = kernel.gradientFactor(r.norm()) * r;
            expected -= m[j] * av.pi<2>((v[i] - v[j]).eval(), r, r.squaredNorm(), rho[i], rho[j]) * gradW;
        }
        largest = std::max(largest, expected.norm());
        worst = std::max(worst, (Eigen::Map<const Vec<2>>(a.data() + 2 * i) - expected).norm());
    }
    EXPECT_GT(largest, 1.0);  // (the field does compress: a term to compare)
    EXPECT_LT(worst, listRoundOff * largest);
}

// A neighbour list too small for the rows flags its overflow; grown (as the solver grows it)
// the pass gives what a list with room gives, exactly
TEST(neighbourList, anOverflowIsFlaggedAndTheGrownListGivesTheSameRates) {
    LatticeFluid L(20, 0.01, 1.3, WendlandC2::support);
    const RatesInput<2> in = L.input();
    std::vector<Real> roomy(in.fluid.n), grown(in.fluid.n);
    NeighbourList<2> list;
    list.resize(in.fluid.n, 128);
    computeDensityRate<2, WendlandC2, DensityDiffusionType::none>(in, {}, roomy.data(), list);
    EXPECT_FALSE(list.overflow);
    list.resize(in.fluid.n, 12);
    computeDensityRate<2, WendlandC2, DensityDiffusionType::none>(in, {}, grown.data(), list);
    EXPECT_TRUE(list.overflow);  // (20 neighbours a particle inside the lattice)
    EXPECT_EQ(list.capacity % NeighbourList<2>::lanes, 0u);  // (rounded up to whole vectors: 16)
    while (list.overflow) {
        list.resize(in.fluid.n, list.capacity * 3 / 2 + 1);
        computeDensityRate<2, WendlandC2, DensityDiffusionType::none>(in, {}, grown.data(), list);
    }
    for (std::size_t i = 0; i < in.fluid.n; ++i) EXPECT_EQ(grown[i], roomy[i]) << i;
}

// h U dt = hUdt, with the limit out of the way unless maxShift is given
template <class K>
std::vector<Real> shifts(LatticeFluid& L, Real hUdt, Real maxShift = 1e9, std::vector<Real>* divergence = nullptr) {
    ParticleShifting shifting;
    shifting.coefficient = 1;
    shifting.maxShift = maxShift;
    shifting.inverseWdx = 1 / KernelAt<K, 2>(L.h).W(L.dx);
    const RatesInput<2> in = L.input();
    NeighbourList<2> list;
    list.resize(in.fluid.n, 128);
    std::vector<Real> unused(in.fluid.n), out(2 * in.fluid.n);
    std::vector<ParticleShifting::Sums<2>> sums;
    const ShiftSums<2> gather{&shifting, &sums};
    computeDensityRate<2, K, DensityDiffusionType::none>(in, {}, unused.data(), list, &gather);
    computeShift<2>(sums, shifting, hUdt, L.dx, out.data());
    if (divergence) {  // div r of each particle, by the same sums
        divergence->assign(in.fluid.n, 0);
        const KernelAt<K, 2> kernel(L.h);
        for (std::size_t i = 0; i < in.fluid.n; ++i) {
            ParticleShifting::Sums<2> s;
            for (std::int32_t k = 0; k < list.fluidCount[i]; ++k) {
                const std::size_t j = static_cast<std::size_t>(list.fluidIndex[i * list.capacity + k]);
                const Vec<2> r = L.x(i) - L.x(j);
                shifting.add<2>(s, L.dx * L.dx, kernel.W(r.norm()), r, list.fluidGradient(i, k));
            }
            (*divergence)[i] = s.divergence;
        }
    }
    return out;
}

std::size_t nearest(const LatticeFluid& L, const Vec<2>& x) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < L.set.size(); ++i)
        if ((L.x(i) - x).norm() < (L.x(best) - x).norm()) best = i;
    return best;
}

}  // namespace

TEST(particleShifting, regularLatticeStaysAndDisplacedParticleReturns) {
    // in the interior of a regular lattice the concentration gradient vanishes: no shift;
    // a particle moved off its site by a small d is shifted back along -d, in proportion
    for (const Real hdx : {1.3, 2.0}) {
        LatticeFluid L(30, 0.01, hdx, WendlandC2::support);
        const Real hUdt = 1e-6;
        const auto regular = shifts<WendlandC2>(L, hUdt);
        for (std::size_t i = 0; i < L.set.size(); ++i)
            if (L.interior(i, WendlandC2::support))
                EXPECT_NEAR(Eigen::Map<const Vec<2>>(regular.data() + 2 * i).norm(), 0, 1e-12 * L.dx);
        const std::size_t c = nearest(L, Vec<2>(0.15, 0.15));
        const Vec<2> site = L.x(c), d = Vec<2>(0.6, -0.8) * 0.02 * L.dx;
        Vec<2> back[2];
        for (int k = 0; k < 2; ++k) {
            L.set.vectors<2>(fields::position)[c] = site + (k + 1) * d;
            const auto s = shifts<WendlandC2>(L, hUdt);
            back[k] = Eigen::Map<const Vec<2>>(s.data() + 2 * c);
        }
        L.set.vectors<2>(fields::position)[c] = site;
        EXPECT_LT(back[0].normalized().dot(d.normalized()), -0.999) << hdx;  // back towards the site
        EXPECT_NEAR(back[1].norm() / back[0].norm(), 2.0, 0.02) << hdx;  // linear in d
    }
}

TEST(particleShifting, freeSurfaceParticlesShiftAlongTheSurfaceOnly) {
    // the lattice's top rows have a truncated support: div r < 1.5 there, about 2 inside;
    // there the gradient is normal to the surface, so what is left of the shift is tangential;
    // a particle displaced along the top row is still brought back along the row
    LatticeFluid L(30, 0.01, 1.3, CubicSpline::support);
    std::vector<Real> div;
    const Real hUdt = 1e-6;
    auto s = shifts<CubicSpline>(L, hUdt, 1e9, &div);
    const Real top = (L.n - 0.5) * L.dx;
    int surface = 0;
    for (std::size_t i = 0; i < L.set.size(); ++i) {
        const Vec<2> x = L.x(i);
        if (L.interior(i, CubicSpline::support)) EXPECT_NEAR(div[i], 2.0, 0.03);
        if (std::fabs(x.y() - top) < 1e-9 && x.x() > 0.1 && x.x() < 0.2) {
            EXPECT_LT(div[i], 1.5);
            EXPECT_NEAR(s[2 * i + 1], 0, 1e-15);  // nothing normal to the surface
            ++surface;
        }
    }
    EXPECT_GT(surface, 5);
    const std::size_t c = nearest(L, Vec<2>(0.155, top));
    L.set.vectors<2>(fields::position)[c] += Vec<2>(0.05 * L.dx, 0);
    s = shifts<CubicSpline>(L, hUdt);
    EXPECT_LT(s[2 * c], 0);
    EXPECT_LT(std::fabs(s[2 * c + 1]), 0.05 * std::fabs(s[2 * c]));  // (the normal tilts a little)
    // and the limit: no shift longer than maxShift dx
    s = shifts<CubicSpline>(L, 1.0, 0.1);
    Real longest = 0;
    for (std::size_t i = 0; i < L.set.size(); ++i)
        longest = std::max(longest, Eigen::Map<const Vec<2>>(s.data() + 2 * i).norm());
    EXPECT_NEAR(longest, 0.1 * L.dx, 1e-12);
}
