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

/// The lanes whose bits are set, ascending, into out[0..]; returns how many.
inline std::size_t list(std::uint64_t mask, std::uint8_t* out) {
    std::size_t m = 0;
    for (; mask != 0; mask &= mask - 1)
        out[m++] = static_cast<std::uint8_t>(std::countr_zero(mask));
    return m;
}

} // namespace pendular::core::lanes
