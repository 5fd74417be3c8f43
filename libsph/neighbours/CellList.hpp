#pragma once
// Description
//     Linked cells for the neighbour search, built by a counting sort (as Cabana does): each
//     particle's cell, a count per cell, an exclusive scan to cell starts, then a stable
//     scatter to cell order. The set is then permuted into that order, so the particles of a
//     cell, and of a row of adjacent cells, are contiguous in memory: the pair loop visits
//     3^(D-1) contiguous ranges per particle. Cells are one kernel support wide and cover
//     the case's domain; a particle outside it is reported, not dropped. Cells may be a
//     fraction 1/reach of the search radius, the search then spanning reach cells each side:
//     half-support cells (reach 2) visit 42 dx^2 of candidates instead of 61 in 2D.

#include "core/Types.hpp"
#include "geometry/Shape.hpp"

#include <array>
#include <vector>

namespace sph {

template <int D>
struct CellGrid {
    Vec<D> origin;
    Vec<D> size = Vec<D>::Ones();  // cell size along each axis
    Vec<D> length = Vec<D>::Zero();  // domain length (the period along periodic axes)
    Vec<D> inverseLength = Vec<D>::Zero();  // 1 / the period along periodic axes, 0 along the others
    std::array<long, D> n{};
    std::array<bool, D> periodic{};
    bool anyPeriodic = false;
    long reach = 1;  // cells searched on each side: ceil(search radius / size)

    //- Cells of at least cellSize covering the domain, searched to reach cells on each side;
    //  along a periodic axis the domain's length is divided into whole cells and wraps
    static CellGrid cover(const BoundBox<D>& domain, Real cellSize, long reach = 1,
                          std::array<bool, D> periodicAxes = {});

    //- The nearest periodic image of a separation vector
    void minimumImage(Vec<D>& r) const {
        if (!anyPeriodic) return;
        for (int d = 0; d < D; ++d)
            if (periodic[d]) r[d] -= length[d] * std::round(r[d] / length[d]);
    }
    //- Component d of a separation brought to its nearest periodic image, without a branch
    //  (the pair loops' form, which vectorises; a non-periodic axis has inverseLength 0)
    Real nearestImage(int d, Real r) const { return r - length[d] * std::rint(r * inverseLength[d]); }
    //- A position brought back into the domain along the periodic axes
    void wrap(Real* x) const {
        for (int d = 0; d < D; ++d)
            if (periodic[d]) x[d] -= length[d] * std::floor((x[d] - origin[d]) / length[d]);
    }
    long count() const {
        long c = 1;
        for (int d = 0; d < D; ++d) c *= n[d];
        return c;
    }
    //- Cell index of p, or -1 outside the grid (without a branch: CellList::build's loop
    //  vectorises)
    long cellOf(const Real* p) const {
        long index = 0, stride = 1;
        bool inside = true;
        for (int d = 0; d < D; ++d) {
            const long k = static_cast<long>(std::floor((p[d] - origin[d]) / size[d]));
            inside &= k >= 0 && k < n[d];
            index += k * stride;
            stride *= n[d];
        }
        return inside ? index : -1;
    }
    std::array<long, D> coordinates(long cell) const {
        std::array<long, D> k;
        for (int d = 0; d < D; ++d) k[d] = cell % n[d], cell /= n[d];
        return k;
    }
};

template <int D>
class CellList {
public:
    //- Sort n particles at positions x (D per particle) into grid cells. Returns -1, or the
    //  index of a particle outside the grid (the list is then not usable)
    long build(const CellGrid<D>& grid, const Real* x, std::size_t n);

    //- order()[k]: the particle that goes to place k in cell order
    const std::vector<Label>& order() const { return order_; }
    //- Particles of cell c are [start()[c], start()[c + 1]) once the set is in cell order
    const std::vector<Label>& start() const { return start_; }
    const std::vector<long>& cellOfParticle() const { return sortedCell_; }

private:
    //- The counting sort by one thread, rewriting cells [from, to)
    void sortSerial(long from, long to, std::size_t n);

    std::vector<long> cell_, sortedCell_;
    std::vector<Label> order_, start_;
    long lo_ = 0, hi_ = -1;  // the cells the last build occupied (none: lo_ > hi_)
    //- Per thread of the sort: the span of cells its particles occupy, its counts over it (then
    //  its cursors), its cells' sum
    std::vector<long> threadLo_, threadHi_;
    std::vector<Label> threadSum_;
    std::vector<std::vector<Label>> threadCount_;
};

//- Call f(begin, end) for the contiguous index ranges of the (2 reach + 1)^D cells around cell;
//  periodic axes wrap (a row that wraps is split in two ranges)
template <int D, class F>
[[gnu::always_inline]] inline void forNeighbourRanges(const CellGrid<D>& grid, const std::vector<Label>& start,
                                                      long cell, F&& f) {
    const auto k = grid.coordinates(cell);
    const long r = grid.reach;
    if (!grid.anyPeriodic) {  // the common case, without the wrapping logic
        const long x0 = std::max<long>(k[0] - r, 0), x1 = std::min<long>(k[0] + r, grid.n[0] - 1);
        if constexpr (D == 1) {
            f(start[x0], start[x1 + 1]);
        } else if constexpr (D == 2) {
            for (long y = std::max<long>(k[1] - r, 0); y <= std::min<long>(k[1] + r, grid.n[1] - 1); ++y)
                f(start[y * grid.n[0] + x0], start[y * grid.n[0] + x1 + 1]);
        } else {
            for (long z = std::max<long>(k[2] - r, 0); z <= std::min<long>(k[2] + r, grid.n[2] - 1); ++z)
                for (long y = std::max<long>(k[1] - r, 0); y <= std::min<long>(k[1] + r, grid.n[1] - 1); ++y) {
                    const long base = (z * grid.n[1] + y) * grid.n[0];
                    f(start[base + x0], start[base + x1 + 1]);
                }
        }
        return;
    }
    auto row = [&](long base) {
        const long lo = k[0] - r, hi = k[0] + r, nx = grid.n[0];
        if (!grid.periodic[0] || (lo >= 0 && hi < nx)) {
            f(start[base + std::max<long>(lo, 0)], start[base + std::min<long>(hi, nx - 1) + 1]);
        } else if (lo < 0) {
            f(start[base + lo + nx], start[base + nx]);
            f(start[base], start[base + hi + 1]);
        } else {
            f(start[base + lo], start[base + nx]);
            f(start[base], start[base + hi - nx + 1]);
        }
    };
    // the cells along axis d around k[d]: wrapped where periodic, clipped otherwise
    auto forEachAlong = [&](int d, auto&& g) {
        for (long c = k[d] - r; c <= k[d] + r; ++c) {
            if (grid.periodic[d])
                g((c + grid.n[d]) % grid.n[d]);
            else if (c >= 0 && c < grid.n[d])
                g(c);
        }
    };
    if constexpr (D == 1) {
        row(0);
    } else if constexpr (D == 2) {
        forEachAlong(1, [&](long y) { row(y * grid.n[0]); });
    } else {
        forEachAlong(2, [&](long z) { forEachAlong(1, [&](long y) { row((z * grid.n[1] + y) * grid.n[0]); }); });
    }
}

//- The ranges forNeighbourRanges finds, gathered into a fixed array, so that a pass writes its
//  pair loop over them once: called back from the several places of forNeighbourRanges, the
//  loop was compiled out of line and the pass's running sums (captured by reference) went
//  through memory at every pair.
struct NeighbourRanges {
    static constexpr int capacity = 128;  // rows (2 reach + 1)^(D - 1), each split in two where it wraps
    std::array<Label, 2 * capacity> bounds;
    int count = 0;
    Label begin(int k) const { return bounds[2 * k]; }
    Label end(int k) const { return bounds[2 * k + 1]; }
};

template <int D>
[[gnu::always_inline]] inline void gatherNeighbourRanges(const CellGrid<D>& grid, const std::vector<Label>& start,
                                                         long cell, NeighbourRanges& out) {
    out.count = 0;
    forNeighbourRanges<D>(grid, start, cell, [&](Label begin, Label end) {
        if (begin == end) return;
        out.bounds[2 * out.count] = begin;
        out.bounds[2 * out.count + 1] = end;
        ++out.count;
    });
}

}  // namespace sph
