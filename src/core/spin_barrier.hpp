#pragma once
/// SpinBarrier: a barrier for the threads of one OpenMP region that spins on one shared
/// counter. libgomp's `#pragma omp barrier` took 1.3-1.4 us with 2 threads on the 2-core VMs of
/// this project, this one 0.4 us (a cache line's round trip between the cores is 0.15-0.22 us);
/// a dry step waits at three of them. Memory effects are those of a barrier: every write a
/// thread made before wait() is visible to every thread after it.
///
/// After about 80 us of spinning a waiting thread yields its core (a step waits far less at
/// its barriers), so that a team with more threads than free cores still makes progress (as
/// libgomp's spin-then-sleep does).
#include <atomic>
#include <thread>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace pendular {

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
            generation_.store(generation + 1, std::memory_order_release);
            return;
        }
        for (unsigned spins = 0; generation_.load(std::memory_order_acquire) == generation;
             ++spins) {
            if (spins < spins_before_yield) {
#if defined(__x86_64__) || defined(__i386__)
                _mm_pause();
#endif
            } else {
                std::this_thread::yield();
            }
        }
    }

private:
    static constexpr unsigned spins_before_yield = 1u << 12; // ~80 us of `pause` here
    alignas(64) std::atomic<unsigned> arrived_{0};
    alignas(64) std::atomic<unsigned> generation_{0};
};

} // namespace pendular
