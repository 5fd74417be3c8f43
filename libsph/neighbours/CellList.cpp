#include "neighbours/CellList.hpp"

#include "core/Error.hpp"
#include "core/FormatPoint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

template <int D>
CellGrid<D> CellGrid<D>::cover(const BoundBox<D>& domain, Real cellSize, long reach, std::array<bool, D> periodicAxes) {
    CellGrid g;
    g.origin = domain.min;
    g.reach = reach;
    // the rows of cells a search visits, (2 reach + 1)^(D - 1), each split in two where it
    // wraps, must fit NeighbourRanges
    const auto fits = [](long r) {
        long rows = 1;
        for (int d = 1; d < D; ++d) rows *= 2 * r + 1;
        return 2 * rows <= NeighbourRanges::capacity;
    };
    if (reach < 1 || !fits(reach)) {
        long largest = 1;
        while (D > 1 && fits(largest + 1)) ++largest;
        fail("a cell search reaching " + std::to_string(reach) + " cells on each side: expected 1 to " +
             (D == 1 ? std::string("any") : std::to_string(largest)) + " in " + std::to_string(D) +
             "D (NeighbourRanges::capacity)");
    }
    g.periodic = periodicAxes;
    for (int d = 0; d < D; ++d) {
        g.length[d] = domain.max[d] - domain.min[d];
        if (periodicAxes[d]) {
            g.anyPeriodic = true;
            g.n[d] = static_cast<long>(std::floor(g.length[d] / cellSize * (1 + 1e-12)));
            if (g.n[d] < 2 * reach + 1)
                fail("a periodic length of " + std::to_string(g.length[d]) + " m is shorter than " +
                     std::to_string((2 * reach + 1) * cellSize) + " m, the neighbour search across the period");
            g.size[d] = g.length[d] / static_cast<Real>(g.n[d]);
            g.inverseLength[d] = 1 / g.length[d];
        } else {
            g.n[d] = std::max<long>(1, static_cast<long>(std::ceil(g.length[d] / cellSize)));
            g.size[d] = cellSize;
        }
    }
    if (static_cast<double>(g.count()) > 5e8)
        fail("the domain " + formatPoint<D>(domain.min) + " to " + formatPoint<D>(domain.max) + " holds " +
             formatNumber(static_cast<double>(g.count())) + " neighbour cells of " + formatNumber(cellSize) +
             " m, more than 5e8");
    return g;
}

template <int D>
long CellList<D>::build(const CellGrid<D>& grid, const Real* x, std::size_t n) {
    cell_.resize(n);
    long outside = -1, lo = std::numeric_limits<long>::max(), hi = -1;  // the occupied cells' range
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi)
    for (std::size_t i = 0; i < n; ++i) {
        const long c = grid.cellOf(x + i * D);
        cell_[i] = c;
        if (c < 0) {
#pragma omp critical
            outside = static_cast<long>(i);
        }
        lo = std::min(lo, c), hi = std::max(hi, c);
    }
    if (outside >= 0) return outside;
    // counts per cell, their running sum (start_[c]: the end of cell c), then the particles
    // placed from the last, each at its cell's end moved down one: the order is stable and
    // start_[c] is left at the cell's start, with no cursor array of its own. Only the cells
    // [from, to) that this build or the last one occupies are rewritten: below both ranges
    // start_ is 0, above them the particle count, as the last build left it (a grid may have
    // more cells than particles: the dam break's tank, mostly empty, has several per particle)
    const long cells = grid.count();
    long from = 0, to = cells;
    // (the last build's count is start_'s last entry; a build of no particles occupies no range)
    if (start_.size() == static_cast<std::size_t>(cells) + 1 && n > 0 && start_.back() == static_cast<Label>(n)) {
        from = std::min(lo, lo_), to = std::max(hi, hi_) + 1;
    } else {
        start_.resize(static_cast<std::size_t>(cells) + 1);
        std::fill(start_.begin(), start_.end(), static_cast<Label>(n));  // (above to: the count)
    }
    std::fill(start_.begin() + from, start_.begin() + to, Label(0));
    for (std::size_t i = 0; i < n; ++i) ++start_[cell_[i]];
    Label sum = 0;  // (in a register: the running sum through memory waited on each store)
    for (long c = from; c < to; ++c) sum += start_[c], start_[c] = sum;
    order_.resize(n);
    sortedCell_.resize(n);
    for (std::size_t i = n; i-- > 0;) {
        const Label k = --start_[cell_[i]];
        order_[k] = static_cast<Label>(i);
        sortedCell_[k] = cell_[i];
    }
    lo_ = lo, hi_ = hi;
    return -1;
}

template struct CellGrid<1>;
template struct CellGrid<2>;
template struct CellGrid<3>;
template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

}  // namespace sph
