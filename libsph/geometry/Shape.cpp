#include "geometry/Shape.hpp"

#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/Box.hpp"
#include "geometry/Circle.hpp"
#include "geometry/Cone.hpp"
#include "geometry/Polygon.hpp"
#include "geometry/Prism.hpp"
#include "geometry/TriangulatedSurface.hpp"

namespace sph {

template <int D>
Vec<D> Shape<D>::outwardNormal(const Vec<D>& p) const {
    const auto b = bounds();
    const Real eps = 1e-7 * std::max<Real>((b.max - b.min).maxCoeff(), 1e-12);
    Vec<D> g;
    for (int d = 0; d < D; ++d) {
        Vec<D> e = Vec<D>::Zero();
        e[d] = eps;
        g[d] = signedDistance(p + e) - signedDistance(p - e);
    }
    const Real norm = g.norm();
    return norm > 0 ? Vec<D>(g / norm) : Vec<D>::Zero();
}

namespace {

template <int D>
std::unique_ptr<Shape<2>> makePolygonal(const Dictionary& entry, const std::string& type) {
    if (D != 2) entry.error("type", "'" + type + "' is a 2D shape; this case is " + std::to_string(D) + "D");
    if (type == "wedge")
        return std::make_unique<Polygon>(
            wedgeVertices(entry.vector<2>("keel"), entry.scalar("breadth"), entry.scalar("deadrise")));
    const std::vector<Vec<2>> vertices = entry.vectorList<2>("vertices");
    if (vertices.size() < 3) entry.error("vertices", "expected at least 3 vertices [x, y]");
    auto polygon = std::make_unique<Polygon>(vertices);
    if (polygon->volume() <= 0) entry.error("vertices", "the polygon has zero area");
    if (polygon->selfIntersecting())
        entry.error("vertices", "the polygon's edges cross: give the vertices in order around it");
    return polygon;
}

}  // namespace

template <int D>
std::unique_ptr<Shape<D>> makeShape(const Dictionary& entry, const std::filesystem::path& caseRoot) {
    const std::string type = entry.word("type");
    std::unique_ptr<Shape<D>> shape;
    if (type == "box") {
        const Vec<D> min = entry.vector<D>("min"), max = entry.vector<D>("max");
        for (int d = 0; d < D; ++d)
            if (!(max[d] > min[d])) entry.error("max", "each component of max must exceed that of min");
        shape = std::make_unique<Box<D>>(min, max);
    } else if (type == "circle") {
        shape = std::make_unique<Circle<D>>(entry.vector<D>("centre"), entry.scalar("radius"));
    } else if (type == "wedge" && D == 3) {
        if constexpr (D == 3) {
            if (!entry.has("length")) entry.error("length", "a 3D wedge (a prism along y) needs its length");
            shape = std::make_unique<Prism>(entry.vector<3>("keel"), entry.scalar("breadth"), entry.scalar("deadrise"),
                                            entry.scalar("length"));
        }
    } else if (type == "polygon" || type == "wedge") {
        if (type == "wedge" && entry.has("length"))
            entry.error("length", "a 2D wedge has no length (it is the section; length makes a 3D prism)");
        if constexpr (D == 2)
            shape = makePolygonal<D>(entry, type);
        else
            makePolygonal<D>(entry, type);
    } else if (type == "cone") {
        if constexpr (D == 3)
            shape = std::make_unique<Cone>(entry.vector<3>("apex"), entry.scalar("deadrise"), entry.scalar("radius"));
        else
            entry.error("type", "'cone' is a 3D shape; this case is " + std::to_string(D) + "D");
    } else if (type == "stl") {
        if constexpr (D == 3)
            shape = [&] {
                PlacedSurface placed = readPlacedSurface(entry, caseRoot);
                return std::make_unique<TriangulatedSurface>(std::move(placed.mesh), placed.where);
            }();
        else
            entry.error("type", "'stl' is a 3D shape; this case is " + std::to_string(D) + "D");
    } else {
        entry.error("type", "no shape '" + type + "'");
    }
    shape->where = entry.where();
    shape->type = type;
    return shape;
}

template class Shape<1>;
template class Shape<2>;
template class Shape<3>;
template std::unique_ptr<Shape<1>> makeShape<1>(const Dictionary&, const std::filesystem::path&);
template std::unique_ptr<Shape<2>> makeShape<2>(const Dictionary&, const std::filesystem::path&);
template std::unique_ptr<Shape<3>> makeShape<3>(const Dictionary&, const std::filesystem::path&);

}  // namespace sph
