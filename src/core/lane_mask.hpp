#pragma once
/// Lane masks: which lanes of a block (at most 64) pass a comparison, as the bits of one
/// integer, and the list of those lanes. The contact pass lists its touching pairs and its
/// sliding contacts so: with AVX2 four lanes are compared at once, and the list is a loop over
/// the set bits, whose only unpredictable branch is its exit. The scalar loop over every lane
/// that it replaces cost about 8 instructions per lane.
#include "core/simd_rows.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>

namespace pendular::core::lanes {

/// Bit k set where a[k] < b[k], for k < count <= 64 (false where either is NaN, as `<`).
inline std::uint64_t less(const double* a, const double* b, std::size_t count) {
    std::uint64_t mask = 0;
    std::size_t k = 0;
#if defined(PENDULAR_SIMD_ROWS)
    for (; k + 4 <= count; k += 4) {
        const __m256d lt =
            _mm256_cmp_pd(_mm256_loadu_pd(a + k), _mm256_loadu_pd(b + k), _CMP_LT_OQ);
        mask |= std::uint64_t(unsigned(_mm256_movemask_pd(lt))) << k;
    }
#endif
    for (; k < count; ++k) mask |= std::uint64_t(a[k] < b[k]) << k;
    return mask;
}

/// Bit k set where a[k] < 0, for k < count <= 64.
inline std::uint64_t negative(const double* a, std::size_t count) {
    std::uint64_t mask = 0;
    std::size_t k = 0;
#if defined(PENDULAR_SIMD_ROWS)
    for (; k + 4 <= count; k += 4) {
        const __m256d lt = _mm256_cmp_pd(_mm256_loadu_pd(a + k), _mm256_setzero_pd(), _CMP_LT_OQ);
        mask |= std::uint64_t(unsigned(_mm256_movemask_pd(lt))) << k;
    }
#endif
    for (; k < count; ++k) mask |= std::uint64_t(a[k] < 0.0) << k;
    return mask;
}

/// Bit k set where a[k] > 0, for k < count <= 64.
inline std::uint64_t positive(const double* a, std::size_t count) {
    std::uint64_t mask = 0;
    std::size_t k = 0;
#if defined(PENDULAR_SIMD_ROWS)
    for (; k + 4 <= count; k += 4) {
        const __m256d gt = _mm256_cmp_pd(_mm256_loadu_pd(a + k), _mm256_setzero_pd(), _CMP_GT_OQ);
        mask |= std::uint64_t(unsigned(_mm256_movemask_pd(gt))) << k;
    }
#endif
    for (; k < count; ++k) mask |= std::uint64_t(a[k] > 0.0) << k;
    return mask;
}

/// Bit k set where a[k] <= value, for k < count <= 64 (false where a[k] is NaN).
inline std::uint64_t at_most(const double* a, double value, std::size_t count) {
    std::uint64_t mask = 0;
    std::size_t k = 0;
#if defined(PENDULAR_SIMD_ROWS)
    const __m256d v = _mm256_set1_pd(value);
    for (; k + 4 <= count; k += 4) {
        const __m256d le = _mm256_cmp_pd(_mm256_loadu_pd(a + k), v, _CMP_LE_OQ);
        mask |= std::uint64_t(unsigned(_mm256_movemask_pd(le))) << k;
    }
#endif
    for (; k < count; ++k) mask |= std::uint64_t(a[k] <= value) << k;
    return mask;
}

/// Bit k set where the byte b[k] is not zero, for k < count <= 64.
inline std::uint64_t nonzero(const std::uint8_t* b, std::size_t count) {
    std::uint64_t mask = 0;
    std::size_t k = 0;
#if defined(PENDULAR_SIMD_ROWS)
    for (; k + 32 <= count; k += 32) {
        const __m256i bytes = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + k));
        const __m256i zero = _mm256_cmpeq_epi8(bytes, _mm256_setzero_si256());
        mask |= std::uint64_t(~unsigned(_mm256_movemask_epi8(zero))) << k;
    }
#endif
    for (; k < count; ++k) mask |= std::uint64_t(b[k] != 0) << k;
    return mask;
}

/// out[k] = a[k] where bit k of mask is set, else +0, for k < count <= 64 (the values
/// themselves: a bitwise and).
inline void select(std::uint64_t mask, const double* a, double* out, std::size_t count) {
    std::size_t k = 0;
#if defined(PENDULAR_SIMD_ROWS)
    const __m256i bit = _mm256_setr_epi64x(1, 2, 4, 8);
    for (; k + 4 <= count; k += 4) {
        const __m256i lanes = _mm256_and_si256(_mm256_set1_epi64x(std::int64_t(mask >> k)), bit);
        const __m256d keep = _mm256_castsi256_pd(_mm256_cmpeq_epi64(lanes, bit));
        _mm256_storeu_pd(out + k, _mm256_and_pd(keep, _mm256_loadu_pd(a + k)));
    }
#endif
    for (; k < count; ++k) out[k] = (mask >> k) & 1u ? a[k] : 0.0;
}

/// The lanes whose bits are set, ascending, into out[0..]; returns how many.
inline std::size_t list(std::uint64_t mask, std::uint8_t* out) {
    std::size_t m = 0;
    for (; mask != 0; mask &= mask - 1)
        out[m++] = static_cast<std::uint8_t>(std::countr_zero(mask));
    return m;
}

} // namespace pendular::core::lanes
