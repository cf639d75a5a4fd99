#pragma once
/// ThreadBalance: contiguous per-thread ranges of a parallel loop, sized in proportion to the
/// speed each thread showed on it in the previous calls.
///
/// Why: a static split in equal halves waits for the slowest core at every loop, and cores are
/// not equally fast (a core that also serves interrupts, a busy hyperthread sibling, a noisy
/// neighbour on a shared machine: measured here, one of the two cores ran the step 15-25 %
/// slower than the other). Dynamic scheduling balances but sends each chunk to a different core
/// every step, and the cache misses cost more than the wait (measured: 0.47 -> 0.78 ms per
/// step). Contiguous ranges keep each core on the same spheres and pairs from step to step.
/// Each item is computed the same way whatever range it falls in: results do not depend on
/// the split (bitwise).
#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pendular::core {

class ThreadBalance {
public:
    /// First item of thread t's range of [0, n) with nt threads (t = nt gives n).
    std::size_t begin(std::size_t n, int t, int nt) const;
    /// Sizes the per-thread slots for up to `max_threads` threads (call outside the region).
    void prepare(int max_threads);
    /// Thread t did `items` items in `seconds` (each thread its own slot, inside the region).
    void record(int t, std::size_t items, double seconds);
    /// Moves the shares of the `nt` threads towards their measured speeds (outside the region).
    void update(int nt);
    /// Fraction of the items that thread t gets (equal shares until measured).
    double share(int t, int nt) const;

private:
    std::vector<double> share_;         ///< fraction of the items per thread; sums to 1
    std::vector<double> speed_;         ///< items per second in the last call; 0 = not measured
    std::vector<double> target_;        ///< scratch of update (no allocation per call)
    std::vector<std::uint8_t> clamped_; ///< scratch of update
};

/// balanced_for's part for thread t of nt, inside a parallel region that the caller runs
/// (balance.prepare() before it, balance.update(nt) after): body(begin, end) on the thread's
/// range of [0, n), timed.
template <class Body>
void balanced_range(ThreadBalance& balance, std::size_t n, int t, int nt, Body&& body) {
    const std::size_t first = balance.begin(n, t, nt), last = balance.begin(n, t + 1, nt);
    const double start = omp_get_wtime();
    body(first, last);
    balance.record(t, last - first, omp_get_wtime() - start);
}

/// Runs body(begin, end) on every thread's range of [0, n), timing each thread to rebalance
/// the ranges of the next call.
template <class Body> void balanced_for(ThreadBalance& balance, std::size_t n, Body&& body) {
    balance.prepare(omp_get_max_threads());
    int used = 1;
#pragma omp parallel
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
        if (t == 0) used = nt;
        balanced_range(balance, n, t, nt, body);
    }
    balance.update(used);
}

} // namespace pendular::core
