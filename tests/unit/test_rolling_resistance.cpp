// Rolling resistance (contact/rolling_resistance.hpp): two like spheres rolling on each other
// without sliding carry a moment that grows as -k_r times their relative rotation, k_r =
// 2.25 k_n mu_r^2 R*^2, up to mu_r R* Fn, then slides at that limit; it acts as a couple
// (+M on j, -M on i); a twist about the normal is not resisted; a wall opposes the spin with
// the limit alone.
#include "io/dem_scenario.hpp"
#include "support/dem_fixtures.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::contact;
using namespace pendular::drivers;

namespace {
/// Two fixed spheres of radius r overlapping by `overlap` along x, spun as two gears about
/// `axis` (w_j = w axis, w_i = -w axis: their contact points move together).
Simulation rolling_pair(const std::string& law, double mu_r, Vec3 axis, double w) {
    ContactParams params = io::default_dem_config().contact;
    params.poisson_ratio = 0.25;
    params.rolling_friction = mu_r;
    auto sim = test::empty_simulation(params, 1.0, law);
    const double r = 2e-5, overlap = 1e-8;
    sim.particles.add(Vec3(0, 0, 0), r);
    sim.particles.add(Vec3(2 * r - overlap, 0, 0), r);
    auto& p = sim.particles;
    for (int k = 0; k < 2; ++k) { // held in place, spins kept
        p.inv_mass[k] = 0.0;
        p.inv_inertia[k] = 0.0;
    }
    p.w[1] = w * axis;
    p.w[0] = -w * axis;
    sim.dt = 1e-8;
    sim.refresh_neighbors();
    return sim;
}
} // namespace

TEST(RollingResistance, ElasticThenAtTheLimitAsACouple) {
    for (const std::string law : {"linear-coulomb", "hertz-mindlin"}) {
        SCOPED_TRACE(law);
        // 1e-4 rad of relative rotation per step: the limit (4.4e-3 rad) in 44 steps.
        const double mu_r = 0.1, w = 5000.0, r = 2e-5, overlap = 1e-8, rs = 0.5 * r;
        Simulation sim = rolling_pair(law, mu_r, Vec3(0, 0, 1), w);
        const ContactParams params = sim.contact->params();
        // The law's normal stiffness and force at this overlap.
        double kn = 0.0, fn = 0.0;
        if (law == "linear-coulomb") {
            kn = 2.0 * params.young_modulus * rs;
            fn = kn * overlap;
        } else {
            const double e_star = params.young_modulus / (2.0 * (1.0 - 0.0625));
            kn = 2.0 * e_star * std::sqrt(rs * overlap);
            fn = 4.0 / 3.0 * e_star * std::sqrt(rs) * std::pow(overlap, 1.5);
        }
        const double kr = 2.25 * kn * mu_r * mu_r * rs * rs, limit = mu_r * rs * fn;
        const int steps = 5;
        for (int s = 0; s < steps; ++s) sim.advance();
        const double elastic = kr * steps * sim.dt * 2.0 * w; // relative rotation 2 w t
        ASSERT_LT(elastic, limit) << "still elastic after a few steps";
        const Vec3 m = sim.pairs.rolling[0];
        EXPECT_NEAR(m.z(), -elastic, 1e-12 * elastic);
        EXPECT_EQ(m.x(), 0.0);
        EXPECT_EQ(m.y(), 0.0);
        EXPECT_EQ(sim.pairs.shear[0].norm(), 0.0) << "gears: no tangential slip";
        EXPECT_NEAR(sim.particles.torque[1].z(), m.z(), 1e-12 * elastic); // +M on j
        EXPECT_NEAR(sim.particles.torque[0].z(), -m.z(), 1e-12 * elastic);
        const int to_limit = int(std::ceil(limit / (kr * sim.dt * 2.0 * w)));
        for (int s = 0; s < to_limit + 10; ++s) sim.advance();
        EXPECT_NEAR(sim.pairs.rolling[0].norm(), limit, 1e-12 * limit) << "slides at the limit";
        EXPECT_LT(sim.pairs.rolling[0].z(), 0.0) << "opposes the relative rotation";
    }
}

TEST(RollingResistance, TwistAboutTheNormalIsFree) {
    Simulation sim = rolling_pair("hertz-mindlin", 0.1, Vec3(1, 0, 0), 50.0);
    for (int s = 0; s < 20; ++s) sim.advance();
    EXPECT_EQ(sim.pairs.rolling[0].norm(), 0.0);
}

TEST(RollingResistance, OffCarriesNoMoment) {
    Simulation sim = rolling_pair("hertz-mindlin", 0.0, Vec3(0, 0, 1), 50.0);
    for (int s = 0; s < 20; ++s) sim.advance();
    EXPECT_TRUE(sim.pairs.rolling.empty()) << "no rolling moments held without the law";
    EXPECT_EQ(sim.particles.torque[1].norm(), 0.0);
}

// A sphere spinning in the plane of the wall it is pressed on: the wall's rolling spring
// (R* = R, the wall does not turn) loads as -k_r w_t t up to mu_r R Fn; a spin about the
// wall's normal is not resisted; the spring's slide counts as friction.
TEST(RollingResistance, WallSpringUpToTheLimit) {
    ContactParams params = io::default_dem_config().contact;
    params.rolling_friction = 0.2;
    const double box = 1e-3, r = 2e-5, overlap = 1e-8, w = 5000.0;
    auto sim = test::empty_simulation(params, box, "linear-coulomb");
    sim.particles.add(Vec3(-box + r - overlap, 0, 0), r);
    auto& p = sim.particles;
    p.inv_mass[0] = 0.0;
    p.inv_inertia[0] = 0.0;
    p.w[0] = Vec3(7.0, 0.0, w); // the x part spins about the wall's normal: not resisted
    sim.dt = 1e-8;
    sim.refresh_neighbors();
    sim.advance();
    // The overlap as the engine reads it from the positions (1e-11 from `overlap`).
    const double d = sim.wall_contacts.overlap[0];
    ASSERT_NEAR(d, overlap, 1e-10 * overlap);
    const double kn = 2.0 * params.young_modulus * r, fn = kn * d;
    const double kr = 2.25 * kn * 0.04 * r * r, limit = 0.2 * r * fn;
    const double first = kr * sim.dt * w;
    ASSERT_LT(first, limit);
    EXPECT_NEAR(sim.wall_contacts.rolling[0].z(), -first, 1e-12 * first);
    EXPECT_EQ(sim.wall_contacts.rolling[0].x(), 0.0);
    EXPECT_NEAR(p.torque[0].z(), -first, 1e-12 * first);
    EXPECT_EQ(sim.wall_contacts.friction_power[0], 0.0) << "elastic: nothing dissipated yet";
    const int to_limit = int(std::ceil(limit / first));
    for (int s = 0; s < to_limit + 5; ++s) sim.advance();
    EXPECT_NEAR(sim.wall_contacts.rolling[0].z(), -limit, 1e-12 * limit);
    EXPECT_NEAR(p.torque[0].z(), -limit, 1e-12 * limit);
    // Sliding at the limit: the trial exceeds it by k_r w dt, which dissipates limit x that
    // slip over the step.
    EXPECT_NEAR(sim.wall_contacts.friction_power[0], limit * w, 1e-9 * limit * w);
}
