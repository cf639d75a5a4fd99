/// Chebyshev fit at Gauss-Lobatto nodes (see bridge_curve.hpp).
#include "capillary/bridge_curve.hpp"

#include "core/math.hpp"

namespace pendular::capillary {
using namespace pendular::core;

std::array<double, curve_order> chebyshev_fit(const std::array<double, curve_order>& values) {
    // Node j sits at t_j = cos(pi j / N), N = curve_order - 1 (t = 2u - 1).
    constexpr int N = curve_order - 1;
    using Matrix = std::array<std::array<double, curve_order>, curve_order>;
    static const Matrix cosines = [] { // cos(pi j k / N), computed once (thread-safe init)
        Matrix m{};
        for (int k = 0; k <= N; ++k)
            for (int j = 0; j <= N; ++j) m[k][j] = std::cos(pi * j * k / N);
        return m;
    }();
    std::array<double, curve_order> c{};
    for (int k = 0; k <= N; ++k) {
        double sum = 0;
        for (int j = 0; j <= N; ++j) {
            const double w = (j == 0 || j == N) ? 0.5 : 1.0;
            sum += w * values[j] * cosines[k][j];
        }
        c[k] = (2.0 / N) * sum * ((k == 0 || k == N) ? 0.5 : 1.0);
    }
    return c;
}

} // namespace pendular::capillary
