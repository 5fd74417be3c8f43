#pragma once
// Description
//     A region of space in D dimensions, known by its signed distance (negative inside).
//     Used to fill fluid regions, to build wall layers outside the tank and body layers
//     inside a body. Shapes are made from a dictionary entry by makeShape; its 'type' picks
//     one of the shapes: box, circle (a sphere in 3D), polygon (2D), wedge (2D; in 3D a prism
//     along y, Prism.hpp), cone (3D), stl (3D: a closed triangle mesh from a file,
//     TriangulatedSurface.hpp).

#include "core/Types.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

template <int D>
struct BoundBox {
    Vec<D> min, max;
};

template <int D>
class Shape {
public:
    virtual ~Shape() = default;

    //- Distance to the surface, negative inside
    virtual Real signedDistance(const Vec<D>& p) const = 0;
    virtual BoundBox<D> bounds() const = 0;
    //- Length, area or volume
    virtual Real volume() const = 0;
    //- Smallest extent of the shape: a particle spacing must resolve it
    virtual Real featureSize() const = 0;
    //- Where the shape is thinner than `thickness` though its featureSize is not (a thin part or
    //  a sharp edge of a mesh), in words for a warning; empty where it is not or cannot tell
    virtual std::string thinParts(Real thickness) const {
        (void)thickness;
        return {};
    }
    virtual Vec<D> centroid() const = 0;

    //- Points spaced about `spacing` apart on the curve `depth` inside the surface (2D),
    //  placed symmetrically along each face so that mirrored halves match; empty where the
    //  shape offers no such curve (3D). Used for surface-conforming body particle layers.
    virtual std::vector<Vec<D>> innerCurve(Real depth, Real spacing) const {
        (void)depth, (void)spacing;
        return {};
    }

    bool inside(const Vec<D>& p) const { return signedDistance(p) < 0; }
    //- Unit normal of the nearest surface, pointing out of the shape
    Vec<D> outwardNormal(const Vec<D>& p) const;

    //- Where the shape was defined (dictionary location) and its type, for messages
    std::string where, type;
};

//- Construct the shape an entry describes ({type: box, min: ..., max: ...}); files it names
//  (stl) are relative to the case's root
template <int D>
std::unique_ptr<Shape<D>> makeShape(const Dictionary& entry, const std::filesystem::path& caseRoot = {});

}  // namespace sph
