#pragma once
// Description
//     The neighbour search's filter: of the candidates in the cells around a particle (the
//     contiguous ranges of NeighbourRanges), those within the kernel support, compacted in
//     their order into a row of the neighbour list. Branch-free: whether a candidate of the
//     surrounding cells lies within the support is close to a coin toss (half of them do),
//     and a mispredicted branch cost more than the test. On a CPU with AVX-512 (a build with
//     SPH_NATIVE) eight candidates at a time, their distances in one vector and the ones
//     inside stored by a compress; elsewhere one at a time. Both give the same row. The
//     fluid's own candidates are tested on a single-precision copy of the positions, sixteen
//     at a time (compactWithinSingle).

#include "neighbours/CellList.hpp"

#include <algorithm>
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__) && !defined(SPH_SINGLE_PRECISION)
#include <immintrin.h>
#define SPH_COMPACT_AVX512 1
#endif

namespace sph {

//- The candidates of ranges within the support (r^2 < support2) of xi, other than self, as
//  j * scale + code into row from place `from`; returns from + their number, which may pass
//  capacity (the list overflows: the pass is repeated with more room; the last place is
//  then overwritten). Periodic: separations to the nearest image.
template <int D, bool Periodic>
[[gnu::always_inline]] inline std::size_t compactWithin(const CellGrid<D>& grid, const NeighbourRanges& ranges,
                                                        const Real* xi, const Real* x, Real support2, Label self,
                                                        std::int32_t scale, std::int32_t code, std::int32_t* row,
                                                        std::size_t from, std::size_t capacity) {
    std::size_t count = from;
    const std::size_t last = capacity - 1;
#ifdef SPH_COMPACT_AVX512
    const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m512d limit = _mm512_set1_pd(support2);
    const __m256i selfIndex = _mm256_set1_epi32(static_cast<int>(self));  // (-1: none)
    __m512d centre[D], period[D], inversePeriod[D];
    for (int d = 0; d < D; ++d) {
        centre[d] = _mm512_set1_pd(xi[d]);
        period[d] = _mm512_set1_pd(grid.length[d]);
        inversePeriod[d] = _mm512_set1_pd(grid.inverseLength[d]);
    }
    for (int k = 0; k < ranges.count; ++k)
        for (Label j0 = ranges.begin(k); j0 < ranges.end(k); j0 += 8) {
            const int n = static_cast<int>(std::min<Label>(8, ranges.end(k) - j0));
            const __mmask8 valid = static_cast<__mmask8>((1u << n) - 1);
            const __m256i j = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(j0)), lanes);
            const __m256i first = _mm256_mullo_epi32(j, _mm256_set1_epi32(D));
            __m512d r2 = _mm512_setzero_pd();
            __m512d xj[D];
            if constexpr (D == 2) {  // the 16 coordinates are contiguous: two loads, then x and y apart
                const int values = 2 * n;
                const __m512d a = _mm512_maskz_loadu_pd(static_cast<__mmask8>((1u << std::min(values, 8)) - 1),
                                                        x + j0 * D),
                              b = _mm512_maskz_loadu_pd(static_cast<__mmask8>((1u << std::max(values - 8, 0)) - 1),
                                                        x + j0 * D + 8);
                xj[0] = _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), b);
                xj[1] = _mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), b);
            } else if constexpr (D == 3) {  // 24 contiguous coordinates: three loads, then x, y and z apart
                const int values = 3 * n;
                const auto part = [&](int offset) {
                    const int count = std::min(std::max(values - offset, 0), 8);
                    return _mm512_maskz_loadu_pd(static_cast<__mmask8>((1u << count) - 1), x + j0 * D + offset);
                };
                const __m512d a = part(0), b = part(8), c = part(16);
                // lanes from a and b first (indices 0-15), then the last ones from c (8 + index in c)
                const auto apart = [&](__m512i fromAB, __m512i fromC) {
                    return _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, fromAB, b), fromC, c);
                };
                xj[0] = apart(_mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13));
                xj[1] = apart(_mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14));
                xj[2] = apart(_mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15));
            } else {
                for (int d = 0; d < D; ++d)
                    xj[d] =
                        _mm512_mask_i32gather_pd(centre[d], valid, _mm256_add_epi32(first, _mm256_set1_epi32(d)), x, 8);
            }
            for (int d = 0; d < D; ++d) {
                __m512d r = _mm512_sub_pd(centre[d], xj[d]);
                if constexpr (Periodic) {  // r - L nearest(r / L), the nearest integer by adding 1.5 2^52
                    const __m512d shift = _mm512_set1_pd(6755399441055744.0);
                    const __m512d periods =
                        _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(r, inversePeriod[d]), shift), shift);
                    r = _mm512_fnmadd_pd(period[d], periods, r);
                }
                r2 = _mm512_fmadd_pd(r, r, r2);
            }
            const __mmask8 inside =
                _mm512_mask_cmp_pd_mask(valid, r2, limit, _CMP_LT_OQ) & _mm256_cmpneq_epi32_mask(j, selfIndex);
            const __m256i codes =
                _mm256_add_epi32(_mm256_mullo_epi32(j, _mm256_set1_epi32(scale)), _mm256_set1_epi32(code));
            const __m256i packed = _mm256_maskz_compress_epi32(inside, codes);
            const std::size_t found = static_cast<std::size_t>(__builtin_popcount(inside));
            if (count + 8 <= capacity) {  // room for all eight lanes: one store
                _mm256_storeu_si256(reinterpret_cast<__m256i*>(row + count), packed);
            } else {
                alignas(32) std::int32_t lane[8];
                _mm256_store_si256(reinterpret_cast<__m256i*>(lane), packed);
                for (std::size_t t = 0; t < found; ++t) row[std::min(count + t, last)] = lane[t];
            }
            count += found;
        }
#else
    for (int k = 0; k < ranges.count; ++k)
        for (Label j = ranges.begin(k); j < ranges.end(k); ++j) {
            Real r2 = 0;
            for (int d = 0; d < D; ++d) {
                Real r = xi[d] - x[j * D + d];
                if constexpr (Periodic) r = grid.nearestImage(d, r);
                r2 += r * r;
            }
            row[std::min(count, last)] = static_cast<std::int32_t>(j) * scale + code;
            count += static_cast<std::size_t>((r2 < support2) & (j != self));
        }
#endif
    return count;
}

//- The same test for the fluid's own candidates (not periodic) on positions in single
//  precision, one array per axis (xs[d][j]): sixteen candidates a vector where the double
//  positions fill eight, and contiguous loads instead of a split of interleaved ones. The
//  test needs no more precision: a pair within 1e-7 of the support, where the two may
//  disagree, has a kernel gradient of zero (the kernels vanish there with two derivatives).
//  The candidates as j into row from place `from`, as compactWithin.
template <int D>
[[gnu::always_inline]] inline std::size_t compactWithinSingle(const NeighbourRanges& ranges, const float* xi,
                                                              const float* const* xs, float support2, Label self,
                                                              std::int32_t* row, std::size_t from,
                                                              std::size_t capacity) {
    std::size_t count = from;
    const std::size_t last = capacity - 1;
#ifdef SPH_COMPACT_AVX512
    const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512 limit = _mm512_set1_ps(support2);
    const __m512i selfIndex = _mm512_set1_epi32(static_cast<int>(self));
    __m512 centre[D];
    for (int d = 0; d < D; ++d) centre[d] = _mm512_set1_ps(xi[d]);
    for (int k = 0; k < ranges.count; ++k)
        for (Label j0 = ranges.begin(k); j0 < ranges.end(k); j0 += 16) {
            const unsigned n = static_cast<unsigned>(std::min<Label>(16, ranges.end(k) - j0));
            const __mmask16 valid = static_cast<__mmask16>((1u << n) - 1);
            const __m512i j = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(j0)), lanes);
            __m512 r2 = _mm512_setzero_ps();
            for (int d = 0; d < D; ++d) {
                const __m512 r = _mm512_sub_ps(centre[d], _mm512_maskz_loadu_ps(valid, xs[d] + j0));
                r2 = _mm512_fmadd_ps(r, r, r2);
            }
            const __mmask16 inside =
                _mm512_mask_cmp_ps_mask(valid, r2, limit, _CMP_LT_OQ) & _mm512_cmpneq_epi32_mask(j, selfIndex);
            const __m512i packed = _mm512_maskz_compress_epi32(inside, j);
            const std::size_t found = static_cast<std::size_t>(__builtin_popcount(inside));
            if (count + 16 <= capacity) {  // room for all sixteen lanes: one store
                _mm512_storeu_si512(row + count, packed);
            } else {
                alignas(64) std::int32_t lane[16];
                _mm512_store_si512(lane, packed);
                for (std::size_t t = 0; t < found; ++t) row[std::min(count + t, last)] = lane[t];
            }
            count += found;
        }
#else
    for (int k = 0; k < ranges.count; ++k)
        for (Label j = ranges.begin(k); j < ranges.end(k); ++j) {
            float r2 = 0;
            for (int d = 0; d < D; ++d) {
                const float r = xi[d] - xs[d][j];
                r2 += r * r;
            }
            row[std::min(count, last)] = static_cast<std::int32_t>(j);
            count += static_cast<std::size_t>((r2 < support2) & (j != self));
        }
#endif
    return count;
}

}  // namespace sph
