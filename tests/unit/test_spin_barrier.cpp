// SpinBarrier: no thread passes before all have arrived, and what each wrote before the
// barrier is what the others read after it, phase after phase, with more threads than cores
// and with threads that sleep while one arrives late.
#include "core/spin_barrier.hpp"

#include <chrono>
#include <gtest/gtest.h>
#include <omp.h>
#include <thread>
#include <vector>

using namespace pendular;
using namespace pendular::core;

TEST(SpinBarrier, NoThreadPassesEarlyAndWritesAreSeen) {
    for (int threads : {2, 3}) { // 3: more threads than the test's cores, waits must yield
        SpinBarrier barrier;
        std::vector<long> slot(std::size_t(threads), -1);
        long mismatches = 0, team = 0;
        constexpr long phases = 3000;
#pragma omp parallel num_threads(threads) reduction(+ : mismatches)
        {
            const int th = omp_get_thread_num(), nt = omp_get_num_threads();
            if (th == 0) team = nt;
            for (long phase = 0; phase < phases; ++phase) {
                // Now and then one thread arrives 2 ms late: the others outlast their spins and
                // sleep, and must be woken.
                if (phase % 300 == 7 && th == int(phase % nt))
                    std::this_thread::sleep_for(std::chrono::milliseconds(2));
                slot[std::size_t(th)] = phase; // plain writes: the barrier orders them
                barrier.wait(nt);
                for (int u = 0; u < nt; ++u) mismatches += slot[std::size_t(u)] != phase;
                barrier.wait(nt); // nobody writes the next phase while another still reads
            }
        }
        EXPECT_EQ(team, threads);
        EXPECT_EQ(mismatches, 0) << threads << " threads";
    }
}
