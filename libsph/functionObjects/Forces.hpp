#pragma once
// Description
//     forces: the force and moment of the fluid on walls and bodies (SolidLoads.hpp),
//     pressure and viscous parts apart, written to postProcessing/<name>/<startTime>/<name>.dat:
//     one row per sample, time then for each set Fp (D components), Fv (D), M (1 in 2D, 3 in 3D)
//     [N per metre of span in 2D, N in 3D; N m/m, N m], the moment about the set's
//     referencePoint (the origin for walls).
// Usage (system/controlDict)
//     functions:
//       - type: forces
//         name: forces            # folder and file name
//         sets: [wedge]           # wall and body sets (absent or []: all of them)
//         writeInterval: 1e-4     # simulated seconds between samples (absent: every step)

#include "functionObjects/FunctionObject.hpp"

#include <fstream>

namespace sph {

template <int D>
class Forces : public FunctionObject<D> {
public:
    Forces(const Dictionary& dict, const Case& c, const std::string& startTimeName, const SimulationState<D>& state);
    void execute(const SimulationState<D>& state) override;

private:
    std::vector<std::string> sets_;
    SampleSchedule schedule_;
    TableFile out_;
};

}  // namespace sph
