// The damping zone's layer: its weight rises as (1 - d/width)^2 from the inner edge to the
// damped walls, is 0 beside undamped sides (the free surface, a symmetry plane) and in the
// interior, and a step multiplies the velocity and the density's departure from the
// reference by exactly exp(-rate w dt).

#include "boundaries/DampingZone.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace sph;

TEST(dampingZone, weightRisesToTheDampedWallsOnly) {
    DampingZone<2> z;
    z.low = Vec<2>(0, 0), z.high = Vec<2>(2, 1);
    z.lowDamped = {false, true};  // x = 0 a symmetry plane, y = 0 the bottom
    z.highDamped = {true, false};  // x = 2 a wall, y = 1 the free surface
    z.width = 0.2;
    EXPECT_EQ(z.weight(Vec<2>(1, 0.5)), 0);  // interior
    EXPECT_EQ(z.weight(Vec<2>(0.01, 0.5)), 0);  // beside the symmetry plane
    EXPECT_EQ(z.weight(Vec<2>(1, 0.99)), 0);  // below the free surface
    EXPECT_DOUBLE_EQ(z.weight(Vec<2>(1, 0)), 1);  // on the bottom
    EXPECT_NEAR(z.weight(Vec<2>(1, 0.05)), 0.5625, 1e-12);  // (1 - 0.25)^2
    EXPECT_NEAR(z.weight(Vec<2>(1.9, 0.5)), 0.25, 1e-12);  // (1 - 0.5)^2 from x = 2
    EXPECT_NEAR(z.weight(Vec<2>(1.95, 0.1)), 0.5625, 1e-12);  // the nearer wall counts
    EXPECT_EQ(z.weight(Vec<2>(1, 0.2)), 0);  // the inner edge
}

TEST(dampingZone, aStepDecaysVelocityAndDensityDepartureExactly) {
    DampingZone<2> z;
    z.low = Vec<2>(0, 0), z.high = Vec<2>(1, 1);
    z.lowDamped = {true, true}, z.highDamped = {true, true};
    z.width = 0.2, z.rate = 1000;
    std::vector<Real> x{0.5, 0.05, 0.5, 0.5}, v{1, -2, 3, 4}, rho{1010, 1010};
    const Real dt = 1e-4;
    z.apply(dt, 2, x.data(), v.data(), rho.data(), [](const auto&) { return Real(1000); });
    const Real f = std::exp(-1000 * 0.5625 * dt);
    EXPECT_DOUBLE_EQ(v[0], f);
    EXPECT_DOUBLE_EQ(v[1], -2 * f);
    EXPECT_DOUBLE_EQ(rho[0], 1000 + 10 * f);
    EXPECT_EQ(v[2], 3);  // the interior particle is untouched
    EXPECT_EQ(rho[1], 1010);
}
