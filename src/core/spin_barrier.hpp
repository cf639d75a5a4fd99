#pragma once
/// SpinBarrier: a barrier for the threads of one OpenMP region that spins on one shared
/// counter. libgomp's `#pragma omp barrier` took 1.3-1.4 us with 2 threads on the 2-core VMs of
/// this project, this one 0.4 us (a cache line's round trip between the cores is 0.15-0.22 us);
/// a dry step waits at three of them. Memory effects are those of a barrier: every write a
/// thread made before wait() is visible to every thread after it.
///
/// A waiting thread spins for about 80 us (a step waits far less at its barriers), then sleeps
/// until released (a futex). A team with more threads than the process has cores sleeps after
/// a few spins instead, as libgomp throttles its own spinning then: a waiting thread would
/// otherwise burn the time slice of the one it waits for (3 threads on 2 cores, 10 000 spheres:
/// 1.59 ms per step spinning 80 us then yielding, 0.56 ms sleeping, 0.75 ms with libgomp's
/// barriers). OMP_WAIT_POLICY=passive makes it sleep at once.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <string>
#include <thread>
#if defined(__linux__)
#include <climits>
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace pendular::core {

class SpinBarrier {
public:
    /// Waits until `threads` threads (the whole team, each calling once) have arrived.
    void wait(int threads) {
        if (threads <= 1) return;
        const unsigned generation = generation_.load(std::memory_order_acquire);
        if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == unsigned(threads)) {
            // The last to arrive: reset the count for the next use, then release the others
            // (they read the count only after seeing the new generation).
            arrived_.store(0, std::memory_order_relaxed);
            generation_.store(generation + 1, std::memory_order_seq_cst);
            if (sleepers_.load(std::memory_order_seq_cst) > 0) wake_all();
            return;
        }
        const unsigned spins_before_sleep = spin_budget(threads);
        for (unsigned spins = 0; generation_.load(std::memory_order_acquire) == generation;
             ++spins) {
            if (spins < spins_before_sleep) {
#if defined(__x86_64__) || defined(__i386__)
                _mm_pause();
#endif
            } else {
                // Sleep until the generation changes: a thread that has lost its core to another
                // job gets it back sooner than from threads that spin or yield. The releaser
                // either sees this sleeper or the sleeper sees the new generation (both
                // sequentially consistent), and the futex returns at once if it changed.
                sleepers_.fetch_add(1, std::memory_order_seq_cst);
                if (generation_.load(std::memory_order_seq_cst) == generation)
                    sleep_while(generation);
                sleepers_.fetch_sub(1, std::memory_order_seq_cst);
            }
        }
    }

private:
    /// `pause`s before sleeping: 4096 (about 80 us here); 16 with more threads than cores;
    /// none with OMP_WAIT_POLICY=passive, which asks OpenMP's own waits to sleep at once.
    static unsigned spin_budget(int threads) {
        static const int cores = std::max(1, omp_get_num_procs());
        static const bool passive = [] {
            const char* policy = std::getenv("OMP_WAIT_POLICY");
            if (!policy) return false;
            std::string p(policy);
            for (char& c : p) c = char(std::tolower(static_cast<unsigned char>(c)));
            return p == "passive";
        }();
        if (passive) return 0;
        return threads > cores ? 16u : 4096u;
    }
    void sleep_while(unsigned generation) {
#if defined(__linux__)
        syscall(SYS_futex, reinterpret_cast<unsigned*>(&generation_), FUTEX_WAIT_PRIVATE,
                generation, nullptr, nullptr, 0);
#else
        (void)generation;
        std::this_thread::yield();
#endif
    }
    void wake_all() {
#if defined(__linux__)
        syscall(SYS_futex, reinterpret_cast<unsigned*>(&generation_), FUTEX_WAKE_PRIVATE, INT_MAX,
                nullptr, nullptr, 0);
#endif
    }
    alignas(64) std::atomic<unsigned> arrived_{0};
    alignas(64) std::atomic<unsigned> generation_{0};
    alignas(64) std::atomic<int> sleepers_{0};
};

} // namespace pendular::core
