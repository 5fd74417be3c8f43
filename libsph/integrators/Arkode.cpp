// Description
//     The arkode integrator (sphSchemes integrator: arkode): SUNDIALS's explicit adaptive
//     Runge-Kutta (ERKStep, order 4; the wrapper ode/ArkodeIntegrator.hpp) on the fluid state
//     y = (x, v, rho) in its stored order, dy/dt = (v, a, drho/dt) with both rates of a stage
//     from one state (sorted into cell order for the passes, then back). Absolute tolerances
//     are relativeTolerance times dx (positions), c0 (velocities) and rho0 (densities). For
//     comparisons with the symplectic default; Adami walls, continuity density, no bodies
//     moving, no symmetry plane (the set-up refuses the rest).

#include "core/FormatPoint.hpp"
#include "integrators/Integrator.hpp"
#include "ode/ArkodeIntegrator.hpp"

#include <algorithm>
#include <memory>

namespace sph {

namespace {

template <int D>
class Arkode : public Integrator<D> {
public:
    Arkode(StepOperations<D>& run, const IntegratorSettings& settings) : run_(run) {
        const ParticleSet& fluid = run.fluidSet();
        const std::size_t n = fluid.size();
        std::vector<double> y(n * (2 * D + 1)), tolerance(y.size());
        std::copy(fluid.data(fields::position), fluid.data(fields::position) + n * D, y.begin());
        std::copy(fluid.data(fields::velocity), fluid.data(fields::velocity) + n * D, y.begin() + n * D);
        std::copy(fluid.data(fields::density), fluid.data(fields::density) + n, y.begin() + 2 * n * D);
        const double rtol = settings.relativeTolerance;
        std::fill(tolerance.begin(), tolerance.begin() + n * D, rtol * settings.dx);
        std::fill(tolerance.begin() + n * D, tolerance.begin() + 2 * n * D, rtol * settings.c0);
        std::fill(tolerance.begin() + 2 * n * D, tolerance.end(), rtol * settings.rho0);
        ode_ = std::make_unique<ArkodeIntegrator>(
            y.size(), y.data(), tolerance.data(), rtol, run.now(),
            [this](double, const double* state, double* rate) { rates(state, rate); });
    }

    bool adaptive() const override { return true; }
    bool keepsStoredOrder() const override { return true; }

    Real step(StepOperations<D>& run, Real, Real tStop) override {
        ParticleSet& fluid = run.fluidSet();
        const std::size_t n = fluid.size();
        const double before = run.now();
        run.setNow(ode_->step(tStop, run.stableTimeStep()));
        const double* y = ode_->state();
        Real* x = fluid.data(fields::position);
        std::copy(y, y + n * D, x);
        for (std::size_t i = 0; i < n; ++i) run.keepInDomain(x + i * D);
        std::copy(y + n * D, y + 2 * n * D, fluid.data(fields::velocity));
        std::copy(y + 2 * n * D, y + 2 * n * D + n, fluid.data(fields::density));
        run.updatePressure();
        // for output, the rates of the last stage, back in the stored order
        Real *a = fluid.data(fields::acceleration), *drho = fluid.data(fields::densityRate);
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = static_cast<std::size_t>(order_[k]);
            for (int d = 0; d < D; ++d) a[i * D + d] = a_[k * D + d];
            drho[i] = drho_[k];
        }
        run.sortPositions(x, n);  // cells of the new positions, for the function objects (through order())
        run.endAdaptiveStep();
        return run.now() - before;
    }

private:
    //- dy/dt of a stage's state y
    void rates(const double* y, double* dydt) {
        const std::size_t n = run_.fluidSet().size();
        const double *x = y, *v = y + n * D, *rho = y + 2 * n * D;
        wrapped_.assign(x, x + n * D);
        for (std::size_t i = 0; i < n; ++i) run_.keepInDomain(wrapped_.data() + i * D);
        order_ = run_.sortPositions(wrapped_.data(), n);
        const Real* mass = run_.fluidSet().data(fields::mass);
        x_.resize(n * D), v_.resize(n * D), rho_.resize(n), p_.resize(n), m_.resize(n), a_.resize(n * D),
            drho_.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = static_cast<std::size_t>(order_[k]);
            for (int d = 0; d < D; ++d) x_[k * D + d] = wrapped_[i * D + d], v_[k * D + d] = v[i * D + d];
            rho_[k] = rho[i];
            p_[k] = run_.pressureOf(rho[i]);
            m_[k] = mass[i];
        }
        run_.ratesOf({x_.data(), v_.data(), rho_.data(), p_.data(), m_.data(), n}, drho_.data(), a_.data());
        std::copy(v, v + n * D, dydt);
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = static_cast<std::size_t>(order_[k]);
            for (int d = 0; d < D; ++d) dydt[n * D + i * D + d] = a_[k * D + d];
            dydt[2 * n * D + i] = drho_[k];
        }
    }

    StepOperations<D>& run_;
    std::unique_ptr<ArkodeIntegrator> ode_;
    std::vector<Label> order_;  // cell order of the last stage
    std::vector<Real> wrapped_, x_, v_, rho_, p_, m_, a_, drho_;  // the stage's state in cell order, its rates
};

const AddIntegrator<Arkode> added("arkode");

}  // namespace

}  // namespace sph
