// The linked-cell search finds exactly the pairs within the support that a brute-force
// search finds, for random particles, in 2D and 3D; so does its filter (compactWithin),
// which keeps them in the cells' order and writes nothing past its row when it overflows;
// so does its single-precision filter; a list built again, by one thread or several,
// matches one built afresh.

#include "core/Error.hpp"
#include "neighbours/CellList.hpp"
#include "neighbours/CompactWithin.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <set>

using namespace sph;

namespace {

// n random particles in the unit box, their cells (cellSize, reach; periodic along x) and
// their positions in cell order
template <int D>
struct RandomParticles {
    std::vector<Real> x, sorted;
    CellGrid<D> grid;
    CellList<D> cells;
    RandomParticles(std::size_t n, unsigned seed, Real cellSize, long reach, bool periodic) : x(n * D), sorted(n * D) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<Real> u(0, 1);
        for (auto& v : x) v = u(rng);
        std::array<bool, D> axes{};
        axes[0] = periodic;
        grid = CellGrid<D>::cover({Vec<D>::Zero(), Vec<D>::Ones()}, cellSize, reach, axes);
        EXPECT_EQ(cells.build(grid, x.data(), n), -1);
        for (std::size_t k = 0; k < n; ++k)
            for (int d = 0; d < D; ++d) sorted[k * D + d] = x[cells.order()[k] * D + d];
    }
};

template <int D>
void compareWithBruteForce(bool periodic = false) {
    const std::size_t n = 600;
    const Real radius = 0.11;
    const RandomParticles<D> p(n, 42, radius, 1, periodic);
    const auto& [x, sorted, grid, cells] = p;
    std::set<std::pair<Label, Label>> found, expected;
    for (std::size_t i = 0; i < n; ++i)
        forNeighbourRanges<D>(grid, cells.start(), cells.cellOfParticle()[i], [&](Label b, Label e) {
            for (Label j = b; j < e; ++j) {
                Vec<D> r;
                for (int d = 0; d < D; ++d) r[d] = sorted[i * D + d] - sorted[j * D + d];
                grid.minimumImage(r);
                if (r.squaredNorm() < radius * radius && j != static_cast<Label>(i))
                    found.insert({cells.order()[i], cells.order()[j]});
            }
        });
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            Real r2 = 0;
            for (int d = 0; d < D; ++d) {
                Real dr = x[i * D + d] - x[j * D + d];
                if (periodic && d == 0) dr -= std::round(dr);  // period 1
                r2 += dr * dr;
            }
            if (r2 < radius * radius && i != j) expected.insert({static_cast<Label>(i), static_cast<Label>(j)});
        }
    EXPECT_EQ(found, expected);
    EXPECT_GT(expected.size(), n);
    // the order is a counting sort: cells ascending, stable within a cell
    for (std::size_t k = 1; k < n; ++k) {
        EXPECT_LE(cells.cellOfParticle()[k - 1], cells.cellOfParticle()[k]);
        if (cells.cellOfParticle()[k - 1] == cells.cellOfParticle()[k])
            EXPECT_LT(cells.order()[k - 1], cells.order()[k]);
    }
}

}  // namespace

TEST(cellList, findsTheSamePairsAsBruteForce2D) { compareWithBruteForce<2>(); }
TEST(cellList, findsTheSamePairsAsBruteForce3D) { compareWithBruteForce<3>(); }
TEST(cellList, periodicAxisFindsPairsAcrossThePeriod) {
    compareWithBruteForce<2>(true);
    compareWithBruteForce<3>(true);
}

namespace {

// Each particle's row from compactWithin (half-radius cells, reach 2, as the solver's)
// against the candidates a plain loop over the same ranges accepts, in the same order; with
// room for only 3 neighbours the count is still right and the guard after the row untouched
template <int D, bool Periodic>
void compactMatchesPlainFilter() {
    const std::size_t n = 800;
    const Real radius = 0.1;
    const RandomParticles<D> p(n, 7, 0.5 * radius, 2, Periodic);
    const auto& [x, sorted, grid, cells] = p;
    const std::size_t capacity = 200, guard = 16;
    std::size_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        NeighbourRanges ranges;
        gatherNeighbourRanges<D>(grid, cells.start(), cells.cellOfParticle()[i], ranges);
        std::vector<std::int32_t> expected;
        for (int k = 0; k < ranges.count; ++k)
            for (Label j = ranges.begin(k); j < ranges.end(k); ++j) {
                Vec<D> r;
                for (int d = 0; d < D; ++d) r[d] = sorted[i * D + d] - sorted[j * D + d];
                grid.minimumImage(r);
                if (r.squaredNorm() < radius * radius && j != static_cast<Label>(i))
                    expected.push_back(static_cast<std::int32_t>(j) * 8 + 3);
            }
        std::vector<std::int32_t> row(capacity + guard, -7);
        const std::size_t count =
            compactWithin<D, Periodic>(grid, ranges, &sorted[i * D], sorted.data(), radius * radius,
                                       static_cast<Label>(i), 8, 3, row.data(), 2, capacity);
        ASSERT_EQ(count, 2 + expected.size()) << "particle " << i;
        EXPECT_EQ(std::vector<std::int32_t>(row.begin() + 2, row.begin() + 2 + expected.size()), expected);
        std::vector<std::int32_t> small(3 + guard, -7);
        EXPECT_EQ((compactWithin<D, Periodic>(grid, ranges, &sorted[i * D], sorted.data(), radius * radius,
                                              static_cast<Label>(i), 8, 3, small.data(), 0, 3)),
                  expected.size());
        for (std::size_t t = 3; t < small.size(); ++t) ASSERT_EQ(small[t], -7) << "written past the row";
        total += expected.size();
    }
    EXPECT_GT(total, 2 * n);  // (enough pairs to mean something)
}

// compactWithinSingle on single-precision positions, one array per axis, against a plain
// filter of the same positions
template <int D>
void compactSingleMatchesPlainFilter() {
    const std::size_t n = 500;
    const Real radius = 0.12;
    RandomParticles<D> p(n, 11, radius / 2, 2, false);
    std::vector<float> single(D * n);
    const float* axes[D];
    for (int d = 0; d < D; ++d) {
        for (std::size_t j = 0; j < n; ++j) single[d * n + j] = static_cast<float>(p.sorted[j * D + d]);
        axes[d] = single.data() + d * n;
    }
    const float radius2 = static_cast<float>(radius * radius);
    std::size_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        NeighbourRanges ranges;
        gatherNeighbourRanges<D>(p.grid, p.cells.start(), p.cells.cellOfParticle()[i], ranges);
        float xi[D];
        for (int d = 0; d < D; ++d) xi[d] = axes[d][i];
        std::vector<std::int32_t> expected;
        for (int k = 0; k < ranges.count; ++k)
            for (Label j = ranges.begin(k); j < ranges.end(k); ++j) {
                float r2 = 0;
                for (int d = 0; d < D; ++d) r2 += (xi[d] - axes[d][j]) * (xi[d] - axes[d][j]);
                if (r2 < radius2 && j != static_cast<Label>(i)) expected.push_back(static_cast<std::int32_t>(j));
            }
        std::vector<std::int32_t> row(200 + 16, -7);
        const std::size_t count =
            compactWithinSingle<D>(ranges, xi, axes, radius2, static_cast<Label>(i), row.data(), 2, 200);
        ASSERT_EQ(count, 2 + expected.size()) << "particle " << i;
        EXPECT_EQ(std::vector<std::int32_t>(row.begin() + 2, row.begin() + 2 + expected.size()), expected);
        std::vector<std::int32_t> small(3 + 16, -7);
        EXPECT_EQ(compactWithinSingle<D>(ranges, xi, axes, radius2, static_cast<Label>(i), small.data(), 0, 3),
                  expected.size());
        for (std::size_t t = 3; t < small.size(); ++t) ASSERT_EQ(small[t], -7) << "written past the row";
        total += expected.size();
    }
    EXPECT_GT(total, 2 * n);
}

}  // namespace

TEST(cellList, compactWithinSingleKeepsTheCandidatesInsideInOrder) {
    compactSingleMatchesPlainFilter<2>();
    compactSingleMatchesPlainFilter<3>();
}

TEST(cellList, compactWithinKeepsTheCandidatesInsideInOrder) {
    compactMatchesPlainFilter<2, false>();
    compactMatchesPlainFilter<3, false>();
    compactMatchesPlainFilter<2, true>();
    compactMatchesPlainFilter<3, true>();
}

namespace {

// a list built again (the threads sort it together, each counting its particles over its own
// span of cells) against one built from nothing (one thread sorts), for a team of `team`
void builtAgainMatchesFresh(int team) {
    // a build rewrites only the cells it or the last build occupies: particles gathered in a
    // corner, then spread out, moved to the far corner, fewer, and back, each time against a
    // list built from nothing (and a cell's start is where its first particle went); then the
    // solver's case, a set in the last build's order moved a little
    const auto grid = CellGrid<2>::cover({Vec<2>::Zero(), Vec<2>::Ones()}, 0.05);
    std::mt19937 random(3);
    std::uniform_real_distribution<Real> uniform(0, 1);
    CellList<2> kept;
    const std::vector<std::pair<Real, Real>> boxes{{0, 0.2}, {0, 1}, {0.7, 1}, {0.7, 1}, {0.1, 0.5}, {0, 0.2}, {0, 1}};
    const std::vector<std::size_t> counts{300, 300, 300, 120, 120, 300, 300};
    const int teamBefore = omp_get_max_threads();
    omp_set_num_threads(team);
    std::vector<Real> last;  // the last set, in cell order
    for (std::size_t s = 0; s < boxes.size() + 3; ++s) {
        const bool moved = s >= boxes.size();
        const std::size_t n = moved ? counts.back() : counts[s];
        std::vector<Real> x(2 * n);
        if (moved)
            for (std::size_t i = 0; i < x.size(); ++i)
                x[i] = std::clamp(last[i] + 0.02 * (uniform(random) - 0.5), 0.0, 0.999);
        else
            for (Real& xi : x) xi = boxes[s].first + (boxes[s].second - boxes[s].first) * uniform(random);
        CellList<2> fresh;
        ASSERT_EQ(kept.build(grid, x.data(), n), -1);
        ASSERT_EQ(fresh.build(grid, x.data(), n), -1);
        EXPECT_EQ(kept.start(), fresh.start()) << "build " << s << ", " << team << " threads";
        EXPECT_EQ(kept.order(), fresh.order()) << "build " << s << ", " << team << " threads";
        EXPECT_EQ(kept.cellOfParticle(), fresh.cellOfParticle()) << "build " << s << ", " << team << " threads";
        ASSERT_EQ(kept.start().back(), static_cast<Label>(n));
        for (std::size_t k = 0; k < n; ++k) {
            const long c = kept.cellOfParticle()[k];
            EXPECT_EQ(grid.cellOf(x.data() + 2 * kept.order()[k]), c);
            EXPECT_LE(kept.start()[c], static_cast<Label>(k));
            EXPECT_GT(kept.start()[c + 1], static_cast<Label>(k));
        }
        last.resize(x.size());
        for (std::size_t k = 0; k < n; ++k)
            for (int d = 0; d < 2; ++d) last[2 * k + d] = x[2 * kept.order()[k] + d];
    }
    omp_set_num_threads(teamBefore);
}

}  // namespace

TEST(cellList, aListBuiltAgainMatchesAFreshOne) {
    for (int team : {1, 2, 3}) builtAgainMatchesFresh(team);
}

TEST(cellList, reportsAParticleOutsideTheGrid) {
    const auto grid = CellGrid<2>::cover({Vec<2>::Zero(), Vec<2>::Ones()}, 0.1);
    std::vector<Real> x{0.5, 0.5, 1.5, 0.5};
    CellList<2> cells;
    EXPECT_EQ(cells.build(grid, x.data(), 2), 1);
}

TEST(cellList, refusesASearchWiderThanItsRangesHold) {
    // NeighbourRanges holds 128 ranges: rows of (2 reach + 1)^(D - 1) cells, two per row
    const BoundBox<2> square{Vec<2>::Zero(), Vec<2>::Ones()};
    const BoundBox<3> cube{Vec<3>::Zero(), Vec<3>::Ones()};
    EXPECT_NO_THROW(CellGrid<2>::cover(square, 0.01, 31));
    EXPECT_NO_THROW(CellGrid<3>::cover(cube, 0.05, 3));
    try {
        CellGrid<3>::cover(cube, 0.05, 4);
        ADD_FAILURE() << "reach 4 in 3D accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("expected 1 to 3 in 3D"), std::string::npos) << e.what();
    }
    try {
        CellGrid<2>::cover(square, 0.01, 32);
        ADD_FAILURE() << "reach 32 in 2D accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("expected 1 to 31 in 2D"), std::string::npos) << e.what();
    }
    EXPECT_THROW(CellGrid<2>::cover(square, 0.1, 0), Error);
}
