#pragma once
// Description
//     The solver's settings, read once from system/sphSchemes (the method) and
//     system/controlDict (run control). Keys and defaults: etc/caseDicts/*.yaml.

#include "case/Case.hpp"
#include "core/Types.hpp"
#include "physics/DensityDiffusion.hpp"
#include "physics/ParticleShifting.hpp"
#include "physics/PressureGradient.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sph {

struct SchemeSettings {
    std::string kernel;
    Real hdx = 1.3;
    enum class Density { continuity, summation } density = Density::continuity;
    PressureGradientForm pressureGradient = PressureGradientForm::symmetric;
    enum class Viscosity { none, artificial, laminar, stress } viscosity = Viscosity::artificial;
    bool artificial() const { return viscosity == Viscosity::artificial; }  // Monaghan's
    bool laminar() const { return viscosity == Viscosity::laminar; }  // Morris's
    bool stress() const { return viscosity == Viscosity::stress; }  // Liu & Liu's viscous stress
    //- A Newtonian viscosity of nu (laminar or stress): nu > 0 and the viscous time-step condition
    bool newtonian() const { return laminar() || stress(); }
    Real alpha = 0.02, beta = 0;
    DensityDiffusionType diffusion = DensityDiffusionType::fourtakas;
    Real delta = 0.1;
    bool shifting = false;  // particle shifting after each step
    ParticleShifting shift;  // its coefficients (inverseWdx set by the solver)
    std::optional<Real> surfaceDivergence;  // absent: 0.75 D
    bool damping = false;  // an absorbing layer along the walls
    Real dampingWidth = 0;
    std::optional<Real> dampingRate;  // absent: 9 c0 / width
    bool noSlip = true;  // the walls' slip (the treatment itself: boundaries/WallBoundary.hpp)
    Real forceCoefficient = 0.25, viscousCoefficient = 0.125;
    //- The integrator (its class: integrators/, by this name)
    std::string integrator = "kickDriftKick";
    bool arkode() const { return integrator == "arkode"; }
    bool predictorCorrector() const { return integrator == "predictorCorrector"; }
    Real arkodeRelativeTolerance = 1e-4;

    //- Reads system/sphSchemes; the rules between its own choices checked (MethodCompatibility.cpp)
    static SchemeSettings read(const Case& c);
};

struct RunControl {
    bool startFromLatest = true;
    Real startTime = 0, endTime = 1, writeInterval = 0.1;
    int timePrecision = 6;
    Real CFL = 0.25;
    std::optional<Real> maxDeltaT, fixedDeltaT;
    int nThreads = 0;
    long logInterval = 200;
    std::optional<std::pair<std::vector<Real>, std::vector<Real>>> domain;
    std::string domainWhere;
    bool removeLeaving = false;  // leavingDomain: remove (else stop)
    Real densityRatio = 1.5;
    std::optional<Real> speedLimit;

    static RunControl read(const Case& c);
};

}  // namespace sph
