#pragma once
// Description
//     An explicit adaptive Runge-Kutta integrator from SUNDIALS (ARKODE's ERKStep, default
//     4th-order table with embedded error estimate) for the fluid state y = (x, v, rho),
//     as an option to compare the symplectic default against: dy/dt = (v, a(x, v, rho),
//     drho/dt(x, v, rho)), both rates from one state. The step adapts to the tolerances and
//     is capped by the acoustic and force conditions. Not symplectic; a restart continues
//     the trajectory but not bit for bit (ARKODE's step-size history starts afresh).
//     (sphSchemes: integrator arkode; arkode {relativeTolerance, ...}). The same class
//     integrates the motion of free bodies (bodies/FreeBody.hpp). The integrator's state is in
//     double precision (SUNDIALS's realtype) whatever the particles' precision (Real).

#include "core/Types.hpp"

#include <functional>
#include <memory>

namespace sph {

class ArkodeIntegrator {
public:
    //- rates(t, y, dydt): y and dydt hold x (n D), v (n D), rho (n)
    using Rates = std::function<void(double t, const double* y, double* dydt)>;

    ArkodeIntegrator(std::size_t stateSize, const double* y0, const double* absoluteTolerances,
                     double relativeTolerance, double t0, Rates rates);
    ~ArkodeIntegrator();
    ArkodeIntegrator(const ArkodeIntegrator&) = delete;
    ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

    //- One adaptive step, no further than tStop and no longer than maxStep; returns the new time
    double step(double tStop, double maxStep);
    //- Steps (adaptive, or of the fixed size) until t1, landing on it exactly
    void advanceTo(double t1);
    //- Start again at t0 from state y0 (same size, tolerances and settings), as a new
    //  integrator would: no step-size history is kept
    void restart(double t0, const double* y0);
    //- Take steps of this size instead of adapting them (0: adapt again)
    void setFixedStep(double h);
    const double* state() const;
    long steps() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sph
