#pragma once
// Five whole steps of the solver on small cases, one per integrator and the main method
// branches (moving and free bodies, a symmetry plane, shifting, damping, dynamic walls,
// summation density, a gas): the state after them (the golden step test,
// tests/unit/solver/goldenStepsTest.cpp; written by updateGolden).

#include "GoldenFile.hpp"
#include "TempCase.hpp"

#include "generation/GenerationSpec.hpp"
#include "generation/ParticleGenerator.hpp"
#include "io/TimeFolder.hpp"
#include "solver/Simulation.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace sph::golden {

struct StepCase {
    std::string name;
    int dimension;
    std::map<std::string, std::string> files;
};

//- A 0.2 m tank, water 0.1 m deep at dx = 0.01 m; with a box body above it moving down and turning
inline std::map<std::string, std::string> tankCase(const std::string& schemes, bool body = true) {
    std::map<std::string, std::string> f;
    f["system/sphGenerateDict"] =
        std::string(
            "dimension: 2\ndx: 0.01\n"
            "tank: {shape: {type: box, min: [0, 0], max: [0.2, 0.2]}, openTop: true}\n"
            "fluid:\n  - {name: water, shape: {type: box, min: [0, 0], max: [0.2, 0.1]}}\n") +
        (body ? "bodies:\n  - {name: block, shape: {type: box, min: [0.07, 0.105], max: [0.13, 0.14]},"
                " referencePoint: [0.1, 0.12]}\n"
              : "");
    f["system/sphSchemes"] = schemes;
    f["constant/fluidProperties"] = "rho0: 1000\nc0: 20\ngravity: [0, -9.81]\nnu: 1.0e-6\n";
    if (body)
        f["constant/bodies"] =
            "bodies:\n  - name: block\n    motion: {type: constantVelocity, velocity: [0, -1],"
            " rotation: {type: constantRate, rate: 90}}\n";
    f["system/controlDict"] = "application: sphSolve\nendTime: 5.0e-5\nwriteInterval: 5.0e-5\nfixedDeltaT: 1.0e-5\n";
    return f;
}

inline std::vector<StepCase> stepCases() {
    std::vector<StepCase> cases;
    cases.push_back({"kickDriftKick", 2, tankCase("kernel: wendlandC2\nhdx: 1.3\n")});
    cases.push_back(
        {"predictorCorrector", 2, tankCase("kernel: wendlandC2\nhdx: 1.3\nintegrator: predictorCorrector\n")});
    {
        auto f = tankCase("kernel: wendlandC2\nhdx: 1.3\nintegrator: arkode\n", false);
        f["system/controlDict"] = "application: sphSolve\nendTime: 2.0e-5\nwriteInterval: 2.0e-5\n";
        cases.push_back({"arkode", 2, f});
    }
    cases.push_back({"kickDriftKick.dynamicWallsSummationLaminar", 2,
                     tankCase("kernel: cubicSpline\nhdx: 1.3\ndensity: summation\nviscosity: {type: laminar}\n"
                              "densityDiffusion: {type: none}\nwallBoundary: {type: dynamic, slip: noSlip}\n")});
    {  // a free wedge on a symmetry plane, with shifting, the damping zone and antuono's diffusion
        StepCase c{"kickDriftKick.freeBodySymmetryShiftingDamping", 2,
                   tankCase("kernel: wendlandC2\nhdx: 2\nshifting: {type: fickian, coefficient: 1}\n"
                            "damping: {type: walls, width: 0.03}\ndensityDiffusion: {type: antuono}\n"
                            "pressureGradient: squared\n",
                            false)};
        c.files["system/sphGenerateDict"] =
            "dimension: 2\ndx: 0.01\ntank: {shape: {type: box, min: [0, 0], max: [0.2, 0.2]}, openTop: true}\n"
            "fluid:\n  - {name: water, shape: {type: box, min: [0, 0], max: [0.2, 0.1]}}\n"
            "bodies:\n  - {name: wedge, shape: {type: wedge, keel: [0, 0.1], breadth: 0.12, deadrise: 25},"
            " referencePoint: [0, 0.1]}\nsymmetryPlane: {axis: x, position: 0}\n";
        c.files["constant/bodies"] =
            "bodies:\n  - name: wedge\n    motion: {type: free, mass: 2, centreOfMass: [0, 0.12],"
            " freeMotion: [y], velocity: [0, -3]}\n";
        cases.push_back(c);
    }
    {  // the shock tube's gas (energy equation), as the tutorial
        StepCase c{"kickDriftKick.gas", 1, {}};
        c.files["system/sphGenerateDict"] =
            "dimension: 1\ndx: 0.0075\nfluid:\n  - {name: left, shape: {type: box, min: [-0.6], max: [0]}, spacing: 0.0075,"
            " density: 1, pressure: 1}\n  - {name: right, shape: {type: box, min: [0], max: [0.6]}, density: 0.25,"
            " pressure: 0.1795}\n";
        c.files["system/sphSchemes"] =
            "kernel: cubicSpline\nhdx: 2\ndensity: summation\ndensityDiffusion: {type: none}\n"
            "pressureGradient: squared\n"
            "viscosity: {type: artificial, alpha: 1, beta: 1}\n";
        c.files["constant/fluidProperties"] =
            "rho0: 1\nc0: 1.18\nequationOfState: {type: idealGas, gamma: 1.4, backgroundPressure: 1}\ngravity: [0]\n";
        c.files["system/controlDict"] =
            "application: sphSolve\nendTime: 0.025\nwriteInterval: 0.025\nfixedDeltaT: 0.005\n"
            "limits: {densityRatio: 100, speed: 10}\ndomain: {min: [-3], max: [3]}\n";
        cases.push_back(c);
    }
    return cases;
}

template <int D>
void runStepCase(const test::TempCase& tc, Outputs& out, const std::string& name) {
    const Case c = tc.get();
    writeTimeFolder(c, "0", 0.0, generateParticles<D>(GenerationSpec<D>::read(c)));
    Simulation<D> simulation(c, false);
    if (simulation.run() != 0) throw std::runtime_error(name + ": the run failed");
    for (const ParticleSet& set : simulation.sets()) {
        const auto& v = set.field("velocity").values;
        const bool moves = std::any_of(v.begin(), v.end(), [](Real x) { return x != 0; });
        std::vector<std::string> fields{"pressure"};  // walls at rest: their pressure (the wall boundary)
        if (set.kind() == SetKind::fluid)
            fields = {"position", "velocity", "density", "pressure", "acceleration"};
        else if (moves)
            fields = {"position", "velocity", "pressure"};
        for (const std::string& f : fields) out[name + "." + set.name() + "." + f] = set.field(f).values;
    }
}

//- Every case's state after its steps, named case.set.field
inline Outputs stepOutputs() {
    Outputs out;
    for (const StepCase& s : stepCases()) {
        const test::TempCase tc(s.files);
        if (s.dimension == 1)
            runStepCase<1>(tc, out, s.name);
        else
            runStepCase<2>(tc, out, s.name);
    }
    return out;
}

}  // namespace sph::golden
