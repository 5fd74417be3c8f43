#include "solver/FluidSystem.hpp"

#include "core/Error.hpp"
#include "core/FormatPoint.hpp"
#include "core/Memory.hpp"
#include "io/TimeFolder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sph {

template <int D>
FluidSystem<D>::FluidSystem(const Case& c, const RunControl& control, const EquationOfState& eos, Real hdx,
                            const TimeStepLimits& limits)
    : control_(control), eos_(eos), limits_(limits) {
    const auto times = c.times();
    if (times.empty()) fail(c.root().string() + ": no time folder to start from: run sphGenerate first");
    TimeFolder start = times.back();
    if (!control_.startFromLatest) {
        bool found = false;
        for (const auto& t : times)
            if (std::fabs(t.value - control_.startTime) <= 1e-12 * std::max<Real>(1, std::fabs(t.value)))
                start = t, found = true;
        if (!found)
            fail(c.system("controlDict").string() + ": 'startTime': no time folder for startTime " +
                 std::to_string(control_.startTime));
    }
    startName_ = start.name;
    startPath_ = c.timePath(start.name).string();
    sets_ = readTimeFolder(c, start.name, &time_);

    bool haveFluid = false;
    for (std::size_t s = 0; s < sets_.size(); ++s) {
        if (sets_[s].dimension() != D)
            fail(c.timePath(start.name).string() + "/" + sets_[s].name() + ".vtp: not a " + std::to_string(D) +
                 "D set");
        if (sets_[s].kind() == SetKind::fluid) {
            if (haveFluid) fail(c.timePath(start.name).string() + ": more than one fluid set");
            fluid_ = s, haveFluid = true;
        } else {
            solids_.push_back(s);
        }
    }
    if (!haveFluid) fail(c.timePath(start.name).string() + ": no fluid set");
    ParticleSet& fluid = sets_[fluid_];
    if (!fluid.has(attributes::particleSpacing))
        fail(c.timePath(start.name).string() +
             "/fluid.vtp has no particleSpacing attribute: regenerate with sphGenerate");
    dx_ = fluid.attribute(attributes::particleSpacing)[0];
    h_ = hdx * dx_;
    if (fluid.has(attributes::symmetryPlane)) {
        const std::vector<Real>& planes = fluid.attribute(attributes::symmetryPlane);
        for (std::size_t q = 0; q + 1 < planes.size(); q += 2) {
            const SymmetryPlaneAt plane{static_cast<int>(planes[q]), planes[q + 1]};
            if (plane.axis < 0 || plane.axis >= D || (q > 0 && plane.axis == symmetryPlanes_[0].axis))
                fail(c.timePath(start.name).string() + "/fluid.vtp: symmetryPlane's axis " +
                     std::to_string(plane.axis) + " is not one of the " + std::to_string(D) +
                     " axes, or two planes share it");
            symmetryPlanes_.push_back(plane);
        }
    }

    // the domain: controlDict, else the one this run started with, else the particles' box
    // (with a symmetry plane: and its mirror image) grown
    if (control_.domain) {
        const auto& [lo, hi] = *control_.domain;
        if (lo.size() != D || hi.size() != D)
            fail(control_.domainWhere + ": expected " + std::to_string(D) + " components");
        for (int d = 0; d < D; ++d) domain_.min[d] = lo[d], domain_.max[d] = hi[d];
    } else if (fluid.has(attributes::domainMin) && fluid.has(attributes::domainMax)) {
        domain_.min = fluid.vectorAttribute<D>(attributes::domainMin);
        domain_.max = fluid.vectorAttribute<D>(attributes::domainMax);
    } else {
        domain_.min = Vec<D>::Constant(HUGE_VAL);
        domain_.max = Vec<D>::Constant(-HUGE_VAL);
        for (const auto& set : sets_) {
            const auto x = set.vectors<D>(fields::position);
            for (std::size_t i = 0; i < set.size(); ++i) {
                domain_.min = domain_.min.cwiseMin(x[i]);
                domain_.max = domain_.max.cwiseMax(x[i]);
            }
        }
        // a half domain: the box of the whole (its mirror image too), so the images fit
        for (const SymmetryPlaneAt& plane : symmetryPlanes_) {
            const int a = plane.axis;
            const Real p = plane.position, lo = domain_.min[a], hi = domain_.max[a];
            domain_.min[a] = std::min(lo, 2 * p - hi), domain_.max[a] = std::max(hi, 2 * p - lo);
        }
        const Vec<D> margin = 0.25 * (domain_.max - domain_.min);
        domain_.min -= margin;
        domain_.max += margin;
    }
    // periodic axes (from sphGenerate): the domain spans exactly the period there
    if (fluid.has(attributes::periodicAxes)) {
        const std::vector<Real>& axes = fluid.attribute(attributes::periodicAxes);
        const std::vector<Real>&lo = fluid.attribute(attributes::periodMin),
              &hi = fluid.attribute(attributes::periodMax);
        if (lo.size() != axes.size() || hi.size() != axes.size())
            fail(c.timePath(start.name).string() +
                 "/fluid.vtp: periodMin and periodMax need one number per periodic axis");
        for (std::size_t k = 0; k < axes.size(); ++k) {
            const int a = static_cast<int>(axes[k]);
            if (a < 0 || a >= D)
                fail(c.timePath(start.name).string() + "/fluid.vtp: periodic axis " + std::to_string(a) +
                     " is not one of the " + std::to_string(D) + " axes");
            periodic_[a] = true;
            domain_.min[a] = lo[k];
            domain_.max[a] = hi[k];
        }
    }
    fluid.setAttribute(attributes::domainMin, std::vector<Real>(domain_.min.data(), domain_.min.data() + D));
    fluid.setAttribute(attributes::domainMax, std::vector<Real>(domain_.max.data(), domain_.max.data() + D));
}

template <int D>
void FluidSystem<D>::buildCells(Real support) {
    try {
        grid_ = CellGrid<D>::cover(domain_, 0.5 * support, 2, periodic_);
    } catch (const Error& e) {  // too many cells: say where the domain came from
        fail((control_.domain ? control_.domainWhere : "the particles of " + startPath_ + " (system/sphGenerateDict)") +
             ": " + e.what() + ": check the geometry, or set a smaller domain in system/controlDict");
    }
    solidCells_.resize(solids_.size());
    for (std::size_t k = 0; k < solids_.size(); ++k) {
        ParticleSet& solid = sets_[solids_[k]];
        const long outside = solidCells_[k].build(grid_, solid.data(fields::position), solid.size());
        if (outside >= 0)
            fail(solid.name() + " particle at " + formatPoint<D>(solid.data(fields::position) + outside * D) +
                 " lies outside the domain: enlarge domain in system/controlDict");
        solid.reorder(solidCells_[k].order());
    }
    if (solids_.size() > 8) fail(startPath_ + ": more than 8 wall and body sets");
    // room for the neighbours of a particle compressed by 20% (or to densityRatio, if less),
    // with a margin of 1 to 8 to a whole number of vectors (NeighbourList::lanes); a particle
    // with more makes the density pass grow the lists and run again
    const Real supportVolume = D == 1   ? 2 * support
                               : D == 2 ? M_PI * support * support
                                        : 4.0 / 3.0 * M_PI * support * support * support;
    const Real compression = std::min<Real>(control_.densityRatio, 1.2);
    const auto room = static_cast<std::size_t>(std::ceil(compression * supportVolume / std::pow(dx_, D)));
    neighbours_.capacity = NeighbourList<D>::wholeVectors(room + 1);
    {  // refuse a run the machine cannot hold, before the neighbour lists are allocated
        const ParticleSet& fluid = sets_[fluid_];
        std::size_t stateBytes = 0;
        for (const auto& s : sets_) stateBytes += s.bytes();
        const double need = double(fluid.size()) * neighbours_.capacity * NeighbourList<D>::bytesPerPlace +
                            4.0 * stateBytes;  // the state, its sort buffers, images and integrator copies
        const double have = availableMemoryBytes();
        if (need > have)
            fail(startPath_ + ": " + std::to_string(fluid.size()) + " fluid particles need about " + formatBytes(need) +
                 " of memory to run; the machine has " + formatBytes(have) +
                 " available: coarsen dx in system/sphGenerateDict and run sphGenerate again");
    }
}

template <int D>
const std::vector<Label>& FluidSystem<D>::sortPositions(const Real* x, std::size_t n) {
    const long outside = fluidCells_.build(grid_, x, n);
    if (outside >= 0)
        fail("blow-up at t = " + std::to_string(time_) + " s: a fluid particle at " + formatPoint<D>(x + outside * D) +
             " left the domain");
    return fluidCells_.order();
}

template <int D>
int FluidSystem<D>::components(const std::string& field, const std::string& where) const {
    const ParticleSet& fluid = sets_[fluid_];
    if (!fluid.hasField(field)) {
        std::vector<std::string> names;
        for (const auto& f : fluid.fields()) names.push_back(f.name);
        fail(where + ": the fluid has no field '" + field + "'; did you mean '" + closestMatch(field, names) + "'?");
    }
    return fluid.field(field).components;
}

template <int D>
std::vector<std::string> FluidSystem<D>::solidNames() const {
    std::vector<std::string> names;
    for (const std::size_t k : solids_) names.push_back(sets_[k].name());
    return names;
}

template <int D>
std::size_t FluidSystem<D>::solidIndex(const std::string& set) const {
    for (std::size_t k = 0; k < solids_.size(); ++k)
        if (sets_[solids_[k]].name() == set) return k;
    fail("no wall or body set '" + set + "'");
}

template <int D>
void FluidSystem<D>::sortIntoCells() {
    ParticleSet& fluid = sets_[fluid_];
    long outside = fluidCells_.build(grid_, fluid.data(fields::position), fluid.size());
    if (outside >= 0 && control_.removeLeaving) {
        removeLeavingParticles();
        outside = fluidCells_.build(grid_, fluid.data(fields::position), fluid.size());
    }
    if (outside >= 0) {
        std::ostringstream s;
        s << "blow-up at t = " << time_ << " s (step " << step_ << "): fluid particle at "
          << formatPoint<D>(fluid.data(fields::position) + outside * D) << " left the domain ["
          << formatPoint<D>(domain_.min.data()) << ", " << formatPoint<D>(domain_.max.data())
          << "] (domain in system/controlDict)";
        fail(s.str());
    }
    fluid.reorder(fluidCells_.order());
}

template <int D>
void FluidSystem<D>::removeLeavingParticles() {
    ParticleSet& fluid = sets_[fluid_];
    const std::size_t n = fluid.size();
    const Real* x = fluid.data(fields::position);
    const Real* m = fluid.data(fields::mass);
    const Real* v = fluid.data(fields::velocity);
    std::vector<char> keep(n, 1);
    std::size_t removed = 0;
    Real mass = 0;
    Vec<D> momentum = Vec<D>::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        bool finite = true, inside = true;
        for (int d = 0; d < D; ++d) {
            finite = finite && std::isfinite(x[i * D + d]);
            inside = inside && x[i * D + d] >= domain_.min[d] && x[i * D + d] <= domain_.max[d];
        }
        if (finite && !inside) {  // (a non-finite one stops the run)
            keep[i] = 0, ++removed, mass += m[i];
            momentum += m[i] * Eigen::Map<const Vec<D>>(v + i * D);
        }
    }
    if (removed == 0) return;
    if (removed == n) fail("at t = " + formatNumber(time_) + " s every fluid particle has left the domain");
    fluid.keepOnly(keep);
    using namespace attributes;
    if (!fluid.has(removedParticles)) fluid.setAttribute(removedParticles, {0}), fluid.setAttribute(removedMass, {0});
    if (!fluid.has(removedMomentum))
        fluid.setAttribute(removedMomentum, std::vector<Real>(D, 0));  // (older states lack it)
    fluid.attribute(removedParticles)[0] += removed;
    fluid.attribute(removedMass)[0] += mass;
    for (int d = 0; d < D; ++d) fluid.attribute(removedMomentum)[d] += momentum[d];
    std::printf(
        "  removed %zu fluid particle(s) leaving the domain at t = %.9g s (mass %.6g kg); in all %.0f, %.6g kg\n",
        removed, time_, mass, fluid.attribute(removedParticles)[0], fluid.attribute(removedMass)[0]);
}

template <int D>
void FluidSystem<D>::updatePressure() {
    ParticleSet& fluid = sets_[fluid_];
    Real* rho = fluid.data(fields::density);
    Real* p = fluid.data(fields::pressure);
    const std::size_t n = fluid.size();
    if (eos_.gas()) {
        const Real* e = fluid.data(fields::internalEnergy);
        soundSpeed_.resize(n);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            p[i] = eos_.gasPressure(rho[i], e[i]);
            soundSpeed_[i] = eos_.gasSoundSpeed(e[i]);
        }
        return;
    }
    const Real rhoMin = eos_.minimumDensity();  // the cavitation floor (0: none)
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        rho[i] = std::max(rho[i], rhoMin);
        p[i] = eos_.pressure(rho[i]);
    }
}

template <int D>
void FluidSystem<D>::permuteLikeFluid(std::vector<Real>& f, int components) {
    const auto& order = fluidCells_.order();
    const std::size_t n = order.size();
    // one buffer per component count, as ParticleSet::reorder's: no step allocates
    if (permuteScratch_.size() <= static_cast<std::size_t>(components))
        permuteScratch_.resize(static_cast<std::size_t>(components) + 1);
    std::vector<Real>& scratch = permuteScratch_[static_cast<std::size_t>(components)];
    scratch.resize(f.size());
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k)
        for (int d = 0; d < components; ++d)
            scratch[k * components + d] = f[static_cast<std::size_t>(order[k]) * components + d];
    f.swap(scratch);
}

template <int D>
std::size_t FluidSystem<D>::pairCount() const {
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < neighbours_.fluidCount.size(); ++i)
        pairs += neighbours_.fluidCount[i] + neighbours_.solidCount[i];
    return pairs;
}

template <int D>
Real FluidSystem<D>::stableTimeStep() const {
    const ParticleSet& fluid = sets_[fluid_];
    const Real *v = fluid.data(fields::velocity), *a = fluid.data(fields::acceleration);
    Real v2 = 0, a2 = 0;
    const std::size_t n = fluid.size();
#pragma omp parallel for reduction(max : v2, a2) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        v2 = std::max(v2, Eigen::Map<const Vec<D>>(v + i * D).squaredNorm());
        a2 = std::max(a2, Eigen::Map<const Vec<D>>(a + i * D).squaredNorm());
    }
    maxSpeed_ = std::sqrt(v2);
    Real c = eos_.c0;
    if (eos_.gas()) c = soundSpeed_.empty() ? 0 : *std::max_element(soundSpeed_.begin(), soundSpeed_.end());
    Real dt = control_.CFL * h_ / (c + std::sqrt(v2));
    if (a2 > 0) dt = std::min(dt, limits_.forceCoefficient * std::sqrt(h_ / std::sqrt(a2)));
    if (limits_.viscous) dt = std::min(dt, limits_.viscousCoefficient * h_ * h_ / limits_.nu);
    if (control_.maxDeltaT) dt = std::min(dt, *control_.maxDeltaT);
    return dt;
}

template <int D>
void FluidSystem<D>::checkState() const {
    const ParticleSet& fluid = sets_[fluid_];
    const Real *x = fluid.data(fields::position), *v = fluid.data(fields::velocity), *rho = fluid.data(fields::density);
    const Real rhoMax = eos_.rho0 * control_.densityRatio, rhoMin = eos_.rho0 / control_.densityRatio;
    const Real vMax = control_.speedLimit ? *control_.speedLimit : eos_.c0;
    long bad = -1;
    const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        bool ok = rho[i] >= rhoMin && rho[i] <= rhoMax;  // false for NaN
        Real v2 = 0;
        for (int d = 0; d < D; ++d) {
            ok = ok && std::isfinite(x[i * D + d]);
            v2 += v[i * D + d] * v[i * D + d];
        }
        ok = ok && v2 <= vMax * vMax;  // false for NaN
        if (!ok) {
#pragma omp critical
            bad = static_cast<long>(i);
        }
    }
    if (bad < 0) return;
    std::ostringstream s;
    s << "blow-up at t = " << time_ << " s (step " << step_ << "): fluid particle at " << formatPoint<D>(x + bad * D)
      << " has density " << rho[bad] << " kg/m^3 (limits [" << rhoMin << ", " << rhoMax
      << "], limits.densityRatio in system/controlDict) and speed " << Eigen::Map<const Vec<D>>(v + bad * D).norm()
      << " m/s (limit " << vMax << ", limits.speed). Reduce CFL or dx, or check the set-up.";
    if (rho[bad] < rhoMin && !eos_.gas() && !eos_.hasFloor())
        s << " The liquid is in tension there (a jet or spray pulling itself apart) and the case has no"
             " cavitation floor (equationOfState.minimumPressure: none in constant/fluidProperties): the"
             " default, -1.0e5 Pa with p = 0 the atmosphere, stops it.";
    fail(s.str());
}

template class FluidSystem<1>;
template class FluidSystem<2>;
template class FluidSystem<3>;

}  // namespace sph
