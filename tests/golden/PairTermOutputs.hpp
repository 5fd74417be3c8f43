#pragma once
// The outputs of every variant of the two neighbour passes on one fixed, disordered particle
// configuration with walls (the golden pair-term test, tests/unit/physics/goldenTest.cpp;
// written by updateGolden).

#include "GoldenFile.hpp"
#include "physics/LatticeFluid.hpp"

#include <map>
#include <random>
#include <string>
#include <vector>

namespace sph::golden {

// 12 x 12 fluid particles jittered by up to 0.2 dx, random velocities and densities, above
// two rows of wall particles with their own pressures
struct Configuration {
    test::LatticeFluid L{12, 0.01, 1.3, 3};
    std::vector<Real> wallX, wallV, wallRho, wallP, wallM, wallViscous;
    CellList<2> wallCells;
    Configuration() {
        std::mt19937 rng(2024);
        std::uniform_real_distribution<Real> u(-1, 1);
        for (std::size_t i = 0; i < L.set.size(); ++i) {
            L.set.vectors<2>(fields::position)[i] += 0.2 * L.dx * Vec<2>(u(rng), u(rng));
            L.set.vectors<2>(fields::velocity)[i] = Vec<2>(u(rng), u(rng));
            L.set.field("density").values[i] = L.rho0 * (1 + 0.01 * u(rng));
            L.set.field("pressure").values[i] = 1e4 * (1 + u(rng));
        }
        L.cells.build(L.grid, L.set.data("position"), L.set.size());
        L.set.reorder(L.cells.order());
        for (int row = 0; row < 2; ++row)
            for (int j = 0; j < 12; ++j) {
                wallX.insert(wallX.end(), {(j + 0.5) * L.dx, -(row + 0.5) * L.dx});
                wallV.insert(wallV.end(), {0.1 * u(rng), 0});
                wallRho.push_back(L.rho0 * (1 + 0.01 * u(rng)));
                wallP.push_back(1e4 * (1 + u(rng)));
                wallM.push_back(L.rho0 * L.dx * L.dx);
                wallViscous.insert(wallViscous.end(), {u(rng), u(rng)});
            }
        wallCells.build(L.grid, wallX.data(), wallM.size());
        auto permute = [&](std::vector<Real>& v, int components) {
            std::vector<Real> sorted(v.size());
            for (std::size_t k = 0; k < wallM.size(); ++k)
                for (int d = 0; d < components; ++d)
                    sorted[k * components + d] = v[wallCells.order()[k] * components + d];
            v.swap(sorted);
        };
        permute(wallX, 2), permute(wallV, 2), permute(wallViscous, 2);
        permute(wallRho, 1), permute(wallP, 1), permute(wallM, 1);
    }
    RatesInput<2> input() {
        RatesInput<2> in = L.input(Vec<2>(0, -9.81));
        in.solids.push_back({&wallCells.start(), wallX.data(), wallV.data(), wallRho.data(), wallP.data(), wallM.data(),
                             wallViscous.data(), true});
        in.viscosity = true;
        in.artificial = ArtificialViscosity{0.1, 0.2, 20, L.h};
        in.laminar = LaminarViscosity{1e-3, L.h};
        return in;
    }
};

template <class K, DensityDiffusionType DT>
std::vector<Real> densityRates(Configuration& c) {
    DensityDiffusion<DT> diffusion;
    diffusion.coefficient = 0.1 * c.L.h * 20;
    diffusion.g = 9.81;
    diffusion.rho0 = c.L.rho0;
    diffusion.B = c.L.rho0 * 400 / 7;
    std::vector<Real> r(c.L.set.size()), gradient(2 * c.L.set.size());
    RatesInput<2> in = c.input();
    computeRenormalisedDensityGradient<2, K>(in, gradient.data());
    in.densityGradient = gradient.data();
    test::densityRate<K, DT>(in, diffusion, r.data());
    return r;
}

template <class K, PressureGradientForm PG, ViscosityType VT>
std::vector<Real> accelerations(Configuration& c) {
    std::vector<Real> a(2 * c.L.set.size());
    test::acceleration<K, PG, VT>(c.input(), a.data());
    return a;
}

template <class K>
void allVariants(Configuration& c, std::map<std::string, std::vector<Real>>& out) {
    const std::string k = K::name;
    out[k + ".densityRate.none"] = densityRates<K, DensityDiffusionType::none>(c);
    out[k + ".densityRate.molteniColagrossi"] = densityRates<K, DensityDiffusionType::molteniColagrossi>(c);
    out[k + ".densityRate.fourtakas"] = densityRates<K, DensityDiffusionType::fourtakas>(c);
    out[k + ".densityRate.antuono"] = densityRates<K, DensityDiffusionType::antuono>(c);
    out[k + ".acceleration.symmetric.artificial"] =
        accelerations<K, PressureGradientForm::symmetric, ViscosityType::artificial>(c);
    out[k + ".acceleration.squared.artificial"] =
        accelerations<K, PressureGradientForm::squared, ViscosityType::artificial>(c);
    out[k + ".acceleration.symmetric.laminar"] =
        accelerations<K, PressureGradientForm::symmetric, ViscosityType::laminar>(c);
    {  // Liu & Liu's viscous stress: the shear rate, then the acceleration (walls: Morris's term)
        RatesInput<2> in = c.input();
        in.stress = ViscousStress{1e-3};
        std::vector<Real> eps, a;
        test::stressViscosity<K>(in, eps, a);
        out[k + ".shearRate"] = eps;
        out[k + ".acceleration.symmetric.stress"] = a;
    }
    {  // the particle shift (coefficient 4, tensile term, free-surface rule; no limit)
        ParticleShifting shifting;
        shifting.maxShift = 1e9;
        shifting.inverseWdx = 1 / KernelAt<K, 2>(c.L.h).W(c.L.dx);
        const RatesInput<2> in = c.input();
        NeighbourList<2> list;
        list.resize(in.fluid.n, 128);
        std::vector<Real> unused(in.fluid.n), shift(2 * in.fluid.n);
        std::vector<ParticleShifting::Sums<2>> sums;
        const ShiftSums<2> gather{&shifting, &sums};
        computeDensityRate<2, K, DensityDiffusionType::none>(in, {}, unused.data(), list, &gather);
        computeShift<2>(sums, shifting, 1e-6, c.L.dx, shift.data());
        out[k + ".shift.fickian"] = shift;
    }
}

//- Every variant's output, named kernel.pass.variant
inline std::map<std::string, std::vector<Real>> pairTermOutputs() {
    Configuration c;
    std::map<std::string, std::vector<Real>> values;
    allVariants<CubicSpline>(c, values);
    allVariants<WendlandC2>(c, values);
    allVariants<QuinticSpline>(c, values);
    return values;
}

}  // namespace sph::golden
