// The contact pass's row moves (core/simd_rows.hpp) and lane masks (core/lane_mask.hpp)
// against the scalar code they replace.
#include "core/lane_mask.hpp"
#include "core/math.hpp"
#include "core/simd_rows.hpp"

#include <cstring>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sys/mman.h>
#include <unistd.h>
#include <vector>

namespace pendular::core {
namespace {

#if defined(PENDULAR_SIMD_ROWS)
TEST(SimdRows, RowsOfFourVectorsBecomeTheirComponentColumns) {
    std::vector<Vec3> rows;
    for (int u = 0; u < 4; ++u) rows.emplace_back(1.0 + u, -2.5 * u, 1e-300 * (u + 1));
    double x[4], y[4], z[4];
    simd::store_columns(simd::load3(rows[0].data()), simd::load3(rows[1].data()),
                        simd::load3(rows[2].data()), simd::load3(rows[3].data()), x, y, z);
    for (int u = 0; u < 4; ++u) {
        EXPECT_EQ(x[u], rows[u].x());
        EXPECT_EQ(y[u], rows[u].y());
        EXPECT_EQ(z[u], rows[u].z());
    }
}

TEST(SimdRows, LoadReadsNothingPastTheVector) {
    // A record that ends a readable page, the next page unreadable: a plain 256-bit load
    // would fault; the masked load reads the three components and gives zero in lane 4.
    const long page = sysconf(_SC_PAGESIZE);
    void* map = mmap(nullptr, std::size_t(2 * page), PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(map, MAP_FAILED);
    char* base = static_cast<char*>(map);
    ASSERT_EQ(mprotect(base + page, std::size_t(page), PROT_NONE), 0);
    double* record = reinterpret_cast<double*>(base + page) - 3;
    record[0] = 3.0;
    record[1] = -4.0;
    record[2] = 5.0;
    alignas(32) double lanes[4];
    _mm256_store_pd(lanes, simd::load3(record));
    EXPECT_EQ(lanes[0], 3.0);
    EXPECT_EQ(lanes[1], -4.0);
    EXPECT_EQ(lanes[2], 5.0);
    EXPECT_EQ(lanes[3], 0.0);
    munmap(map, std::size_t(2 * page));
}
TEST(SimdRows, ColumnsOfFourLanesBecomeRowsWithAZeroFourthLane) {
    const double x[4] = {1, 2, 3, 4}, y[4] = {-5, -6, -7, -8}, z[4] = {1e-300, 0.5, -0.0, 9};
    __m256d rows[4];
    simd::load_rows(x, y, z, rows);
    for (int u = 0; u < 4; ++u) {
        alignas(32) double r[4];
        _mm256_store_pd(r, rows[u]);
        EXPECT_EQ(r[0], x[u]);
        EXPECT_EQ(r[1], y[u]);
        EXPECT_EQ(r[2], z[u]);
        EXPECT_EQ(r[3], 0.0);
        EXPECT_EQ(std::signbit(r[2]), std::signbit(z[u]));
    }
}
#endif

#if defined(__AVX512F__)
TEST(SimdRows, EightLanesStoredAsEightVectorsAndNothingElse) {
    double cols[3][8];
    for (int a = 0; a < 3; ++a)
        for (int k = 0; k < 8; ++k) cols[a][k] = 100.0 * a + k + 0.25;
    std::vector<double> out(26, -1.0); // one guard value on each side
    simd::store_vec3x8(_mm512_loadu_pd(cols[0]), _mm512_loadu_pd(cols[1]), _mm512_loadu_pd(cols[2]),
                       out.data() + 1);
    EXPECT_EQ(out.front(), -1.0);
    EXPECT_EQ(out.back(), -1.0);
    for (int k = 0; k < 8; ++k)
        for (int a = 0; a < 3; ++a) EXPECT_EQ(out[1 + 3 * k + a], cols[a][k]) << k << " " << a;
}
#else
TEST(SimdRows, EightLanesStoredAsEightVectorsAndNothingElse) {
    GTEST_SKIP() << "this build's target has no AVX-512 (__AVX512F__): the eight-lane stores "
                    "are not compiled";
}
#endif

TEST(LaneMask, MasksAndListsEqualTheScalarTests) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t count : {0u, 1u, 3u, 4u, 5u, 31u, 63u, 64u}) {
        double a[64], b[64];
        for (std::size_t k = 0; k < 64; ++k) {
            a[k] = k % 11 == 5 ? nan : u(rng);
            b[k] = k % 13 == 7 ? nan : (k % 9 == 0 ? a[k] : u(rng));
        }
        a[0] = -0.0; // not negative
        const std::uint64_t less = lanes::less(a, b, count), neg = lanes::negative(a, count);
        std::uint8_t listed[64];
        const std::size_t n = lanes::list(less, listed);
        std::size_t expected = 0;
        for (std::size_t k = 0; k < 64; ++k) {
            const bool in = k < count;
            EXPECT_EQ(bool((less >> k) & 1u), in && a[k] < b[k]) << count << " " << k;
            EXPECT_EQ(bool((neg >> k) & 1u), in && a[k] < 0.0) << count << " " << k;
            if (in && a[k] < b[k]) {
                ASSERT_LT(expected, n);
                EXPECT_EQ(listed[expected], k);
                ++expected;
            }
        }
        EXPECT_EQ(n, expected);
    }
}

// The wet sweep's masks (capillary pass): positive, at_most, nonzero bytes, and the select
// that keeps a lane's value or gives +0.
TEST(LaneMask, WetSweepMasksAndSelectEqualTheScalarTests) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t count : {0u, 1u, 3u, 4u, 5u, 31u, 32u, 33u, 63u, 64u}) {
        double a[64], kept[64];
        std::uint8_t bytes[64];
        for (std::size_t k = 0; k < 64; ++k) {
            a[k] = k % 11 == 5 ? nan : (k % 7 == 3 ? 0.25 : u(rng));
            bytes[k] = k % 3 == 0 ? 0 : std::uint8_t(rng() % 255 + 1);
            kept[k] = 7.0;
        }
        a[1] = -0.0;
        const std::uint64_t pos = lanes::positive(a, count), le = lanes::at_most(a, 0.25, count);
        const std::uint64_t nz = lanes::nonzero(bytes, count);
        lanes::select(nz, a, kept, count);
        for (std::size_t k = 0; k < 64; ++k) {
            const bool in = k < count;
            EXPECT_EQ(bool((pos >> k) & 1u), in && a[k] > 0.0) << count << " " << k;
            EXPECT_EQ(bool((le >> k) & 1u), in && a[k] <= 0.25) << count << " " << k;
            EXPECT_EQ(bool((nz >> k) & 1u), in && bytes[k] != 0) << count << " " << k;
            const double want = !in ? 7.0 : (bytes[k] != 0 ? a[k] : 0.0);
            EXPECT_EQ(std::memcmp(&kept[k], &want, sizeof(double)), 0) << count << " " << k;
        }
    }
}

#if !defined(PENDULAR_SIMD_ROWS)
TEST(SimdRows, NotCompiledWithoutAvx2) {
    GTEST_SKIP() << "this build's target has no AVX2: the contact pass copies component by "
                    "component";
}
#endif

} // namespace
} // namespace pendular::core
