#pragma once
// Description
//     Circle in 2D, sphere in 3D (an interval in 1D): centre and radius.
// Usage
//     {type: circle, centre: [x, y], radius: R}   [m]

#include "geometry/Shape.hpp"

#include <cmath>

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

private:
    Vec<D> centre_;
    Real radius_;
};

}  // namespace sph
