#include "solver/Simulation.hpp"

#include "bodies/BodyMotion.hpp"
#include "core/Error.hpp"
#include "core/FormatPoint.hpp"
#include "core/Memory.hpp"
#include "core/RunId.hpp"
#include "core/WallClock.hpp"
#include "dictionary/Dictionary.hpp"
#include "io/TimeFolder.hpp"
#include "io/VtpFile.hpp"
#include "kernels/Kernels.hpp"
#include "solver/Interrupt.hpp"
#include "solver/MethodCompatibility.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sph {

namespace {

void ensureField(ParticleSet& set, const FieldName& field, bool& present) {
    present = set.hasField(field);
    if (!present) set.addField(field);
}

}  // namespace

template <int D>
Simulation<D>::Simulation(const Case& c, bool log) : case_(c) {
    control_ = RunControl::read(c);
    scheme_ = SchemeSettings::read(c);
    const Dictionary properties = Dictionary::read(c.constant("fluidProperties"), "fluidProperties");
    eos_ = EquationOfState::fromProperties(properties);
    gravity_ = properties.vector<D>("gravity");
    if (properties.has("bodyForce")) bodyForce_ = properties.vector<D>("bodyForce");
    nu_ = properties.scalar("nu");
    if (scheme_.newtonian() && nu_ <= 0)
        properties.error("nu", std::string("the ") + (scheme_.stress() ? "stress" : "laminar") +
                                   " viscosity of system/sphSchemes needs a kinematic viscosity nu > 0");

    sys_ = FluidSystem<D>(c, control_, eos_, scheme_.hdx,
                          {scheme_.forceCoefficient, scheme_.viscousCoefficient, nu_, scheme_.newtonian()});
    ParticleSet& fluid = sys_.fluid();
    const std::string start = c.timePath(sys_.startName()).string();
    bool haveAcceleration = true, present = true;
    ensureField(fluid, fields::acceleration, haveAcceleration);
    ensureField(fluid, fields::densityRate, present);
    if (eos_.gas()) {
        if (!fluid.hasField(fields::internalEnergy))
            fail(start +
                 "/fluid.vtp has no internalEnergy, which the idealGas equation of "
                 "state needs: regenerate with sphGenerate");
        ensureField(fluid, fields::energyRate, present);
        ensureField(fluid, fields::energyRateOfAcceleration, present);
        haveAcceleration = haveAcceleration && present;
    }
    checkCaseChoices(scheme_, control_, {eos_.gas(), sys_.solidCount() > 0, !sys_.symmetryPlanes().empty()}, c);
    if (!sys_.symmetryPlanes().empty()) {
        std::vector<typename SymmetryPlaneBoundary<D>::Plane> planes;
        for (const SymmetryPlaneAt& plane : sys_.symmetryPlanes()) planes.push_back({plane.axis, plane.position});
        symmetry_ = SymmetryPlaneBoundary<D>(planes, kernelSupport(scheme_.kernel) * sys_.h());
    }
    bodies_.read(c, sys_, symmetry_, gravity_, scheme_);
    if (scheme_.damping)
        damping_ = DampingZone<D>::setUp(
            fluid, gravity_, sys_.dx(), sys_.periodic(), mirroredAxes(), scheme_.dampingWidth,
            scheme_.dampingRate.value_or(9 * eos_.c0 / scheme_.dampingWidth), c.system("sphSchemes").string());
    warnOfReflections(sys_.periodic(), log);
    sys_.buildCells(kernelSupport(scheme_.kernel) * sys_.h());
    for (std::size_t k = 0; k < sys_.solidCount(); ++k)
        viscousVelocity_.emplace_back(sys_.solid(k).field(fields::velocity).values);
    solidSplits_.resize(sys_.solidCount());
    {
        const Dictionary schemes = Dictionary::read(case_.system("sphSchemes"), "sphSchemes");
        const Dictionary entry = schemes.subDict("wallBoundary");
        walls_ = WallBoundarySelector<D>::New(entry, "type", entry, scheme_.kernel);
        checkWallBoundary(scheme_, walls_->advancedWithDensity(), walls_->backstop(), schemes);
        const bool kickDriftKick = !scheme_.predictorCorrector() && !scheme_.arkode();
        if (walls_->backstop().value_or(kickDriftKick) && sys_.solidCount() > 0)
            backstop_ = WallBackstop<D>(sys_.solidCount());
    }
    passes_ = FluidScheme<D>(scheme_, eos_, nu_, sys_.h(), gravity_.norm());
    scheme_.shift.inverseWdx = 1 / passes_.W(sys_.dx());
    scheme_.shift.surfaceDivergence = scheme_.surfaceDivergence ? *scheme_.surfaceDivergence : 0.75 * D;

    if (control_.nThreads > 0) omp_set_num_threads(control_.nThreads);
    sortIntoCells();
    updatePressure();  // recomputes the written pressure exactly; a gas's speed of sound
    buildMirrors();
    if (!haveAcceleration || backstop_.on()) {  // (the backstop's first step needs the neighbours)
        std::vector<Real> unused(fluid.size());
        if (!scheme_.predictorCorrector()) std::swap(unused, fluid.field(fields::densityRate).values);
        evaluateDensityRate();  // finds the neighbours; kickDriftKick does not apply the rate
        if (!scheme_.predictorCorrector()) std::swap(unused, fluid.field(fields::densityRate).values);
        if (!haveAcceleration) evaluateAcceleration();
    }
    integrator_ = IntegratorSelector<D>::New(Dictionary::read(c.system("sphSchemes"), "sphSchemes"), "integrator",
                                             *this, {scheme_.arkodeRelativeTolerance, sys_.dx(), eos_.c0, eos_.rho0});
    bodies_.startRecords(c, sys_, loads());
    functions_ = makeFunctionObjects<D>(c, sys_.startName(), *this);
    if (log) {
        printHeader(sys_.startName());
        reportScene();
    }
}

template <int D>
void Simulation<D>::ratesOf(const FluidArrays<D>& f, Real* densityRate, Real* acceleration) {
    RatesInput<D> in = ratesInput(f);
    prepareDensityGradient(in);
    if (sys_.neighbours().fluidCount.size() != f.n) sys_.neighbours().resize(f.n, sys_.neighbours().capacity);
    while (true) {
        passes_.densityRate(in, densityRate, sys_.neighbours(), nullptr);  // (arkode: no shifting)
        if (!sys_.neighbours().overflow) break;
        sys_.neighbours().resize(f.n, sys_.neighbours().capacity * 3 / 2 + 1);
    }
    const WallFluid<D> walls = wallFluid(f);
    for (std::size_t k = 0; k < sys_.solidCount(); ++k)
        walls_->beforeAcceleration(walls, sys_.solidCells(k).cellOfParticle(), solidArrays(k));
    passes_.acceleration(in, sys_.neighbours(), acceleration, nullptr);
}

template <int D>
SolidLoads<D> Simulation<D>::solidLoads(const std::string& set) const {
    if (integrator_->keepsStoredOrder())
        fail(
            "the forces function object needs the fluid in cell order (the kickDriftKick or predictorCorrector integrator)");

    for (std::size_t k = 0; k < sys_.solidCount(); ++k)
        if (sys_.solid(k).name() == set) return loadsOn(k, referencePoint(set));
    fail("no wall or body set '" + set + "'");
}

template <int D>
template <class F>
void Simulation<D>::forFluidNear(const Vec<D>& x, F&& f) const {
    const Real support2 = std::pow(kernelSupport(scheme_.kernel) * sys_.h(), 2);
    const long cell = sys_.grid().cellOf(x.data());
    if (cell < 0) return;
    const Real* px = sys_.fluid().data(fields::position);
    // with arkode the fluid keeps its order and the cells index it through order()
    const Label* order = integrator_->keepsStoredOrder() ? sys_.fluidCells().order().data() : nullptr;
    forNeighbourRanges<D>(sys_.grid(), sys_.fluidCells().start(), cell, [&](Label begin, Label end) {
        for (Label k = begin; k < end; ++k) {
            const Label j = order ? order[k] : k;
            Vec<D> r = x - Eigen::Map<const Vec<D>>(px + j * D);
            sys_.grid().minimumImage(r);
            if (r.squaredNorm() < support2) f(j, r, 0u);
        }
    });
    if (const Mirror* m = fluidImage())
        forNeighbourRanges<D>(sys_.grid(), m->cells.start(), cell, [&](Label begin, Label end) {
            for (Label k = begin; k < end; ++k) {
                const Vec<D> r = x - Eigen::Map<const Vec<D>>(m->x.data() + k * D);
                if (r.squaredNorm() < support2) f(static_cast<Label>(m->of[k]), r, m->mask[k]);
            }
        });
}

template <int D>
Real Simulation<D>::interpolate(const std::string& name, int component, const Vec<D>& x) const {
    const ParticleSet& fluid = sys_.fluid();
    const Field& field = fluid.field(name);
    const Real *m = fluid.data(fields::mass), *rho = fluid.data(fields::density);
    // a vector's component normal to a symmetry plane changes sign in the mirror image across it
    const bool vector = field.components == D;
    Real sum = 0, weight = 0;
    forFluidNear(x, [&](Label j, const Vec<D>& r, unsigned mask) {
        const Real w = passes_.W(r.norm()) * m[j] / rho[j];
        sum += w * (vector ? symmetry_.sign(mask, component) : 1) * field.values[j * field.components + component];
        weight += w;
    });
    return weight > 0 ? sum / weight : std::nan("");
}

template <int D>
typename SimulationState<D>::SurfaceSample Simulation<D>::sampleSurface(const std::string& set, const Vec<D>& x) const {
    const std::size_t k = solidIndex(set);
    Vec<D> a = bodies_.acceleration(k);
    const BodyMotion<D>* motion = bodies_.motion(k);
    if (motion && motion->turns())  // a turning body: A + alpha x r + omega x (omega x r) at the sensor
        a += turningAcceleration<D>(motion->angularVelocity(sys_.time()), motion->angularAcceleration(sys_.time()),
                                    x - referencePoint(set));
    const Vec<D> g = gravity_ + bodyForce_ - a;
    const ParticleSet& fluid = sys_.fluid();
    const Real *m = fluid.data(fields::mass), *rho = fluid.data(fields::density), *p = fluid.data(fields::pressure);
    Real sumW = 0, sumPW = 0, sumVW = 0;
    forFluidNear(x, [&](Label j, const Vec<D>& r, unsigned) {
        const Real W = passes_.W(r.norm());
        sumW += W;
        sumPW += (p[j] + rho[j] * g.dot(r)) * W;
        sumVW += m[j] / rho[j] * W;
    });
    typename SimulationState<D>::SurfaceSample sample;
    sample.kernelSum = sumVW;
    sample.pressure = sumW > 0 ? sumPW / sumW : eos_.backgroundPressure;
    return sample;
}

template <int D>
void Simulation<D>::printHeader(const std::string& startName) const {
    std::size_t total = 0;
    for (const auto& s : sys_.sets()) total += s.size();
    std::printf("sphSolve: %dD, %zu particles (", D, total);
    for (std::size_t s = 0; s < sys_.sets().size(); ++s)
        std::printf("%s%s %zu", s ? ", " : "", sys_.sets()[s].name().c_str(), sys_.sets()[s].size());
        // the vector instructions the pair loops were compiled for (CMake option SPH_NATIVE)
#if defined(__AVX512F__)
    const char* simd = "AVX-512";
#elif defined(__AVX2__)
    const char* simd = "AVX2";
#else
    const char* simd = "SSE2";
#endif
    std::printf("), %d threads, %s precision, %s\n", omp_get_max_threads(),
                sizeof(Real) == sizeof(double) ? "double" : "single", simd);
    std::printf("Run id: %s\n", runId().c_str());
    std::printf(
        "Scheme: %s kernel, h = %g m (%g dx), c0 = %g m/s, %s viscosity %g, "
        "density diffusion %s delta %g\n",
        scheme_.kernel.c_str(), sys_.h(), scheme_.hdx, eos_.c0,
        scheme_.laminar()  ? "laminar, nu"
        : scheme_.stress() ? "stress (Liu & Liu), nu"
                           : "artificial, alpha",
        scheme_.newtonian()    ? nu_
        : scheme_.artificial() ? scheme_.alpha
                               : 0.0,
        scheme_.diffusion == DensityDiffusionType::none        ? "none"
        : scheme_.diffusion == DensityDiffusionType::fourtakas ? "fourtakas"
        : scheme_.diffusion == DensityDiffusionType::antuono   ? "antuono"
                                                               : "molteniColagrossi",
        scheme_.delta);
    if (!eos_.gas())
        std::printf("Liquid: pressure floor (cavitation) %s; walls: %s; backstop %s\n",
                    eos_.hasFloor() ? (formatNumber(eos_.minimumPressure) + " Pa").c_str() : "none",
                    walls_->describe().c_str(), backstopDescription().c_str());
    if (scheme_.shifting)
        std::printf("Particle shifting: fickian, coefficient %g, at most %g dx a step, free surface where div r < %g\n",
                    scheme_.shift.coefficient, scheme_.shift.maxShift, scheme_.shift.surfaceDivergence);
    std::printf("Integrator: %s\n", scheme_.arkode()               ? "arkode (SUNDIALS ERKStep, adaptive, order 4)"
                                    : scheme_.predictorCorrector() ? "predictorCorrector (Monaghan)"
                                                                   : "kickDriftKick (Stormer-Verlet)");
    std::printf("Starting from time %s (t = %.9g s) to endTime %g s, writing every %g s\n\n", startName.c_str(),
                sys_.time(), control_.endTime, control_.writeInterval);
    std::fflush(stdout);
}

template <int D>
FluidArrays<D> Simulation<D>::fluidArrays() {
    ParticleSet& fluid = sys_.fluid();
    return FluidArrays<D>{fluid.data(fields::position),
                          fluid.data(fields::velocity),
                          fluid.data(fields::density),
                          fluid.data(fields::pressure),
                          fluid.data(fields::mass),
                          fluid.size(),
                          eos_.gas() ? sys_.soundSpeed().data() : nullptr};
}

template <int D>
RatesInput<D> Simulation<D>::ratesInput() {
    return ratesInput(fluidArrays());
}

template <int D>
RatesInput<D> Simulation<D>::ratesInput(const FluidArrays<D>& f) {
    RatesInput<D> in{&sys_.grid(),
                     &sys_.fluidCells().start(),
                     &sys_.fluidCells().cellOfParticle(),
                     f,
                     {},
                     Vec<D>(gravity_ + bodyForce_),
                     gravity_.norm() > 0 ? Vec<D>(-gravity_.normalized()) : Vec<D>::Zero(),
                     sys_.h(),
                     scheme_.artificial(),
                     passes_.artificial(),
                     LaminarViscosity{nu_, sys_.h()},
                     ViscousStress{nu_}};
    if (scheme_.stress()) in.shearRate = shearRate_.data();
    for (std::size_t k = 0; k < sys_.solidCount(); ++k) {
        const ParticleSet& solid = sys_.solid(k);
        // a body whose surface only slides (a lid) does not move: the continuity equation sees
        // it at rest (its sliding would otherwise be a density source and sink at the ends of
        // the sliding part); the viscous terms see the sliding velocity
        const bool slides = bodies_.slides(k);
        if (slides && restingVelocity_.size() < solid.size() * D) restingVelocity_.assign(solid.size() * D, 0);
        in.solids.push_back({&sys_.solidCells(k).start(), solid.data(fields::position),
                             slides ? restingVelocity_.data() : solid.data(fields::velocity),
                             solid.data(fields::density), solid.data(fields::pressure), solid.data(fields::mass),
                             viscousVelocity_[k].data(), scheme_.noSlip, solid.data(fields::normal),
                             solid.hasField(fields::surfaceDepth.name) ? solid.data(fields::surfaceDepth) : nullptr});
    }
    for (const Mirror& m : symmetry_.mirrors())
        in.solids.push_back({&m.cells.start(), m.x.data(), m.v.data(), m.rho.data(), m.p.data(), m.m.data(),
                             m.viscous.data(), m.source < 0 || scheme_.noSlip, m.source < 0 ? nullptr : m.normal.data(),
                             m.depth.empty() ? nullptr : m.depth.data()});
    in.impact = wallImpact();
    if (in.impact.on()) {
        wallNormal_.resize(f.n * D);
        wallNormalVelocity_.resize(f.n);
        in.wallNormal = wallNormal_.data();
        in.wallNormalVelocity = wallNormalVelocity_.data();
    }
    return in;
}

template <int D>
typename SymmetryPlaneBoundary<D>::Sources Simulation<D>::mirrorSources() const {
    typename SymmetryPlaneBoundary<D>::Sources s{&sys_.fluid(), {}, &viscousVelocity_, {}};
    for (std::size_t k = 0; k < sys_.solidCount(); ++k) {
        s.solids.push_back(&sys_.solid(k));
        s.slides.push_back(bodies_.slides(k));  // at rest, see ratesInput
    }
    return s;
}

template <int D>
void Simulation<D>::prepareDensityGradient(RatesInput<D>& in) {
    if (scheme_.diffusion != DensityDiffusionType::antuono) return;
    renormalisedGradient_.resize(in.fluid.n * D);
    passes_.densityGradient(in, renormalisedGradient_.data());
    in.densityGradient = renormalisedGradient_.data();
}

template <int D>
void Simulation<D>::evaluateDensityRate() {
    const std::size_t n = sys_.fluid().size();
    if (sys_.neighbours().fluidCount.size() != n) sys_.neighbours().resize(n, sys_.neighbours().capacity);
    using Density = SchemeSettings::Density;
    RatesInput<D> in = ratesInput();
    prepareDensityGradient(in);
    const ShiftSums<D> shiftSums{&scheme_.shift, &shiftSums_};
    const ShiftSums<D>* shift = scheme_.shifting ? &shiftSums : nullptr;
    while (true) {
        if (scheme_.density == Density::continuity) {
            passes_.densityRate(in, sys_.fluid().data(fields::densityRate), sys_.neighbours(), shift);
        } else {
            summedDensity_.resize(n);
            passes_.densitySum(ratesInput(), false, summedDensity_.data(), sys_.neighbours(), shift);
        }
        if (!sys_.neighbours().overflow) break;
        sys_.neighbours().resize(n, sys_.neighbours().capacity * 3 / 2 + 1);
    }
}

template <int D>
void Simulation<D>::advanceDensity(Real dt) {
    ParticleSet& fluid = sys_.fluid();
    {  // the walls' state of their own, where they have one (DBC's density)
        const WallFluid<D> f = wallFluid(fluidArrays());
        for (std::size_t k = 0; k < sys_.solidCount(); ++k)
            walls_->afterDensity(f, sys_.solidCells(k).cellOfParticle(), solidArrays(k), dt);
    }
    if (scheme_.density == SchemeSettings::Density::continuity) {
        const Real* drho = fluid.data(fields::densityRate);
        Real* rho = fluid.data(fields::density);
        const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) rho[i] += dt * drho[i];
    } else {
        std::copy(summedDensity_.begin(), summedDensity_.end(), fluid.field(fields::density).values.begin());
    }
}

template <int D>
void Simulation<D>::evaluateAcceleration() {
    RatesInput<D> in = ratesInput();
    double t0 = wallSeconds();
    if (walls_->fromFluid()) {
        refreshMirrors(
            SymmetryPlaneBoundary<D>::Of::fluid);  // the fluid's image, which the walls' extrapolation includes
        const WallFluid<D> f = wallFluid(in.fluid);
        for (std::size_t k = 0; k < sys_.solidCount(); ++k)
            walls_->beforeAcceleration(f, sys_.solidCells(k).cellOfParticle(), solidArrays(k));
        refreshMirrors(
            SymmetryPlaneBoundary<D>::Of::solids);  // then the walls' images, with the pressure just extrapolated
    } else {
        refreshMirrors();
    }
    if (scheme_.stress()) {  // the shear rate of every particle first (the walls' velocity is set now)
        shearRate_.resize(in.fluid.n * D * D);
        in.shearRate = shearRate_.data();
        computeShearRate<D>(in, sys_.neighbours(), shearRate_.data());
    }
    double t1 = wallSeconds();
    passes_.acceleration(in, sys_.neighbours(), sys_.fluid().data(fields::acceleration),
                         eos_.gas() ? sys_.fluid().data(fields::energyRate) : nullptr);
    if (eos_.gas())
        passes_.energyRateOf(in, sys_.neighbours(), sys_.fluid().data(fields::acceleration),
                             sys_.fluid().data(fields::energyRateOfAcceleration));
    log_.times.wallPressure += t1 - t0;
    log_.times.acceleration += wallSeconds() - t1;
}

template <int D>
void Simulation<D>::backstop(Real dt) {
    if (!backstop_.on()) return;
    ParticleSet& fluid = sys_.fluid();
    const std::size_t solids = sys_.solidCount();
    using Target = typename WallBackstop<D>::Target;
    backstop_.apply(
        ratesInput(), sys_.neighbours(), sys_.dx(), dt, fluid.data(fields::velocity), fluid.data(fields::mass),
        [&](std::int32_t code) {
            const std::size_t s = static_cast<std::size_t>(code % 8), j = static_cast<std::size_t>(code / 8);
            if (s < solids)  // (RatesInput's solids: the sets, then the mirror images)
                return Target{s, Vec<D>::Ones(),
                              Eigen::Map<const Vec<D>>(sys_.solid(s).data(fields::position) + j * D)};
            const Mirror& m = symmetry_.mirrors()[s - solids];
            const std::size_t k = static_cast<std::size_t>(m.source);
            Vec<D> sign;
            for (int d = 0; d < D; ++d) sign[d] = symmetry_.sign(m.mask[j], d);
            return Target{k, sign, Eigen::Map<const Vec<D>>(sys_.solid(k).data(fields::position) + m.of[j] * D)};
        });
}

template <int D>
std::string Simulation<D>::backstopDescription() const {
    if (!backstop_.on()) return "none";
    std::string unknown;
    for (std::size_t k = 0; k < sys_.solidCount(); ++k)
        if (!sys_.solid(k).hasField(fields::surfaceDepth.name))
            unknown += (unknown.empty() ? "" : ", ") + sys_.solid(k).name();
    return unknown.empty() ? "at the solids' surface"
                           : "at the solids' surface, taken dx/2 outside the particles of " + unknown +
                                 " (their files have no surfaceDepth: run sphGenerate again for their shape's own)";
}

template <int D>
void Simulation<D>::reportBackstop(bool end) {
    if (!backstop_.on()) return;
    if (backstop_.sinceReport() > 0 || backstop_.shiftsSinceReport() > 0) {
        std::printf(
            "  backstop since the last write: %ld approach(es) stopped at a solid's surface (the fastest "
            "%.3g m/s), %ld shift(s) held there\n",
            backstop_.sinceReport(), backstop_.fastestSinceReport(), backstop_.shiftsSinceReport());
        backstop_.reported();
    }
    if (!end) return;
    std::printf("Backstop: %ld approach(es) stopped at a solid's surface and %ld shift(s) held there in this run",
                backstop_.total(), backstop_.shiftsInAll());
    for (std::size_t k = 0; k < sys_.solidCount() && backstop_.total() > 0; ++k)
        std::printf("%s %s %s N s", k ? "," : "; impulse on", sys_.solid(k).name().c_str(),
                    formatPoint<D>(backstop_.impulse(k)).c_str());
    std::printf("\n");
}

template <int D>
void Simulation<D>::kickEnergy(Real dt) {
    if (!eos_.gas()) return;
    ParticleSet& fluid = sys_.fluid();
    Real* e = fluid.data(fields::internalEnergy);
    const Real *de = fluid.data(fields::energyRate), *deA = fluid.data(fields::energyRateOfAcceleration);
    const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) e[i] += dt * (de[i] + 0.5 * dt * deA[i]);
}

template <int D>
void Simulation<D>::finishStep(Real dt) {
    if (scheme_.damping) {
        damping_.damp(dt, sys_.fluid(), eos_, gravity_);
        updatePressure();
    }
    bodies_.updateFreeBodyLoads(sys_,
                                loads());  // for the next step (before the shift: the state the walls' pressure is of)
    if (scheme_.shifting) {
        shiftParticles(dt);
        updatePressure();
    }
    sys_.setTime(sys_.time() + dt);
    sys_.countStep();
    bodies_.record(sys_);
    sys_.checkState();
}

template <int D>
void Simulation<D>::shiftParticles(Real dt) {
    ParticleSet& fluid = sys_.fluid();
    const std::size_t n = fluid.size();
    Real *x = fluid.data(fields::position), *v = fluid.data(fields::velocity), *rho = fluid.data(fields::density);
    Real v2 = 0;
#pragma omp parallel for reduction(max : v2) schedule(static)
    for (std::size_t i = 0; i < n; ++i) v2 = std::max(v2, Eigen::Map<const Vec<D>>(v + i * D).squaredNorm());
    shiftVector_.resize(n * D), shiftVelocity_.resize(n * D), shiftDensity_.resize(n);
    const Real hUdt = sys_.h() * std::sqrt(v2) * dt;
    if (backstop_.on() && sys_.neighbours().solidCount.size() == n) {
        // the backstop holds a shift at a solid's surface too, from the step's neighbours
        const RatesInput<D> in = ratesInput();
        long cut = 0;
        computeShift<D>(shiftSums_, scheme_.shift, hUdt, sys_.dx(), shiftVector_.data(), shiftVelocity_.data(),
                        shiftDensity_.data(), [&](std::size_t i, Vec<D>& dr) {
                            if (limitShift<D>(in, sys_.neighbours(), i, sys_.dx(), dr)) {
#pragma omp atomic
                                ++cut;
                            }
                        });
        backstop_.countShifts(cut);
    } else {
        computeShift<D>(shiftSums_, scheme_.shift, hUdt, sys_.dx(), shiftVector_.data(), shiftVelocity_.data(),
                        shiftDensity_.data());
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        rho[i] += shiftDensity_[i];
        for (int d = 0; d < D; ++d) {
            x[i * D + d] += shiftVector_[i * D + d];
            v[i * D + d] += shiftVelocity_[i * D + d];
        }
        sys_.grid().wrap(x + i * D);
        symmetry_.reflect(x + i * D);
    }
}

template <int D>
void Simulation<D>::write(const std::string& name) {
    writeTimeFolder(case_, name, sys_.time(), sys_.sets());
}

template <int D>
int Simulation<D>::run() {
    catchInterrupts();
    const Real interval = control_.writeInterval, end = control_.endTime;
    if (sys_.time() >= end * (1 - 1e-12)) {
        std::printf("Time %g is at or past endTime %g: nothing to do\n", sys_.time(), end);
        return 0;
    }
    log_.start(sys_.time(), end, sys_.step(), control_.logInterval, control_.timePrecision,
               ::isatty(STDOUT_FILENO));  // a progress bar on a terminal, else log lines
    long nextWriteIndex = static_cast<long>(std::floor(sys_.time() / interval * (1 + 1e-12) + 1e-9)) + 1;
    for (auto& f : functions_) f->execute(*this);
    if (control_.fixedDeltaT && *control_.fixedDeltaT > stableTimeStep())
        std::printf("Warning: fixedDeltaT %g s exceeds the stable time step %g s at t = %g s\n", *control_.fixedDeltaT,
                    stableTimeStep(), sys_.time());
    while (true) {
        const Real nextWrite = std::min(nextWriteIndex * interval, end);
        const Real stable = stableTimeStep();  // also the largest speed, for the log
        Real dt = control_.fixedDeltaT ? *control_.fixedDeltaT : stable;
        bool writeNow = false;
        if (sys_.time() + dt >= nextWrite * (1 - 1e-12)) {
            dt = nextWrite - sys_.time();
            writeNow = true;
        } else if (sys_.time() + 1.5 * dt > nextWrite) {
            dt = 0.5 * (nextWrite - sys_.time());
        }
        dt = integrator_->step(*this, dt, nextWrite);
        if (integrator_->adaptive()) writeNow = sys_.time() >= nextWrite * (1 - 1e-12);
        if (writeNow) sys_.setTime(nextWrite);
        for (auto& f : functions_) f->execute(*this);
        const bool done = sys_.time() >= end * (1 - 1e-12);
        if (writeNow) {
            write(Case::timeName(sys_.time(), control_.timePrecision));
            ++nextWriteIndex;
            reportBackstop(false);
        }
        log_.afterStep(sys_.time(), dt, sys_.step(), sys_.maxSpeed(), sys_.fluid().size(), writeNow, done);
        if (done) break;
        if (const int signal = interruptSignal()) {
            const std::string name = Case::timeName(sys_.time(), std::max<double>(control_.timePrecision, 12));
            write(name);
            std::printf(
                "\nInterrupted (signal %d) at t = %.12g s: state written to %s; restart with startFrom latestTime\n",
                signal, sys_.time(), name.c_str());
            return 128 + signal;
        }
    }
    log_.end(sys_.step());
    reportBackstop(true);
    if (control_.removeLeaving) {
        const ParticleSet& fluid = sys_.fluid();
        const bool any = fluid.has(attributes::removedParticles);
        std::printf("Removed (leavingDomain remove): %.0f fluid particles, %.6g kg, since generation; %zu remain\n",
                    any ? fluid.attribute(attributes::removedParticles)[0] : 0.0,
                    any ? fluid.attribute(attributes::removedMass)[0] : 0.0, fluid.size());
    }
    std::printf("Neighbours per fluid particle (fluid and solid, last step): %.1f\n",
                static_cast<double>(pairCount()) / std::max<std::size_t>(1, sys_.fluid().size()));
    const RunLog::PhaseTimes& p = log_.times;
    std::printf(
        "Time in: sort %.1f s, density rate %.1f s, wall pressure %.1f s, acceleration %.1f s, "
        "update and checks %.1f s\n",
        p.sort, p.densityRate, p.wallPressure, p.acceleration, p.update);
    return 0;
}

namespace {
template <int D>
int runOrCheck(const Case& c, bool dryRun) {
    Simulation<D> simulation(c);
    if (dryRun) {
        std::printf("Dry run: the case is set up; no step taken\n");
        return 0;
    }
    return simulation.run();
}
}  // namespace

int runSolver(const Case& given, bool dryRun) {
    Case c = given;
    if (dryRun) c.setCheckOnly();
    if (const int found = recoverInterruptedWrites(c))
        std::printf("Tidied %d folder(s) left by an interrupted write\n", found);
    // the dimension is that of the particle files of the start time
    const auto times = c.times();
    if (times.empty()) fail(c.root().string() + ": no time folder to start from: run sphGenerate first");
    const auto sets = readTimeFolder(c, times.front().name);
    switch (sets.front().dimension()) {
        case 1:
            return runOrCheck<1>(c, dryRun);
        case 2:
            return runOrCheck<2>(c, dryRun);
        default:
            return runOrCheck<3>(c, dryRun);
    }
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph
