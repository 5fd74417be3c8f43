#pragma once
// Description
//     Simple (non-self-intersecting) polygon in 2D, vertices in order (either orientation).
//     A wedge is the triangle of a keel point, a breadth and a deadrise angle.
// Usage
//     {type: polygon, vertices: [[x, y], ...]}                       [m]
//     {type: wedge, keel: [x, y], breadth: B, deadrise: beta}        [m], [m], [deg]

#include "geometry/Shape.hpp"

#include <vector>

namespace sph {

class Polygon : public Shape<2> {
public:
    explicit Polygon(std::vector<Vec<2>> vertices);

    Real signedDistance(const Vec<2>& p) const override;
    BoundBox<2> bounds() const override;
    Real volume() const override;
    Real featureSize() const override;
    Vec<2> centroid() const override;
    std::vector<Vec<2>> innerCurve(Real depth, Real spacing) const override;
    const std::vector<Vec<2>>& vertices() const { return vertices_; }
    //- Whether two edges that are not neighbours cross
    bool selfIntersecting() const;

private:
    std::vector<Vec<2>> vertices_;
};

//- Points along each edge of a polygon offset by depth into it, spaced about `spacing`:
//  a point at each corner of at most 100 degrees and the rest spread evenly along the edges;
//  a point nearer another edge than depth (at concave corners) is dropped
std::vector<Vec<2>> offsetPolygonPoints(const std::vector<Vec<2>>& vertices, Real depth, Real spacing);

//- Triangle with its keel (lowest point) at keel, half-breadth B/2 reached at height (B/2) tan(beta)
std::vector<Vec<2>> wedgeVertices(const Vec<2>& keel, Real breadth, Real deadriseDegrees);

}  // namespace sph
