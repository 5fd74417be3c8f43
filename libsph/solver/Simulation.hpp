#pragma once
// Description
//     A weakly compressible SPH run of a case: reads the start time folder, then steps the
//     fluid with the scheme of system/sphSchemes until endTime, writing time folders every
//     writeInterval. The step itself is the integrator's (integrators/Integrator.hpp: one
//     class per integrator, chosen by sphSchemes `integrator`), composed from the operations
//     this class provides (StepOperations): the sort, the two neighbour passes (bound once to
//     the scheme's kernel and variants, solver/FluidScheme.hpp), the bodies, and what every step
//     ends with:
//       damp     the absorbing layer along the walls, when on (boundaries/DampingZone.hpp)
//       loads    the fluid's force on the free bodies, for the next step
//       shift    particle shifting, when on (physics/ParticleShifting.hpp)
//       checks   finite state, density and speed within limits, particles in the domain
//     and the run picks dt = min of the acoustic and force conditions, clipped to write times.
//     The fluid's acceleration is part of the written state, so a run restarted from a
//     written time continues exactly as the uninterrupted run.
//     Parts: FluidSystem (the particles, cells, neighbour lists and clock; sorting,
//     pressure, time step, checks), FluidScheme (the passes bound), the integrator,
//     WallBoundary, RigidBodies, SymmetryPlaneBoundary (mirror images), DampingZone, RunLog.
//     Files: Simulation.cpp (set-up, passes, the run loop), SimulationBodies.cpp (moving and
//     free bodies, the loads on them).

#include "bodies/BodyMotion.hpp"
#include "bodies/FreeBody.hpp"
#include "boundaries/DampingZone.hpp"
#include "boundaries/SymmetryPlaneBoundary.hpp"
#include "boundaries/WallBackstop.hpp"
#include "boundaries/WallBoundary.hpp"
#include "case/Case.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "integrators/Integrator.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "physics/EquationOfState.hpp"
#include "solver/FluidRates.hpp"
#include "solver/FluidScheme.hpp"
#include "solver/FluidSystem.hpp"
#include "solver/RigidBodies.hpp"
#include "solver/RunLog.hpp"
#include "solver/SolverSettings.hpp"

#include <array>
#include <functional>

namespace sph {

template <int D>
class Simulation : public SimulationState<D>, private StepOperations<D> {
public:
    //- Set up the run; log: print the run's header
    explicit Simulation(const Case& c, bool log = true);

    //- Run to endTime; returns the exit status (0, or 128 + signal when interrupted)
    int run();

    //- Advance one step of size dt with the integrator (public for tests and benchmarks)
    void step(Real dt) { integrator_->step(*this, dt, sys_.time() + dt); }
    Real stableTimeStep() const override { return sys_.stableTimeStep(); }
    double time() const override { return sys_.time(); }
    Real interpolate(const std::string& field, int component, const Vec<D>& x) const override;
    int components(const std::string& field, const std::string& where) const override {
        return sys_.components(field, where);
    }
    bool inDomain(const Vec<D>& x) const override { return sys_.inDomain(x); }
    bool onKeptSide(const Vec<D>& x) const override { return symmetry_.holds(x.data()); }
    std::vector<std::string> solidNames() const override { return sys_.solidNames(); }
    SolidLoads<D> solidLoads(const std::string& set) const override;
    typename SimulationState<D>::SurfaceSample sampleSurface(const std::string& set, const Vec<D>& x) const override;
    Vec<D> displacement(const std::string& set) const override;
    std::vector<Real> orientation(const std::string& set) const override;
    Vec<D> referencePoint(const std::string& set) const override;
    const ParticleSet& fluid() const { return sys_.fluid(); }
    //- Fluid-fluid and fluid-solid pairs within the support in the last step (each counted
    //  once per fluid particle that sees it)
    std::size_t pairCount() const { return sys_.pairCount(); }
    const std::vector<ParticleSet>& sets() const { return sys_.sets(); }

private:
    // the operations integrators compose their steps from (integrators/Integrator.hpp)
    ParticleSet& fluidSet() override { return sys_.fluid(); }
    double now() const override { return sys_.time(); }
    void setNow(double t) override { sys_.setTime(t); }
    bool keepInDomain(Real* x, Real* v) const override {
        sys_.grid().wrap(x);
        return symmetry_.reflect(x, v);
    }
    void sortFluid() override {
        sortIntoCells();
        buildMirrors();
    }
    void advanceDensity(Real dt) override;
    bool gas() const override { return eos_.gas(); }
    void addPhaseTimes(double t0, double t1, double t2, double t3, double t4, double end) override {
        log_.times.addStep(t0, t1, t2, t3, t4, end);
    }
    const std::vector<Label>& sortPositions(const Real* x, std::size_t n) override { return sys_.sortPositions(x, n); }
    void ratesOf(const FluidArrays<D>& fluid, Real* densityRate, Real* acceleration) override;
    Real pressureOf(Real rho) const override { return eos_.pressure(rho); }
    void endAdaptiveStep() override {
        sys_.countStep();
        sys_.checkState();
    }

    SolidArrays<D> solidArrays(std::size_t solid);
    void sortIntoCells() { sys_.sortIntoCells(); }
    //- The fluid's state as the passes read it
    FluidArrays<D> fluidArrays();
    RatesInput<D> ratesInput();
    RatesInput<D> ratesInput(const FluidArrays<D>& fluid);
    void evaluateAcceleration() override;
    void updatePressure() override { sys_.updatePressure(); }
    //- A gas: e += dt r(v + dt/2 a), with r the energy rate at the current velocity
    //  ("energyRate") and r(a) ("energyRateOfAcceleration"), dt the kick's length
    void kickEnergy(Real dt) override;
    //- Particle shifting at the end of a step of size dt (physics/ParticleShifting.hpp)
    void shiftParticles(Real dt);
    //- What every step ends with, after the fluid's state is updated: the damping zone, the
    //  free bodies' loads for the next step, particle shifting, the clock and the checks
    void finishStep(Real dt) override;
    void permuteLikeFluid(std::vector<Real>& f, int components) override { sys_.permuteLikeFluid(f, components); }
    std::vector<Real> shearRate_;  // eps per fluid particle (stress viscosity)
    void write(const std::string& name);
    void printHeader(const std::string& startName) const;

    Case case_;
    FluidSystem<D> sys_;  // the particles, their cells and the clock
    RunControl control_;
    SchemeSettings scheme_;
    EquationOfState eos_;
    Vec<D> gravity_, bodyForce_ = Vec<D>::Zero();
    Real nu_ = 0;
    std::vector<std::vector<Real>> viscousVelocity_;  // per solid set, see AdamiWall.hpp
    std::vector<ThreadSplit> solidSplits_;  // per solid set: the walls' pressure extrapolation's
    RigidBodies<D> bodies_;  // the solid sets' motions
    std::vector<Real> restingVelocity_;  // zeros: the continuity velocity of a body whose surface only slides
    SymmetryPlaneBoundary<D> symmetry_;  // off where the case has none
    using Mirror = typename SymmetryPlaneBoundary<D>::Mirror;
    //- The axes a symmetry plane is normal to
    std::array<bool, D> mirroredAxes() const {
        std::array<bool, D> a{};
        for (int d = 0; d < D; ++d) a[d] = symmetry_.mirrors(d);
        return a;
    }
    const Mirror* fluidImage() const { return symmetry_.fluidImage(); }
    //- The sets the symmetry plane mirrors, as they are now
    typename SymmetryPlaneBoundary<D>::Sources mirrorSources() const;
    void buildMirrors() { symmetry_.build(sys_.grid(), mirrorSources()); }
    //- Copy the sources' current state into their images: the fluid's, the walls' and bodies', or both
    void refreshMirrors(typename SymmetryPlaneBoundary<D>::Of which = SymmetryPlaneBoundary<D>::Of::all) {
        symmetry_.refresh(mirrorSources(), which);
    }
    DampingZone<D> damping_;
    std::size_t solidIndex(const std::string& set) const { return sys_.solidIndex(set); }
    //- Calls f(j, r, mask) for each fluid particle j within the kernel support of x, r = x - x_j
    //  (nearest image, mask 0), and for the mirror images of the fluid particles near the
    //  symmetry planes, with r from the image and mask its planes (SymmetryPlaneBoundary)
    template <class F>
    void forFluidNear(const Vec<D>& x, F&& f) const;
    //- What the scene needs: the start-up report (SceneReport.cpp)
    void reportScene() const;
    //- Warn when a pressure wave from a moving body can come back from a wall before endTime
    void warnOfReflections(const std::array<bool, D>& periodic, bool log) const;
    void moveBodies(Real dt) override { bodies_.move(sys_, dt); }
    void backstop(Real dt) override;
    WallBackstop<D> backstop_;  // off where the case has no solids or the scheme none
    //- The backstop's stops since the last report, in the log (at writes and at the end)
    void reportBackstop(bool end);
    //- The backstop for the header (where the solids' surface depth comes from)
    std::string backstopDescription() const;
    FluidScheme<D> passes_;  // the scheme's passes, bound to its kernel and variants
    std::vector<Real> summedDensity_;
    std::vector<Real> renormalisedGradient_;  // antuono diffusion
    //- The renormalised density gradient, when the diffusion needs it
    void prepareDensityGradient(RatesInput<D>& in);
    std::unique_ptr<Integrator<D>> integrator_;
    std::vector<Real> wallNormal_, wallNormalVelocity_;  // q n and v . n of each fluid particle (RatesInput)
    WallImpact wallImpact() const { return {walls_->contact() ? eos_.c0 : Real(0), sys_.dx()}; }
    //- The fluid's loads on solid set k (with the fluid's mirror image), the moment about reference
    SolidLoads<D> loadsOn(std::size_t k, const Vec<D>& reference) const;
    typename RigidBodies<D>::Loads loads() const {
        return [this](std::size_t k, const Vec<D>& reference) { return loadsOn(k, reference); };
    }
    std::vector<ParticleShifting::Sums<D>> shiftSums_;  // gathered by the density pass, when shifting
    std::vector<Real> shiftVector_, shiftVelocity_, shiftDensity_;
    std::vector<std::unique_ptr<FunctionObject<D>>> functions_;
    void evaluateDensityRate() override;
    std::unique_ptr<WallBoundary<D>> walls_;  // the wall boundary treatment (sphSchemes wallBoundary)
    //- The fluid as the wall boundary sees it (with its mirror image)
    WallFluid<D> wallFluid(const FluidArrays<D>& f) const;

    RunLog log_;  // the progress lines, the end summary, the phase times
};

//- Run the solver on a case (dimension from its particle files); returns the exit status.
//  dryRun: set the run up (every dictionary and the start state checked) and stop there
int runSolver(const Case& c, bool dryRun = false);

}  // namespace sph
