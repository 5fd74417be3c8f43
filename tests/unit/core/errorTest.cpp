#include "core/Error.hpp"

#include <gtest/gtest.h>

TEST(error, editDistanceAndClosestMatch) {
    EXPECT_EQ(sph::editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(sph::closestMatch("endTme", {"startTime", "endTime", "writeInterval"}), "endTime");
}
