// Adami et al. 2012 wall pressure: below a fluid with p = rho0 g (H - y) the extrapolated wall
// pressure continues the hydrostatic line exactly (rho constant), including a wall
// acceleration; a wall particle out of reach of the fluid takes the background pressure.

#include "../physics/LatticeFluid.hpp"
#include "boundaries/AdamiWall.hpp"

#include <gtest/gtest.h>

using namespace sph;

TEST(adamiWall, extrapolatesTheHydrostaticPressure) {
    test::LatticeFluid L(40, 0.01, 1.3, CubicSpline::support);
    const Real g = 9.81, H = 0.4;
    for (std::size_t i = 0; i < L.set.size(); ++i) L.set.field("pressure").values[i] = L.rho0 * g * (H - L.x(i).y());
    // three wall layers below the fluid, and one particle far below
    std::vector<Real> x, rho, p;
    for (int layer = 0; layer < 3; ++layer)
        for (int j = 0; j < 40; ++j) x.insert(x.end(), {(j + 0.5) * L.dx, -(layer + 0.5) * L.dx});
    const std::size_t n = x.size() / 2;
    rho.assign(n, 0);
    p.assign(n, 0);
    std::vector<Real> wallVelocity(2 * n, 0), viscous(2 * n, 0);
    CellList<2> wallCells;
    ASSERT_EQ(wallCells.build(L.grid, x.data(), n), -1);
    std::vector<Real> sorted(x.size());
    for (std::size_t k = 0; k < n; ++k)
        for (int d = 0; d < 2; ++d) sorted[2 * k + d] = x[2 * wallCells.order()[k] + d];
    EquationOfState eos;
    eos.rho0 = L.rho0;
    eos.c0 = 20;
    const FluidArrays<2> fluid = L.input().fluid;
    auto extrapolate = [&](Real wallAcceleration) {
        SolidArrays<2> wall{
            sorted.data(), wallVelocity.data(), rho.data(), p.data(), viscous.data(), n, Vec<2>(0, wallAcceleration)};
        extrapolateWallPressure<2, CubicSpline>(L.grid, L.cells.start(), fluid, wallCells.cellOfParticle(), wall,
                                                Vec<2>(0, -g), L.h, eos);
        return p;
    };
    const std::vector<Real> still = extrapolate(0), up3 = extrapolate(3), up6 = extrapolate(6);
    int checked = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const Real y = sorted[2 * k + 1];
        if (sorted[2 * k] < 0.05 || sorted[2 * k] > 0.35) continue;  // away from the ends of the wall
        if (y < -0.02) {  // the third layer, 0.03 m from the nearest fluid: beyond the 0.026 m support
            EXPECT_EQ(still[k], eos.backgroundPressure);
            continue;
        }
        EXPECT_NEAR(still[k], L.rho0 * g * (H - y), 1e-9 * L.rho0 * g * H) << "y = " << y;
        // an upward wall acceleration a adds rho0 a (mean fluid height - y_w) > 0, linear in a
        EXPECT_GT(up3[k] - still[k], L.rho0 * 3 * 0.5 * L.dx);
        EXPECT_NEAR(up6[k] - still[k], 2 * (up3[k] - still[k]), 1e-9 * L.rho0 * g * H);
        ++checked;
    }
    EXPECT_EQ(checked, 2 * 30);
    extrapolate(0);
    for (std::size_t k = 0; k < n; ++k) EXPECT_NEAR(eos.pressure(rho[k]), p[k], 1e-6 * L.rho0 * g * H);
    // a fluid in tension, p = -rho0 g (H - y) (gravity up): the walls would continue the line
    // below -rho0 g H; with that as the liquid's floor (cavitation) they stop at it
    for (std::size_t i = 0; i < L.set.size(); ++i) L.set.field("pressure").values[i] = -L.rho0 * g * (H - L.x(i).y());
    eos.minimumPressure = -L.rho0 * g * H;
    {
        SolidArrays<2> wall{sorted.data(), wallVelocity.data(), rho.data(), p.data(), viscous.data(), n};
        extrapolateWallPressure<2, CubicSpline>(L.grid, L.cells.start(), fluid, wallCells.cellOfParticle(), wall,
                                                Vec<2>(0, g), L.h, eos);
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (sorted[2 * k] < 0.05 || sorted[2 * k] > 0.35 || sorted[2 * k + 1] < -0.02) continue;
        EXPECT_EQ(p[k], eos.minimumPressure);
        EXPECT_NEAR(rho[k], eos.minimumDensity(), 1e-12 * L.rho0);
    }
    eos.minimumPressure = -HUGE_VAL;
    for (std::size_t i = 0; i < L.set.size(); ++i) L.set.field("pressure").values[i] = L.rho0 * g * (H - L.x(i).y());
    // no-slip: a fluid sliding at (1, 0) over a wall at rest is mirrored to (-1, 0) for the
    // viscous terms; a wall particle out of the fluid's reach keeps the wall's velocity
    for (std::size_t i = 0; i < L.set.size(); ++i) L.set.vectors<2>(fields::velocity)[i] = Vec<2>(1, 0);
    extrapolate(0);
    for (std::size_t k = 0; k < n; ++k) {
        const bool reached = sorted[2 * k + 1] > -0.02;
        EXPECT_NEAR(viscous[2 * k], reached ? -1.0 : 0.0, 1e-12);
        EXPECT_NEAR(viscous[2 * k + 1], 0.0, 1e-12);
    }
}
