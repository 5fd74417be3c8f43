#pragma once
// A square lattice of fluid particles (spacing dx, n x n) with its cell list, for testing
// the pair terms on analytic fields; interior() selects particles a full support from the edge.

#include "kernels/Kernels.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "solver/FluidRates.hpp"

namespace sph::test {

struct LatticeFluid {
    Real dx, h, rho0 = 1000;
    int n;
    ParticleSet set = ParticleSet::withStandardFields("fluid", SetKind::fluid, 2, 0);
    CellGrid<2> grid;
    CellList<2> cells;

    LatticeFluid(int n_, Real dx_, Real hdx, Real support) : dx(dx_), h(hdx * dx_), n(n_) {
        set.resize(static_cast<std::size_t>(n) * n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const std::size_t k = static_cast<std::size_t>(i) * n + j;
                set.vectors<2>(fields::position)[k] = Vec<2>((j + 0.5) * dx, (i + 0.5) * dx);
                set.field("mass").values[k] = rho0 * dx * dx;
                set.field("density").values[k] = rho0;
            }
        grid = CellGrid<2>::cover({Vec<2>(-5 * dx, -5 * dx), Vec<2>((n + 5) * dx, (n + 5) * dx)}, support * h);
        cells.build(grid, set.data("position"), set.size());
        set.reorder(cells.order());
    }
    Vec<2> x(std::size_t i) const { return set.vectors<2>(fields::position)[i]; }
    bool interior(std::size_t i, Real support) const {
        const Vec<2> p = x(i);
        const Real margin = support * h + dx;
        return p.minCoeff() > margin && p.maxCoeff() < n * dx - margin;
    }
    RatesInput<2> input(const Vec<2>& gravity = Vec<2>::Zero()) {
        FluidArrays<2> f{set.data("position"), set.data("velocity"), set.data("density"),
                         set.data("pressure"), set.data("mass"),     set.size()};
        ArtificialViscosity av{0, 0, 1, h};
        return RatesInput<2>{&grid,
                             &cells.start(),
                             &cells.cellOfParticle(),
                             f,
                             {},
                             gravity,
                             gravity.norm() > 0 ? Vec<2>(-gravity.normalized()) : Vec<2>::Zero(),
                             h,
                             false,
                             av};
    }
};

//- The density pass alone (its neighbour list discarded)
template <class K, DensityDiffusionType DT>
void densityRate(const RatesInput<2>& in, const DensityDiffusion<DT>& diffusion, Real* out) {
    NeighbourList<2> list;
    list.resize(in.fluid.n, 128);
    computeDensityRate<2, K, DT>(in, diffusion, out, list);
}

//- The acceleration pass over the neighbours a density pass finds
template <class K, PressureGradientForm PG, ViscosityType VT = ViscosityType::artificial>
void acceleration(const RatesInput<2>& in, Real* out) {
    NeighbourList<2> list;
    list.resize(in.fluid.n, 128);
    std::vector<Real> unused(in.fluid.n);
    computeDensityRate<2, K, DensityDiffusionType::none>(in, {}, unused.data(), list);
    computeAcceleration<2, K, PG, VT>(in, list, out);
}

//- Liu & Liu's stress viscosity: the shear-rate pass, then with it the acceleration pass
//  (symmetric pressure gradient), over the neighbours a density pass finds
template <class K>
void stressViscosity(RatesInput<2> in, std::vector<Real>& shearRate, std::vector<Real>& acceleration) {
    NeighbourList<2> list;
    list.resize(in.fluid.n, 128);
    std::vector<Real> unused(in.fluid.n);
    computeDensityRate<2, K, DensityDiffusionType::none>(in, {}, unused.data(), list);
    shearRate.resize(4 * in.fluid.n), acceleration.resize(2 * in.fluid.n);
    computeShearRate<2>(in, list, shearRate.data());
    in.shearRate = shearRate.data();
    computeAcceleration<2, K, PressureGradientForm::symmetric, ViscosityType::stress>(in, list, acceleration.data());
}

}  // namespace sph::test
