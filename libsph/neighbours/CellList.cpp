#include "neighbours/CellList.hpp"

#include "core/Error.hpp"
#include "core/FormatPoint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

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
    order_.resize(n);
    sortedCell_.resize(n);
    // A counting sort: counts per cell, their running sum, each particle placed at its cell's
    // cursor; stable (a cell's particles in the order they come). Only the cells [from, to)
    // that this build or the last one occupies are rewritten: below both ranges start_ is 0,
    // above them the particle count, as the last build left it (a grid may have more cells
    // than particles: the dam break's tank, mostly empty, has several per particle). The last
    // build's count is start_'s last entry; a build of no particles occupies no range.
    const long cells = grid.count();
    const bool again =
        start_.size() == static_cast<std::size_t>(cells) + 1 && n > 0 && start_.back() == static_cast<Label>(n);
    if (!again) {
        start_.resize(static_cast<std::size_t>(cells) + 1);
        std::fill(start_.begin(), start_.end(), static_cast<Label>(n));  // (above to: the count)
    }
    const std::size_t maxTeam = static_cast<std::size_t>(omp_get_max_threads());
    threadLo_.resize(maxTeam), threadHi_.resize(maxTeam), threadSum_.resize(maxTeam), threadCount_.resize(maxTeam);
    long outside = -1, lo = 0, hi = -1;
    bool wide = false;  // a thread's span too wide to count in
#pragma omp parallel
    {
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t first = n * t / team, last = n * (t + 1) / team;  // this thread's particles
        long tLo = std::numeric_limits<long>::max(), tHi = -1;
        long* cellOfI = cell_.data();
#pragma omp simd reduction(min : tLo) reduction(max : tHi)
        for (std::size_t i = first; i < last; ++i) {
            const long c = grid.cellOf(x + i * D);
            cellOfI[i] = c;
            tLo = std::min(tLo, c), tHi = std::max(tHi, c);
        }
        if (tLo < 0) {  // (a particle outside: cell -1)
            std::size_t i = first;
            while (cellOfI[i] >= 0) ++i;
#pragma omp critical
            outside = static_cast<long>(i);
        }
        // Sorted again (the set in the last build's order, its particles moved a little since),
        // each thread's particles span a few rows of cells of their own: each counts them over
        // that span only, and the passes over the cells and the placing are split among the
        // threads. Otherwise (a first build, a span too wide to count in) one thread sorts.
        std::vector<Label>& count = threadCount_[t];
        if (tHi >= tLo && tHi - tLo > 8 * static_cast<long>(last - first) + 4096) {
#pragma omp atomic write
            wide = true;
        } else if (again && team > 1 && tHi >= tLo) {
            count.assign(static_cast<std::size_t>(tHi - tLo + 1), 0);
            for (std::size_t i = first; i < last; ++i) ++count[static_cast<std::size_t>(cell_[i] - tLo)];
        }
        threadLo_[t] = tLo, threadHi_[t] = tHi;
#pragma omp barrier
        long lowest = std::numeric_limits<long>::max(), highest = -1;  // the cells this build occupies
        for (std::size_t k = 0; k < team; ++k)
            lowest = std::min(lowest, threadLo_[k]), highest = std::max(highest, threadHi_[k]);
        const long from = again ? std::min(lowest, lo_) : 0, to = again ? std::max(highest, hi_) + 1 : cells;
        if (outside >= 0) {
        } else if (!again || team == 1 || wide) {
#pragma omp single
            sortSerial(from, to, n);
        } else {
            const long cellFirst = from + (to - from) * static_cast<long>(t) / static_cast<long>(team);
            const long cellLast = from + (to - from) * static_cast<long>(t + 1) / static_cast<long>(team);
            Label* s = start_.data();
            // the cells [a, b) of this thread's that thread k's span covers, and k's counts
            // from cell a on
            const auto overlap = [&](std::size_t k, long& a, long& b) -> Label* {
                a = std::max(cellFirst, threadLo_[k]), b = std::min(cellLast, threadHi_[k] + 1);
                return a < b ? threadCount_[k].data() + (a - threadLo_[k]) : nullptr;
            };
            // this thread's cells' counts, summed over the threads whose spans cover them
            std::fill(s + cellFirst, s + cellLast, Label(0));
            for (std::size_t k = 0; k < team; ++k) {
                long a, b;
                const Label* counts = overlap(k, a, b);
                for (long c = a; c < b; ++c) s[c] += counts[c - a];
            }
            Label sum = 0;
            for (long c = cellFirst; c < cellLast; ++c) sum += s[c];
            threadSum_[t] = sum;
#pragma omp barrier
            // their running sum from the cells before them (s[c]: the end of cell c), then each
            // thread's count in a cell turned into the end of its share there, moving the
            // cell's end down to its start (the higher threads' shares last)
            Label end = 0;
            for (std::size_t k = 0; k < t; ++k) end += threadSum_[k];
            for (long c = cellFirst; c < cellLast; ++c) end += s[c], s[c] = end;
            for (std::size_t k = team; k-- > 0;) {
                long a, b;
                Label* counts = overlap(k, a, b);
                for (long c = a; c < b; ++c) {
                    const Label m = counts[c - a];
                    counts[c - a] = s[c], s[c] -= m;
                }
            }
#pragma omp barrier
            // each thread's particles placed from its last, at its share's end moved down one
            for (std::size_t i = last; i-- > first;) {
                const long c = cell_[i];
                const Label k = --count[static_cast<std::size_t>(c - tLo)];
                order_[static_cast<std::size_t>(k)] = static_cast<Label>(i);
                sortedCell_[static_cast<std::size_t>(k)] = c;
            }
        }
        if (t == 0) lo = lowest, hi = highest;
    }
    if (outside >= 0) return outside;
    lo_ = lo, hi_ = hi;
    return -1;
}

template <int D>
void CellList<D>::sortSerial(long from, long to, std::size_t n) {
    // the particles placed from the last, each at its cell's end moved down one: start_[c] is
    // left at the cell's start, with no cursor array of its own
    std::fill(start_.begin() + from, start_.begin() + to, Label(0));
    for (std::size_t i = 0; i < n; ++i) ++start_[cell_[i]];
    Label sum = 0;  // (in a register: the running sum through memory waited on each store)
    for (long c = from; c < to; ++c) sum += start_[c], start_[c] = sum;
    for (std::size_t i = n; i-- > 0;) {
        const Label k = --start_[cell_[i]];
        order_[k] = static_cast<Label>(i);
        sortedCell_[k] = cell_[i];
    }
}

template struct CellGrid<1>;
template struct CellGrid<2>;
template struct CellGrid<3>;
template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

}  // namespace sph
