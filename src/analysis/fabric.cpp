#include "analysis/fabric.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::analysis {

OrientationHistogram orientation_histogram(const std::vector<Vec3>& n,
                                           const std::vector<double>& fl, int bins, int axis) {
    OrientationHistogram h;
    h.theta_edges.resize(bins + 1);
    for (int b = 0; b <= bins; ++b) h.theta_edges[b] = 90.0 * b / bins;
    h.count.assign(bins, 0);
    h.density.assign(bins, 0.0);
    h.density_error.assign(bins, 0.0);
    h.mean_fl.assign(bins, 0.0);
    std::vector<double> sum_fl(bins, 0.0);
    double total_fl = 0.0;
    for (std::size_t k = 0; k < n.size(); ++k) {
        const double c = std::min(1.0, std::abs(n[k][axis]));
        const double theta = rad_to_deg(std::acos(c));
        const int b = std::min(bins - 1, static_cast<int>(theta / 90.0 * bins));
        ++h.count[b];
        sum_fl[b] += fl[k];
        total_fl += fl[k];
    }
    h.total = static_cast<long>(n.size());
    if (h.total == 0) return h;
    const double mean_all = total_fl / double(h.total);
    for (int b = 0; b < bins; ++b) {
        // Fraction of the hemisphere's solid angle in the band: cos(theta1) - cos(theta2).
        const double omega =
            std::cos(deg_to_rad(h.theta_edges[b])) - std::cos(deg_to_rad(h.theta_edges[b + 1]));
        const double frac = double(h.count[b]) / double(h.total);
        h.density[b] = frac / omega;
        h.density_error[b] = std::sqrt(double(h.count[b])) / double(h.total) / omega;
        if (h.count[b] > 0 && mean_all != 0.0)
            h.mean_fl[b] = sum_fl[b] / double(h.count[b]) / mean_all;
    }
    return h;
}

FabricSnapshot fabric_snapshot(const Simulation& sim, int bins) {
    const auto& t = sim.pairs;
    std::vector<Vec3> nc, nm;
    std::vector<double> flc, flm;
    for (std::size_t c = 0; c < t.size(); ++c) {
        if (t.gap[c] < 0.0) {
            nc.push_back(t.normal[c]);
            flc.push_back(t.contact_force(c).dot(t.normal[c]) *
                          (t.gap[c] + sim.particles.radius[t.i[c]] + sim.particles.radius[t.j[c]]));
        }
        if (t.bridge[c]) {
            nm.push_back(t.normal[c]);
            flm.push_back(t.f_cap[c] *
                          (t.gap[c] + sim.particles.radius[t.i[c]] + sim.particles.radius[t.j[c]]));
        }
    }
    return {orientation_histogram(nc, flc, bins), orientation_histogram(nm, flm, bins)};
}

} // namespace pendular::analysis
