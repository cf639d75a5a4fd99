// fused_meniscus_fraction on a hand-built configuration: four equal spheres, three bridged to
// sphere 0 (A along +x, B at 60 deg from A in the xy plane, C along -x) and A touching B,
// so four bridges: 0A, 0B, 0C, AB. The angle between two bridges on one sphere is that of
// their branch directions: on 0, 0A-0B 60 deg, 0A-0C 180 deg, 0B-0C 120 deg; on A, 0A-AB
// 60 deg; on B, 0B-AB 60 deg. Each bridge's volume is the toroidal volume of a filling angle
// chosen by hand (equal spheres: the filling angle is the same on both spheres), so which
// bridges fuse (d_a + d_b > angle) and the fraction follow by hand.
#include "analysis/meniscus_fusion.hpp"
#include "capillary/capillary_pass.hpp"
#include "capillary/closed_form.hpp"
#include "support/dem_fixtures.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <utility>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::drivers;
using namespace pendular::capillary;

namespace {

constexpr double R = 2.5e-5; // m

struct Cluster {
    Simulation sim = test::empty_simulation();
    Cluster() {
        const double d = 2 * R - 1e-9;       // touching: the bridges form at contact
        sim.particles.add(Vec3(0, 0, 0), R); // 0
        sim.particles.add(Vec3(d, 0, 0), R); // A
        sim.particles.add(Vec3(d * std::cos(pi / 3), d * std::sin(pi / 3), 0), R); // B
        sim.particles.add(Vec3(-d, 0, 0), R);                                      // C
        CapillaryPassSpec spec;
        spec.mode = "suction";
        spec.law.model = "rabinovich"; // closed form: the volumes are set below anyway
        spec.law.suction = 1e4;
        spec.law.r_min = R;
        spec.law.r_max = R;
        sim.extra_passes.push_back(make_capillary_pass(spec));
        sim.dt = 1e-9;
        sim.refresh_neighbors();
        sim.compute_forces();
    }
    /// Sets each bridge's volume to the toroidal volume of filling angle `fill_deg[(i, j)]`.
    void fill(const std::map<std::pair<unsigned, unsigned>, double>& fill_deg) {
        auto& t = sim.pairs;
        int bridges = 0;
        for (std::size_t c = 0; c < t.size(); ++c) {
            if (!t.bridge[c]) continue;
            ++bridges;
            const double f = deg_to_rad(fill_deg.at({t.i[c], t.j[c]}));
            const ToroidalBridge b = toroidal_from_geometry(f, 0.0, 0.0);
            ASSERT_TRUE(b.valid);
            t.bridge_volume[c] = b.volume * R * R * R;
        }
        ASSERT_EQ(bridges, 4);
    }
    double fraction() const { return analysis::fused_meniscus_fraction(sim, 0.0); }
};

} // namespace

TEST(MeniscusFusion, FractionOfHandBuiltConfiguration) {
    Cluster c;
    // Small bridges (25 deg each): 25 + 25 < 60 on every sphere, nothing fuses.
    c.fill({{{0, 1}, 25.0}, {{0, 2}, 25.0}, {{0, 3}, 25.0}, {{1, 2}, 25.0}});
    EXPECT_EQ(c.fraction(), 0.0);
    // 35 deg each: 70 > 60 on 0 (0A, 0B), on A (0A, AB) and on B (0B, AB); 0C's neighbours
    // are 120 and 180 deg away: 3 of 4 bridges fused.
    c.fill({{{0, 1}, 35.0}, {{0, 2}, 35.0}, {{0, 3}, 35.0}, {{1, 2}, 35.0}});
    EXPECT_EQ(c.fraction(), 0.75);
    // One large bridge: 0A 45 deg, 0B 20 deg (65 > 60 on 0: both fuse), AB 10 deg (45 + 10
    // on A, 20 + 10 on B: below 60), 0C 10 deg (55 < 180): 2 of 4.
    c.fill({{{0, 1}, 45.0}, {{0, 2}, 20.0}, {{0, 3}, 10.0}, {{1, 2}, 10.0}});
    EXPECT_EQ(c.fraction(), 0.5);
    // No bridges: 0.
    for (auto& b : c.sim.pairs.bridge) b = 0;
    EXPECT_EQ(c.fraction(), 0.0);
}
