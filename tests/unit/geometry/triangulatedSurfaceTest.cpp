// Closed triangle meshes (STL and PLY): the files read back, the mesh checks (open,
// non-manifold, inconsistent, inside out) with their counts, and the signed distance against
// closed-form shapes at points near faces, edges and vertices, a sharp keel included; the
// built-in prismatic wedge against its mesh.

#include "../TempCase.hpp"
#include "core/Error.hpp"
#include "geometry/Box.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/Polygon.hpp"
#include "geometry/Prism.hpp"
#include "geometry/Shape.hpp"
#include "geometry/TriangulatedSurface.hpp"
#include "io/SurfaceFile.hpp"

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

using namespace sph;
using sph::test::TempCase;
using testing::HasSubstr;

namespace {

//- The axis-aligned box [lo, hi] as 12 triangles facing out
TriangleMesh boxMesh(const Vec<3>& lo, const Vec<3>& hi) {
    TriangleMesh m;
    for (int k = 0; k < 8; ++k)
        m.points.push_back(Vec<3>(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()));
    // each face as two triangles, counterclockwise seen from outside
    const long quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

//- A 2D polygon (counterclockwise) extruded along z over [0, length]: a prism
TriangleMesh prismMesh(const std::vector<Vec<2>>& polygon, Real length) {
    TriangleMesh m;
    const long n = static_cast<long>(polygon.size());
    for (Real z : {0.0, length})
        for (const Vec<2>& p : polygon) m.points.push_back(Vec<3>(p.x(), p.y(), z));
    for (long k = 1; k + 1 < n; ++k) {
        m.triangles.push_back({0, k + 1, k});  // the end at z = 0 faces -z
        m.triangles.push_back({n, n + k, n + k + 1});  // the end at z = length faces +z
    }
    for (long k = 0; k < n; ++k) {
        const long a = k, b = (k + 1) % n;
        m.triangles.push_back({a, b, n + b});
        m.triangles.push_back({a, n + b, n + a});
    }
    return m;
}

//- An icosphere: an icosahedron's faces split `levels` times, the points put on the sphere
TriangleMesh sphereMesh(const Vec<3>& centre, Real radius, int levels) {
    const Real t = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vec<3>> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                             {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<long, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                          {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                          {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                          {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (auto& q : p) q.normalize();
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<long, long>, long> middle;
        auto mid = [&](long a, long b) {
            const auto key = std::make_pair(std::min(a, b), std::max(a, b));
            if (auto it = middle.find(key); it != middle.end()) return it->second;
            p.push_back((p[a] + p[b]).normalized());
            return middle[key] = static_cast<long>(p.size()) - 1;
        };
        std::vector<std::array<long, 3>> g;
        for (const auto& q : f) {
            const long a = mid(q[0], q[1]), b = mid(q[1], q[2]), c = mid(q[2], q[0]);
            g.push_back({q[0], a, c});
            g.push_back({q[1], b, a});
            g.push_back({q[2], c, b});
            g.push_back({a, b, c});
        }
        f = g;
    }
    TriangleMesh m;
    for (const auto& q : p) m.points.push_back(centre + radius * q);
    m.triangles = f;
    return m;
}

void writeAsciiStl(const std::filesystem::path& file, const TriangleMesh& m) {
    std::ofstream out(file);
    out.precision(17);
    out << "solid test\n";
    for (const auto& t : m.triangles) {
        const Vec<3> n = (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).normalized();
        out << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
        for (long v : t)
            out << "   vertex " << m.points[v].x() << " " << m.points[v].y() << " " << m.points[v].z() << "\n";
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid test\n";
}

void writeBinaryStl(const std::filesystem::path& file, const TriangleMesh& m) {
    std::ofstream out(file, std::ios::binary);
    const std::string header(80, ' ');
    out.write(header.data(), 80);
    const std::uint32_t n = static_cast<std::uint32_t>(m.triangles.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : m.triangles) {
        float values[12] = {0, 0, 0};
        for (int k = 0; k < 3; ++k)
            for (int d = 0; d < 3; ++d) values[3 + 3 * k + d] = static_cast<float>(m.points[t[k]][d]);
        out.write(reinterpret_cast<const char*>(values), sizeof(values));
        const std::uint16_t attribute = 0;
        out.write(reinterpret_cast<const char*>(&attribute), 2);
    }
}

std::string failure(const TriangleMesh& m) {
    try {
        TriangulatedSurface surface(m, "hull.stl");
    } catch (const Error& e) { return e.what(); }
    return "";
}

}  // namespace

// the box's mesh has the box's signed distance everywhere: in faces, along edges, at corners
TEST(triangulatedSurface, cubeMatchesTheBoxAtFacesEdgesAndCorners) {
    const Vec<3> lo(0, 0, 0), hi(1, 2, 0.5);
    const TriangulatedSurface mesh(boxMesh(lo, hi), "cube");
    const Box<3> box(lo, hi);
    EXPECT_NEAR(mesh.volume(), 1.0, 1e-14);
    EXPECT_NEAR((mesh.centroid() - Vec<3>(0.5, 1, 0.25)).norm(), 0, 1e-14);
    std::mt19937 rng(3);
    std::uniform_real_distribution<Real> u(-0.3, 1.3);
    int outside = 0, inside = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec<3> p(u(rng), 2 * u(rng), 0.5 * u(rng));
        const Real d = box.signedDistance(p);
        EXPECT_NEAR(mesh.signedDistance(p), d, 1e-12) << p.transpose();
        (d > 0 ? outside : inside)++;
    }
    EXPECT_GT(inside, 500);
    EXPECT_GT(outside, 500);
    // on the diagonals out of corners and edges, and just inside them
    EXPECT_NEAR(mesh.signedDistance(Vec<3>(-0.1, -0.1, -0.1)), std::sqrt(0.03), 1e-12);
    EXPECT_NEAR(mesh.signedDistance(Vec<3>(1.1, 1.0, 0.6)), std::sqrt(0.02), 1e-12);
    EXPECT_NEAR(mesh.signedDistance(Vec<3>(1e-6, 1e-6, 1e-6)), -1e-6, 1e-15);
}

// a thin-edged wedge (10 deg deadrise, a 160 deg keel) extruded: near the keel and the chines
// the mesh's distance and sign are the 2D wedge's in the mid-length plane
TEST(triangulatedSurface, sharpKeelPrismMatchesTheWedge) {
    const std::vector<Vec<2>> section = wedgeVertices(Vec<2>(0, 0), 0.6, 10);
    const Polygon wedge(section);
    const TriangulatedSurface prism(prismMesh(section, 2.0), "wedge");
    EXPECT_NEAR(prism.volume(), 2.0 * wedge.volume(), 1e-12);
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> ux(-0.35, 0.35), uy(-0.02, 0.08);
    for (int k = 0; k < 4000; ++k) {
        const Vec<2> q(ux(rng), uy(rng));  // a band around the bottom: keel, faces, chines
        EXPECT_NEAR(prism.signedDistance(Vec<3>(q.x(), q.y(), 1.0)), wedge.signedDistance(q), 1e-12) << q.transpose();
    }
    // just below and just above the keel line
    EXPECT_GT(prism.signedDistance(Vec<3>(0, -1e-4, 1.0)), 0);
    EXPECT_LT(prism.signedDistance(Vec<3>(0, 1e-4, 1.0)), 0);
    EXPECT_GT(prism.signedDistance(Vec<3>(1e-3, 1e-4, 1.0)), 0);  // beside the keel, under the face
}

// an icosphere: the sign right through the thin shell between the mesh and its sphere, the
// distance within the mesh's departure from the sphere, the volume converging on 4/3 pi R^3
TEST(triangulatedSurface, icosphereApproachesTheSphere) {
    const Vec<3> c(0.1, -0.2, 0.3);
    const Real R = 0.5;
    const TriangleMesh m = sphereMesh(c, R, 4);
    const TriangulatedSurface sphere(m, "sphere");
    Real gap = 0;  // the mesh's largest departure inside the sphere: at face centres
    for (const auto& t : m.triangles)
        gap = std::max(gap, R - ((m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3 - c).norm());
    EXPECT_NEAR(sphere.volume(), 4.0 / 3.0 * M_PI * R * R * R, 3 * 4 * M_PI * R * R * gap);
    EXPECT_NEAR((sphere.centroid() - c).norm(), 0, 1e-12);
    std::mt19937 rng(11);
    std::normal_distribution<Real> g;
    for (int k = 0; k < 2000; ++k) {
        const Vec<3> direction = Vec<3>(g(rng), g(rng), g(rng)).normalized();
        for (Real r : {0.5 * R, R - 2 * gap, R + 1e-3, 1.5 * R}) {
            const Real d = sphere.signedDistance(c + r * direction);
            EXPECT_NEAR(d, r - R, gap + 1e-12) << r;
            EXPECT_EQ(d < 0, r < R) << r;
        }
    }
}

// ASCII and binary STL and PLY read back as the mesh written (corners merged)
TEST(triangulatedSurface, stlAsciiBinaryAndPlyReadBack) {
    const TempCase c(std::map<std::string, std::string>{});
    const TriangleMesh box = boxMesh(Vec<3>(0, 0, 0), Vec<3>(1, 0.5, 0.25));
    writeAsciiStl(c.root() / "ascii.stl", box);
    writeBinaryStl(c.root() / "binary.STL", box);
    {
        std::ofstream ply(c.root() / "box.ply");
        ply << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
               "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
        for (const Vec<3>& p : box.points) ply << p.x() << " " << p.y() << " " << p.z() << "\n";
        for (int q = 0; q < 6; ++q) {  // the quads again, from the triangle pairs
            const auto &a = box.triangles[2 * q], &b = box.triangles[2 * q + 1];
            ply << "4 " << a[0] << " " << a[1] << " " << a[2] << " " << b[2] << "\n";
        }
    }
    for (const char* name : {"ascii.stl", "binary.STL", "box.ply"}) {
        const TriangleMesh m = readSurfaceFile(c.root() / name);
        EXPECT_EQ(m.points.size(), 8u) << name;
        EXPECT_EQ(m.triangles.size(), 12u) << name;
        const TriangulatedSurface s(m, name);
        EXPECT_NEAR(s.volume(), 0.125, 1e-7) << name;
        EXPECT_NEAR(s.signedDistance(Vec<3>(0.5, 0.25, 0.125)), -0.125, 1e-7) << name;
    }
    EXPECT_THAT([&] { readSurfaceFile(c.root() / "missing.stl"); },
                testing::ThrowsMessage<Error>(HasSubstr("missing.stl: no such file")));
    c.write("hull.obj", "v 0 0 0\n");
    EXPECT_THAT([&] { readSurfaceFile(c.root() / "hull.obj"); },
                testing::ThrowsMessage<Error>(HasSubstr("expected a surface mesh in an .stl or .ply file")));
    c.write("empty.stl", "solid empty\nendsolid empty\n");
    EXPECT_THROW(readSurfaceFile(c.root() / "empty.stl"), Error);
}

// a hole, a doubled face, a flipped face and an inside-out mesh are refused with their counts
TEST(triangulatedSurface, badMeshesAreRefusedWithTheCountOfBadEdges) {
    const TriangleMesh box = boxMesh(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1));
    TriangleMesh open = box;
    open.triangles.pop_back();
    EXPECT_THAT(failure(open),
                HasSubstr("hull.stl: the surface is not closed: 3 edges with a triangle on one side only"));
    TriangleMesh doubled = box;
    doubled.triangles.push_back(box.triangles[0]);
    EXPECT_THAT(failure(doubled), HasSubstr("not manifold: 3 edges shared by more than two triangles"));
    TriangleMesh flipped = box;
    std::swap(flipped.triangles[4][1], flipped.triangles[4][2]);
    EXPECT_THAT(failure(flipped), HasSubstr("orientation is inconsistent: 3 edges"));
    TriangleMesh inverted = box;
    for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
    EXPECT_THAT(failure(inverted), HasSubstr("inside out"));
    EXPECT_EQ(failure(box), "");
}

// scale, turn, then move: the volume scales by s^3, the centroid follows; a negative scale
// mirrors the mesh and keeps it facing out
TEST(triangulatedSurface, transformScalesTurnsAndMoves) {
    TriangleMesh m = boxMesh(Vec<3>(0, 0, 0), Vec<3>(2, 1, 1));
    transformMesh(m, 0.5, Vec<3>(0, 0, 90), Vec<3>(1, 2, 3));
    const TriangulatedSurface s(m, "turned");
    EXPECT_NEAR(s.volume(), 0.25, 1e-14);
    EXPECT_NEAR((s.centroid() - Vec<3>(1 - 0.25, 2 + 0.5, 3 + 0.25)).norm(), 0, 1e-14);  // x -> y, y -> -x
    TriangleMesh mirrored = boxMesh(Vec<3>(0, 0, 0), Vec<3>(2, 1, 1));
    transformMesh(mirrored, -1, Vec<3>::Zero(), Vec<3>::Zero());
    EXPECT_NEAR(TriangulatedSurface(mirrored, "mirrored").volume(), 2, 1e-14);
}

// Thin parts: a plate 1 cm thick is thin at 2 cm from its two large faces (and only at 2 cm);
// a 30 deg wedge prism only in the strips along its chines, as wide as the face over which
// the solid is thinner (T / tan 30 deg on the bottom and on the deck); a sphere nowhere
TEST(triangulatedSurface, thinPartsAreFoundWhereTheSolidIsThinnerThanAsked) {
    const TriangulatedSurface plate(boxMesh(Vec<3>(0, 0, 0), Vec<3>(1, 1, 0.01)), "plate.stl");
    const auto thin = plate.thinness(0.02);
    EXPECT_NEAR(thin.areaShare, 2.0 / 2.04, 1e-9);
    EXPECT_NEAR(thin.thinnest, 0.01, 1e-9);
    EXPECT_THAT(plate.thinParts(0.02), HasSubstr("plate.stl: 98.0% of the surface"));
    EXPECT_EQ(plate.thinness(0.005).areaShare, 0);
    EXPECT_EQ(plate.thinParts(0.005), "");

    const Real T = 0.02, length = 2, beta = M_PI / 6, half = 0.3;
    const TriangulatedSurface wedge(prismMesh(wedgeVertices(Vec<2>(0, 0), 2 * half, 30), length), "wedge");
    const Real area = 2 * length * half / std::cos(beta) + length * 2 * half + 2 * half * half * std::tan(beta);
    const Real strips = 2 * 2 * (T / std::tan(beta)) * length;
    const auto w = wedge.thinness(T);
    EXPECT_NEAR(w.areaShare, strips / area, 0.02 * strips / area);
    EXPECT_LT(w.thinnest, 0.1 * T);
    EXPECT_NEAR(std::abs(w.where.x()), half, T / std::tan(beta));
    EXPECT_NEAR(w.where.y(), half * std::tan(beta), T);

    const TriangulatedSurface sphere(sphereMesh(Vec<3>(0, 0, 0), 0.5, 3), "sphere");
    EXPECT_EQ(sphere.thinness(0.1).areaShare, 0);
}

// the built-in 3D wedge (a prism along y, Prism.hpp) against the mesh of the same prism, whose
// distance is exact for a polyhedron: the faces, the keel line, the chines and the flat ends
TEST(triangulatedSurface, builtInPrismaticWedgeMatchesItsMesh) {
    const Vec<3> keel(0.1, 0.5, 0.2);
    const Real length = 2.0;
    const Prism wedge(keel, 0.6, 10, length);
    // the mesh: the section in its own (x, y) extruded along z from 0; a prism point (x, y, z)
    // is the mesh's (x, z, y - (keel y - length / 2))
    const TriangulatedSurface mesh(prismMesh(wedgeVertices(Vec<2>(keel.x(), keel.z()), 0.6, 10), length), "wedge");
    EXPECT_NEAR(wedge.volume(), mesh.volume(), 1e-12);
    const BoundBox<3> b = wedge.bounds();
    EXPECT_NEAR(b.min.y(), -0.5, 1e-15);
    EXPECT_NEAR(b.max.y(), 1.5, 1e-15);
    EXPECT_NEAR(b.min.z(), 0.2, 1e-15);
    std::mt19937 rng(3);
    std::uniform_real_distribution<Real> ux(-0.3, 0.5), uy(-0.7, 1.7), uz(0.15, 0.3);
    for (int k = 0; k < 6000; ++k) {
        const Vec<3> p(ux(rng), uy(rng), uz(rng));  // around the bottom and both ends
        EXPECT_NEAR(wedge.signedDistance(p), mesh.signedDistance(Vec<3>(p.x(), p.z(), p.y() + 0.5)), 1e-12)
            << p.transpose();
    }
    EXPECT_LT(wedge.signedDistance(Vec<3>(0.1, 1.49, 0.21)), 0);  // inside, near an end
    EXPECT_GT(wedge.signedDistance(Vec<3>(0.1, 1.51, 0.21)), 0);  // past it
}

// the wedge entry: a prism in 3D with its length, a section in 2D without one
TEST(triangulatedSurface, wedgeEntryNeedsItsLengthIn3DOnly) {
    auto shape = [](const std::string& dimension, const std::string& wedge) {
        const std::string text = "dimension: " + dimension + "\ndx: 0.05\nfluid:\n  - shape: {type: box, min: [0, 0" +
                                 (dimension == "3" ? ", 0" : "") + "], max: [1, 1" + (dimension == "3" ? ", 1" : "") +
                                 "]}\nbodies:\n  - name: w\n    shape: " + wedge + "\n";
        return Dictionary::parse(text, "sphGenerateDict", "case/system/sphGenerateDict")
            .list("bodies")[0]
            .subDict("shape");
    };
    const auto prism = makeShape<3>(shape("3",
                                          "{type: wedge, keel: [0.1, 0.5, 0.2], breadth: 0.6, deadrise: 10, "
                                          "length: 2}"));
    EXPECT_NEAR(prism->volume(), Prism(Vec<3>(0.1, 0.5, 0.2), 0.6, 10, 2).volume(), 1e-15);
    try {
        makeShape<3>(shape("3", "{type: wedge, keel: [0.1, 0.5, 0.2], breadth: 0.6, deadrise: 10}"));
        ADD_FAILURE() << "a 3D wedge without its length was accepted";
    } catch (const Error& e) { EXPECT_THAT(e.what(), HasSubstr("length")); }
    try {
        makeShape<2>(shape("2", "{type: wedge, keel: [0.1, 0.2], breadth: 0.6, deadrise: 10, length: 2}"));
        ADD_FAILURE() << "a 2D wedge with a length was accepted";
    } catch (const Error& e) { EXPECT_THAT(e.what(), HasSubstr("length")); }
}
