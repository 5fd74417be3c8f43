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

std::vector<Vec<2>> Polygon::innerCurve(Real depth, Real spacing) const {
    return offsetPolygonPoints(vertices_, depth, spacing);
}

std::vector<Vec<2>> offsetPolygonPoints(const std::vector<Vec<2>>& vertices, Real depth, Real spacing) {
    const Polygon polygon(vertices);
    const std::size_t n = vertices.size();
    Real twiceArea = 0;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++)
        twiceArea += vertices[j].x() * vertices[i].y() - vertices[i].x() * vertices[j].y();
    const Real orientation = twiceArea > 0 ? 1 : -1;  // counterclockwise: the inside is to the left
    // edge i runs from vertex i to i + 1; its offset line: a point and a direction
    std::vector<Vec<2>> origin(n), direction(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec<2> e = (vertices[(i + 1) % n] - vertices[i]).normalized();
        const Vec<2> inward = orientation * Vec<2>(-e.y(), e.x());
        origin[i] = vertices[i] + depth * inward;
        direction[i] = e;
    }
    // parameter along line a where it meets line b (or the fallback when they are parallel)
    auto meet = [&](std::size_t a, std::size_t b, Real fallback) {
        const Real cross = direction[a].x() * direction[b].y() - direction[a].y() * direction[b].x();
        if (std::fabs(cross) < 1e-12) return fallback;
        const Vec<2> w = origin[b] - origin[a];
        return (w.x() * direction[b].y() - w.y() * direction[b].x()) / cross;
    };
    // a corner of interior angle up to 100 degrees (a box's, a wedge's chine) holds a point of
    // its own; along each edge the points are spread evenly, half a spacing from a corner
    // without a point (a wedge's keel: the row stays symmetric about it) and a whole spacing
    // from one with a point, so an axis-aligned box gets the points of the lattice
    auto sharp = [&](std::size_t v) {  // the corner between edge v - 1 and edge v
        const Vec<2>& a = direction[(v + n - 1) % n];
        const Vec<2>& b = direction[v];
        const Real turn = orientation * (a.x() * b.y() - a.y() * b.x());  // > 0: convex
        return turn > 0 && a.dot(b) <= std::cos(80.0 * M_PI / 180.0) + 1e-12;
    };
    std::vector<Vec<2>> points;
    auto keep = [&](const Vec<2>& p) {
        if (std::fabs(polygon.signedDistance(p) + depth) < 0.25 * spacing) points.push_back(p);
    };
    for (std::size_t i = 0; i < n; ++i) {
        const Real length = (vertices[(i + 1) % n] - vertices[i]).norm();
        const Real t0 = meet(i, (i + n - 1) % n, 0), t1 = meet(i, (i + 1) % n, length);
        if (t1 <= t0) continue;  // the edge vanishes this deep inside
        const bool startPoint = sharp(i), endPoint = sharp((i + 1) % n);
        if (startPoint) keep(origin[i] + t0 * direction[i]);
        const Real gaps = (startPoint ? 1.0 : 0.5) + (endPoint ? 1.0 : 0.5);
        const long count = std::max<long>(0, std::lround((t1 - t0) / spacing - gaps) + 1);
        const Real step = (t1 - t0) / (count - 1 + gaps);
        for (long k = 0; k < count; ++k) keep(origin[i] + (t0 + step * ((startPoint ? 1.0 : 0.5) + k)) * direction[i]);
    }
    return points;
}

std::vector<Vec<2>> wedgeVertices(const Vec<2>& keel, Real breadth, Real deadriseDegrees) {
    const Real half = 0.5 * breadth;
    const Real height = half * std::tan(deadriseDegrees * M_PI / 180.0);
    return {keel, keel + Vec<2>(half, height), keel + Vec<2>(-half, height)};
}

}  // namespace sph
