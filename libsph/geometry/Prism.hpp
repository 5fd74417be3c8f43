#pragma once
// Description
//     A 2D section extruded along y: a prismatic wedge (a 2D wedge of the given breadth and
//     deadrise, keel down, over a length), the 3D form of the wedge shape. The section lies
//     in the (x, z) plane, the keel line along y, centred on the keel point given. The signed
//     distance is the extrusion's exact one: with d the section's distance at (x, z) and
//     e = |y - y0| - L/2, min(max(d, e), 0) + |(max(d, 0), max(e, 0))|.
// Usage
//     {type: wedge, keel: [x, y, z], breadth: B, deadrise: 30, length: L}   [m, deg]

#include "geometry/Polygon.hpp"
#include "geometry/Shape.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

class Prism : public Shape<3> {
public:
    //- A wedge's section about the keel (x, z), extruded over `length` centred on keel y
    Prism(const Vec<3>& keel, Real breadth, Real deadriseDegrees, Real length)
        : keel_(keel), length_(length), section_(wedgeVertices(Vec<2>(keel.x(), keel.z()), breadth, deadriseDegrees)) {}

    Real signedDistance(const Vec<3>& p) const override {
        const Real d = section_.signedDistance(Vec<2>(p.x(), p.z()));
        const Real e = std::abs(p.y() - keel_.y()) - length_ / 2;
        return std::min(std::max(d, e), Real(0)) + std::hypot(std::max(d, Real(0)), std::max(e, Real(0)));
    }
    BoundBox<3> bounds() const override {
        const BoundBox<2> s = section_.bounds();
        return {Vec<3>(s.min.x(), keel_.y() - length_ / 2, s.min.y()),
                Vec<3>(s.max.x(), keel_.y() + length_ / 2, s.max.y())};
    }
    Real volume() const override { return section_.volume() * length_; }
    Real featureSize() const override { return std::min(section_.featureSize(), length_); }
    Vec<3> centroid() const override {
        const Vec<2> c = section_.centroid();
        return Vec<3>(c.x(), keel_.y(), c.y());
    }

private:
    Vec<3> keel_;
    Real length_;
    Polygon section_;
};

}  // namespace sph
