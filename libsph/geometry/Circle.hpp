#pragma once
// Description
//     Circle in 2D, sphere in 3D (an interval in 1D): centre and radius.
// Usage
//     {type: circle, centre: [x, y], radius: R}   [m]

#include "geometry/Revolve.hpp"
#include "geometry/Shape.hpp"

#include <cmath>
#include <vector>

namespace sph {

template <int D>
class Circle : public Shape<D> {
public:
    Circle(const Vec<D>& centre, Real radius) : centre_(centre), radius_(radius) {}

    Real signedDistance(const Vec<D>& p) const override { return (p - centre_).norm() - radius_; }
    BoundBox<D> bounds() const override {
        return {centre_ - Vec<D>::Constant(radius_), centre_ + Vec<D>::Constant(radius_)};
    }
    Real volume() const override {
        if (D == 1) return 2 * radius_;
        if (D == 2) return M_PI * radius_ * radius_;
        return 4.0 / 3.0 * M_PI * radius_ * radius_ * radius_;
    }
    Real featureSize() const override { return 2 * radius_; }
    Vec<D> centroid() const override { return centre_; }
    //- A ring of radius R - depth, its points symmetric about the vertical through the centre;
    //  in 3D the sphere of radius R - depth, that ring's right half revolved about the vertical
    std::vector<Vec<D>> innerCurve(Real depth, Real spacing) const override {
        if constexpr (D == 3) {
            const Circle<2> section(Vec<2>(0, centre_.z()), radius_);
            return revolveAboutVerticalAxis(section.innerCurve(depth, spacing), centre_.x(), centre_.y(), spacing);
        } else if constexpr (D != 2) {
            return Shape<D>::innerCurve(depth, spacing);
        } else {
            const Real r = radius_ - depth;
            if (r <= 0) return {};
            const long count = std::max<long>(1, std::lround(2 * M_PI * r / spacing));
            std::vector<Vec<D>> points;
            for (long k = 0; k < count; ++k) {
                const Real a = 0.5 * M_PI + 2 * M_PI * (k + 0.5) / count;
                points.push_back(centre_ + r * Vec<D>(std::cos(a), std::sin(a)));
            }
            return points;
        }
    }

private:
    Vec<D> centre_;
    Real radius_;
};

}  // namespace sph
