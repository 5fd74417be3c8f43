// Shapes: signed distance, volume, centroid and normals against closed-form values.

#include "geometry/Box.hpp"
#include "geometry/Circle.hpp"
#include "geometry/Cone.hpp"
#include "geometry/Polygon.hpp"

#include <gtest/gtest.h>

using namespace sph;

TEST(shape, boxSignedDistanceAndNormal) {
    const Box<2> box(Vec<2>(0, 0), Vec<2>(2, 1));
    EXPECT_DOUBLE_EQ(box.signedDistance(Vec<2>(1, 0.5)), -0.5);
    EXPECT_DOUBLE_EQ(box.signedDistance(Vec<2>(3, 0.5)), 1.0);
    EXPECT_NEAR(box.signedDistance(Vec<2>(3, 2)), std::sqrt(2.0), 1e-15);
    EXPECT_DOUBLE_EQ(box.volume(), 2.0);
    EXPECT_DOUBLE_EQ(box.featureSize(), 1.0);
    EXPECT_NEAR((box.outwardNormal(Vec<2>(1, -0.3)) - Vec<2>(0, -1)).norm(), 0, 1e-6);
    EXPECT_NEAR((box.outwardNormal(Vec<2>(-0.2, 0.5)) - Vec<2>(-1, 0)).norm(), 0, 1e-6);
    EXPECT_NEAR((box.outwardNormal(Vec<2>(2.1, 1.1)) - Vec<2>(1, 1).normalized()).norm(), 0, 1e-6);
    const Box<3> cube(Vec<3>::Zero(), Vec<3>::Constant(2));
    EXPECT_DOUBLE_EQ(cube.volume(), 8.0);
}

TEST(shape, circleAndSphere) {
    const Circle<2> c(Vec<2>(1, 1), 0.5);
    EXPECT_DOUBLE_EQ(c.signedDistance(Vec<2>(1, 1)), -0.5);
    EXPECT_NEAR(c.volume(), M_PI * 0.25, 1e-15);
    EXPECT_NEAR((c.outwardNormal(Vec<2>(1.3, 1.4)) - Vec<2>(0.6, 0.8)).norm(), 0, 1e-6);
    EXPECT_NEAR(Circle<3>(Vec<3>::Zero(), 1).volume(), 4.0 / 3.0 * M_PI, 1e-14);
    EXPECT_DOUBLE_EQ(Circle<1>(Vec<1>(0), 1).volume(), 2.0);
}

TEST(shape, polygonInsideAreaCentroid) {
    // an L-shape of area 3, centroid (5/6, 5/6)
    const Polygon l({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
    EXPECT_NEAR(l.volume(), 3.0, 1e-15);
    EXPECT_NEAR((l.centroid() - Vec<2>(5.0 / 6.0, 5.0 / 6.0)).norm(), 0, 1e-14);
    EXPECT_TRUE(l.inside(Vec<2>(0.5, 1.5)));
    EXPECT_FALSE(l.inside(Vec<2>(1.5, 1.5)));
    EXPECT_NEAR(l.signedDistance(Vec<2>(1.5, 1.5)), 0.5, 1e-15);
    EXPECT_NEAR(l.signedDistance(Vec<2>(0.5, 0.25)), -0.25, 1e-15);
    // the same polygon clockwise
    const Polygon cw({{0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}, {0, 0}});
    EXPECT_NEAR(cw.volume(), 3.0, 1e-15);
    EXPECT_NEAR(cw.signedDistance(Vec<2>(0.5, 0.25)), -0.25, 1e-15);
}

TEST(shape, wedgeGeometry) {
    const double beta = 30, B = 0.6;
    const Polygon wedge(wedgeVertices(Vec<2>(0, 0), B, beta));
    const double height = 0.3 * std::tan(M_PI / 6);
    EXPECT_NEAR(wedge.volume(), 0.5 * B * height, 1e-15);
    EXPECT_NEAR(wedge.bounds().max.y(), height, 1e-15);
    // the normal of the right face points down and out at the deadrise angle
    const Vec<2> onFace(0.15, 0.15 * std::tan(M_PI / 6));
    EXPECT_NEAR(
        (wedge.outwardNormal(onFace + Vec<2>(0, -1e-4)) - Vec<2>(std::sin(M_PI / 6), -std::cos(M_PI / 6))).norm(), 0,
        1e-6);
}

TEST(shape, selfIntersectingPolygonIsDetected) {
    EXPECT_TRUE(Polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).selfIntersecting());  // a bow tie
    EXPECT_FALSE(Polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).selfIntersecting());
    EXPECT_FALSE(Polygon(wedgeVertices(Vec<2>(0, 0), 1, 20)).selfIntersecting());
}

// the 3D sphere's and cone's conforming layers: on the surface depth inside, about dx apart
// (the sphere's area over dx^2 within 10%), and mirror-symmetric in the planes x = x0, y = y0
TEST(shape, sphereAndConeLayersAreSymmetricSurfacesOfRevolution) {
    const Real dx = 0.01, depth = 0.5 * dx;
    const Circle<3> sphere(Vec<3>(0.2, -0.1, 0.3), 0.1);
    const Cone cone(Vec<3>(0.2, -0.1, 0.0), 30, 0.1);
    for (const Shape<3>* shape : {static_cast<const Shape<3>*>(&sphere), static_cast<const Shape<3>*>(&cone)}) {
        const std::vector<Vec<3>> points = shape->innerCurve(depth, dx);
        ASSERT_FALSE(points.empty());
        auto has = [&](const Vec<3>& q) {
            for (const Vec<3>& p : points)
                if ((p - q).norm() < 1e-12) return true;
            return false;
        };
        Real closest = HUGE_VAL;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Vec<3>& p = points[i];
            EXPECT_NEAR(shape->signedDistance(p), -depth, 1e-9);
            EXPECT_TRUE(has(Vec<3>(0.4 - p.x(), p.y(), p.z())));  // mirrored in x = 0.2
            EXPECT_TRUE(has(Vec<3>(p.x(), -0.2 - p.y(), p.z())));  // mirrored in y = -0.1
            for (std::size_t j = 0; j < i; ++j) closest = std::min(closest, (points[j] - p).norm());
        }
        EXPECT_GT(closest, 0.5 * dx);
    }
    const Real r = 0.1 - depth;
    EXPECT_NEAR(sphere.innerCurve(depth, dx).size() / (4 * M_PI * r * r / (dx * dx)), 1, 0.1);
}
