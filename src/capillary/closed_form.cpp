/// Closed-form bridge approximations (see closed_form.hpp).
#include "capillary/closed_form.hpp"

#include "capillary/root_finding.hpp"
#include "core/math.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pendular::capillary {
using namespace pendular::core;
namespace {

double cap(double d) {
    const double c = std::cos(d);
    return pi * (1 - c) * (1 - c) * (2 + c) / 3;
}

// Fills volume, area, force and suction of a toroidal bridge with known fill, rho and neck.
ToroidalBridge finish(ToroidalBridge b, double theta) {
    if (!(b.rho > 0 && b.neck > 0)) return b;
    const double a = b.rho * std::cos(b.fill + theta); // half width of the liquid column
    const double yc = b.neck + b.rho;                  // height of the arc's centre
    const double root = std::sqrt(std::max(0.0, b.rho * b.rho - a * a));
    const double arc_int = a * root + b.rho * b.rho * std::asin(std::clamp(a / b.rho, -1.0, 1.0));
    const double v_rev =
        pi * (2 * a * (yc * yc + b.rho * b.rho) - 2 * a * a * a / 3 - 2 * yc * arc_int);
    b.volume = v_rev - 2 * cap(b.fill);
    const double half_angle = std::asin(std::clamp(a / b.rho, -1.0, 1.0));
    b.area = 2 * 2 * pi * b.rho * (yc * half_angle - a); // Pappus, both halves
    b.force = 2 * pi * b.neck + pi * b.suction * b.neck * b.neck;
    b.valid = std::isfinite(b.volume) && b.volume > 0 && b.force > 0;
    return b;
}

constexpr double fill_lo = 1e-3;

} // namespace

double derjaguin_radius(double r1, double r2) {
    return 2 * r1 * r2 / (r1 + r2);
}

ToroidalBridge toroidal_from_geometry(double fill, double gap, double theta) {
    ToroidalBridge b;
    b.fill = fill;
    b.gap = gap;
    const double c = std::cos(fill + theta);
    if (!(c > 0)) return b;
    b.rho = ((1 - std::cos(fill)) + 0.5 * gap) / c;
    b.neck = std::sin(fill) - b.rho * (1 - std::sin(fill + theta));
    b.suction = 1 / b.rho - 1 / b.neck;
    return finish(b, theta);
}

ToroidalBridge toroidal_from_suction(double fill, double suction, double theta) {
    // 1/rho - 1/(sin d - rho k) = s is a quadratic in rho: s k rho^2 - (1 + k + s sin d) rho +
    // sin d = 0; the smaller root (written without cancellation) has y0 > 0.
    ToroidalBridge b;
    b.fill = fill;
    b.suction = suction;
    const double k = 1 - std::sin(fill + theta), sd = std::sin(fill);
    const double A = 1 + k + suction * sd;
    const double disc = A * A - 4 * suction * k * sd;
    if (!(disc >= 0) || !(std::cos(fill + theta) > 0)) return b;
    b.rho = 2 * sd / (A + std::sqrt(disc));
    b.neck = sd - b.rho * k;
    b.gap = 2 * (b.rho * std::cos(fill + theta) - (1 - std::cos(fill)));
    return finish(b, theta);
}

ToroidalBridge toroidal_rupture(double suction, double theta) {
    const double hi = 0.5 * pi - theta - 1e-6;
    const int n = 64;
    double best = fill_lo, best_gap = -std::numeric_limits<double>::max();
    for (int k = 0; k < n; ++k) {
        const double d = fill_lo + (hi - fill_lo) * k / (n - 1);
        const ToroidalBridge b = toroidal_from_suction(d, suction, theta);
        if (b.valid && b.gap > best_gap) {
            best_gap = b.gap;
            best = d;
        }
    }
    const double step = (hi - fill_lo) / (n - 1);
    auto f = [&](double d) {
        const ToroidalBridge b = toroidal_from_suction(d, suction, theta);
        return b.valid ? -b.gap : std::numeric_limits<double>::max();
    };
    const double d =
        brent_minimize(f, std::max(fill_lo, best - step), std::min(hi, best + step), 1e-12).first;
    ToroidalBridge b = toroidal_from_suction(d, suction, theta);
    if (!b.valid || b.gap < best_gap) b = toroidal_from_suction(best, suction, theta);
    return b;
}

ToroidalBridge toroidal_at_suction(double gap, double suction, double theta) {
    const ToroidalBridge r = toroidal_rupture(suction, theta);
    gap = std::max(gap, 0.0);
    if (!r.valid || gap > r.gap) return {};
    const double hi = 0.5 * pi - theta - 1e-6;
    auto f = [&](double d) {
        const ToroidalBridge b = toroidal_from_suction(d, suction, theta);
        return b.valid ? b.gap - gap : -1.0;
    };
    const int n = 64;
    double a = r.fill;
    for (int k = 1; k <= n; ++k) {
        const double d = r.fill + (hi - r.fill) * k / n;
        const double fd = f(d);
        if (fd < 0)
            return toroidal_from_suction(brent_root(f, a, d, f(a), fd, 1e-14), suction, theta);
        a = d;
    }
    return {};
}

ToroidalBridge toroidal_at_volume(double volume, double gap, double theta) {
    gap = std::max(gap, 0.0);
    const double hi = 0.5 * pi - theta - 1e-6;
    auto f = [&](double d) {
        const ToroidalBridge b = toroidal_from_geometry(d, gap, theta);
        return b.valid ? b.volume - volume : -volume;
    };
    const int n = 64;
    double a = fill_lo, fa = f(a);
    for (int k = 1; k <= n; ++k) {
        const double d = fill_lo + (hi - fill_lo) * k / n;
        const double fd = f(d);
        if (fa < 0 && fd >= 0)
            return toroidal_from_geometry(brent_root(f, a, d, fa, fd, 1e-14), gap, theta);
        a = d;
        fa = fd;
    }
    return {};
}

double willett_force(double radius, double volume, double gap, double gamma, double theta) {
    const double S = 0.5 * std::max(gap, 0.0) * std::sqrt(radius / volume);
    return 2 * pi * radius * gamma * std::cos(theta) / (1 + 2.1 * S + 10 * S * S);
}

double rabinovich_force(double radius, double volume, double gap, double gamma, double theta) {
    const double D = std::max(gap, 0.0);
    // q - D = D(-1 + sqrt(1 + 2V/(pi R D^2))) = 2 d_sp, written so that D = 0 is regular.
    const double q = std::sqrt(D * D + 2 * volume / (pi * radius));
    return 2 * pi * radius * gamma * std::cos(theta) / (1 + D / (q - D));
}

double rabinovich_filling_term(double radius, double volume, double gap, double gamma,
                               double theta) {
    const double D = std::max(gap, 0.0);
    const double q = std::sqrt(D * D + 2 * volume / (pi * radius));
    const double alpha = std::sqrt(2 * (q - D) / radius);
    return 2 * pi * radius * gamma * std::sin(alpha) * std::sin(theta + alpha);
}

double lian_rupture_distance(double volume, double theta) {
    return (1 + 0.5 * theta) * std::cbrt(volume);
}

} // namespace pendular::capillary
