#pragma once
// Description
//     A 3D cone with a vertical axis, apex down, closed by a flat top: its surface makes the
//     deadrise angle beta with the horizontal, its top (the base) has radius R at the height
//     R tan(beta) above the apex. The signed distance at p is that of the cone's meridional
//     section (a 2D wedge of breadth 2R, Polygon.hpp) at (r, z), r the distance from the axis.
// Usage
//     {type: cone, apex: [x, y, z], deadrise: 30, radius: R}   [m, deg]

#include "geometry/Polygon.hpp"
#include "geometry/Revolve.hpp"
#include "geometry/Shape.hpp"

#include <cmath>

namespace sph {

class Cone : public Shape<3> {
public:
    Cone(const Vec<3>& apex, Real deadriseDegrees, Real radius)
        : apex_(apex),
          beta_(deadriseDegrees * M_PI / 180),
          radius_(radius),
          section_(wedgeVertices(Vec<2>::Zero(), 2 * radius, deadriseDegrees)) {}

    Real signedDistance(const Vec<3>& p) const override {
        const Vec<3> q = p - apex_;
        return section_.signedDistance(Vec<2>(std::hypot(q.x(), q.y()), q.z()));
    }
    BoundBox<3> bounds() const override {
        return {apex_ - Vec<3>(radius_, radius_, 0), apex_ + Vec<3>(radius_, radius_, height())};
    }
    Real volume() const override { return M_PI * radius_ * radius_ * height() / 3; }
    Real featureSize() const override { return std::min(2 * radius_, height()); }
    Vec<3> centroid() const override { return apex_ + Vec<3>(0, 0, 0.75 * height()); }
    //- The surface depth inside: the meridional section's offset points revolved about the axis
    std::vector<Vec<3>> innerCurve(Real depth, Real spacing) const override {
        std::vector<Vec<2>> section = section_.innerCurve(depth, spacing);
        for (Vec<2>& s : section) s.y() += apex_.z();
        return revolveAboutVerticalAxis(section, apex_.x(), apex_.y(), spacing);
    }
    Real deadrise() const { return beta_; }
    Real radius() const { return radius_; }

private:
    Real height() const { return radius_ * std::tan(beta_); }
    Vec<3> apex_;
    Real beta_, radius_;
    Polygon section_;
};

}  // namespace sph
