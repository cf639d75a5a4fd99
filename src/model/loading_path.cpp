#include "model/loading_path.hpp"

#include "core/error.hpp"
#include "core/principal.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace pendular::model {
using namespace pendular::core;

namespace {
constexpr int axis = 1; // axial direction Y, as in the DEM

Mat3 triaxial_stress(double axial, double lateral) {
    Mat3 s = lateral * Mat3::Identity();
    s(axis, axis) = axial;
    return s;
}

/// Solves sigma_yy for the axial strain increment d_eps at constant lateral stress.
/// Returns the accepted trial and the number of evaluations, or nothing when not converged.
std::optional<Trial> solve_axial(const Assembly& a, double d_eps, double stiffness_guess,
                                 int& evaluations) {
    const double lateral = a.stress()(0, 0);
    const double s0 = a.stress()(axis, axis);
    const double tol = 1e-9 * std::abs(d_eps) + 1e-15;
    evaluations = 0;
    auto g = [&](double s, Trial& t) {
        ++evaluations;
        t = a.evaluate(triaxial_stress(s, lateral));
        return t.d_strain(axis, axis) - d_eps;
    };
    Trial t_lo, t_hi, t;
    double x0 = s0, g0 = g(x0, t_lo);
    if (std::abs(g0) < tol) return t_lo;
    // Bracket: the axial strain increases with sigma_yy.
    double step = std::max(stiffness_guess * std::abs(d_eps), 1e-9 * std::abs(s0) + 1e-6);
    double x1 = g0 < 0 ? x0 + step : x0 - step;
    double g1 = g(x1, t_hi);
    int expand = 0;
    while (g0 * g1 > 0 && expand++ < 60) {
        x0 = x1;
        g0 = g1;
        t_lo = t_hi;
        step *= 2.0;
        x1 = g0 < 0 ? x0 + step : x0 - step;
        g1 = g(x1, t_hi);
    }
    if (g0 * g1 > 0) return std::nullopt;
    // Illinois regula falsi on [x0, x1].
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        const double x = (x0 * g1 - x1 * g0) / (g1 - g0);
        const double gx = g(x, t);
        if (std::abs(gx) < tol || std::abs(x1 - x0) < 1e-13 * std::abs(x)) return t;
        if (gx * g1 > 0) {
            x1 = x;
            g1 = gx;
            if (side == -1) g0 *= 0.5;
            side = -1;
        } else {
            x0 = x;
            g0 = gx;
            if (side == 1) g1 *= 0.5;
            side = 1;
        }
    }
    return std::nullopt;
}
} // namespace

std::vector<std::string> series_columns() {
    return {"stage",      "step",   "eps_axial", "eps_lateral",    "eps_vol",
            "void_ratio", "q",      "p",         "sigma_1",        "sigma_3",
            "saturation", "cap_s1", "cap_s2",    "sigma_star_1",   "sigma_star_3",
            "p_star",     "e_c",    "tan_phi_p", "plastic_planes", "iterations"};
}

std::vector<double> series_values(const SeriesRow& r) {
    return {static_cast<double>(r.step),
            r.eps_axial,
            r.eps_lateral,
            r.eps_vol,
            r.void_ratio,
            r.q,
            r.p,
            r.sigma_1,
            r.sigma_3,
            r.saturation,
            r.cap_s1,
            r.cap_s2,
            r.sigma_star_1,
            r.sigma_star_3,
            r.p_star,
            r.e_c,
            r.tan_phi_p,
            static_cast<double>(r.plastic_planes),
            static_cast<double>(r.iterations)};
}

SeriesRow describe(const Assembly& a, const std::string& stage, long step, const Mat3& strain0,
                   int iterations) {
    SeriesRow r;
    r.stage = stage;
    r.step = step;
    const Mat3 de = a.strain() - strain0;
    r.eps_axial = de(axis, axis);
    r.eps_lateral = 0.5 * (de(0, 0) + de(2, 2));
    r.eps_vol = de.trace();
    r.void_ratio = a.void_ratio();
    const auto s = axial_lateral_principal(a.stress(), axis);
    r.sigma_1 = s.axial;
    r.sigma_3 = s.lateral;
    r.q = s.axial - s.lateral;
    r.p = a.stress().trace() / 3.0;
    r.saturation = a.saturation();
    const Mat3 cap = a.capillary_stress();
    const auto c = axial_lateral_principal(cap, axis);
    r.cap_s1 = c.axial;
    r.cap_s2 = c.lateral;
    const auto ss = axial_lateral_principal(a.intergranular_stress(), axis);
    r.sigma_star_1 = ss.axial;
    r.sigma_star_3 = ss.lateral;
    r.p_star = a.intergranular_stress().trace() / 3.0;
    r.e_c = a.critical_void_ratio();
    r.tan_phi_p = a.tan_phi_p();
    r.plastic_planes = a.plastic_planes();
    r.iterations = iterations;
    return r;
}

void isotropic_path(Assembly& a, double p_target, std::vector<SeriesRow>& rows) {
    const Mat3 zero = a.strain();
    const double p_start = a.stress().trace() / 3.0;
    const double inc = a.config().isotropic_increment;
    const long n = std::max(1L, static_cast<long>(std::ceil(std::abs(p_target - p_start) / inc)));
    rows.push_back(describe(a, "isotropic", 0, zero, 0));
    for (long k = 1; k <= n; ++k) {
        const double p = p_start + (p_target - p_start) * static_cast<double>(k) / n;
        a.commit(a.evaluate(p * Mat3::Identity()));
        if (k == n || k % a.config().output_every == 0)
            rows.push_back(describe(a, "isotropic", k, zero, 1));
    }
}

TestSummary triaxial_path(Assembly& a, std::vector<SeriesRow>& rows) {
    const ModelConfig& cfg = a.config();
    const Mat3 zero = a.strain();
    TestSummary sum;
    sum.void_ratio_initial = a.void_ratio();
    sum.saturation_initial = a.saturation();
    sum.sigma_cap_initial_mean = a.capillary_stress().trace() / 3.0;
    rows.push_back(describe(a, "triaxial", 0, zero, 0));
    const double target = cfg.final_axial_strain;
    const double base = cfg.strain_increment;
    // Initial axial stiffness from the macroscopic tangent compliance (then the last secant).
    double stiffness = 1.0 / std::max(a.tangent_compliance()(axis, axis), 1e-30);
    long step = 0;
    double eps = 0.0;
    auto track = [&](const SeriesRow& r) {
        if (r.q > sum.q_peak) {
            sum.q_peak = r.q;
            sum.eps_axial_at_q_peak = r.eps_axial;
        }
        const double phi =
            rad_to_deg(std::asin(std::clamp(r.q / (r.sigma_1 + r.sigma_3), -1.0, 1.0)));
        const double phis = rad_to_deg(std::asin(std::clamp(
            (r.sigma_star_1 - r.sigma_star_3) / (r.sigma_star_1 + r.sigma_star_3), -1.0, 1.0)));
        sum.friction_angle_peak = std::max(sum.friction_angle_peak, phi);
        sum.friction_angle_peak_intergranular =
            std::max(sum.friction_angle_peak_intergranular, phis);
    };
    while (eps < target - 1e-12 * target) {
        const double d_eps = std::min(base, target - eps);
        // Sub-stepping by halving: a stack of pending increments.
        std::vector<std::pair<double, int>> pending{{d_eps, 0}};
        int last_evals = 0;
        while (!pending.empty()) {
            auto [d, level] = pending.back();
            pending.pop_back();
            int evals = 0;
            auto trial = solve_axial(a, d, stiffness, evals);
            last_evals += evals;
            if (!trial) {
                if (level >= cfg.max_halvings)
                    throw NumericalError("model triaxial: increment at eps_axial = " +
                                         std::to_string(eps) + " did not converge after " +
                                         std::to_string(level) + " halvings (sigma_yy solve)");
                ++sum.halvings;
                pending.push_back({0.5 * d, level + 1});
                pending.push_back({0.5 * d, level + 1});
                continue;
            }
            const double ds = trial->stress(axis, axis) - a.stress()(axis, axis);
            if (std::abs(d) > 0 && std::abs(ds) > 0) stiffness = std::abs(ds / d);
            a.commit(*trial);
            ++sum.increments;
        }
        eps += d_eps;
        ++step;
        SeriesRow r = describe(a, "triaxial", step, zero, last_evals);
        track(r);
        if (step % cfg.output_every == 0 || eps >= target - 1e-12 * target) rows.push_back(r);
    }
    const SeriesRow& last = rows.back();
    sum.saturation_final = last.saturation;
    sum.eps_vol_final = last.eps_vol;
    sum.q_final = last.q;
    const double cap_mean = (last.cap_s1 + 2.0 * last.cap_s2) / 3.0;
    sum.cap_anisotropy_final =
        std::abs(cap_mean) > 0 ? std::abs(last.cap_s1 - last.cap_s2) / std::abs(cap_mean) : 0.0;
    return sum;
}

TestResult run_test(const ModelConfig& cfg) {
    TestResult res;
    Assembly a(cfg);
    isotropic_path(a, cfg.confining_pressure, res.rows);
    res.summary = triaxial_path(a, res.rows);
    return res;
}

} // namespace pendular::model
