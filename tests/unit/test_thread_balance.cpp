// ThreadBalance: contiguous ranges that cover the loop exactly, and that follow the threads'
// measured speeds.
#include "core/thread_balance.hpp"

#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;

namespace {
/// Feeds `calls` measurements in which thread t runs `speed[t]` items per second.
void measure(ThreadBalance& b, std::size_t n, const std::vector<double>& speed, int calls) {
    const int nt = int(speed.size());
    b.prepare(nt);
    for (int k = 0; k < calls; ++k) {
        for (int t = 0; t < nt; ++t) {
            const std::size_t items = b.begin(n, t + 1, nt) - b.begin(n, t, nt);
            b.record(t, items, double(items) / speed[std::size_t(t)]);
        }
        b.update(nt);
    }
}
} // namespace

TEST(ThreadBalance, EqualRangesUntilMeasured) {
    const ThreadBalance b;
    EXPECT_EQ(b.begin(10, 0, 2), 0u);
    EXPECT_EQ(b.begin(10, 1, 2), 5u);
    EXPECT_EQ(b.begin(10, 2, 2), 10u);
    EXPECT_EQ(b.begin(7, 1, 3), 2u);
    EXPECT_EQ(b.begin(7, 3, 3), 7u);
}

TEST(ThreadBalance, RangesFollowTheMeasuredSpeeds) {
    ThreadBalance b;
    const std::size_t n = 10000;
    measure(b, n, {2.0, 1.0}, 200); // thread 0 twice as fast: two thirds of the items
    EXPECT_NEAR(b.share(0, 2), 2.0 / 3.0, 1e-3);
    EXPECT_NEAR(double(b.begin(n, 1, 2)), 2.0 / 3.0 * n, 2.0);
    // The ranges tile [0, n) without gap or overlap.
    EXPECT_EQ(b.begin(n, 0, 2), 0u);
    EXPECT_EQ(b.begin(n, 2, 2), n);
    // The speeds swap: the split follows.
    measure(b, n, {1.0, 3.0}, 200);
    EXPECT_NEAR(b.share(1, 2), 0.75, 1e-3);
}

TEST(ThreadBalance, NoThreadIsStarved) {
    ThreadBalance b;
    measure(b, 1000, {1000.0, 1.0}, 500); // thread 1 all but stopped (preempted, say)
    EXPECT_GE(b.share(1, 2), 0.25 / 2 - 1e-9) << "a quarter of an equal share at least";
    EXPECT_GT(b.begin(1000, 2, 2), b.begin(1000, 1, 2));
}

TEST(ThreadBalance, AThreadWithoutMeasurementKeepsTheSplit) {
    ThreadBalance b;
    measure(b, 100, {2.0, 1.0}, 50);
    const double before = b.share(0, 2);
    b.record(0, 60, 1.0);
    b.record(1, 0, 0.0); // no items: no speed
    b.update(2);
    EXPECT_DOUBLE_EQ(b.share(0, 2), before);
}
