#pragma once
/// Row-to-column moves for the contact pass's gathers: four 3-vectors (24-byte records, as
/// Eigen's Vector3d in a std::vector) loaded as one 256-bit row each and transposed into
/// three arrays of components, instead of twelve scalar loads and twelve scalar stores.
/// Pure data movement: the values, and so the results, are those of the scalar copy.
/// Compiled only where the target has AVX2 (`PENDULAR_SIMD_ROWS`); elsewhere the callers
/// keep their scalar loops.
#if defined(__AVX2__)
#include <immintrin.h>
#define PENDULAR_SIMD_ROWS 1

namespace pendular::core::simd {

/// x, y, z of the 3-vector at p in lanes 0-2 and zero in lane 3, reading nothing past p[2]
/// (a masked load: the last sphere's record may end the allocation).
inline __m256d load3(const double* p) {
#if defined(__AVX512VL__)
    return _mm256_maskz_loadu_pd(0x7, p);
#else
    return _mm256_maskload_pd(p, _mm256_setr_epi64x(-1, -1, -1, 0));
#endif
}

/// Rows r0..r3 (x y z, lane 3 ignored) stored as columns: x[0..3], y[0..3], z[0..3].
inline void store_columns(__m256d r0, __m256d r1, __m256d r2, __m256d r3, double* x, double* y,
                          double* z) {
    const __m256d t0 = _mm256_unpacklo_pd(r0, r1); // x0 x1 z0 z1
    const __m256d t1 = _mm256_unpackhi_pd(r0, r1); // y0 y1 -  -
    const __m256d t2 = _mm256_unpacklo_pd(r2, r3); // x2 x3 z2 z3
    const __m256d t3 = _mm256_unpackhi_pd(r2, r3); // y2 y3 -  -
    _mm256_storeu_pd(x, _mm256_permute2f128_pd(t0, t2, 0x20));
    _mm256_storeu_pd(y, _mm256_permute2f128_pd(t1, t3, 0x20));
    _mm256_storeu_pd(z, _mm256_permute2f128_pd(t0, t2, 0x31));
}

/// Columns x[0..3], y[0..3], z[0..3] as four rows (x y z 0): store_columns' inverse.
inline void load_rows(const double* x, const double* y, const double* z, __m256d (&rows)[4]) {
    const __m256d vx = _mm256_loadu_pd(x), vy = _mm256_loadu_pd(y), vz = _mm256_loadu_pd(z);
    const __m256d zero = _mm256_setzero_pd();
    const __m256d t0 = _mm256_unpacklo_pd(vx, vy);   // x0 y0 x2 y2
    const __m256d t1 = _mm256_unpackhi_pd(vx, vy);   // x1 y1 x3 y3
    const __m256d t2 = _mm256_unpacklo_pd(vz, zero); // z0 0 z2 0
    const __m256d t3 = _mm256_unpackhi_pd(vz, zero); // z1 0 z3 0
    rows[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    rows[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    rows[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    rows[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

#if defined(__AVX512F__)
/// Eight lanes of three columns (x[0..7], y[0..7], z[0..7]) stored as eight 3-vectors, the
/// 24 doubles at `out` (three 512-bit stores instead of 24 scalar ones).
inline void store_vec3x8(__m512d x, __m512d y, __m512d z, double* out) {
    // Each output register: x and y lanes from one two-source permute, z inserted by a masked
    // one. Index bit 3 picks the second source.
    const __m512i xy0 = _mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10);
    const __m512i z0 = _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 0, 0);
    const __m512i xy1 = _mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5);
    const __m512i z1 = _mm512_setr_epi64(2, 0, 0, 3, 0, 0, 4, 0);
    const __m512i xy2 = _mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0);
    const __m512i z2 = _mm512_setr_epi64(0, 5, 0, 0, 6, 0, 0, 7);
    _mm512_storeu_pd(out,
                     _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(x, xy0, y), 0x24, z0, z));
    _mm512_storeu_pd(out + 8,
                     _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(x, xy1, y), 0x49, z1, z));
    _mm512_storeu_pd(out + 16,
                     _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(x, xy2, y), 0x92, z2, z));
}
#endif

} // namespace pendular::core::simd
#endif
