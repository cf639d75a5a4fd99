// Measures the closed-form bridge models against the exact Laplace-Young solution across the
// range of the tables (radius ratio 1-50, dimensionless suction 0.5-100, contact angle 0-60 deg)
// and writes docs/capillary-approximations.md's table (markdown on stdout) and the CSV behind
// its figure (argv[1], default capillary_approximations.csv).
// Run: build/bench/capillary_approximations docs/figures/capillary_approximations.csv
#include "capillary/bridge_model_registry.hpp"
#include "capillary/closed_form.hpp"
#include "capillary/laplace_young_solver.hpp"
#include "core/math.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::capillary;

namespace {
struct Stats {
    std::vector<double> e;
    void add(double v) {
        if (std::isfinite(v)) e.push_back(std::fabs(v));
    }
    double max() const { return e.empty() ? NAN : *std::max_element(e.begin(), e.end()); }
    double median() const {
        if (e.empty()) return NAN;
        std::vector<double> c = e;
        std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
        return c[c.size() / 2];
    }
};
std::string pct(double v) {
    return std::isfinite(v) ? fmt::format("{:.1f} %", 100 * v) : "n/a";
}
} // namespace

int main(int argc, char** argv) {
    const std::string csv_path = argc > 1 ? argv[1] : "capillary_approximations.csv";
    const std::vector<std::string> models{"toroidal", "willett", "rabinovich"};
    const double gamma = 0.073, r1 = 1e-5;
    // suction mode: force and volume at D/D_rup in {0, .25, .5, .75, .9}, rupture distance
    std::map<std::string, Stats> sf, sv, sr, sf_paper, vf, vr;
    std::ofstream csv(csv_path);
    csv << "mode,model,ratio,suction_star,theta_deg,gap_fraction,force_ratio\n";
    for (double ratio : {1.0, 2.0, 3.2, 10.0, 50.0})
        for (double s : {0.5, 1.7, 5.5, 20.0, 100.0})
            for (double theta_deg : {0.0, 30.0, 60.0}) {
                const double theta = deg_to_rad(theta_deg);
                const LaplaceYoungSolver solver({ratio, s, theta});
                double drup;
                try {
                    drup = solver.rupture().gap;
                } catch (const std::exception&) {
                    continue;
                }
                const bool paper = ratio <= 3.2 && s >= 1.7 && s <= 5.5 && theta_deg == 0;
                BridgeQuery q;
                q.r1 = r1;
                q.r2 = ratio * r1;
                q.suction = s * gamma / r1;
                q.theta = theta;
                for (const auto& m : models) {
                    q.gap = 0;
                    const BridgeState c0 = solve_bridge(m, q);
                    sr[m].add(c0.rupture_distance / (drup * r1) - 1);
                }
                for (double f : {0.0, 0.25, 0.5, 0.75, 0.9}) {
                    const ProfileSolution p = solver.at_gap(f * drup);
                    if (!p.valid) continue;
                    q.gap = f * drup * r1;
                    for (const auto& m : models) {
                        const BridgeState c = solve_bridge(m, q);
                        if (!c.exists) continue;
                        const double ef = c.force / (p.force * gamma * r1) - 1;
                        sf[m].add(ef);
                        if (paper) sf_paper[m].add(ef);
                        sv[m].add(c.volume / (p.volume * r1 * r1 * r1) - 1);
                        if ((ratio == 1.0 || ratio == 3.2) && s == 5.5 && theta_deg == 0)
                            csv << fmt::format("suction,{},{},{},{},{},{}\n", m, ratio, s,
                                               theta_deg, f, 1 + ef);
                    }
                }
            }
    // volume mode: force at D/D_rup in {0, .25, .5, .75, .9}; rupture vs Lian / toroidal
    for (double ratio : {1.0, 3.2, 10.0})
        for (double v : {1e-3, 1e-2, 5e-2})
            for (double theta_deg : {0.0, 30.0}) {
                const double theta = deg_to_rad(theta_deg);
                const std::vector<double> fr{0.0, 0.25, 0.5, 0.75, 0.9};
                std::vector<VolumeControlled> ex;
                try {
                    ex = solve_volume_controlled_curve(ratio, theta, v, fr);
                } catch (const std::exception&) {
                    continue;
                }
                BridgeQuery q;
                q.r1 = r1;
                q.r2 = ratio * r1;
                q.theta = theta;
                q.volume = v * r1 * r1 * r1;
                const double drup = ex[0].rupture_gap * r1;
                q.gap = 0;
                for (const auto& m : models)
                    vr[m].add(solve_bridge(m, q).rupture_distance / drup - 1);
                vr["lian"].add(lian_rupture_distance(q.volume, theta) / drup - 1);
                for (std::size_t k = 0; k < fr.size(); ++k) {
                    if (!ex[k].valid) continue;
                    q.gap = fr[k] * drup;
                    for (const auto& m : models) {
                        try {
                            const BridgeState c = solve_bridge(m, q);
                            const double ef = c.force / (ex[k].bridge.force * gamma * r1) - 1;
                            vf[m].add(ef);
                            if (ratio == 1.0 && v == 1e-2 && theta_deg == 0)
                                csv << fmt::format("volume,{},{},{},{},{},{}\n", m, ratio, v,
                                                   theta_deg, fr[k], 1 + ef);
                        } catch (const std::exception&) {
                            // past the model's own rupture: not counted
                        }
                    }
                }
            }
    fmt::print("| model | suction mode: force, median / max | force, paper range, max | volume, "
               "median / max | rupture distance, median / max | volume mode: force, median / max "
               "| volume-mode rupture, median / max |\n|---|---|---|---|---|---|---|\n");
    for (const auto& m : models)
        fmt::print("| {} | {} / {} | {} | {} / {} | {} / {} | {} / {} | {} / {} |\n", m,
                   pct(sf[m].median()), pct(sf[m].max()), pct(sf_paper[m].max()),
                   pct(sv[m].median()), pct(sv[m].max()), pct(sr[m].median()), pct(sr[m].max()),
                   pct(vf[m].median()), pct(vf[m].max()), pct(vr[m].median()), pct(vr[m].max()));
    fmt::print("| lian (rupture only) | | | | | | {} / {} |\n", pct(vr["lian"].median()),
               pct(vr["lian"].max()));
    return 0;
}
