// The symmetry planes' mirror images: one image per plane a particle is near, and with two
// planes a third across both (the corner), each with its position, velocity and normal
// mirrored in the planes it is reflected in.

#include "boundaries/SymmetryPlaneBoundary.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace sph;

TEST(symmetryPlane, twoPlanesGiveThreeImagesInTheCorner) {
    const Real reach = 0.1;
    SymmetryPlaneBoundary<3> planes({{0, 0.0}, {1, 0.0}}, reach);
    ParticleSet fluid = ParticleSet::withStandardFields("fluid", SetKind::fluid, 3, 4);
    const Vec<3> x[4] = {{0.05, 0.05, 0.3}, {0.05, 0.5, 0.3}, {0.5, 0.02, 0.3}, {0.5, 0.5, 0.3}};
    for (int i = 0; i < 4; ++i) {
        fluid.vectors<3>(fields::position)[i] = x[i];
        fluid.vectors<3>(fields::velocity)[i] = Vec<3>(1, 2, 3);
        fluid.data(fields::density)[i] = 1000 + i;
    }
    const CellGrid<3> grid = CellGrid<3>::cover({Vec<3>::Constant(-1), Vec<3>::Constant(1)}, 0.2);
    const std::vector<std::vector<Real>> viscous;
    planes.build(grid, {&fluid, {}, &viscous, {}});
    const auto* image = planes.fluidImage();
    ASSERT_NE(image, nullptr);
    // particle 0 near both planes: 3 images; 1 near x = 0 only, 2 near y = 0 only; 3 near none
    std::map<std::size_t, int> count;
    for (std::size_t k = 0; k < image->of.size(); ++k) {
        const std::size_t i = image->of[k];
        ++count[i];
        const unsigned mask = image->mask[k];
        const Vec<3> expected(mask & 1u ? -x[i].x() : x[i].x(), mask & 2u ? -x[i].y() : x[i].y(), x[i].z());
        EXPECT_NEAR((Eigen::Map<const Vec<3>>(image->x.data() + 3 * k) - expected).norm(), 0, 1e-15);
        const Vec<3> v(mask & 1u ? -1 : 1, mask & 2u ? -2 : 2, 3);
        EXPECT_EQ(Eigen::Map<const Vec<3>>(image->v.data() + 3 * k), v);
        EXPECT_EQ(image->rho[k], 1000 + i);
    }
    EXPECT_EQ(count[0], 3);
    EXPECT_EQ(count[1], 1);
    EXPECT_EQ(count[2], 1);
    EXPECT_EQ(count.count(3), 0u);
    // a particle that crossed both planes comes back into the quarter, its velocity reversed there
    Real p[3] = {-0.01, -0.02, 0.3}, v[3] = {-1, -1, 0};
    EXPECT_TRUE(planes.reflect(p, v));
    EXPECT_DOUBLE_EQ(p[0], 0.01);
    EXPECT_DOUBLE_EQ(p[1], 0.02);
    EXPECT_EQ(v[0], 1);
    EXPECT_EQ(v[1], 1);
    EXPECT_EQ(planes.sign(3u, 0), -1);
    EXPECT_EQ(planes.sign(2u, 0), 1);
    EXPECT_THROW(SymmetryPlaneBoundary<3>({{0, 0.0}, {0, 1.0}}, reach), Error);  // two planes normal to x
}
