#pragma once
// Description
//     The two neighbour passes of a step, each a sweep over the fluid and solid neighbours
//     of every fluid particle in the surrounding cells:
//       computeDensityRate:  d rho / dt = continuity + density diffusion (fluid neighbours)
//       computeAcceleration: dv / dt    = pressure gradient + viscosity + gravity
//     They are separate because the symplectic step needs the density rate from the kicked
//     velocity and the acceleration from the updated density (see Simulation.hpp).
//     Templated on the kernel, the pressure-gradient form and the diffusion variant, chosen
//     once per run (no per-pair dispatch). Walls and bodies enter with the pressure and
//     density the wall boundary gave them.

#include "boundaries/AdamiWall.hpp"
#include "physics/ArtificialViscosity.hpp"
#include "physics/ContinuityDensity.hpp"
#include "physics/DensityDiffusion.hpp"
#include "physics/PressureGradient.hpp"

#include <vector>

namespace sph {

template <int D>
struct SolidNeighbours {
    const std::vector<Label>* start;
    const Real *x, *v, *rho, *p, *m;
    bool viscous;  // no-slip: the viscous term sees the solid's velocity
};

template <int D>
struct RatesInput {
    const CellGrid<D>* grid;
    const std::vector<Label>* fluidStart;
    const std::vector<long>* fluidCells;
    FluidArrays<D> fluid;
    std::vector<SolidNeighbours<D>> solids;
    Vec<D> gravity;
    Vec<D> up;        // unit vector against gravity (height = up . x)
    Real h;
    bool viscosity;
    ArtificialViscosity artificial;
};

//- For fluid particle i call fluidPair(j, rIJ, r2, gradW) for each fluid neighbour j != i and
//  solidPair(solid, j, rIJ, r2, gradW) for each solid neighbour, within the kernel support
template <int D, class Kernel, class FluidPair, class SolidPair>
inline void forEachNeighbour(const RatesInput<D>& in, std::size_t i, FluidPair&& fluidPair, SolidPair&& solidPair) {
    const FluidArrays<D>& f = in.fluid;
    const Real h = in.h, support2 = Kernel::support * h * Kernel::support * h;
    const Eigen::Map<const Vec<D>> xi(f.x + i * D);
    const long cell = (*in.fluidCells)[i];
    forNeighbourRanges<D>(*in.grid, *in.fluidStart, cell, [&](Label begin, Label end) {
        for (Label j = begin; j < end; ++j) {
            const Vec<D> rIJ = xi - Eigen::Map<const Vec<D>>(f.x + j * D);
            const Real r2 = rIJ.squaredNorm();
            if (r2 >= support2 || static_cast<std::size_t>(j) == i) continue;
            const Real r = std::sqrt(r2);
            fluidPair(j, rIJ, r2, ((Kernel::template dWdr<D>(r, h) / r) * rIJ).eval());
        }
    });
    for (const SolidNeighbours<D>& w : in.solids)
        forNeighbourRanges<D>(*in.grid, *w.start, cell, [&](Label begin, Label end) {
            for (Label j = begin; j < end; ++j) {
                const Vec<D> rIJ = xi - Eigen::Map<const Vec<D>>(w.x + j * D);
                const Real r2 = rIJ.squaredNorm();
                if (r2 >= support2) continue;
                const Real r = std::sqrt(r2);
                solidPair(w, j, rIJ, r2, ((Kernel::template dWdr<D>(r, h) / r) * rIJ).eval());
            }
        });
}

//- d rho / dt of every fluid particle: continuity (fluid and solid neighbours) + diffusion (fluid)
template <int D, class Kernel, DensityDiffusionType DT>
void computeDensityRate(const RatesInput<D>& in, const DensityDiffusion<DT>& diffusion, Real* densityRate) {
    const FluidArrays<D>& f = in.fluid;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < f.n; ++i) {
        const Eigen::Map<const Vec<D>> vi(f.v + i * D);
        const Real rhoI = f.rho[i];
        const auto hydrostatic = diffusion.local(rhoI);
        Real drho = 0;
        forEachNeighbour<D, Kernel>(
            in, i,
            [&](Label j, const Vec<D>& rIJ, Real r2, const Vec<D>& gradW) {
                const Vec<D> vIJ = vi - Eigen::Map<const Vec<D>>(f.v + j * D);
                drho += ContinuityDensity::rate<D>(rhoI, f.m[j], f.rho[j], vIJ, gradW) +
                        diffusion.template rate<D>(rhoI, f.rho[j], f.m[j], rIJ, r2, in.up.dot(rIJ), gradW, hydrostatic);
            },
            [&](const SolidNeighbours<D>& w, Label j, const Vec<D>&, Real, const Vec<D>& gradW) {
                const Vec<D> vIJ = vi - Eigen::Map<const Vec<D>>(w.v + j * D);
                drho += ContinuityDensity::rate<D>(rhoI, w.m[j], w.rho[j], vIJ, gradW);
            });
        densityRate[i] = drho;
    }
}

//- dv / dt of every fluid particle: pressure gradient + viscosity + gravity
template <int D, class Kernel, PressureGradientForm PG>
void computeAcceleration(const RatesInput<D>& in, Real* acceleration) {
    const FluidArrays<D>& f = in.fluid;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < f.n; ++i) {
        const Eigen::Map<const Vec<D>> vi(f.v + i * D);
        const Real rhoI = f.rho[i], pI = f.p[i];
        Vec<D> a = in.gravity;
        forEachNeighbour<D, Kernel>(
            in, i,
            [&](Label j, const Vec<D>& rIJ, Real r2, const Vec<D>& gradW) {
                const Real rhoJ = f.rho[j];
                Real s = PressureGradient<PG>::factor(pI, rhoI, f.p[j], rhoJ);
                if (in.viscosity)
                    s += in.artificial.template pi<D>((vi - Eigen::Map<const Vec<D>>(f.v + j * D)).eval(), rIJ, r2, rhoI, rhoJ);
                a -= (f.m[j] * s) * gradW;
            },
            [&](const SolidNeighbours<D>& w, Label j, const Vec<D>& rIJ, Real r2, const Vec<D>& gradW) {
                const Real rhoJ = w.rho[j];
                Real s = PressureGradient<PG>::factor(pI, rhoI, w.p[j], rhoJ);
                if (in.viscosity && w.viscous)
                    s += in.artificial.template pi<D>((vi - Eigen::Map<const Vec<D>>(w.v + j * D)).eval(), rIJ, r2, rhoI, rhoJ);
                a -= (w.m[j] * s) * gradW;
            });
        Eigen::Map<Vec<D>>(acceleration + i * D) = a;
    }
}

}  // namespace sph
