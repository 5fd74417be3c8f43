#pragma once
// Description
//     Points on a surface of revolution about a vertical axis, from points of its meridional
//     section: a section point at radius r (its x, from the axis) and height z (its y) becomes
//     a ring of points about dx apart, a whole number in each quadrant at the quadrant's
//     middles (i + 1/2) of equal arcs, so that the points are mirror-symmetric in the vertical
//     planes through the axis along x and y (a half or quarter domain matches its images). Section
//     points left of the axis (x < 0, the mirror half) are skipped; one on it gives one point.
//     Used for the surface-conforming particle layers of 3D bodies of revolution.

#include "core/Types.hpp"

#include <cmath>
#include <vector>

namespace sph {

inline std::vector<Vec<3>> revolveAboutVerticalAxis(const std::vector<Vec<2>>& section, Real axisX, Real axisY,
                                                    Real spacing) {
    std::vector<Vec<3>> points;
    for (const Vec<2>& s : section) {
        const Real r = s.x();
        if (r < -0.25 * spacing) continue;  // the mirror half of the section
        if (r <= 0.25 * spacing) {  // on the axis
            points.push_back(Vec<3>(axisX, axisY, s.y()));
            continue;
        }
        const long n = std::max<long>(1, std::lround(0.5 * M_PI * r / spacing));
        for (int quadrant = 0; quadrant < 4; ++quadrant)
            for (long i = 0; i < n; ++i) {
                const Real phi = 0.5 * M_PI * (quadrant + (i + 0.5) / n);
                points.push_back(Vec<3>(axisX + r * std::cos(phi), axisY + r * std::sin(phi), s.y()));
            }
    }
    return points;
}

}  // namespace sph
