#pragma once
// Description
//     probes: fluid fields at fixed points, interpolated with the Shepard-normalised kernel
//     sum, written to postProcessing/<name>/<startTime>/<name>.dat: a header listing the
//     points, then one row per sample: time and, for each point, each field's components.
//     A point with no fluid within the kernel support (dry) gives nan.
// Usage (system/controlDict)
//     functions:
//       - type: probes
//         name: probes                # folder and file name
//         fields: [pressure]          # fluid fields (pressure, density, velocity, ...)
//         points: [[1, 0.1], [1, 0.5]]
//         writeInterval: 0.01         # simulated seconds between samples (absent: every step)

#include "functionObjects/FunctionObject.hpp"

#include <fstream>

namespace sph {

template <int D>
class Probes : public FunctionObject<D> {
public:
    Probes(const Dictionary& dict, const Case& c, const std::string& startTimeName, const SimulationState<D>& state);
    void execute(const SimulationState<D>& state) override;

private:
    std::vector<std::string> fields_;
    std::vector<int> components_;
    std::vector<Vec<D>> points_;
    SampleSchedule schedule_;
    TableFile out_;
};

}  // namespace sph
