#include "core/Error.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>

using namespace sph;

// keepOnly removes particles from every field alike and keeps the others in order
TEST(particleSet, keepOnlyRemovesFromEveryFieldInOrder) {
    ParticleSet set = ParticleSet::withStandardFields("fluid", SetKind::fluid, 2, 5);
    for (std::size_t i = 0; i < 5; ++i) {
        set.vectors<2>(fields::position)[i] = Vec<2>(i, 10.0 * i);
        set.field("mass").values[i] = 100.0 + i;
    }
    set.keepOnly({1, 0, 1, 0, 1});
    ASSERT_EQ(set.size(), 3u);
    for (const auto& f : set.fields()) EXPECT_EQ(f.values.size(), 3u * f.components) << f.name;
    const double expected[] = {0, 2, 4};
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(set.vectors<2>(fields::position)[k], Vec<2>(expected[k], 10.0 * expected[k]));
        EXPECT_EQ(set.field("mass").values[k], 100.0 + expected[k]);
    }
    EXPECT_THROW(set.keepOnly({1, 1}), Error);  // one flag per particle
}

// the solver's fields are looked up with their shape checked, and attributes with their length
TEST(particleSet, fieldShapesAndAttributeLengthsAreChecked) {
    ParticleSet set = ParticleSet::withStandardFields("body", SetKind::body, 3, 2);
    EXPECT_EQ(set.vectors<3>(fields::normal).size, 2u);
    EXPECT_THROW(set.vectors<2>(fields::position), Error);  // a 3D set asked for 2D points
    EXPECT_THROW(set.vectors<3>(fields::density), Error);  // a scalar asked for as vectors
    EXPECT_THROW(set.data(fields::acceleration), Error);  // not registered
    set.addField("acceleration", "m/s^2", 1);  // registered with the wrong shape
    EXPECT_THROW(set.data(fields::acceleration), Error);

    set.setAttribute(attributes::referencePoint, {1, 2, 3});
    EXPECT_EQ(set.vectorAttribute<3>(attributes::referencePoint), Vec<3>(1, 2, 3));
    EXPECT_THROW(set.setAttribute(attributes::referencePoint, {1, 2}), Error);
    set.setAttribute(attributes::orientation, {1, 0, 0, 0});  // a quaternion in 3D
    EXPECT_THROW(set.setAttribute(attributes::orientation, {0}), Error);
    set.setAttribute(attributes::periodicAxes, {0, 2});
    EXPECT_THROW(set.setAttribute(attributes::periodicAxes, {0, 1, 2, 0}), Error);
    EXPECT_THROW(set.attribute(attributes::centreOfMass), Error);  // not set
    EXPECT_THROW(set.setAttribute("centreOfMas", {1, 2, 3}, "0/body.vtp"), Error);  // unknown name
}
