#include "core/Error.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

using namespace sph;

// keepOnly removes particles from every field alike and keeps the others in order
TEST(particleSet, keepOnlyRemovesFromEveryFieldInOrder) {
    ParticleSet set = ParticleSet::withStandardFields("fluid", SetKind::fluid, 2, 5);
    for (std::size_t i = 0; i < 5; ++i) {
        set.vec<2>("position", i) = Vec<2>(i, 10.0 * i);
        set.field("mass").values[i] = 100.0 + i;
    }
    set.keepOnly({1, 0, 1, 0, 1});
    ASSERT_EQ(set.size(), 3u);
    for (const auto& f : set.fields()) EXPECT_EQ(f.values.size(), 3u * f.components) << f.name;
    const double expected[] = {0, 2, 4};
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(set.vec<2>("position", k), Vec<2>(expected[k], 10.0 * expected[k]));
        EXPECT_EQ(set.field("mass").values[k], 100.0 + expected[k]);
    }
    EXPECT_THROW(set.keepOnly({1, 1}), Error);  // one flag per particle
}
