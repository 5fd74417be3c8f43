#pragma once
// The golden tests' comparison: the same names as the stored file, none empty, each value
// within 1e-12 of the largest magnitude of its list (round-off of a different compiler or
// machine; a changed term moves results by far more).

#include "GoldenFile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sph::golden {

inline void expectMatchesStored(const std::string& name, const Outputs& values) {
    const Outputs stored = read(name);
    ASSERT_FALSE(values.empty()) << "nothing computed to compare with " << path(name);
    ASSERT_EQ(stored.size(), values.size()) << path(name) << " holds other outputs: regenerate it (updateGolden)";
    for (const auto& [key, v] : values) {
        const auto found = stored.find(key);
        ASSERT_NE(found, stored.end()) << key << " is not in " << path(name);
        const std::vector<Real>& s = found->second;
        ASSERT_FALSE(v.empty()) << key << ": an empty output compares with nothing";
        ASSERT_EQ(s.size(), v.size()) << key;
        Real scale = 0;
        for (const Real x : s) scale = std::max(scale, std::fabs(x));
        ASSERT_GT(scale, 0) << key << ": all zero in " << path(name);
        for (std::size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v[i], s[i], 1e-12 * scale) << key << "[" << i << "]";
    }
}

}  // namespace sph::golden
