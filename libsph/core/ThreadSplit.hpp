#pragma once
// Description
//     A parallel loop whose items are dealt to the threads in contiguous ranges, as a static
//     schedule deals them (each thread keeps its particles and their neighbours together in
//     its cache, and the next pass over the same items finds its rows there), but with the
//     ranges sized by what each block of items took the last time the loop ran, not by equal
//     counts. Equal counts leave a thread waiting where the work per item differs: particles
//     near the walls have solid pairs, those at the free surface fewer fluid pairs. Each
//     item's result does not depend on which thread computes it, so the split changes no
//     result.

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace sph {

class ThreadSplit {
public:
    //- body(i) for every i in [0, n), as `omp for`: called by every thread of a parallel
    //  region, each running its own range of blocks; ends with a barrier. The first run, and
    //  a run with another n or team size, splits by equal counts.
    template <class Body>
    void forEach(std::size_t n, Body&& body) {
        const std::size_t teamSize = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t blocks = (n + block - 1) / block;
        if (n != n_ || first_.size() != teamSize + 1) {  // (the same branch in every thread)
#pragma omp barrier
#pragma omp single
            {
                n_ = n;
                seconds_.assign(blocks, 0);
                first_.resize(teamSize + 1);
                for (std::size_t k = 0; k <= teamSize; ++k) first_[k] = (blocks * k + teamSize - 1) / teamSize;
            }
        }
        for (std::size_t b = first_[t]; b < first_[t + 1]; ++b) {
            const auto start = Clock::now();
            const std::size_t end = std::min(n, (b + 1) * block);
            for (std::size_t i = b * block; i < end; ++i) body(i);
            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            seconds_[b] = 0.5 * (seconds_[b] + seconds);  // (halved each run: a preempted block's spike fades)
        }
#pragma omp barrier
#pragma omp single
        rebalance();
    }

    //- Thread t's first item (T + 1 entries for a team of T; the last is n), for tests
    std::vector<std::size_t> firstItems() const {
        std::vector<std::size_t> items(first_.size());
        for (std::size_t k = 0; k < first_.size(); ++k) items[k] = std::min(n_, first_[k] * block);
        return items;
    }

    static constexpr std::size_t block = 64;  // items timed together (a clock read costs about 20 ns)

private:
    using Clock = std::chrono::steady_clock;

    //- Thread k's first block: where the blocks' times summed from the start pass k / T of
    //  their total
    void rebalance() {
        const std::size_t teamSize = first_.size() - 1, blocks = seconds_.size();
        double total = 0;
        for (double s : seconds_) total += s;
        if (!(total > 0)) return;
        double sum = 0;
        std::size_t b = 0;
        for (std::size_t k = 1; k < teamSize; ++k) {
            const double target = total * static_cast<double>(k) / static_cast<double>(teamSize);
            while (b < blocks && sum + 0.5 * seconds_[b] < target) sum += seconds_[b++];
            first_[k] = b;
        }
        first_[0] = 0;
        first_[teamSize] = blocks;
    }

    std::size_t n_ = 0;
    std::vector<double> seconds_;  // per block, what it took (averaged over runs)
    std::vector<std::size_t> first_;  // per thread, its first block
};

}  // namespace sph
