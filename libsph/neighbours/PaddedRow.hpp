#pragma once
// Description
//     The pair loops' shape over a neighbour row padded to whole vectors of eight pairs
//     (NeighbourList::padded): sixteen pairs wide over the row's first multiple of sixteen,
//     then the last eight eight wide, so that no pair runs scalar. pair(k) is the term of the
//     row's k-th place, written once as an always-inlined lambda; GCC vectorises it in both
//     loops (check with -fopt-info-vec-optimized on libsph/solver/FluidScheme.cpp).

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
#pragma omp simd simdlen(8) reduction(+ : sum)
    for (std::size_t k = n16; k < padded; ++k) sum += pair(k);
    return sum;
}

}  // namespace sph
