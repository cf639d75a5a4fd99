// Linear Coulomb law: elastic values, the Coulomb cap, shear-spring objectivity, third law.
#include "contact/linear_coulomb.hpp"
#include "core/rng.hpp"
#include "io/dem_scenario.hpp"
#include "support/dem_fixtures.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::contact;
using namespace pendular::drivers;
using namespace pendular::io;

TEST(LinearCoulomb, NormalStiffnessAndElasticShear) {
    ContactParams p = io::default_dem_config().contact;
    LinearCoulomb law(p);
    const double r1 = 1e-5, r2 = 3e-5;
    EXPECT_DOUBLE_EQ(law.kn(r1, r2), 2.0 * 1.5e8 * r1 * r2 / (r1 + r2)); // eq. 10
    Vec3 shear = Vec3::Zero();
    const Vec3 n(0, 0, 1);
    const double overlap = 1e-8;
    const Vec3 du(1e-10, 0, 0); // small: stays elastic
    const Vec3 f = law.eval(r1, r2, overlap, n, du, shear);
    EXPECT_DOUBLE_EQ(f[2], law.kn(r1, r2) * overlap);
    EXPECT_DOUBLE_EQ(f[0], -0.5 * law.kn(r1, r2) * 1e-10); // dFt = -Kt dUt, Kt = 0.5 Kn
}

// The shear force grows by Kt per unit slip until |Ft| = tan(phi) Fn, then stays there.
TEST(LinearCoulomb, SlidingThreshold) {
    ContactParams p = io::default_dem_config().contact;
    p.friction_angle = 30.0;
    LinearCoulomb law(p);
    const double r = 2e-5, overlap = 1e-8;
    const Vec3 n(1, 0, 0);
    const double fn = law.kn(r, r) * overlap;
    const double cap = std::tan(deg_to_rad(30.0)) * fn;
    const double kt = 0.5 * law.kn(r, r);
    Vec3 shear = Vec3::Zero();
    const double step = cap / kt / 50.0; // reach the cap in 50 increments
    for (int k = 1; k <= 100; ++k) {
        const Vec3 f = law.eval(r, r, overlap, n, Vec3(0, step, 0), shear);
        const double expected = std::min(k * step * kt, cap);
        EXPECT_NEAR(-f[1], expected, 1e-12 * cap) << "increment " << k;
        EXPECT_LE(shear.norm(), cap * (1 + 1e-14));
    }
    // Reversing the slip unloads elastically from the cap.
    const Vec3 f = law.eval(r, r, overlap, n, Vec3(0, -step, 0), shear);
    EXPECT_NEAR(-f[1], cap - step * kt, 1e-12 * cap);
}

// A loaded contact rotated rigidly as a whole (positions, velocities and spins of a rigid
// rotation) must carry its shear force along: same magnitude, rotated direction.
TEST(ContactPass, ShearSpringObjectivityUnderRigidRotation) {
    ContactParams p = io::default_dem_config().contact;
    p.friction_angle = 89.0; // never slides here
    auto sim = test::empty_simulation(p);
    const double r = 2e-5, overlap = 2e-8;
    sim.particles.add(Vec3(0, 0, 0), r);
    sim.particles.add(Vec3(2 * r - overlap, 0, 0), r);
    sim.dt = 1e-9;
    sim.refresh_neighbors();
    // Load the spring: sphere 1 slides along +y for a while.
    sim.particles.v[1] = Vec3(0, 1e-3, 0);
    for (int s = 0; s < 10; ++s) {
        sim.compute_forces();
        sim.particles.x[1] += sim.dt * sim.particles.v[1];
    }
    sim.particles.v[1].setZero();
    sim.compute_forces();
    const Vec3 s0 = sim.pairs.shear[0];
    ASSERT_GT(s0.norm(), 0.0);
    // Rigid rotation about z through the origin at rate omega, in small steps.
    const double omega = 2e3; // rad/s
    const Vec3 w(0, 0, omega);
    const int steps = 2000;
    for (int s = 0; s < steps; ++s) {
        for (int i = 0; i < 2; ++i) {
            sim.particles.w[i] = w;
            sim.particles.v[i] = w.cross(sim.particles.x[i]);
        }
        sim.compute_forces();
        const Eigen::AngleAxisd rot(omega * sim.dt, Vec3::UnitZ());
        for (int i = 0; i < 2; ++i) sim.particles.x[i] = rot * sim.particles.x[i];
    }
    sim.compute_forces();
    const double angle = omega * sim.dt * steps;
    const Vec3 expected = Eigen::AngleAxisd(angle, Vec3::UnitZ()) * s0;
    const Vec3 got = sim.pairs.shear[0];
    EXPECT_NEAR(got.norm(), s0.norm(), 1e-9 * s0.norm());
    EXPECT_LT((got - expected).norm(), 2e-3 * s0.norm()) << "rotated by " << angle << " rad";
    EXPECT_NEAR(got.dot(sim.pairs.normal[0]), 0.0, 1e-12 * s0.norm());
}

// A loaded pair rotated rigidly about an axis with a component along the contact normal: the
// spring must turn with the rigid rotation, tilt and twist alike (contact_pass.hpp turns it by
// the tilt of the normal, then by the mean spin about the normal). Sphere 1 sits on +x, so the
// normal is x; the axis (1, 0, 1)/sqrt(2) tilts the normal (its z part) and spins the contact
// about it (its x part). Returns the spring after a rotation by `angle` in `steps` equal steps,
// and (in `expected`) the spring rotated exactly (Rodrigues' formula: Eigen's AngleAxis).
namespace {
Vec3 rigidly_rotated_spring(double angle, int steps, Vec3& expected, Vec3& normal) {
    ContactParams p = io::default_dem_config().contact;
    p.friction_angle = 89.0; // never slides here
    auto sim = test::empty_simulation(p);
    const double r = 2e-5, overlap = 2e-8;
    sim.particles.add(Vec3(0, 0, 0), r);
    sim.particles.add(Vec3(2 * r - overlap, 0, 0), r);
    sim.dt = 1e-9;
    sim.refresh_neighbors();
    // Load the spring: sphere 1 slides along +y and +z, so that the spring has a part along
    // the axis's tangential direction (z) and one across it (y).
    sim.particles.v[1] = Vec3(0, 1e-3, 0.5e-3);
    for (int s = 0; s < 10; ++s) {
        sim.compute_forces();
        sim.particles.x[1] += sim.dt * sim.particles.v[1];
    }
    sim.particles.v[1].setZero();
    sim.compute_forces();
    const Vec3 s0 = sim.pairs.shear[0];
    const Vec3 axis = Vec3(1, 0, 1).normalized();
    const double omega = angle / (steps * sim.dt); // rad/s
    const Eigen::AngleAxisd step_rotation(omega * sim.dt, axis);
    for (int s = 0; s < steps; ++s) {
        for (int i = 0; i < 2; ++i) {
            sim.particles.w[i] = omega * axis;
            sim.particles.v[i] = (omega * axis).cross(sim.particles.x[i]);
        }
        sim.compute_forces(); // the spin part of this step's rotation
        for (int i = 0; i < 2; ++i) sim.particles.x[i] = step_rotation * sim.particles.x[i];
    }
    // At rest: this last pass adds the tilt of the last step only, so the spring has been
    // turned by `steps` tilts and `steps` spins, the rotation by `angle`.
    for (int i = 0; i < 2; ++i) {
        sim.particles.w[i].setZero();
        sim.particles.v[i].setZero();
    }
    sim.compute_forces();
    expected = Eigen::AngleAxisd(angle, axis) * s0;
    normal = sim.pairs.normal[0];
    return sim.pairs.shear[0];
}
} // namespace

// The incremental rotation turns the spring by the tilt, then by the twist, each to first
// order, then restores its length; the composition of the two turns differs from the one rigid
// rotation by half their commutator, O((omega dt)^2) per step with a fixed sign, so the spring
// is off the Rodrigues-rotated one by O(angle omega dt) after `angle`: first order in the step.
// Measured (angle 1 rad, omega dt = 1e-3 and 2.5e-4): 1.002e-4 and 2.501e-5 of |s|, i.e.
// 0.100 angle omega dt, observed order 1.001. Without the twist term (checked by deleting it)
// the error is the twist part of the rotation itself, 0.7 rad whatever the step: order 0.
TEST(ContactPass, ShearSpringTurnsWithARotationAboutAnAxisAlongTheNormal) {
    const double angle = 1.0; // rad
    Vec3 expected, normal;
    const Vec3 coarse = rigidly_rotated_spring(angle, 1000, expected, normal);
    const double s = expected.norm();
    const double e_coarse = (coarse - expected).norm() / s;
    const Vec3 fine = rigidly_rotated_spring(angle, 4000, expected, normal);
    const double e_fine = (fine - expected).norm() / s;
    // First order: a step four times smaller, an error four times smaller (order 1.001
    // measured; the band leaves room for the higher-order terms, and a second-order scheme
    // (order 2) or an error that does not shrink (order 0) both fall outside it).
    const double order = std::log(e_coarse / e_fine) / std::log(4.0);
    EXPECT_NEAR(order, 1.0, 0.1) << "errors " << e_coarse << ", " << e_fine;
    // Its size: 0.100 angle omega dt measured; twice that bounds it.
    EXPECT_LT(e_fine, 0.2 * angle * angle / 4000) << e_fine;
    EXPECT_LT(e_coarse, 0.2 * angle * angle / 1000) << e_coarse;
    // The length is kept (rescaled every step; 4e-12 of |s| measured after 4000 rescales,
    // round-off) and the spring stays in the contact plane.
    EXPECT_NEAR(fine.norm(), s, 1e-10 * s);
    EXPECT_NEAR(fine.dot(normal), 0.0, 1e-12 * s);
}

// `count` spheres of radius 15-30 um at random in a 0.2 mm cube (overlapping: a dense
// cluster of contacts).
namespace {
void add_random_cluster(Simulation& sim, Rng& rng, int count) {
    for (int k = 0; k < count; ++k)
        sim.particles.add(Vec3(rng.uniform(0, 2e-4), rng.uniform(0, 2e-4), rng.uniform(0, 2e-4)),
                          rng.uniform(1.5e-5, 3e-5));
}
} // namespace

// Pair forces are equal and opposite, and their moments balance: in a random dense cluster
// the total force and the total moment about the origin vanish to round-off.
TEST(ContactPass, NewtonThirdLaw) {
    ContactParams p = io::default_dem_config().contact;
    auto sim = test::empty_simulation(p);
    Rng rng(7);
    add_random_cluster(sim, rng, 200);
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        sim.particles.v[i] = Vec3(rng.normal(), rng.normal(), rng.normal()) * 1e-3;
        sim.particles.w[i] = Vec3(rng.normal(), rng.normal(), rng.normal()) * 10.0;
    }
    sim.dt = 1e-9;
    sim.refresh_neighbors();
    for (int s = 0; s < 5; ++s) sim.compute_forces(); // build shear history
    Vec3 f = Vec3::Zero(), m = Vec3::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        f += sim.particles.f[i];
        m += sim.particles.torque[i] + sim.particles.x[i].cross(sim.particles.f[i]);
        scale += sim.particles.f[i].norm();
    }
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(f.norm(), 1e-12 * scale);
    EXPECT_LT(m.norm(), 1e-12 * scale * 2e-4);
}

// The contact pass slides only the lanes whose spring passes the Coulomb cap (a list of those
// lanes, then the forces of all): in a cluster whose contacts slide and stick side by side in
// the same blocks, every spring ends on or inside the cap, and the sliding ones on it.
TEST(ContactPass, SlidingAndStickingLanesSideBySide) {
    ContactParams p = io::default_dem_config().contact;
    p.friction_angle = 0.5;
    auto sim = test::empty_simulation(p);
    Rng rng(11);
    add_random_cluster(sim, rng, 300);
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        // Speeds over five decades: slow pairs stick, fast ones slide.
        const double speed = std::pow(10.0, rng.uniform(-4.0, 1.0));
        sim.particles.v[i] = speed * Vec3(rng.normal(), rng.normal(), rng.normal());
    }
    sim.dt = 1e-8;
    sim.refresh_neighbors();
    for (int s = 0; s < 3; ++s) sim.compute_forces();
    const LinearCoulomb law(p);
    const auto& t = sim.pairs;
    int sliding = 0, sticking = 0;
    for (std::size_t c = 0; c < t.size(); ++c) {
        if (!(t.gap[c] < 0.0)) continue;
        const double r1 = sim.particles.radius[t.i[c]], r2 = sim.particles.radius[t.j[c]];
        const double cap = law.slip_limit(law.kn(r1, r2) * -t.gap[c]);
        const double s = t.shear[c].norm();
        ASSERT_LE(s, cap * (1.0 + 1e-12)) << "pair " << c;
        if (s >= cap * (1.0 - 1e-12))
            ++sliding;
        else
            ++sticking;
    }
    EXPECT_GE(sliding, 20);
    EXPECT_GE(sticking, 20);
}
