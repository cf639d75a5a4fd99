#include "core/thread_balance.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::core {

namespace {
/// Fraction of the way to the measured shares per call: one step's timing is noisy (an
/// interrupt is a few per cent of a loop), so the split follows a trend over ~10 calls.
constexpr double follow = 0.1;
/// No thread's share goes below this fraction of an equal share (a thread that was preempted
/// once must not be starved of work, and keeps being measured).
constexpr double min_relative_share = 0.25;
} // namespace

double ThreadBalance::share(int t, int nt) const {
    if (int(share_.size()) != nt) return 1.0 / nt;
    return share_[std::size_t(t)];
}

std::size_t ThreadBalance::begin(std::size_t n, int t, int nt) const {
    if (t >= nt) return n;
    if (int(share_.size()) != nt) return n * std::size_t(t) / std::size_t(nt);
    double cumulative = 0.0;
    for (int s = 0; s < t; ++s) cumulative += share_[std::size_t(s)];
    return std::min(n, static_cast<std::size_t>(std::llround(cumulative * double(n))));
}

void ThreadBalance::prepare(int max_threads) {
    if (int(speed_.size()) < max_threads) speed_.assign(std::size_t(max_threads), 0.0);
}

void ThreadBalance::record(int t, std::size_t items, double seconds) {
    speed_[std::size_t(t)] = (items > 0 && seconds > 0.0) ? double(items) / seconds : 0.0;
}

void ThreadBalance::update(int nt) {
    if (nt <= 1) return;
    const std::size_t m = std::size_t(nt);
    if (share_.size() != m) share_.assign(m, 1.0 / nt);
    for (std::size_t t = 0; t < m; ++t)
        if (speed_[t] <= 0.0) return; // a thread without a measurement: keep the split
    // Target shares in proportion to the speeds, those below the floor raised to it and the
    // rest shared among the others in proportion to their speeds (repeat while some fall below).
    const double floor = min_relative_share / nt;
    clamped_.assign(m, 0);
    target_.resize(m);
    for (std::size_t pass = 0; pass < m; ++pass) {
        double free_speed = 0.0, free_share = 1.0;
        for (std::size_t t = 0; t < m; ++t) {
            if (clamped_[t])
                free_share -= floor;
            else
                free_speed += speed_[t];
        }
        bool changed = false;
        for (std::size_t t = 0; t < m; ++t) {
            target_[t] = clamped_[t] ? floor : free_share * speed_[t] / free_speed;
            if (!clamped_[t] && target_[t] < floor) {
                clamped_[t] = 1;
                changed = true;
            }
        }
        if (!changed) break;
    }
    // Targets and shares each sum to 1, and so do their blends.
    for (std::size_t t = 0; t < m; ++t) share_[t] += follow * (target_[t] - share_[t]);
}

} // namespace pendular::core
