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

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sph {

namespace {

void ensureField(ParticleSet& set, const std::string& name, const std::string& unit, int components, bool& present) {
    present = set.hasField(name);
    if (!present) set.addField(name, unit, components);
}

}  // namespace

template <int D>
Simulation<D>::Simulation(const Case& c, bool log) : case_(c) {
    control_ = RunControl::read(c);
    scheme_ = SchemeSettings::read(c);
    if (control_.removeLeaving && (scheme_.arkode || scheme_.predictorCorrector))
        fail(c.system("controlDict").string() + ": 'leavingDomain': remove works with the kickDriftKick integrator only "
             "(system/sphSchemes integrator)");
    const Dictionary properties = Dictionary::read(c.constant("fluidProperties"), "fluidProperties");
    eos_ = EquationOfState::fromProperties(properties);
    gravity_ = properties.vector<D>("gravity");
    if (properties.has("bodyForce")) bodyForce_ = properties.vector<D>("bodyForce");
    nu_ = properties.scalar("nu");
    if (scheme_.newtonian() && nu_ <= 0)
        properties.error("nu", std::string("the ") + (scheme_.stress ? "stress" : "laminar") +
                                   " viscosity of system/sphSchemes needs a kinematic viscosity nu > 0");

    const auto times = c.times();
    if (times.empty()) fail(c.root().string() + ": no time folder to start from: run sphGenerate first");
    TimeFolder start = times.back();
    if (!control_.startFromLatest) {
        bool found = false;
        for (const auto& t : times)
            if (std::fabs(t.value - control_.startTime) <= 1e-12 * std::max<Real>(1, std::fabs(t.value))) start = t, found = true;
        if (!found)
            fail(c.system("controlDict").string() + ": 'startTime': no time folder for startTime " +
                 std::to_string(control_.startTime));
    }
    sets_ = readTimeFolder(c, start.name, &time_);

    bool haveFluid = false;
    for (std::size_t s = 0; s < sets_.size(); ++s) {
        if (sets_[s].dimension() != D) fail(c.timePath(start.name).string() + "/" + sets_[s].name() + ".vtp: not a " + std::to_string(D) + "D set");
        if (sets_[s].kind() == SetKind::fluid) {
            if (haveFluid) fail(c.timePath(start.name).string() + ": more than one fluid set");
            fluid_ = s, haveFluid = true;
        } else {
            solids_.push_back(s);
        }
    }
    if (!haveFluid) fail(c.timePath(start.name).string() + ": no fluid set");
    ParticleSet& fluid = sets_[fluid_];
    const auto spacing = fluid.attributes().find("particleSpacing");
    if (spacing == fluid.attributes().end() || spacing->second.empty())
        fail(c.timePath(start.name).string() + "/fluid.vtp has no particleSpacing attribute: regenerate with sphGenerate");
    dx_ = spacing->second[0];
    h_ = scheme_.hdx * dx_;

    bool haveAcceleration = true, present = true;
    ensureField(fluid, "acceleration", "m/s^2", D, haveAcceleration);
    ensureField(fluid, "densityRate", "kg/(m^3 s)", 1, present);
    if (eos_.gas()) {
        if (!fluid.hasField("internalEnergy"))
            fail(c.timePath(start.name).string() + "/fluid.vtp has no internalEnergy, which the idealGas equation of "
                 "state needs: regenerate with sphGenerate");
        ensureField(fluid, "energyRate", "W/kg", 1, present);
        ensureField(fluid, "energyRateOfAcceleration", "W s^2/(kg m)", 1, present);
        haveAcceleration = haveAcceleration && present;
        if (!solids_.empty()) fail(c.constant("fluidProperties").string() + ": the idealGas runs without walls or bodies so far");
        if (scheme_.arkode || scheme_.predictorCorrector)
            fail(c.system("sphSchemes").string() + ": 'integrator': only kickDriftKick integrates the energy equation");
        if (scheme_.shifting) fail(c.system("sphSchemes").string() + ": 'shifting': particle shifting is for liquids (it does not carry the internal energy)");
        if (scheme_.stress) fail(c.system("sphSchemes").string() + ": 'viscosity': the stress viscosity is for liquids (the energy equation does not carry it)");
    }

    // the domain: controlDict, else the one this run started with, else the particles' box
    // (with a symmetry plane: and its mirror image) grown
    auto& attributes = fluid.attributes();
    if (control_.domain) {
        const auto& [lo, hi] = *control_.domain;
        if (lo.size() != D || hi.size() != D) fail(control_.domainWhere + ": expected " + std::to_string(D) + " components");
        for (int d = 0; d < D; ++d) domain_.min[d] = lo[d], domain_.max[d] = hi[d];
    } else if (attributes.count("domainMin") && attributes.count("domainMax")) {
        for (int d = 0; d < D; ++d) domain_.min[d] = attributes["domainMin"][d], domain_.max[d] = attributes["domainMax"][d];
    } else {
        domain_.min = Vec<D>::Constant(HUGE_VAL);
        domain_.max = Vec<D>::Constant(-HUGE_VAL);
        for (const auto& set : sets_)
            for (std::size_t i = 0; i < set.size(); ++i) {
                domain_.min = domain_.min.cwiseMin(set.vec<D>("position", i));
                domain_.max = domain_.max.cwiseMax(set.vec<D>("position", i));
            }
        // a half domain: the box of the whole (its mirror image too), so the images fit
        if (const auto sym = attributes.find("symmetryPlane"); sym != attributes.end() && sym->second.size() == 2) {
            const int a = static_cast<int>(sym->second[0]);
            const Real p = sym->second[1], lo = domain_.min[a], hi = domain_.max[a];
            domain_.min[a] = std::min(lo, 2 * p - hi), domain_.max[a] = std::max(hi, 2 * p - lo);
        }
        const Vec<D> margin = 0.25 * (domain_.max - domain_.min);
        domain_.min -= margin;
        domain_.max += margin;
    }
    // periodic axes (from sphGenerate): the domain spans exactly the period there
    std::array<bool, D> periodic{};
    if (attributes.count("periodicAxes")) {
        const auto& axes = attributes["periodicAxes"];
        for (std::size_t k = 0; k < axes.size(); ++k) {
            const int a = static_cast<int>(axes[k]);
            periodic[a] = true;
            domain_.min[a] = attributes["periodMin"][k];
            domain_.max[a] = attributes["periodMax"][k];
        }
    }
    attributes["domainMin"] = std::vector<Real>(domain_.min.data(), domain_.min.data() + D);
    attributes["domainMax"] = std::vector<Real>(domain_.max.data(), domain_.max.data() + D);

    if (const auto sym = attributes.find("symmetryPlane"); sym != attributes.end() && sym->second.size() == 2) {
        symmetry_ = SymmetryPlaneBoundary<D>(static_cast<int>(sym->second[0]), sym->second[1], kernelSupport(scheme_.kernel) * h_);
        if (scheme_.arkode) fail(c.system("sphSchemes").string() + ": 'integrator': arkode does not support the symmetry plane");
    }
    readBodyMotions(c);
    if (scheme_.damping)
        damping_ = DampingZone<D>::setUp(fluid, gravity_, dx_, periodic, symmetry_.axis(), scheme_.dampingWidth,
                                         scheme_.dampingRate.value_or(9 * eos_.c0 / scheme_.dampingWidth),
                                         c.system("sphSchemes").string());
    warnOfReflections(periodic, log);
    const Real support = kernelSupport(scheme_.kernel) * h_;
    try {
        grid_ = CellGrid<D>::cover(domain_, 0.5 * support, 2, periodic);
    } catch (const Error& e) {  // too many cells: say where the domain came from
        fail((control_.domain ? control_.domainWhere
                              : "the particles of " + c.timePath(start.name).string() + " (system/sphGenerateDict)") +
             ": " + e.what() + ": check the geometry, or set a smaller domain in system/controlDict");
    }
    solidCells_.resize(solids_.size());
    for (std::size_t k = 0; k < solids_.size(); ++k) {
        ParticleSet& solid = sets_[solids_[k]];
        const long outside = solidCells_[k].build(grid_, solid.data("position"), solid.size());
        if (outside >= 0)
            fail(solid.name() + " particle at " + formatPoint<D>(solid.data("position") + outside * D) +
                 " lies outside the domain: enlarge domain in system/controlDict");
        solid.reorder(solidCells_[k].order());
        viscousVelocity_.emplace_back(solid.field("velocity").values);
    }

    bindScheme();

    if (solids_.size() > 8) fail(c.timePath(start.name).string() + ": more than 8 wall and body sets");
    // room for the neighbours of a particle compressed to densityRatio, with a margin
    const Real supportVolume = D == 1 ? 2 * support : D == 2 ? M_PI * support * support
                                                            : 4.0 / 3.0 * M_PI * support * support * support;
    neighbours_.capacity =
        static_cast<std::size_t>(std::ceil(control_.densityRatio * supportVolume / std::pow(dx_, D))) + 8;
    {  // refuse a run the machine cannot hold, before the neighbour lists are allocated
        std::size_t stateBytes = 0;
        for (const auto& s : sets_) stateBytes += s.bytes();
        const double need = double(fluid.size()) * neighbours_.capacity * 2 * (sizeof(std::int32_t) + D * sizeof(Real)) +
                            4.0 * stateBytes;  // the state, its sort buffers, images and integrator copies
        const double have = availableMemoryBytes();
        if (need > have)
            fail(c.timePath(start.name).string() + ": " + std::to_string(fluid.size()) +
                 " fluid particles need about " + formatBytes(need) + " of memory to run; the machine has " +
                 formatBytes(have) + " available: coarsen dx in system/sphGenerateDict and run sphGenerate again");
    }

    if (control_.nThreads > 0) omp_set_num_threads(control_.nThreads);
    sortIntoCells();
    updatePressure();  // recomputes the written pressure exactly; a gas's speed of sound
    buildMirrors();
    if (!haveAcceleration) {
        std::vector<Real> unused(fluid.size());
        if (!scheme_.predictorCorrector) std::swap(unused, fluid.field("densityRate").values);
        evaluateDensityRate();  // finds the neighbours; kickDriftKick does not apply the rate
        if (!scheme_.predictorCorrector) std::swap(unused, fluid.field("densityRate").values);
        evaluateAcceleration();
    }
    integrator_ = IntegratorSelector<D>::New(Dictionary::read(c.system("sphSchemes"), "sphSchemes"), "integrator", *this,
                                             {scheme_.arkodeRelativeTolerance, dx_, eos_.c0, eos_.rho0});
    for (std::size_t k = 0; k < solids_.size(); ++k)
        if (FreeBody<D>* body = freeBodies_[k]) {
            if (!sets_[solids_[k]].attributes().count("fluidForce")) updateFreeBodyLoads(k);  // a fresh start; a restart has them
            body->storeState(sets_[solids_[k]]);
            body->openRecord(openTable(c, c.root() / "postProcessing" / "bodies" / start.name / (sets_[solids_[k]].name() + ".dat")));
            body->record(time_);
        }
    functions_ = makeFunctionObjects<D>(c, start.name, *this);
    if (log) printHeader(start.name);
}

template <int D>
const std::vector<Label>& Simulation<D>::sortPositions(const Real* x, std::size_t n) {
    const long outside = fluidCells_.build(grid_, x, n);
    if (outside >= 0)
        fail("blow-up at t = " + std::to_string(time_) + " s: a fluid particle at " + formatPoint<D>(x + outside * D) +
             " left the domain");
    return fluidCells_.order();
}

template <int D>
void Simulation<D>::ratesOf(const FluidArrays<D>& f, Real* densityRate, Real* acceleration) {
    RatesInput<D> in = ratesInput(f);
    prepareDensityGradient(in);
    if (neighbours_.fluidCount.size() != f.n) neighbours_.resize(f.n, neighbours_.capacity);
    while (true) {
        densityRate_(in, densityRate, neighbours_, nullptr);  // (arkode: no shifting)
        if (!neighbours_.overflow) break;
        neighbours_.resize(f.n, neighbours_.capacity * 3 / 2 + 1);
    }
    for (std::size_t k = 0; k < solids_.size(); ++k) wallPressure_(f, k);
    acceleration_(in, neighbours_, acceleration, nullptr);
}

template <int D>
int Simulation<D>::components(const std::string& field, const std::string& where) const {
    const ParticleSet& fluid = sets_[fluid_];
    if (!fluid.hasField(field)) {
        std::vector<std::string> names;
        for (const auto& f : fluid.fields()) names.push_back(f.name);
        fail(where + ": the fluid has no field '" + field + "'; did you mean '" + closestMatch(field, names) + "'?");
    }
    return fluid.field(field).components;
}

template <int D>
std::vector<std::string> Simulation<D>::solidNames() const {
    std::vector<std::string> names;
    for (const std::size_t k : solids_) names.push_back(sets_[k].name());
    return names;
}

template <int D>
SolidLoads<D> Simulation<D>::solidLoads(const std::string& set) const {
    if (integrator_->keepsStoredOrder())
        fail("the forces function object needs the fluid in cell order (the kickDriftKick or predictorCorrector integrator)");

    for (std::size_t k = 0; k < solids_.size(); ++k)
        if (sets_[solids_[k]].name() == set) return solidLoads_(k, referencePoint(set));
    fail("no wall or body set '" + set + "'");
}

template <int D>
bool Simulation<D>::inDomain(const Vec<D>& x) const {
    return grid_.cellOf(x.data()) >= 0;
}

template <int D>
template <class F>
void Simulation<D>::forFluidNear(const Vec<D>& x, F&& f) const {
    const Real support2 = std::pow(kernelSupport(scheme_.kernel) * h_, 2);
    const long cell = grid_.cellOf(x.data());
    if (cell < 0) return;
    const Real* px = sets_[fluid_].data("position");
    // with arkode the fluid keeps its order and the cells index it through order()
    const Label* order = integrator_->keepsStoredOrder() ? fluidCells_.order().data() : nullptr;
    forNeighbourRanges<D>(grid_, fluidCells_.start(), cell, [&](Label begin, Label end) {
        for (Label k = begin; k < end; ++k) {
            const Label j = order ? order[k] : k;
            Vec<D> r = x - Eigen::Map<const Vec<D>>(px + j * D);
            grid_.minimumImage(r);
            if (r.squaredNorm() < support2) f(j, r, false);
        }
    });
    if (const Mirror* m = fluidImage())
        forNeighbourRanges<D>(grid_, m->cells.start(), cell, [&](Label begin, Label end) {
            for (Label k = begin; k < end; ++k) {
                const Vec<D> r = x - Eigen::Map<const Vec<D>>(m->x.data() + k * D);
                if (r.squaredNorm() < support2) f(static_cast<Label>(m->of[k]), r, true);
            }
        });
}

template <int D>
Real Simulation<D>::interpolate(const std::string& name, int component, const Vec<D>& x) const {
    const ParticleSet& fluid = sets_[fluid_];
    const Field& field = fluid.field(name);
    const Real *m = fluid.data("mass"), *rho = fluid.data("density");
    // a vector's component normal to the symmetry plane changes sign in the mirror image
    const bool odd = field.components == D && component == symmetry_.axis();
    Real sum = 0, weight = 0;
    forFluidNear(x, [&](Label j, const Vec<D>& r, bool mirrored) {
        const Real w = kernelW_(r.norm()) * m[j] / rho[j];
        sum += w * (mirrored && odd ? -1 : 1) * field.values[j * field.components + component];
        weight += w;
    });
    return weight > 0 ? sum / weight : std::nan("");
}

template <int D>
std::size_t Simulation<D>::solidIndex(const std::string& set) const {
    for (std::size_t k = 0; k < solids_.size(); ++k)
        if (sets_[solids_[k]].name() == set) return k;
    fail("no wall or body set '" + set + "'");
}

template <int D>
typename SimulationState<D>::SurfaceSample Simulation<D>::sampleSurface(const std::string& set, const Vec<D>& x) const {
    const std::size_t k = solidIndex(set);
    Vec<D> a = bodyAcceleration_[k];
    if (motions_[k] && motions_[k]->turns())  // a turning body: A + alpha x r + omega x (omega x r) at the sensor
        a += turningAcceleration<D>(motions_[k]->angularVelocity(time_), motions_[k]->angularAcceleration(time_),
                                    x - referencePoint(set));
    const Vec<D> g = gravity_ + bodyForce_ - a;
    const ParticleSet& fluid = sets_[fluid_];
    const Real *m = fluid.data("mass"), *rho = fluid.data("density"), *p = fluid.data("pressure");
    Real sumW = 0, sumPW = 0, sumVW = 0;
    forFluidNear(x, [&](Label j, const Vec<D>& r, bool) {
        const Real W = kernelW_(r.norm());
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
    for (const auto& s : sets_) total += s.size();
    std::printf("sphSolve: %dD, %zu particles (", D, total);
    for (std::size_t s = 0; s < sets_.size(); ++s)
        std::printf("%s%s %zu", s ? ", " : "", sets_[s].name().c_str(), sets_[s].size());
    std::printf("), %d threads, %s precision\n", omp_get_max_threads(), sizeof(Real) == sizeof(double) ? "double" : "single");
    std::printf("Run id: %s\n", runId().c_str());
    std::printf("Scheme: %s kernel, h = %g m (%g dx), c0 = %g m/s, %s viscosity %g, "
                "density diffusion %s delta %g\n",
                scheme_.kernel.c_str(), h_, scheme_.hdx, eos_.c0,
                scheme_.laminar ? "laminar, nu" : scheme_.stress ? "stress (Liu & Liu), nu" : "artificial, alpha",
                scheme_.newtonian() ? nu_ : scheme_.viscosity ? scheme_.alpha : 0.0,
                scheme_.diffusion == DensityDiffusionType::none ? "none"
                : scheme_.diffusion == DensityDiffusionType::fourtakas ? "fourtakas"
                : scheme_.diffusion == DensityDiffusionType::antuono   ? "antuono"
                                                                       : "molteniColagrossi",
                scheme_.delta);
    if (!eos_.gas())
        std::printf("Liquid: pressure floor (cavitation) %s; walls: %s\n",
                    eos_.hasFloor() ? (formatNumber(eos_.minimumPressure) + " Pa").c_str() : "none",
                    scheme_.dynamicWalls ? "dynamic boundary particles"
                    : scheme_.wallImpact ? "adami, contact with the water-hammer pressure of an approach (impact acoustic)"
                                         : "adami (impact none)");
    if (scheme_.shifting)
        std::printf("Particle shifting: fickian, coefficient %g, at most %g dx a step, free surface where div r < %g\n",
                    scheme_.shift.coefficient, scheme_.shift.maxShift, scheme_.shift.surfaceDivergence);
    std::printf("Integrator: %s\n", scheme_.arkode ? "arkode (SUNDIALS ERKStep, adaptive, order 4)"
                                     : scheme_.predictorCorrector ? "predictorCorrector (Monaghan)"
                                                    : "kickDriftKick (Stormer-Verlet)");
    std::printf("Starting from time %s (t = %.9g s) to endTime %g s, writing every %g s\n\n", startName.c_str(), time_,
                control_.endTime, control_.writeInterval);
    std::fflush(stdout);
}

template <int D>
void Simulation<D>::sortIntoCells() {
    ParticleSet& fluid = sets_[fluid_];
    long outside = fluidCells_.build(grid_, fluid.data("position"), fluid.size());
    if (outside >= 0 && control_.removeLeaving) {
        removeLeavingParticles();
        outside = fluidCells_.build(grid_, fluid.data("position"), fluid.size());
    }
    if (outside >= 0) {
        std::ostringstream s;
        s << "blow-up at t = " << time_ << " s (step " << step_ << "): fluid particle at "
          << formatPoint<D>(fluid.data("position") + outside * D) << " left the domain [" << formatPoint<D>(domain_.min.data())
          << ", " << formatPoint<D>(domain_.max.data()) << "] (domain in system/controlDict)";
        fail(s.str());
    }
    fluid.reorder(fluidCells_.order());
}

template <int D>
void Simulation<D>::removeLeavingParticles() {
    ParticleSet& fluid = sets_[fluid_];
    const std::size_t n = fluid.size();
    const Real* x = fluid.data("position");
    const Real* m = fluid.data("mass");
    const Real* v = fluid.data("velocity");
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
    auto& a = fluid.attributes();
    if (!a.count("removedParticles")) a["removedParticles"] = {0}, a["removedMass"] = {0};
    if (!a.count("removedMomentum")) a["removedMomentum"] = std::vector<Real>(D, 0);  // (older states lack it)
    a["removedParticles"][0] += removed;
    a["removedMass"][0] += mass;
    for (int d = 0; d < D; ++d) a["removedMomentum"][d] += momentum[d];
    std::printf("  removed %zu fluid particle(s) leaving the domain at t = %.9g s (mass %.6g kg); in all %.0f, %.6g kg\n",
                removed, time_, mass, a["removedParticles"][0], a["removedMass"][0]);
}

template <int D>
void Simulation<D>::updatePressure() {
    ParticleSet& fluid = sets_[fluid_];
    Real* rho = fluid.data("density");
    Real* p = fluid.data("pressure");
    const std::size_t n = fluid.size();
    if (eos_.gas()) {
        const Real* e = fluid.data("internalEnergy");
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
RatesInput<D> Simulation<D>::ratesInput() {
    ParticleSet& fluid = sets_[fluid_];
    return ratesInput(FluidArrays<D>{fluid.data("position"), fluid.data("velocity"), fluid.data("density"),
                                     fluid.data("pressure"), fluid.data("mass"), fluid.size(),
                                     eos_.gas() ? soundSpeed_.data() : nullptr});
}

template <int D>
RatesInput<D> Simulation<D>::ratesInput(const FluidArrays<D>& f) {
    RatesInput<D> in{&grid_, &fluidCells_.start(), &fluidCells_.cellOfParticle(), f, {}, Vec<D>(gravity_ + bodyForce_),
                     gravity_.norm() > 0 ? Vec<D>(-gravity_.normalized()) : Vec<D>::Zero(), h_, scheme_.viscosity,
                     artificial_, LaminarViscosity{nu_, h_}, ViscousStress{nu_}};
    if (scheme_.stress) in.shearRate = shearRate_.data();
    for (std::size_t k = 0; k < solids_.size(); ++k) {
        const ParticleSet& solid = sets_[solids_[k]];
        // a body whose surface only slides (a lid) does not move: the continuity equation sees
        // it at rest (its sliding would otherwise be a density source and sink at the ends of
        // the sliding part); the viscous terms see the sliding velocity
        const bool slides = motions_[k] && !motions_[k]->translates();
        if (slides && restingVelocity_.size() < solid.size() * D) restingVelocity_.assign(solid.size() * D, 0);
        in.solids.push_back({&solidCells_[k].start(), solid.data("position"),
                             slides ? restingVelocity_.data() : solid.data("velocity"),
                             solid.data("density"), solid.data("pressure"), solid.data("mass"),
                             viscousVelocity_[k].data(), scheme_.noSlip, solid.data("normal")});
    }
    for (const Mirror& m : symmetry_.mirrors())
        in.solids.push_back({&m.cells.start(), m.x.data(), m.v.data(), m.rho.data(), m.p.data(), m.m.data(),
                             m.viscous.data(), m.source < 0 || scheme_.noSlip, m.source < 0 ? nullptr : m.normal.data()});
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
    typename SymmetryPlaneBoundary<D>::Sources s{&sets_[fluid_], {}, &viscousVelocity_, {}};
    for (std::size_t k = 0; k < solids_.size(); ++k) {
        s.solids.push_back(&sets_[solids_[k]]);
        s.slides.push_back(motions_[k] && !motions_[k]->translates());  // at rest, see ratesInput
    }
    return s;
}

template <int D>
void Simulation<D>::prepareDensityGradient(RatesInput<D>& in) {
    if (scheme_.diffusion != DensityDiffusionType::antuono) return;
    renormalisedGradient_.resize(in.fluid.n * D);
    densityGradient_(in, renormalisedGradient_.data());
    in.densityGradient = renormalisedGradient_.data();
}

template <int D>
void Simulation<D>::evaluateDensityRate() {
    const std::size_t n = sets_[fluid_].size();
    if (neighbours_.fluidCount.size() != n) neighbours_.resize(n, neighbours_.capacity);
    using Density = SchemeSettings::Density;
    RatesInput<D> in = ratesInput();
    prepareDensityGradient(in);
    const ShiftSums<D> shiftSums{&scheme_.shift, &shiftSums_};
    const ShiftSums<D>* shift = scheme_.shifting ? &shiftSums : nullptr;
    while (true) {
        if (scheme_.density == Density::continuity) {
            densityRate_(in, sets_[fluid_].data("densityRate"), neighbours_, shift);
        } else {
            summedDensity_.resize(n);
            densitySum_(ratesInput(), false, summedDensity_.data(), neighbours_, shift);
        }
        if (!neighbours_.overflow) break;
        neighbours_.resize(n, neighbours_.capacity * 3 / 2 + 1);
    }
}

template <int D>
void Simulation<D>::advanceDensity(Real dt) {
    ParticleSet& fluid = sets_[fluid_];
    if (scheme_.dynamicWalls) {
        const RatesInput<D> in = ratesInput();
        for (std::size_t k = 0; k < solids_.size(); ++k) dynamicWalls_(in.fluid, k, dt);
    }
    if (scheme_.density == SchemeSettings::Density::continuity) {
        const Real* drho = fluid.data("densityRate");
        Real* rho = fluid.data("density");
        const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) rho[i] += dt * drho[i];
    } else {
        std::copy(summedDensity_.begin(), summedDensity_.end(), fluid.field("density").values.begin());
    }
}

template <int D>
void Simulation<D>::evaluateAcceleration() {
    RatesInput<D> in = ratesInput();
    double t0 = wallSeconds();
    if (!scheme_.dynamicWalls) {
        refreshMirrors(SymmetryPlaneBoundary<D>::Of::fluid);  // the fluid's image, which the walls' extrapolation includes
        for (std::size_t k = 0; k < solids_.size(); ++k) wallPressure_(in.fluid, k);
        refreshMirrors(SymmetryPlaneBoundary<D>::Of::solids);  // then the walls' images, with the pressure just extrapolated
    } else {
        refreshMirrors();
    }
    if (scheme_.stress) {  // the shear rate of every particle first (the walls' velocity is set now)
        shearRate_.resize(in.fluid.n * D * D);
        in.shearRate = shearRate_.data();
        computeShearRate<D>(in, neighbours_, shearRate_.data());
    }
    double t1 = wallSeconds();
    acceleration_(in, neighbours_, sets_[fluid_].data("acceleration"),
                  eos_.gas() ? sets_[fluid_].data("energyRate") : nullptr);
    if (eos_.gas())
        energyRateOf_(in, neighbours_, sets_[fluid_].data("acceleration"), sets_[fluid_].data("energyRateOfAcceleration"));
    times_.wallPressure += t1 - t0;
    times_.acceleration += wallSeconds() - t1;
}

template <int D>
void Simulation<D>::kickEnergy(Real dt) {
    if (!eos_.gas()) return;
    ParticleSet& fluid = sets_[fluid_];
    Real* e = fluid.data("internalEnergy");
    const Real *de = fluid.data("energyRate"), *deA = fluid.data("energyRateOfAcceleration");
    const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) e[i] += dt * (de[i] + 0.5 * dt * deA[i]);
}

template <int D>
void Simulation<D>::finishStep(Real dt) {
    if (scheme_.damping) {
        damping_.damp(dt, sets_[fluid_], eos_, gravity_);
        updatePressure();
    }
    updateFreeBodyLoads();  // for the next step (before the shift: the state the walls' pressure is of)
    if (scheme_.shifting) {
        shiftParticles(dt);
        updatePressure();
    }
    time_ += dt;
    ++step_;
    recordFreeBodies();
    checkState();
}

template <int D>
void Simulation<D>::permuteLikeFluid(std::vector<Real>& f, int components) {
    const auto& order = fluidCells_.order();
    const std::size_t n = order.size();
    permuteScratch_.resize(f.size());
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k)
        for (int d = 0; d < components; ++d)
            permuteScratch_[k * components + d] = f[static_cast<std::size_t>(order[k]) * components + d];
    f.swap(permuteScratch_);
}

template <int D>
void Simulation<D>::shiftParticles(Real dt) {
    ParticleSet& fluid = sets_[fluid_];
    const std::size_t n = fluid.size();
    Real *x = fluid.data("position"), *v = fluid.data("velocity"), *rho = fluid.data("density");
    Real v2 = 0;
#pragma omp parallel for reduction(max : v2) schedule(static)
    for (std::size_t i = 0; i < n; ++i) v2 = std::max(v2, Eigen::Map<const Vec<D>>(v + i * D).squaredNorm());
    shiftVector_.resize(n * D), shiftVelocity_.resize(n * D), shiftDensity_.resize(n);
    computeShift<D>(shiftSums_, scheme_.shift, h_ * std::sqrt(v2) * dt, dx_, shiftVector_.data(), shiftVelocity_.data(),
                    shiftDensity_.data());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        rho[i] += shiftDensity_[i];
        for (int d = 0; d < D; ++d) {
            x[i * D + d] += shiftVector_[i * D + d];
            v[i * D + d] += shiftVelocity_[i * D + d];
        }
        grid_.wrap(x + i * D);
        symmetry_.reflect(x + i * D);
    }
}

template <int D>
std::size_t Simulation<D>::pairCount() const {
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < neighbours_.fluidCount.size(); ++i)
        pairs += neighbours_.fluidCount[i] + neighbours_.solidCount[i];
    return pairs;
}

template <int D>
Real Simulation<D>::stableTimeStep() const {
    const ParticleSet& fluid = sets_[fluid_];
    const Real *v = fluid.data("velocity"), *a = fluid.data("acceleration");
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
    if (a2 > 0) dt = std::min(dt, scheme_.forceCoefficient * std::sqrt(h_ / std::sqrt(a2)));
    if (scheme_.newtonian()) dt = std::min(dt, scheme_.viscousCoefficient * h_ * h_ / nu_);
    if (control_.maxDeltaT) dt = std::min(dt, *control_.maxDeltaT);
    return dt;
}

template <int D>
void Simulation<D>::checkState() const {
    const ParticleSet& fluid = sets_[fluid_];
    const Real *x = fluid.data("position"), *v = fluid.data("velocity"), *rho = fluid.data("density");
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
      << "], limits.densityRatio in system/controlDict) and speed "
      << Eigen::Map<const Vec<D>>(v + bad * D).norm() << " m/s (limit " << vMax
      << ", limits.speed). Reduce CFL or dx, or check the set-up.";
    if (rho[bad] < rhoMin && !eos_.gas() && !eos_.hasFloor())
        s << " The liquid is in tension there (a jet or spray pulling itself apart): a cavitation floor,"
             " equationOfState.minimumPressure in constant/fluidProperties (e.g. -1.0e5 Pa with p = 0 the"
             " atmosphere), stops it.";
    fail(s.str());
}

template <int D>
void Simulation<D>::write(const std::string& name) {
    writeTimeFolder(case_, name, time_, sets_);
}

template <int D>
int Simulation<D>::run() {
    catchInterrupts();
    const Real interval = control_.writeInterval, end = control_.endTime;
    const std::size_t particles = sets_[fluid_].size();
    if (time_ >= end * (1 - 1e-12)) {
        std::printf("Time %g is at or past endTime %g: nothing to do\n", time_, end);
        return 0;
    }
    const Real startTime = time_;
    const bool terminal = ::isatty(STDOUT_FILENO);  // a progress bar instead of log lines
    double nextBar = 0;
    const auto wallStart = std::chrono::steady_clock::now();
    auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count(); };
    const long firstStep = step_;
    long nextWriteIndex = static_cast<long>(std::floor(time_ / interval * (1 + 1e-12) + 1e-9)) + 1;
    for (auto& f : functions_) f->execute(*this);
    if (control_.fixedDeltaT && *control_.fixedDeltaT > stableTimeStep())
        std::printf("Warning: fixedDeltaT %g s exceeds the stable time step %g s at t = %g s\n", *control_.fixedDeltaT,
                    stableTimeStep(), time_);
    while (true) {
        const Real nextWrite = std::min(nextWriteIndex * interval, end);
        const Real stable = stableTimeStep();  // also the largest speed, for the log
        Real dt = control_.fixedDeltaT ? *control_.fixedDeltaT : stable;
        bool writeNow = false;
        if (time_ + dt >= nextWrite * (1 - 1e-12)) {
            dt = nextWrite - time_;
            writeNow = true;
        } else if (time_ + 1.5 * dt > nextWrite) {
            dt = 0.5 * (nextWrite - time_);
        }
        dt = integrator_->step(*this, dt, nextWrite);
        if (integrator_->adaptive()) writeNow = time_ >= nextWrite * (1 - 1e-12);
        if (writeNow) time_ = nextWrite;
        for (auto& f : functions_) f->execute(*this);
        const bool done = time_ >= end * (1 - 1e-12);
        if (writeNow) {
            write(Case::timeName(time_, control_.timePrecision));
            ++nextWriteIndex;
        }
        if (step_ % control_.logInterval == 0 || writeNow || done || (terminal && seconds() > nextBar)) {
            const double elapsed = seconds();
            const double rate = static_cast<double>(particles) * (step_ - firstStep) / std::max<double>(elapsed, 1e-9);
            const double eta = elapsed * (end - time_) / std::max<double>(time_ - startTime, 1e-30);
            if (terminal) {  // one line, redrawn: a progress bar
                const int width = 30, filled = static_cast<int>(width * (time_ - startTime) / (end - startTime));
                std::printf("\r[%s%s] %3.0f%%  Time = %-10.6g step %-8ld %.3g particle-steps/s  ETA %.0f s   ",
                            std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                            100.0 * (time_ - startTime) / (end - startTime), time_, step_, rate, eta);
                if (writeNow) std::printf("\n  written %s\n", Case::timeName(time_, control_.timePrecision).c_str());
                nextBar = elapsed + 0.5;
            } else {
                std::printf("Time = %-10.6g dt = %.3e  step %-8ld |v|max %-9.3g %.3g particle-steps/s  elapsed %.1f s  ETA %.0f s%s\n",
                            time_, dt, step_, maxSpeed_, rate, elapsed, eta, writeNow ? "  (written)" : "");
            }
            std::fflush(stdout);
        }
        if (done) break;
        if (const int signal = interruptSignal()) {
            const std::string name = Case::timeName(time_, std::max<double>(control_.timePrecision, 12));
            write(name);
            std::printf("\nInterrupted (signal %d) at t = %.12g s: state written to %s; restart with startFrom latestTime\n",
                        signal, time_, name.c_str());
            return 128 + signal;
        }
    }
    std::printf("\nEnd: %ld steps, %.1f s wall time, %.3g particle-steps/s\n", step_ - firstStep, seconds(),
                static_cast<double>(particles) * (step_ - firstStep) / std::max<double>(seconds(), 1e-9));
    if (control_.removeLeaving) {
        const auto& a = sets_[fluid_].attributes();
        const bool any = a.count("removedParticles") != 0;
        std::printf("Removed (leavingDomain remove): %.0f fluid particles, %.6g kg, since generation; %zu remain\n",
                    any ? a.at("removedParticles")[0] : 0.0, any ? a.at("removedMass")[0] : 0.0, sets_[fluid_].size());
    }
    std::printf("Neighbours per fluid particle (fluid and solid, last step): %.1f\n",
                static_cast<double>(pairCount()) / std::max<std::size_t>(1, particles));
    const PhaseTimes& p = times_;
    std::printf("Time in: sort %.1f s, density rate %.1f s, wall pressure %.1f s, acceleration %.1f s, "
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
        case 1: return runOrCheck<1>(c, dryRun);
        case 2: return runOrCheck<2>(c, dryRun);
        default: return runOrCheck<3>(c, dryRun);
    }
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph
