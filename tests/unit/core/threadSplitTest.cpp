#include "core/ThreadSplit.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <vector>

using namespace sph;

namespace {

// every item run once, by some thread of the team, over several runs
void visitsEachItemOnce(std::size_t n, int team) {
    ThreadSplit split;
    for (int run = 0; run < 3; ++run) {
        std::vector<int> visits(n, 0);
#pragma omp parallel num_threads(team)
        split.forEach(n, [&](std::size_t i) { ++visits[i]; });
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(visits[i], 1) << "item " << i << ", n " << n << ", run " << run;
        const std::vector<std::size_t> first = split.firstItems();
        ASSERT_EQ(first.front(), 0u);
        ASSERT_EQ(first.back(), n);
    }
}

void spin(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {}
}

}  // namespace

TEST(threadSplit, runsEveryItemOnce) {
    for (int team : {1, 2, 3})
        for (std::size_t n : {0, 1, 63, 64, 65, 1000, 4097}) visitsEachItemOnce(n, team);
}

TEST(threadSplit, givesTheCostlyItemsFewerToAThread) {
    // the first quarter of the items ten times as costly as the rest: once timed, the first
    // thread's range ends near 13/80 of the items (equal cost on each side), not at half (the
    // bounds are wide: a thread slowed by another program on its core looks costlier)
    const std::size_t n = 2048;
    ThreadSplit split;
    for (int run = 0; run < 4; ++run) {
#pragma omp parallel num_threads(2)
        split.forEach(n, [&](std::size_t i) { spin(i < n / 4 ? 20e-6 : 2e-6); });
    }
    const std::size_t boundary = split.firstItems()[1];
    EXPECT_GT(boundary, n / 20);
    EXPECT_LT(boundary, n / 3);
}
