#pragma once
// Description
//     Axis-aligned box between corners min and max.
// Usage
//     {type: box, min: [x, y], max: [x, y]}   corners [m]

#include "geometry/Polygon.hpp"
#include "geometry/Shape.hpp"

namespace sph {

template <int D>
class Box : public Shape<D> {
public:
    Box(const Vec<D>& min, const Vec<D>& max) : min_(min), max_(max) {}

    Real signedDistance(const Vec<D>& p) const override {
        const Vec<D> centre = 0.5 * (min_ + max_), half = 0.5 * (max_ - min_);
        const Vec<D> q = (p - centre).cwiseAbs() - half;
        return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), Real(0));
    }
    BoundBox<D> bounds() const override { return {min_, max_}; }
    Real volume() const override { return (max_ - min_).prod(); }
    Real featureSize() const override { return (max_ - min_).minCoeff(); }
    Vec<D> centroid() const override { return 0.5 * (min_ + max_); }
    std::vector<Vec<D>> innerCurve(Real depth, Real spacing) const override {
        if constexpr (D == 2) {
            return offsetPolygonPoints({min_, Vec<2>(max_.x(), min_.y()), max_, Vec<2>(min_.x(), max_.y())}, depth,
                                       spacing);
        } else {
            return Shape<D>::innerCurve(depth, spacing);
        }
    }

private:
    Vec<D> min_, max_;
};

}  // namespace sph
