#pragma once
/// BridgeCurve: the force-gap and volume-gap curves of one pair of spheres, stored as Chebyshev
/// series in u = sqrt(1 - D/D_rupture). This is what a bridge law precomputes per pair when the
/// bridge forms (prepare) and what the hot loop evaluates every step (eval_curve, ~10-20 ns).
///
/// Why u: at fixed suction the gap has a fold at rupture, D ~ D_rup - a (d1 - d1*)^2, so force
/// and volume behave like sqrt(D_rup - D) in D but are smooth (analytic) in u. A Chebyshev
/// series of modest degree is therefore uniformly accurate up to the rupture point itself.
#include <array>
#include <cmath>
#include <cstddef>

namespace pendular::capillary {

/// Result of one evaluation in the hot loop.
struct BridgeSample {
    double force;  ///< capillary force, N, attractive > 0
    double volume; ///< liquid volume of the bridge, m^3
};

/// Number of Chebyshev coefficients per curve (degree curve_order - 1).
inline constexpr int curve_order = 16;

/// Per-pair curves (SI units). 34 doubles = 272 bytes.
struct BridgeCurve {
    double rupture_gap = 0;     ///< D_rupture, m: the bridge exists for gap <= rupture_gap
    double inv_rupture_gap = 0; ///< 1 / rupture_gap, 1/m
    std::array<double, curve_order> force{};  ///< Chebyshev coefficients of F(t), N
    std::array<double, curve_order> volume{}; ///< Chebyshev coefficients of V(t), m^3
};

/// u at Chebyshev-Gauss-Lobatto node j (j = 0 .. curve_order-1): u_0 = 1 (contact, D = 0),
/// u_last = 0 (rupture). D_j = D_rupture (1 - u_j^2).
inline double curve_node_u(int j) {
    return 0.5 * (1.0 + std::cos(3.141592653589793 * j / (curve_order - 1)));
}

/// Chebyshev coefficients from values at the Lobatto nodes (discrete cosine transform, type I).
std::array<double, curve_order> chebyshev_fit(const std::array<double, curve_order>& values);

/// Builds a curve from a rupture gap (m) and a sampler f(j) -> BridgeSample at node j, i.e. at
/// gap D_j = rupture_gap * (1 - curve_node_u(j)^2).
template <class Sampler> BridgeCurve make_curve(double rupture_gap, Sampler&& sample) {
    std::array<double, curve_order> f{}, v{};
    for (int j = 0; j < curve_order; ++j) {
        const BridgeSample s = sample(j);
        f[j] = s.force;
        v[j] = s.volume;
    }
    BridgeCurve c;
    c.rupture_gap = rupture_gap;
    c.inv_rupture_gap = rupture_gap > 0 ? 1.0 / rupture_gap : 0.0;
    c.force = chebyshev_fit(f);
    c.volume = chebyshev_fit(v);
    return c;
}

/// Force and volume at surface gap D (m). D <= 0 gives the values at D = 0 (paper: the force is
/// constant over the elastic overlap); D > rupture_gap is the caller's responsibility (the
/// bridge has broken) and gives the values at rupture. Pure, branch-light, no allocation.
inline BridgeSample eval_curve(const BridgeCurve& c, double gap) {
    double x = gap * c.inv_rupture_gap;
    x = x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
    const double t = 2.0 * std::sqrt(1.0 - x) - 1.0, t2 = 2.0 * t;
    // Clenshaw recurrences for both series, interleaved.
    double bf1 = 0, bf2 = 0, bv1 = 0, bv2 = 0;
    for (int k = curve_order - 1; k >= 1; --k) {
        const double bf = c.force[k] + t2 * bf1 - bf2;
        const double bv = c.volume[k] + t2 * bv1 - bv2;
        bf2 = bf1;
        bf1 = bf;
        bv2 = bv1;
        bv1 = bv;
    }
    return {c.force[0] + t * bf1 - bf2, c.volume[0] + t * bv1 - bv2};
}

/// Force only (N) at surface gap D (m), as eval_curve: the per-step hot path, which needs no
/// volume (volumes are refreshed for the analyses only).
inline double eval_curve_force(const BridgeCurve& c, double gap) {
    double x = gap * c.inv_rupture_gap;
    x = x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
    const double t = 2.0 * std::sqrt(1.0 - x) - 1.0, t2 = 2.0 * t;
    double b1 = 0, b2 = 0;
    for (int k = curve_order - 1; k >= 1; --k) {
        const double b = c.force[k] + t2 * b1 - b2;
        b2 = b1;
        b1 = b;
    }
    return c.force[0] + t * b1 - b2;
}

/// eval_curve_force on n curves, curves[q] at gaps[q], into out[q]: the same operations on
/// each (the same bits), four recurrences interleaved. One Clenshaw recurrence is a chain of
/// 15 dependent multiply-adds, bound by their latency; four independent ones fill the
/// pipeline (the stretched bridges of a sheared sample cost a fifth of a wet step when
/// evaluated one after another).
inline void eval_curve_forces(const BridgeCurve* const* curves, const double* gaps, double* out,
                              std::size_t n) {
    constexpr int w = 4;
    std::size_t q = 0;
    for (; q + w <= n; q += w) {
        const BridgeCurve* c[w];
        double t[w], t2[w], b1[w], b2[w];
        for (int u = 0; u < w; ++u) {
            c[u] = curves[q + u];
            double x = gaps[q + u] * c[u]->inv_rupture_gap;
            x = x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
            t[u] = 2.0 * std::sqrt(1.0 - x) - 1.0;
            t2[u] = 2.0 * t[u];
            b1[u] = b2[u] = 0.0;
        }
        for (int k = curve_order - 1; k >= 1; --k)
            for (int u = 0; u < w; ++u) {
                const double b = c[u]->force[k] + t2[u] * b1[u] - b2[u];
                b2[u] = b1[u];
                b1[u] = b;
            }
        for (int u = 0; u < w; ++u) out[q + u] = c[u]->force[0] + t[u] * b1[u] - b2[u];
    }
    for (; q < n; ++q) out[q] = eval_curve_force(*curves[q], gaps[q]);
}

} // namespace pendular::capillary
