// Description
//     One step of the default integrator, Stormer-Verlet kick-drift-kick with the density
//     advanced like the position (the order of the step: Simulation.hpp), then what every
//     step ends with (Simulation::finishStep: damping zone, free bodies' loads, shifting).

#include "core/WallClock.hpp"
#include "solver/Simulation.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
void Simulation<D>::step(Real dt) {
    ParticleSet& fluid = sets_[fluid_];
    std::size_t n = fluid.size();
    const Real half = 0.5 * dt;
    double t0 = wallSeconds();
    {
        Real *x = fluid.data("position"), *v = fluid.data("velocity");
        const Real* a = fluid.data("acceleration");
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            for (int d = 0; d < D; ++d) {
                v[i * D + d] += half * a[i * D + d];
                x[i * D + d] += dt * v[i * D + d];
            }
            grid_.wrap(x + i * D);
            reflectAcrossSymmetryPlane(x + i * D, v + i * D);  // specular reflection
        }
        kickEnergy(half);
    }
    moveBodies(dt);
    double t1 = wallSeconds();
    sortFluid();
    n = fluid.size();  // less any particle that left the domain (leavingDomain remove)
    buildMirrors();
    double t2 = wallSeconds();
    evaluateDensityRate();
    if (scheme_.dynamicWalls) {
        const RatesInput<D> in = ratesInput();
        for (std::size_t k = 0; k < solids_.size(); ++k) dynamicWalls_(in.fluid, k, dt);
    }
    if (scheme_.density == SchemeSettings::Density::continuity) {
        const Real* drho = fluid.data("densityRate");
        Real* rho = fluid.data("density");
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) rho[i] += dt * drho[i];
    } else {
        std::copy(summedDensity_.begin(), summedDensity_.end(), fluid.field("density").values.begin());
    }
    updatePressure();
    double t3 = wallSeconds();
    evaluateAcceleration();
    double t4 = wallSeconds();
    {
        Real* v = fluid.data("velocity");
        const Real* a = fluid.data("acceleration");
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n * D; ++i) v[i] += half * a[i];
        kickEnergy(half);
        if (eos_.gas()) {  // the energy rate at the kicked velocity, for the next step's first kick
            Real* de = fluid.data("energyRate");
            const Real* deA = fluid.data("energyRateOfAcceleration");
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) de[i] += half * deA[i];
        }
    }
    if (eos_.gas()) updatePressure();
    finishStep(dt);
    times_.addStep(t0, t1, t2, t3, t4, wallSeconds());
}

template void Simulation<1>::step(Real);
template void Simulation<2>::step(Real);
template void Simulation<3>::step(Real);

}  // namespace sph
