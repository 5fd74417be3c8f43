#pragma once
// Description
//     surfacePressure: pressure sensors on the surface of a body that move with it. Each
//     sensor reads the pressure extrapolated from the fluid the way the wall boundary
//     extrapolates it to wall particles (AdamiWall.hpp: Shepard-weighted fluid pressure plus
//     the hydrostatic and body-acceleration term), so a sensor on the surface reads what the
//     body feels. A sensor is wetted when the fluid's kernel sum at it reaches wetThreshold
//     (a flat wetted surface sees about 0.5); a dry sensor reads 0 (the ambient pressure).
//     Written to postProcessing/<name>/<startTime>/<name>.dat: a header listing each sensor's
//     position at zero displacement (as in sphGenerateDict), then per sample the time, the
//     body's displacement and orientation (2D: angle; 3D: quaternion w x y z; see
//     bodies/RigidRotation.hpp), so sensor k is at its listed position plus
//     the displacement, turned by the orientation about the reference point, and per sensor
//     p [Pa] and wet (1 or 0).
// Usage (system/controlDict)
//     functions:
//       - type: surfacePressure
//         name: wedgePressure
//         body: wedge
//         lines: [{from: [0, 1], to: [0.3, 1.1732], n: 121}]   # and/or points:, arcs:
//         writeInterval: 1e-4

#include "functionObjects/FunctionObject.hpp"

#include <fstream>

namespace sph {

template <int D>
class SurfacePressure : public FunctionObject<D> {
public:
    SurfacePressure(const Dictionary& dict, const Case& c, const std::string& startTimeName,
                    const SimulationState<D>& state);
    void execute(const SimulationState<D>& state) override;
    const std::vector<Vec<D>>& sensors() const { return sensors_; }

private:
    std::string body_;
    std::vector<Vec<D>> sensors_;  // at zero displacement
    Real wetThreshold_ = 0;
    SampleSchedule schedule_;
    TableFile out_;
};

}  // namespace sph
