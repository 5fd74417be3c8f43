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
#include "boundaries/WallImpact.hpp"
#include "core/ThreadSplit.hpp"
#include "kernels/Kernels.hpp"
#include "neighbours/CompactWithin.hpp"
#include "neighbours/PaddedRow.hpp"
#include "physics/ArtificialViscosity.hpp"
#include "physics/ContinuityDensity.hpp"
#include "physics/DensityDiffusion.hpp"
#include "physics/LaminarViscosity.hpp"
#include "physics/ParticleShifting.hpp"
#include "physics/PressureGradient.hpp"
#include "physics/SummationDensity.hpp"
#include "physics/ViscousStress.hpp"

#include <Eigen/LU>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace sph {

template <int D>
struct SolidNeighbours {
    const std::vector<Label>* start;
    const Real *x, *v, *rho, *p, *m;  // v: how the particles move (the continuity equation)
    const Real* viscousVelocity;  // what the viscous terms see (the no-slip extrapolation)
    bool viscous;  // no-slip: viscous terms with this solid on
    const Real* normal = nullptr;  // into the fluid (WallImpact); nullptr: the fluid's mirror image
    const Real* depth = nullptr;  // inside the solid's surface (WallBackstop); nullptr: not known
};

template <int D>
struct RatesInput {
    const CellGrid<D>* grid;
    const std::vector<Label>* fluidStart;
    const std::vector<long>* fluidCells;
    FluidArrays<D> fluid;
    std::vector<SolidNeighbours<D>> solids;
    Vec<D> gravity;
    Vec<D> up;  // unit vector against gravity (height = up . x)
    Real h;
    bool viscosity;  // artificial viscosity on
    ArtificialViscosity artificial;
    LaminarViscosity laminar;  // used by the laminar instantiation of the acceleration pass
    ViscousStress stress;  // and the stress instantiation, with the shear rate below
    const Real* shearRate = nullptr;  // eps of every fluid particle (D x D, column-major), stress only
    const Real* densityGradient = nullptr;  // renormalised grad rho (antuono diffusion), D per particle
    WallImpact impact = {};  // the solids' pressure on a particle closing on them
    //- Where impact is on, written by the acceleration pass per fluid particle: q_i n_i (D per
    //  particle, zero where there are no solids) and v_i . n_i, which the loads on the solids
    //  read so that both sides of a pair use the same contact pressure (WallImpact.hpp)
    Real* wallNormal = nullptr;
    Real* wallNormalVelocity = nullptr;
};

enum class ViscosityType { none, artificial, laminar, stress };

//- The neighbours found by the density pass, kept with their kernel gradients (and mu_ij) for
//  the acceleration pass of the same step (positions and velocities do not change in
//  between): the second pass then neither searches cells nor evaluates the kernel. Fixed
//  capacity per particle; a particle with more neighbours sets overflow and the pass is
//  repeated with more room.
template <int D>
struct NeighbourList {
    std::size_t capacity = 0;
    std::vector<std::int32_t> fluidCount, solidCount, fluidIndex, solidIndex;  // solidIndex: j * 8 + solid
    //- The fluid pairs' kernel gradients are kept in single precision (to 6e-8 relative, far
    //  below the method's error): the fluid rows' memory and traffic 40% less; the pair terms are
    //  summed in Real. A pair's two gradients round alike (grad_j W_ji = -grad_i W_ij), so the
    //  fluid's momentum stays conserved, and the energy and momentum equations read the same
    //  value. The solid pairs' stay in Real: the loads on the solids (SolidLoads.hpp) balance
    //  them to round-off.
    using Stored = float;
    using StoredVec = Eigen::Matrix<Stored, D, 1>;
    std::vector<Stored> fluidGradW;
    //- Each fluid pair's mu_ij = h min(v_ij . r_ij, 0) / (r_ij^2 + 0.01 h^2) (ArtificialViscosity.hpp),
    //  in single precision as the gradients: positions and velocities do not change between the
    //  two passes, so the acceleration pass takes it from here instead of gathering x_j and v_j
    std::vector<Stored> fluidMu;
    std::vector<Real> solidGradW;
    bool overflow = false;
    //- Per fluid particle, computed at the start of each pass so that the pair loops do not
    //  divide: rho and the volume m/rho side by side (density pass: a neighbour's two from one
    //  cache line) and 1/rho (acceleration and energy passes, which take the list as it
    //  stands: scratch, hence mutable)
    std::vector<Real> densityVolume;
    //- The fluid positions in single precision, one array of n per axis (density pass
    //  scratch: the neighbour search's test, compactWithinSingle)
    std::vector<float> singlePositions;
    mutable std::vector<Real> inverseDensity;
    //- p, 1/rho, rho and m of each fluid particle side by side (acceleration pass scratch): a
    //  neighbour's four values from one cache line
    mutable std::vector<Real> pairData;
    //- The density and acceleration passes' particles dealt to the threads by what they took
    //  the last step (core/ThreadSplit.hpp)
    ThreadSplit densitySplit;
    mutable ThreadSplit accelerationSplit;

    //- Room for perParticle neighbours, rounded up to whole vectors of eight (below)
    void resize(std::size_t n, std::size_t perParticle) {
        capacity = wholeVectors(perParticle);
        fluidCount.assign(n, 0);
        solidCount.assign(n, 0);
        fluidIndex.resize(n * capacity);
        solidIndex.resize(n * capacity);
        fluidGradW.resize(n * capacity * D);
        fluidMu.resize(n * capacity);
        solidGradW.resize(n * capacity * D);
    }
    //- Record fluid neighbour j of particle i as its k-th (beyond capacity: counted only)
    void addFluid(std::size_t i, std::size_t k, Label j, const Vec<D>& gradW, Real mu) {
        if (k >= capacity) return;
        fluidIndex[i * capacity + k] = static_cast<std::int32_t>(j);
        fluidMu[i * capacity + k] = static_cast<Stored>(mu);
        Eigen::Map<StoredVec>(fluidGradW.data() + (i * capacity + k) * D) = gradW.template cast<Stored>();
    }
    //- Record particle j of solid set `solid` as the k-th solid neighbour of i
    void addSolid(std::size_t i, std::size_t k, long solid, Label j, const Vec<D>& gradW) {
        if (k >= capacity) return;
        solidIndex[i * capacity + k] = static_cast<std::int32_t>(j * 8 + solid);
        Eigen::Map<Vec<D>>(solidGradW.data() + (i * capacity + k) * D) = gradW;
    }
    //- The fluid rows are padded to whole vectors of eight pairs (the pair loops run sixteen
    //  pairs wide, then the last eight eight wide, with no scalar remainder; padded to sixteen,
    //  a 2D row of about 20 pairs ran 32 lanes): places [count, padded) hold the particle itself
    //  with a zero kernel gradient and mu, whose terms vanish exactly. The capacity is a whole
    //  number of vectors, so a full row is padded too
    static constexpr std::size_t lanes = 8;
    static std::size_t wholeVectors(std::size_t places) { return (places + lanes - 1) / lanes * lanes; }
    //- Memory of one place of a particle's rows: fluid and solid index, the fluid pair's
    //  gradient and mu, the solid pair's gradient
    static constexpr std::size_t bytesPerPlace = 2 * sizeof(std::int32_t) + (D + 1) * sizeof(Stored) + D * sizeof(Real);
    std::size_t padded(std::size_t count) const { return std::min(wholeVectors(count), capacity); }
    //- Fill particle i's fluid row from place count to padded(count)
    void pad(std::size_t i, std::size_t count) {
        for (std::size_t k = std::min(count, capacity); k < padded(count); ++k) {
            fluidIndex[i * capacity + k] = static_cast<std::int32_t>(i);
            fluidMu[i * capacity + k] = 0;
            for (int d = 0; d < D; ++d) fluidGradW[(i * capacity + k) * D + d] = 0;
        }
    }
    //- The k-th fluid and solid neighbours' kernel gradients of particle i
    Vec<D> fluidGradient(std::size_t i, std::size_t k) const {
        return Eigen::Map<const StoredVec>(fluidGradW.data() + (i * capacity + k) * D).template cast<Real>();
    }
    Vec<D> solidGradient(std::size_t i, std::size_t k) const {
        return Eigen::Map<const Vec<D>>(solidGradW.data() + (i * capacity + k) * D);
    }
    //- Close particle i's record; flags overflow when a count passed the capacity
    bool finish(std::size_t i, std::size_t nf, std::size_t ns) {
        fluidCount[i] = static_cast<std::int32_t>(nf);
        solidCount[i] = static_cast<std::int32_t>(ns);
        return nf > capacity || ns > capacity;
    }
};

//- For fluid particle i call fluidPair(j, rIJ, r, F, gradW) for each fluid neighbour j != i
//  and solidPair(solid, j, rIJ, r, F, gradW) for each solid neighbour, within the kernel
//  support; r = |r_ij|, F = (dW/dr) / r, gradW = F r_ij. Always inlined, so that the
//  pass's running sums stay in registers (NeighbourRanges)
template <int D, class Kernel, class FluidPair, class SolidPair>
[[gnu::always_inline]] inline void forEachNeighbour(const RatesInput<D>& in, std::size_t i, FluidPair&& fluidPair,
                                                    SolidPair&& solidPair) {
    const FluidArrays<D>& f = in.fluid;
    const KernelAt<Kernel, D> kernel(in.h);
    const Real support2 = kernel.support2;
    const Eigen::Map<const Vec<D>> xi(f.x + i * D);
    const long cell = (*in.fluidCells)[i];
    NeighbourRanges ranges;
    gatherNeighbourRanges<D>(*in.grid, *in.fluidStart, cell, ranges);
    for (int k = 0; k < ranges.count; ++k)
        for (Label j = ranges.begin(k); j < ranges.end(k); ++j) {
            Vec<D> rIJ = xi - Eigen::Map<const Vec<D>>(f.x + j * D);
            in.grid->minimumImage(rIJ);
            const Real r2 = rIJ.squaredNorm();
            if (r2 >= support2 || static_cast<std::size_t>(j) == i) continue;
            const Real r = std::sqrt(r2), F = kernel.gradientFactor(r);
            fluidPair(j, rIJ, r, F, (F * rIJ).eval());
        }
    for (const SolidNeighbours<D>& w : in.solids) {
        gatherNeighbourRanges<D>(*in.grid, *w.start, cell, ranges);
        for (int k = 0; k < ranges.count; ++k)
            for (Label j = ranges.begin(k); j < ranges.end(k); ++j) {
                Vec<D> rIJ = xi - Eigen::Map<const Vec<D>>(w.x + j * D);
                in.grid->minimumImage(rIJ);
                const Real r2 = rIJ.squaredNorm();
                if (r2 >= support2) continue;
                const Real r = std::sqrt(r2), F = kernel.gradientFactor(r);
                solidPair(w, j, rIJ, r, F, (F * rIJ).eval());
            }
    }
}

//- Where particle shifting is on, the density pass also gathers each particle's shift sums
//  (ParticleShifting.hpp) over the same pairs, at the positions of the step's end (the drift
//  is done) and with the velocities and densities the pass sees; computeShift turns them
//  into the shift at the step's end. The fluid pairs' sums are taken in the density pass's
//  pair loop itself (a loop of their own after it gathered x_j, v_j, rho_j and V_j and took
//  the square root again: a fifth of the wedge tutorial's run).
template <int D>
struct ShiftSums {
    const ParticleShifting* shifting;
    std::vector<ParticleShifting::Sums<D>>* sums;  // one per fluid particle, resized by the pass

    //- Fluid neighbour j of a particle with velocity vi and density rhoI: volume V_j, kernel
    //  value W_ij, r_ij, grad_i W_ij
    void addFluid(ParticleShifting::Sums<D>& s, const FluidArrays<D>& f, const Real* vi, Real rhoI, std::size_t j,
                  Real volumeJ, Real W, const Vec<D>& rIJ, const Vec<D>& gradW) const {
        shifting->add<D>(s, volumeJ, W, rIJ, gradW);
        const Vec<D> vJI = Eigen::Map<const Vec<D>>(f.v + j * D) - Eigen::Map<const Vec<D>>(vi);
        const Real rhoJI = f.rho[j] - rhoI;
        ParticleShifting::addDifferences<D>(s, volumeJ, gradW, &vJI, &rhoJI);
    }
    //- Solid neighbour j: it holds the particle off the wall; a no-slip one drags the velocity
    void addSolid(ParticleShifting::Sums<D>& s, const SolidNeighbours<D>& w, const Real* vi, std::size_t j, Real W,
                  const Vec<D>& rIJ, const Vec<D>& gradW) const {
        const Real volumeJ = w.m[j] / w.rho[j];
        shifting->add<D>(s, volumeJ, W, rIJ, gradW);
        if (w.viscous) {
            const Vec<D> vJI = Eigen::Map<const Vec<D>>(w.viscousVelocity + j * D) - Eigen::Map<const Vec<D>>(vi);
            ParticleShifting::addDifferences<D>(s, volumeJ, gradW, &vJI, nullptr);
        }
    }
};

//- d rho / dt of every fluid particle: continuity (fluid and solid neighbours) + diffusion
//  (fluid); records the neighbours and kernel gradients in list; with shift, the shift sums.
//  Per particle: the neighbours within the support found and compacted first (compactWithin),
//  then the pair terms over them in a loop the compiler vectorises (omp simd)
template <int D, class Kernel, DensityDiffusionType DT, bool Periodic>
void computeDensityRateOf(const RatesInput<D>& in, const DensityDiffusion<DT>& diffusion, Real* densityRate,
                          NeighbourList<D>& list, const ShiftSums<D>* shift) {
    const FluidArrays<D>& f = in.fluid;
    const CellGrid<D>& grid = *in.grid;
    const KernelAt<Kernel, D> kernel(in.h);
    const std::size_t C = list.capacity;
    if (shift) shift->sums->resize(f.n);
    list.densityVolume.resize(2 * f.n);
    Real* rhoV = list.densityVolume.data();  // rho, m/rho
    float* xs[D] = {};  // (periodic: the test on the double positions, which it takes to the nearest image)
    if constexpr (!Periodic) {
        list.singlePositions.resize(D * f.n);
        for (int d = 0; d < D; ++d) xs[d] = list.singlePositions.data() + d * f.n;
    }
    const float support2Single = static_cast<float>(kernel.support2);
    const Real *x = f.x, *v = f.v, *rho = f.rho;
    const ArtificialViscosity artificial = in.artificial;  // (locals: the loop keeps them in registers)
    const ParticleShifting shifting = shift ? *shift->shifting : ParticleShifting();
    Real up[D];
    for (int d = 0; d < D; ++d) up[d] = in.up[d];
    bool overflow = false;
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < f.n; ++i) {
            rhoV[2 * i] = f.rho[i], rhoV[2 * i + 1] = f.m[i] / f.rho[i];
            if constexpr (!Periodic)
                for (int d = 0; d < D; ++d) xs[d][i] = static_cast<float>(x[i * D + d]);
        }
        // the cell ranges of the fluid and of each solid set, kept while the particles (in cell
        // order) share a cell (25 rows a set in 3D, 5 in 2D: the wedge's five sets made their
        // look-ups a seventh of its density pass)
        NeighbourRanges ranges;
        std::vector<NeighbourRanges> solidRanges(in.solids.size());
        long rangesCell = -1;
        bool threadOverflow = false;
        list.densitySplit.forEach(f.n, [&](std::size_t i) {
            const Real* xi = x + i * D;
            const Real* vi = v + i * D;
            const Real rhoI = rho[i];
            const auto hydrostatic = diffusion.local(rhoI);
            const long cell = (*in.fluidCells)[i];
            if (cell != rangesCell) {
                gatherNeighbourRanges<D>(grid, *in.fluidStart, cell, ranges);
                for (std::size_t s = 0; s < in.solids.size(); ++s)
                    gatherNeighbourRanges<D>(grid, *in.solids[s].start, cell, solidRanges[s]);
                rangesCell = cell;
            }
            std::int32_t* fluidRow = list.fluidIndex.data() + i * C;
            std::size_t nf;
            if constexpr (Periodic) {
                nf = compactWithin<D, true>(grid, ranges, xi, x, kernel.support2, static_cast<Label>(i), 1, 0, fluidRow,
                                            0, C);
            } else {
                float xiSingle[D];
                for (int d = 0; d < D; ++d) xiSingle[d] = xs[d][i];
                nf =
                    compactWithinSingle<D>(ranges, xiSingle, xs, support2Single, static_cast<Label>(i), fluidRow, 0, C);
            }
            const std::size_t nfKept = std::min(nf, C), nfPadded = list.padded(nfKept);
            list.pad(i, nfKept);
            typename NeighbourList<D>::Stored* fluidGradW = list.fluidGradW.data() + i * C * D;
            typename NeighbourList<D>::Stored* fluidMu = list.fluidMu.data() + i * C;
            // pair k's rate, its kernel gradient and mu stored; given shift lanes (not noLanes),
            // the pair's shift sums added into their lane l (ShiftSums; g the gradient as stored)
            constexpr std::nullptr_t* noLanes = nullptr;
            const auto pair = [&](std::size_t k, auto* lanes, std::size_t l) __attribute__((always_inline))->Real {
                const std::size_t j = static_cast<std::size_t>(fluidRow[k]);
                Real r[D], r2 = 0;
                for (int d = 0; d < D; ++d) {
                    r[d] = xi[d] - x[j * D + d];
                    if constexpr (Periodic) r[d] = grid.nearestImage(d, r[d]);
                    r2 += r[d] * r[d];
                }
                const Real rLength = std::sqrt(r2), factor = kernel.gradientFactor(rLength);
                const Real F = k < nfKept ? factor : Real(0);  // (0: the padding; a select, not a branch)
                Real vDotGradW = 0, zIJ = 0, vr = 0, g[D], vJI[D];
                for (int d = 0; d < D; ++d) {
                    const Real gradW = F * r[d];
                    const auto stored = static_cast<typename NeighbourList<D>::Stored>(gradW);
                    fluidGradW[k * D + d] = stored;
                    g[d] = stored;
                    vJI[d] = v[j * D + d] - vi[d];
                    vDotGradW -= vJI[d] * gradW;
                    vr -= vJI[d] * r[d];
                    // the height difference only where the diffusion uses it (Fourtakas)
                    if constexpr (DT == DensityDiffusionType::fourtakas) zIJ += up[d] * r[d];
                }
                fluidMu[k] = static_cast<typename NeighbourList<D>::Stored>(artificial.mu(vr, r2));
                const Real rhoJ = rhoV[2 * j], volumeJ = rhoV[2 * j + 1];
                if constexpr (!std::is_same_v<decltype(lanes), std::nullptr_t*>)
                    shifting.add(*lanes, l, volumeJ, kernel.W(rLength), r, g, vJI, rhoJ - rhoI);
                return ContinuityDensity::rate(rhoI, volumeJ, vDotGradW) +
                       diffusion.rate(rhoI, rhoJ, volumeJ, F, zIJ, hydrostatic);
            };
            Real drho;
            ParticleShifting::Sums<D> shiftSums;
            if (!shift) {
                drho = sumOverPaddedRow(
                    nfPadded, [&](std::size_t k) __attribute__((always_inline)) { return pair(k, noLanes, 0); });
            } else {
                ParticleShifting::Lanes<D, 16> lanes;
                drho = sumOverPaddedRowByLane(
                    nfPadded, [&](std::size_t k, std::size_t l)
                                  __attribute__((always_inline)) { return pair(k, &lanes, l); });
                lanes.addTo(shiftSums);
            }
            if constexpr (DT == DensityDiffusionType::antuono)
                for (std::size_t k = 0; k < nfKept; ++k) {
                    const std::size_t j = static_cast<std::size_t>(fluidRow[k]);
                    const Vec<D> gradW = list.fluidGradient(i, k);
                    drho += diffusion.template gradientCorrection<D>(
                        in.densityGradient + i * D, in.densityGradient + j * D, gradW, rhoV[2 * j + 1]);
                }
            // the solids: each set's neighbours compacted after the previous set's
            std::int32_t* solidRow = list.solidIndex.data() + i * C;
            Real* solidGradW = list.solidGradW.data() + i * C * D;
            std::size_t ns = 0;
            for (std::size_t s = 0; s < in.solids.size(); ++s) {
                const SolidNeighbours<D>& w = in.solids[s];
                const std::size_t from = ns;
                ns = compactWithin<D, Periodic>(grid, solidRanges[s], xi, w.x, kernel.support2, -1, 8,
                                                static_cast<std::int32_t>(s), solidRow, from, C);
                const std::size_t to = std::min(ns, C);
                // most particles have no solid neighbours: skip the vector loop's set-up and
                // reduction, which cost 10% of the pass when run empty
                if (to <= from) continue;
                const Real *wx = w.x, *wv = w.v, *wm = w.m, *wrho = w.rho;
#pragma omp simd reduction(+ : drho)
                for (std::size_t k = from; k < to; ++k) {
                    const std::size_t j = static_cast<std::size_t>(solidRow[k] / 8);
                    Real r[D], r2 = 0;
                    for (int d = 0; d < D; ++d) {
                        r[d] = xi[d] - wx[j * D + d];
                        if constexpr (Periodic) r[d] = grid.nearestImage(d, r[d]);
                        r2 += r[d] * r[d];
                    }
                    const Real F = kernel.gradientFactor(std::sqrt(r2));
                    Real vDotGradW = 0;
                    for (int d = 0; d < D; ++d) {
                        const Real gradW = F * r[d];
                        solidGradW[k * D + d] = gradW;
                        vDotGradW += (vi[d] - wv[j * D + d]) * gradW;
                    }
                    drho += ContinuityDensity::rate(rhoI, wm[j] / wrho[j], vDotGradW);
                }
            }
            densityRate[i] = drho;
            if (shift) {  // the solid pairs' shift sums
                for (std::size_t k = 0; k < std::min(ns, C); ++k) {
                    const SolidNeighbours<D>& w = in.solids[solidRow[k] % 8];
                    const std::size_t j = static_cast<std::size_t>(solidRow[k] / 8);
                    Vec<D> rIJ = Eigen::Map<const Vec<D>>(xi) - Eigen::Map<const Vec<D>>(w.x + j * D);
                    grid.minimumImage(rIJ);
                    const Vec<D> gradW = list.solidGradient(i, k);
                    shift->addSolid(shiftSums, w, vi, j, kernel.W(rIJ.norm()), rIJ, gradW);
                }
                (*shift->sums)[i] = shiftSums;
            }
            if (list.finish(i, nf, ns)) threadOverflow = true;
        });
        if (threadOverflow) {
#pragma omp atomic write
            overflow = true;
        }
    }
    list.overflow = overflow;
}

template <int D, class Kernel, DensityDiffusionType DT>
void computeDensityRate(const RatesInput<D>& in, const DensityDiffusion<DT>& diffusion, Real* densityRate,
                        NeighbourList<D>& list, const ShiftSums<D>* shift = nullptr) {
    if (in.grid->anyPeriodic)
        computeDensityRateOf<D, Kernel, DT, true>(in, diffusion, densityRate, list, shift);
    else
        computeDensityRateOf<D, Kernel, DT, false>(in, diffusion, densityRate, list, shift);
}

//- The renormalised density gradient of every fluid particle (fluid neighbours):
//  <grad rho>_i = L_i sum_j (rho_j - rho_i) grad_i W_ij V_j, L_i = [sum_j r_ji (x) grad_i W_ij V_j]^-1.
//  Where the matrix is near singular (a particle with few neighbours, e.g. in spray) L_i = I.
template <int D, class Kernel>
void computeRenormalisedDensityGradient(const RatesInput<D>& in, Real* gradient) {
    const FluidArrays<D>& f = in.fluid;
    using Mat = Eigen::Matrix<Real, D, D>;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < f.n; ++i) {
        Mat M = Mat::Zero();
        Vec<D> g = Vec<D>::Zero();
        forEachNeighbour<D, Kernel>(
            in, i,
            [&](Label j, const Vec<D>& rIJ, Real, Real, const Vec<D>& gradW) {
                const Real volumeJ = f.m[j] / f.rho[j];
                M -= volumeJ * rIJ * gradW.transpose();  // r_ji (x) grad W
                g += ((f.rho[j] - f.rho[i]) * volumeJ) * gradW;
            },
            [&](const SolidNeighbours<D>&, Label, const Vec<D>&, Real, Real, const Vec<D>&) {});
        const Real det = M.determinant();
        Eigen::Map<Vec<D>> out(gradient + i * D);
        if (std::fabs(det) > 1e-3 * std::pow(M.norm() / std::sqrt(Real(D)), D) && std::fabs(det) > 0)
            out = M.transpose().inverse() * g;
        else
            out = g;
    }
}

//- Density of every fluid particle by (normalised) summation, into density; records the
//  neighbours and kernel gradients in list as computeDensityRate does, and the shift sums
template <int D, class Kernel>
void computeDensitySum(const RatesInput<D>& in, bool normalised, Real* density, NeighbourList<D>& list,
                       const ShiftSums<D>* shift = nullptr) {
    const FluidArrays<D>& f = in.fluid;
    const KernelAt<Kernel, D> kernel(in.h);
    if (shift) shift->sums->resize(f.n);
    bool overflow = false;
#pragma omp parallel for schedule(static) reduction(|| : overflow)
    for (std::size_t i = 0; i < f.n; ++i) {
        SummationDensity sum;
        sum.add(f.m[i], f.rho[i], kernel.W(0));
        ParticleShifting::Sums<D> sums;
        std::size_t nf = 0, ns = 0;
        forEachNeighbour<D, Kernel>(
            in, i,
            [&](Label j, const Vec<D>& rIJ, Real r, Real, const Vec<D>& gradW) {
                const Real W = kernel.W(r);
                sum.add(f.m[j], f.rho[j], W);
                list.addFluid(
                    i, nf++, j, gradW,
                    in.artificial.mu(
                        (Eigen::Map<const Vec<D>>(f.v + i * D) - Eigen::Map<const Vec<D>>(f.v + j * D)).dot(rIJ),
                        rIJ.squaredNorm()));
                if (shift) shift->addFluid(sums, f, f.v + i * D, f.rho[i], j, f.m[j] / f.rho[j], W, rIJ, gradW);
            },
            [&](const SolidNeighbours<D>& w, Label j, const Vec<D>& rIJ, Real r, Real, const Vec<D>& gradW) {
                const Real W = kernel.W(r);
                sum.add(w.m[j], w.rho[j], W);
                list.addSolid(i, ns++, &w - in.solids.data(), j, gradW);
                if (shift) shift->addSolid(sums, w, f.v + i * D, j, W, rIJ, gradW);
            });
        density[i] = sum.density(normalised);
        if (shift) (*shift->sums)[i] = sums;
        if (list.finish(i, nf, ns)) overflow = true;
        list.pad(i, nf);
    }
    list.overflow = overflow;
}

//- 1/rho of every fluid particle, into the list's scratch
template <int D>
Real* inverseDensities(const FluidArrays<D>& f, const NeighbourList<D>& list) {
    list.inverseDensity.resize(f.n);
    Real* inverse = list.inverseDensity.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < f.n; ++i) inverse[i] = 1 / f.rho[i];
    return inverse;
}

//- The factor of grad_i W_ij between fluid particles i and j in the momentum and energy
//  equations: the pressure-gradient factor s_ij, plus the artificial viscosity Pi_ij when
//  it is on (VT artificial) from the pair's mu_ij (the neighbour list's, as the acceleration
//  pass takes it); inverseRho 1/rho of every fluid particle
template <int D, PressureGradientForm PG, ViscosityType VT>
inline Real fluidPairFactor(const RatesInput<D>& in, const Real* inverseRho, std::size_t i, std::size_t j, Real mu) {
    const FluidArrays<D>& f = in.fluid;
    Real s = PressureGradient<PG>::factorOfInverse(f.p[i], inverseRho[i], f.p[j], inverseRho[j]);
    if constexpr (VT == ViscosityType::artificial) {
        if (in.viscosity) {
            const Real cIJ = f.c ? 0.5 * (f.c[i] + f.c[j]) : in.artificial.c;
            s += in.artificial.piOfMu(mu, f.rho[i], f.rho[j], cIJ);
        }
    }
    return s;
}

//- The shear-rate tensor eps of every fluid particle (ViscousStress.hpp) over the neighbours
//  the density pass recorded; no-slip solids with their extrapolated velocity
template <int D>
void computeShearRate(const RatesInput<D>& in, const NeighbourList<D>& list, Real* shearRate) {
    const FluidArrays<D>& f = in.fluid;
    const std::size_t C = list.capacity;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < f.n; ++i) {
        const Eigen::Map<const Vec<D>> vi(f.v + i * D);
        Mat<D> eps = Mat<D>::Zero();
        for (std::int32_t k = 0; k < list.fluidCount[i]; ++k) {
            const std::size_t j = static_cast<std::size_t>(list.fluidIndex[i * C + k]);
            const Vec<D> gradW = list.fluidGradient(i, k);
            ViscousStress::addShearRate<D>(eps, f.m[j] / f.rho[j], (Eigen::Map<const Vec<D>>(f.v + j * D) - vi).eval(),
                                           gradW.eval());
        }
        for (std::int32_t k = 0; k < list.solidCount[i]; ++k) {
            const std::int32_t code = list.solidIndex[i * C + k];
            const SolidNeighbours<D>& w = in.solids[code % 8];
            if (!w.viscous) continue;
            const std::size_t j = static_cast<std::size_t>(code / 8);
            const Vec<D> gradW = list.solidGradient(i, k);
            ViscousStress::addShearRate<D>(eps, w.m[j] / w.rho[j],
                                           (Eigen::Map<const Vec<D>>(w.viscousVelocity + j * D) - vi).eval(),
                                           gradW.eval());
        }
        Eigen::Map<Mat<D>>(shearRate + i * D * D) = eps;
    }
}

//- dv / dt of every fluid particle: pressure gradient + viscosity + gravity, over the
//  neighbours the density pass recorded. VT laminar uses in.laminar; artificial uses
//  in.artificial when in.viscosity. With Energy, also the energy equation
//    de_i/dt = 1/2 sum_j m_j (s_ij + Pi_ij) v_ij . grad_i W_ij
//  (s_ij the pressure-gradient factor), which with the momentum equation conserves
//  kinetic + internal energy pair by pair.
template <int D, class Kernel, PressureGradientForm PG, ViscosityType VT = ViscosityType::artificial,
          bool Energy = false>
void computeAcceleration(const RatesInput<D>& in, const NeighbourList<D>& list, Real* acceleration,
                         Real* energyRate = nullptr) {
    const FluidArrays<D>& f = in.fluid;
    const std::size_t C = list.capacity;
    Real* inverseRho = inverseDensities(f, list);
    Real* pairData = nullptr;  // (the vectorised fluid loop's: artificial viscosity)
    if constexpr (VT == ViscosityType::artificial) {
        list.pairData.resize(4 * f.n);
        pairData = list.pairData.data();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < f.n; ++i) {
            pairData[4 * i] = f.p[i], pairData[4 * i + 1] = inverseRho[i];
            pairData[4 * i + 2] = f.rho[i], pairData[4 * i + 3] = f.m[i];
        }
    }
#pragma omp parallel
    list.accelerationSplit.forEach(f.n, [&](std::size_t i) {
        const Eigen::Map<const Vec<D>> xi(f.x + i * D), vi(f.v + i * D);
        const Real rhoI = f.rho[i], pI = f.p[i];
        Mat<D> epsOverRhoI = Mat<D>::Zero();  // this particle's shear rate over its density (stress)
        if constexpr (VT == ViscosityType::stress)
            epsOverRhoI = Eigen::Map<const Mat<D>>(in.shearRate + i * D * D) / rhoI;
        Vec<D> a = in.gravity;
        Real de = 0;
        // the walls' normal at i, weighted by how far inside its natural distance from them i
        // is: one direction for all of i's solid pairs (WallImpact.hpp)
        Vec<D> normalI = Vec<D>::Zero();
        Real qI = 0, vnI = 0;
        if (in.impact.on()) {
            for (std::int32_t k = 0; k < list.solidCount[i]; ++k) {
                const std::int32_t code = list.solidIndex[i * C + k];
                const SolidNeighbours<D>& w = in.solids[code % 8];
                if (!w.normal) continue;
                const Vec<D> gradW = list.solidGradient(i, k);
                normalI += gradW.norm() * Eigen::Map<const Vec<D>>(w.normal + (code / 8) * D);
            }
            const Real length = normalI.norm();
            if (length > 0) {
                normalI /= length;
                Real nearest = std::numeric_limits<Real>::max();  // distance along it to the nearest solid particle
                for (std::int32_t k = 0; k < list.solidCount[i]; ++k) {
                    const std::int32_t code = list.solidIndex[i * C + k];
                    const SolidNeighbours<D>& w = in.solids[code % 8];
                    if (!w.normal) continue;
                    Vec<D> rIJ = xi - Eigen::Map<const Vec<D>>(w.x + (code / 8) * D);
                    in.grid->minimumImage(rIJ);
                    nearest = std::min(nearest, rIJ.dot(normalI));
                }
                qI = in.impact.weight(nearest);
            }
            vnI = vi.dot(normalI);
            Eigen::Map<Vec<D>>(in.wallNormal + i * D) = qI * normalI;
            in.wallNormalVelocity[i] = vnI;
        }
        const bool contact = qI > 0;  // (q = 0: the plain pair term, exactly)
        if constexpr (VT == ViscosityType::artificial) {
            // the fluid pairs in a loop the compiler vectorises (omp simd): scalars only
            const std::size_t nf =
                list.padded(static_cast<std::size_t>(list.fluidCount[i]));  // (terms of 0 past the count)
            const std::int32_t* row = list.fluidIndex.data() + i * C;
            const typename NeighbourList<D>::Stored* gradW = list.fluidGradW.data() + i * C * D;
            const typename NeighbourList<D>::Stored* mu = list.fluidMu.data() + i * C;
            const Real *v = f.v, *c = f.c;
            const Real inverseRhoI = inverseRho[i], cI = Energy ? c[i] : in.artificial.c;
            const Real viscous = in.viscosity ? 1 : 0;  // (a factor, not a branch: the loop stays vectorised)
            const ArtificialViscosity artificial = in.artificial;
            Real velocity[D];  // (a local: loads the loop can hoist)
            for (int d = 0; d < D; ++d) velocity[d] = vi[d];
            // pair k's terms into the sums: sixteen pairs wide, the rows' last eight eight wide
            const auto pair = [&](std::size_t k, Real & a0, Real & a1, Real & a2, Real & de)
                __attribute__((always_inline)) {
                const std::size_t j = static_cast<std::size_t>(row[k]);
                const Real* q = pairData + 4 * j;  // p, 1/rho, rho, m
                Real s = PressureGradient<PG>::factorOfInverse(pI, inverseRhoI, q[0], q[1]);
                Real vDotGradW = 0;
                const Real cIJ = Energy ? 0.5 * (cI + c[j]) : cI;
                s += viscous * artificial.piOfMu(mu[k], rhoI, q[2], cIJ);  // (mu from the density pass)
                if constexpr (Energy) {
                    for (int d = 0; d < D; ++d) vDotGradW += (velocity[d] - v[j * D + d]) * gradW[k * D + d];
                    de += 0.5 * q[3] * s * vDotGradW;
                }
                const Real ms = q[3] * s;
                a0 -= ms * gradW[k * D];
                if constexpr (D > 1) a1 -= ms * gradW[k * D + 1];
                if constexpr (D > 2) a2 -= ms * gradW[k * D + 2];
            };
            const std::size_t n16 = nf / 16 * 16;
            Real a0 = 0, a1 = 0, a2 = 0;
#pragma omp simd simdlen(16) reduction(+ : a0, a1, a2, de)
            for (std::size_t k = 0; k < n16; ++k) pair(k, a0, a1, a2, de);
            if (nf > n16) {  // (a loop of known length eight, as in PaddedRow.hpp)
#pragma omp simd simdlen(8) reduction(+ : a0, a1, a2, de)
                for (std::size_t l = 0; l < 8; ++l) pair(n16 + l, a0, a1, a2, de);
            }
            a[0] += a0;
            if constexpr (D > 1) a[1] += a1;
            if constexpr (D > 2) a[2] += a2;
        } else
            for (std::int32_t k = 0; k < list.fluidCount[i]; ++k) {
                const std::size_t j = static_cast<std::size_t>(list.fluidIndex[i * C + k]);
                const Vec<D> gradW = list.fluidGradient(i, k);
                const Real rhoJ = f.rho[j];
                const Real s = fluidPairFactor<D, PG, VT>(in, inverseRho, i, j, list.fluidMu[i * C + k]);
                if constexpr (Energy) de += 0.5 * f.m[j] * s * (vi - Eigen::Map<const Vec<D>>(f.v + j * D)).dot(gradW);
                if constexpr (VT == ViscosityType::laminar) {
                    Vec<D> rIJ = xi - Eigen::Map<const Vec<D>>(f.x + j * D);
                    in.grid->minimumImage(rIJ);
                    a += in.laminar.template acceleration<D>(f.m[j], rhoI, rhoJ, rIJ, rIJ.squaredNorm(), gradW.eval(),
                                                             (vi - Eigen::Map<const Vec<D>>(f.v + j * D)).eval());
                }
                if constexpr (VT == ViscosityType::stress)
                    a += in.stress.template acceleration<D>(
                        f.m[j], epsOverRhoI, rhoJ, Eigen::Map<const Mat<D>>(in.shearRate + j * D * D), gradW.eval());
                a -= (f.m[j] * s) * gradW;
            }
        for (std::int32_t k = 0; k < list.solidCount[i]; ++k) {
            const std::int32_t code = list.solidIndex[i * C + k];
            const SolidNeighbours<D>& w = in.solids[code % 8];
            const std::size_t j = static_cast<std::size_t>(code / 8);
            const Vec<D> gradW = list.solidGradient(i, k);
            const Real rhoJ = w.rho[j];
            Real s = contact && w.normal
                         ? in.impact.template factor<PG>(pI, rhoI, w.p[j], rhoJ, qI, vnI,
                                                         Eigen::Map<const Vec<D>>(w.v + j * D).dot(normalI))
                         : PressureGradient<PG>::factor(pI, rhoI, w.p[j], rhoJ);
            if constexpr (VT == ViscosityType::artificial) {
                if (in.viscosity && w.viscous) {
                    Vec<D> rIJ = xi - Eigen::Map<const Vec<D>>(w.x + j * D);
                    in.grid->minimumImage(rIJ);
                    s += in.artificial.template pi<D>((vi - Eigen::Map<const Vec<D>>(w.viscousVelocity + j * D)).eval(),
                                                      rIJ, rIJ.squaredNorm(), rhoI, rhoJ);
                }
            }
            if constexpr (VT == ViscosityType::laminar || VT == ViscosityType::stress) {
                if (w.viscous) {
                    Vec<D> rIJ = xi - Eigen::Map<const Vec<D>>(w.x + j * D);
                    in.grid->minimumImage(rIJ);
                    a += in.laminar.template acceleration<D>(
                        w.m[j], rhoI, rhoJ, rIJ, rIJ.squaredNorm(), gradW.eval(),
                        (vi - Eigen::Map<const Vec<D>>(w.viscousVelocity + j * D)).eval());
                }
            }
            a -= (w.m[j] * s) * gradW;
        }
        Eigen::Map<Vec<D>>(acceleration + i * D) = a;
        if constexpr (Energy) energyRate[i] = de;
    });
}

//- The energy equation's pair sum with a vector field w in place of the velocity,
//    r_i(w) = 1/2 sum_j m_j (s_ij + Pi_ij) w_ij . grad_i W_ij,
//  the factors exactly those of computeAcceleration on the same input (fluidPairFactor; fluid
//  pairs: a gas runs without walls). The energy rate is linear in w, so the kicks can take
//  it at the mid-kick velocity v + dt/4 a: r(v) + dt/4 r(a), which makes each kick conserve
//  kinetic + internal energy to round-off (integrators/KickDriftKick.cpp).
template <int D, class Kernel, PressureGradientForm PG, ViscosityType VT>
void computeEnergyRateOf(const RatesInput<D>& in, const NeighbourList<D>& list, const Real* w, Real* out) {
    const FluidArrays<D>& f = in.fluid;
    const std::size_t C = list.capacity;
    const Real* inverseRho = inverseDensities(f, list);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < f.n; ++i) {
        const Eigen::Map<const Vec<D>> wi(w + i * D);
        Real r = 0;
        for (std::int32_t k = 0; k < list.fluidCount[i]; ++k) {
            const std::size_t j = static_cast<std::size_t>(list.fluidIndex[i * C + k]);
            const Vec<D> gradW = list.fluidGradient(i, k);
            const Real s = fluidPairFactor<D, PG, VT>(in, inverseRho, i, j, list.fluidMu[i * C + k]);
            r += 0.5 * f.m[j] * s * (wi - Eigen::Map<const Vec<D>>(w + j * D)).dot(gradW);
        }
        out[i] = r;
    }
}

//- The particle shift of every fluid particle from the sums the density pass gathered
//  (ShiftSums); hUdt = h U dt; into shift (D per particle), and the velocity and density
//  changes that carry them to the shifted place into dv (D) and drho; limit, where given,
//  limit(i, dr) may cut each particle's shift first (the walls' backstop, WallBackstop.hpp)
struct NoShiftLimit {
    template <class V>
    void operator()(std::size_t, V&) const {}
};

template <int D, class Limit = NoShiftLimit>
void computeShift(const std::vector<ParticleShifting::Sums<D>>& sums, const ParticleShifting& shifting, Real hUdt,
                  Real dx, Real* shift, Real* dv = nullptr, Real* drho = nullptr, const Limit& limit = {}) {
    const std::size_t n = sums.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> dr = shifting.shift<D>(sums[i], hUdt, dx);
        limit(i, dr);
        Eigen::Map<Vec<D>>(shift + i * D) = dr;
        if (dv) Eigen::Map<Vec<D>>(dv + i * D) = sums[i].velocityGradient.transpose() * dr;
        if (drho) drho[i] = sums[i].densityGradient.dot(dr);
    }
}

}  // namespace sph
