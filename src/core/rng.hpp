#pragma once
/// Reproducible random numbers: same seed, same numbers on every platform
/// (std:: distributions are implementation-defined, so we map the raw 64-bit stream ourselves).
#include <cstdint>
#include <random>

namespace pendular::core {

/// Seeded generator with platform-independent uniform deviates.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}
    /// Uniform on [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    /// Uniform on [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Standard normal deviate (Box-Muller, deterministic).
    double normal();

private:
    std::mt19937_64 engine_;
};

} // namespace pendular::core
