// Description
//     Monaghan's (1989) predictor-corrector (sphSchemes integrator: predictorCorrector):
//     half a step with the rates of the last evaluation, the rates there (density rate, then
//     the acceleration from the new pressure: the same two neighbour passes as
//     kick-drift-kick), then the whole step from the start state with them,
//       x += dt v_h,  v += dt a_h,  rho += dt drho_h,  v_h = v + dt/2 a_h,
//     the bodies moved in two half steps. The half step's rates are the next step's predictor
//     rates and part of the written state, so a restart continues bit for bit. Stable at
//     CFL 0.4 (see etc/doc/method.md). Continuity density, Adami walls and prescribed bodies
//     (solver/MethodCompatibility.cpp refuses the rest).

#include "core/WallClock.hpp"
#include "integrators/Integrator.hpp"

namespace sph {

namespace {

template <int D>
class PredictorCorrector : public Integrator<D> {
public:
    PredictorCorrector(StepOperations<D>&, const IntegratorSettings&) {}

    Real step(StepOperations<D>& run, Real dt, Real) override {
        ParticleSet& fluid = run.fluidSet();
        const std::size_t n = fluid.size();
        const Real half = 0.5 * dt;
        const double start = run.now();
        const double t0 = wallSeconds();
        {  // predictor: half a step with the last evaluation's rates
            Real *x = fluid.data(fields::position), *v = fluid.data(fields::velocity),
                 *rho = fluid.data(fields::density);
            const Real *a = fluid.data(fields::acceleration), *drho = fluid.data(fields::densityRate);
            startX_.assign(x, x + n * D), startV_.assign(v, v + n * D), startRho_.assign(rho, rho + n);
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                for (int d = 0; d < D; ++d) {
                    x[i * D + d] += half * v[i * D + d];
                    v[i * D + d] += half * a[i * D + d];
                }
                rho[i] += half * drho[i];
                // across the plane: the step goes on from the start state's mirror image
                if (run.keepInDomain(x + i * D, v + i * D))
                    run.keepInDomain(startX_.data() + i * D, startV_.data() + i * D);
            }
        }
        run.updatePressure();  // (the cavitation floor on the half step's density)
        run.moveBodies(half);
        const double t1 = wallSeconds();
        run.sortFluid();
        run.permuteLikeFluid(startX_, D), run.permuteLikeFluid(startV_, D), run.permuteLikeFluid(startRho_, 1);
        const double t2 = wallSeconds();
        run.evaluateDensityRate();  // the rates at the half step
        const double t3 = wallSeconds();
        run.evaluateAcceleration();
        const double t4 = wallSeconds();
        {  // corrector and the full step from the start state: phi = phi0 + dt rate_h
            Real *x = fluid.data(fields::position), *v = fluid.data(fields::velocity),
                 *rho = fluid.data(fields::density);
            const Real *a = fluid.data(fields::acceleration), *drho = fluid.data(fields::densityRate);
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                for (int d = 0; d < D; ++d) {
                    const Real vHalf = startV_[i * D + d] + half * a[i * D + d];
                    x[i * D + d] = startX_[i * D + d] + dt * vHalf;
                    v[i * D + d] = 2 * vHalf - startV_[i * D + d];
                }
                rho[i] = startRho_[i] + dt * drho[i];
                run.keepInDomain(x + i * D, v + i * D);
            }
        }
        run.setNow(start + half);
        run.moveBodies(half);
        run.setNow(start);
        run.updatePressure();
        run.finishStep(dt);  // (free bodies and shifting are refused with this integrator)
        run.addPhaseTimes(t0, t1, t2, t3, t4, wallSeconds());
        return dt;
    }

private:
    std::vector<Real> startX_, startV_, startRho_;  // the step's start state
};

const AddIntegrator<PredictorCorrector> added("predictorCorrector");

}  // namespace

}  // namespace sph
