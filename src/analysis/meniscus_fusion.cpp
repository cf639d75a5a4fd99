#include "analysis/meniscus_fusion.hpp"

#include "capillary/closed_form.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::analysis {

double fused_meniscus_fraction(const Simulation& sim, double contact_angle_deg) {
    const auto& t = sim.pairs;
    const auto& p = sim.particles;
    const double theta = deg_to_rad(contact_angle_deg);
    // Filling angle of each bridge on sphere i (fill_i) and on sphere j (fill_j), rad.
    std::vector<double> fill_i(t.size(), 0.0), fill_j(t.size(), 0.0);
    long n_bridges = 0;
    for (std::size_t c = 0; c < t.size(); ++c) {
        if (!t.bridge[c]) continue;
        ++n_bridges;
        const double ri = p.radius[t.i[c]], rj = p.radius[t.j[c]];
        const double rs = capillary::derjaguin_radius(ri, rj);
        const auto tb = capillary::toroidal_at_volume(t.bridge_volume[c] / (rs * rs * rs),
                                                      std::max(0.0, t.gap[c]) / rs, theta);
        const double a = tb.valid ? rs * std::sin(tb.fill) : 0.0;
        fill_i[c] = std::asin(std::min(1.0, a / ri));
        fill_j[c] = std::asin(std::min(1.0, a / rj));
    }
    if (n_bridges == 0) return 0.0;
    std::vector<std::uint8_t> fused(t.size(), 0);
    for (std::size_t s = 0; s < p.size(); ++s) {
        const std::uint32_t b0 = t.csr_offset[s], b1 = t.csr_offset[s + 1];
        for (std::uint32_t a = b0; a < b1; ++a) {
            const std::uint32_t ca = ContactTable::csr_pair(t.csr_contact[a]);
            if (!t.bridge[ca]) continue;
            const Vec3 da = t.i[ca] == s ? t.normal[ca] : Vec3(-t.normal[ca]);
            const double fa = t.i[ca] == s ? fill_i[ca] : fill_j[ca];
            for (std::uint32_t b = a + 1; b < b1; ++b) {
                const std::uint32_t cb = ContactTable::csr_pair(t.csr_contact[b]);
                if (!t.bridge[cb]) continue;
                const Vec3 db = t.i[cb] == s ? t.normal[cb] : Vec3(-t.normal[cb]);
                const double fb = t.i[cb] == s ? fill_i[cb] : fill_j[cb];
                const double angle = std::acos(std::clamp(da.dot(db), -1.0, 1.0));
                if (fa + fb > angle) fused[ca] = fused[cb] = 1;
            }
        }
    }
    long n_fused = 0;
    for (auto f : fused) n_fused += f;
    return double(n_fused) / double(n_bridges);
}

} // namespace pendular::analysis
