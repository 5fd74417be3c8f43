#pragma once
// Description
//     The pair loops' shape over a neighbour row padded to whole vectors of eight pairs
//     (NeighbourList::padded): sixteen pairs wide over the row's first multiple of sixteen,
//     then the last eight eight wide, so that no pair runs scalar. pair(k) is the term of the
//     row's k-th place, written once as an always-inlined lambda; GCC vectorises it in both
//     loops (check with -fopt-info-vec-optimized on libsph/solver/FluidScheme.cpp). The row's
//     length is a whole number of vectors of eight (NeighbourList::wholeVectors). The last
//     eight are a loop of known length eight: GCC takes simdlen as a hint only, and a loop of
//     unknown length that stores floats (the kernel gradients) ran sixteen wide, leaving the
//     last eight to its scalar remainder.

#include "core/Types.hpp"

#include <cstddef>

namespace sph {

//- The sum of pair(k) over places [0, padded) of a row padded to eight
template <class Pair>
[[gnu::always_inline]] inline Real sumOverPaddedRow(std::size_t padded, Pair&& pair) {
    const std::size_t n16 = padded / 16 * 16;
    Real sum = 0;
#pragma omp simd simdlen(16) reduction(+ : sum)
    for (std::size_t k = 0; k < n16; ++k) sum += pair(k);
    if (padded > n16) {  // (a loop of known length eight: see above)
#pragma omp simd simdlen(8) reduction(+ : sum)
        for (std::size_t l = 0; l < 8; ++l) sum += pair(n16 + l);
    }
    return sum;
}

//- The same sum where pair(k, l) also keeps sums of its own in lanes (l < 16: the pair's lane
//  in the vector, for sums over the row other than the returned one, e.g. the shift sums)
template <class Pair>
[[gnu::always_inline]] inline Real sumOverPaddedRowByLane(std::size_t padded, Pair&& pair) {
    Real lane[16] = {};
    std::size_t k0 = 0;
    for (; k0 + 16 <= padded; k0 += 16) {
#pragma omp simd simdlen(16)
        for (std::size_t l = 0; l < 16; ++l) lane[l] += pair(k0 + l, l);
    }
    if (k0 < padded) {
#pragma omp simd simdlen(8)
        for (std::size_t l = 0; l < 8; ++l) lane[l] += pair(k0 + l, l);
    }
    Real sum = 0;
    for (std::size_t l = 0; l < 16; ++l) sum += lane[l];
    return sum;
}

}  // namespace sph
