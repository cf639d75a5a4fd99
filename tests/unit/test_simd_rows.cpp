// The contact pass's row moves (core/simd_rows.hpp) against the scalar copies they replace.
#include "core/math.hpp"
#include "core/simd_rows.hpp"

#include <gtest/gtest.h>

#include <sys/mman.h>
#include <unistd.h>
#include <vector>

namespace pendular {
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
#else
TEST(SimdRows, NotCompiledWithoutAvx2) {
    GTEST_SKIP() << "this build's target has no AVX2: the contact pass copies component by "
                    "component";
}
#endif

} // namespace
} // namespace pendular
