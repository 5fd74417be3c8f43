#include "geometry/Polygon.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

Polygon::Polygon(std::vector<Vec<2>> vertices) : vertices_(std::move(vertices)) {
    if (vertices_.size() < 3) fail("a polygon needs at least 3 vertices");
}

bool Polygon::selfIntersecting() const {
    auto cross = [](const Vec<2>& a, const Vec<2>& b) { return a.x() * b.y() - a.y() * b.x(); };
    const std::size_t n = vertices_.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbouring edges share a vertex
            const Vec<2>&p = vertices_[i], &r = vertices_[(i + 1) % n], &q = vertices_[j], &s = vertices_[(j + 1) % n];
            const Real d1 = cross(r - p, q - p), d2 = cross(r - p, s - p);
            const Real d3 = cross(s - q, p - q), d4 = cross(s - q, r - q);
            if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0)
                return true;
        }
    return false;
}

Real Polygon::signedDistance(const Vec<2>& p) const {
    Real d2 = std::numeric_limits<Real>::max();
    bool inside = false;
    const std::size_t n = vertices_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec<2>& a = vertices_[j];
        const Vec<2>& b = vertices_[i];
        const Vec<2> e = b - a, w = p - a;
        const Real t = std::clamp(w.dot(e) / e.squaredNorm(), Real(0), Real(1));
        d2 = std::min(d2, (w - t * e).squaredNorm());
        // even-odd rule: does the edge cross the horizontal ray to the right of p?
        if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * e.x() / e.y()) inside = !inside;
    }
    return inside ? -std::sqrt(d2) : std::sqrt(d2);
}

BoundBox<2> Polygon::bounds() const {
    BoundBox<2> b{vertices_[0], vertices_[0]};
    for (const auto& v : vertices_) {
        b.min = b.min.cwiseMin(v);
        b.max = b.max.cwiseMax(v);
    }
    return b;
}

Real Polygon::volume() const {
    Real twiceArea = 0;
    for (std::size_t i = 0, j = vertices_.size() - 1; i < vertices_.size(); j = i++)
        twiceArea += vertices_[j].x() * vertices_[i].y() - vertices_[i].x() * vertices_[j].y();
    return std::fabs(0.5 * twiceArea);
}

Real Polygon::featureSize() const {
    const auto b = bounds();
    return (b.max - b.min).minCoeff();
}

Vec<2> Polygon::centroid() const {
    Real twiceArea = 0;
    Vec<2> c = Vec<2>::Zero();
    for (std::size_t i = 0, j = vertices_.size() - 1; i < vertices_.size(); j = i++) {
        const Real cross = vertices_[j].x() * vertices_[i].y() - vertices_[i].x() * vertices_[j].y();
        twiceArea += cross;
        c += cross * (vertices_[j] + vertices_[i]);
    }
    return c / (3 * twiceArea);
}

std::vector<Vec<2>> wedgeVertices(const Vec<2>& keel, Real breadth, Real deadriseDegrees) {
    const Real half = 0.5 * breadth;
    const Real height = half * std::tan(deadriseDegrees * M_PI / 180.0);
    return {keel, keel + Vec<2>(half, height), keel + Vec<2>(-half, height)};
}

}  // namespace sph
