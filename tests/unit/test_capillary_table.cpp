// BridgeTable and the hot-path laws: interpolation against direct solves within the written
// bound, cache round trip, range errors, law symmetry and overlap handling.
#include "capillary/bridge_law.hpp"
#include "capillary/bridge_table.hpp"
#include "capillary/closed_form.hpp"
#include "core/error.hpp"
#include "core/math.hpp"
#include "core/rng.hpp"
#include "support/cache_dir.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::capillary;

namespace {
double rel(double a, double b) {
    return std::fabs(a / b - 1);
}
// The test's own cache folder (support/test_main.cpp).
std::string temp_cache() {
    return test::cache_dir("suction-table");
}
// The paper's sample: radii 12.5-40 um, du = 10 kPa, gamma = 0.073 N/m.
BridgeTableSpec paper_spec(double theta_deg) {
    BridgeTableSpec s;
    s.theta = deg_to_rad(theta_deg);
    s.ratio_max = 3.2;
    s.suction_min = 1e4 * 12.5e-6 / 0.073;
    s.suction_max = 1e4 * 40e-6 / 0.073;
    s.step = 0.2;
    return s;
}
} // namespace

// Off-grid points drawn at random (not the cell centres the bound was measured at), at gaps up
// to 0.99 D_rupture: every error must lie within the written bound, and the bound must meet the
// issue's 0.1 % target.
TEST(BridgeTable, InterpolationWithinWrittenBound) {
    for (double theta_deg : {0.0, 40.0}) {
        const BridgeTable t = BridgeTable::build(paper_spec(theta_deg));
        const TableErrorBound& b = t.error_bound();
        EXPECT_LE(b.force, 1e-3);
        EXPECT_LE(b.volume, 1e-3);
        EXPECT_LE(b.rupture, 1e-3);
        EXPECT_GT(b.checks, 50);
        Rng rng(7);
        for (int k = 0; k < 30; ++k) {
            const double ratio = std::exp(rng.uniform(0, std::log(3.2)));
            const double s = std::exp(rng.uniform(std::log(1.72), std::log(5.47)));
            const LaplaceYoungSolver solver({ratio, s, deg_to_rad(theta_deg)});
            const BridgeCurve c = t.curve(ratio, s);
            const double drup = solver.rupture().gap;
            EXPECT_LE(rel(c.rupture_gap, drup), b.rupture) << ratio << " " << s;
            const double frac = rng.uniform(0, 0.99);
            const ProfileSolution p = solver.at_gap(frac * drup);
            ASSERT_TRUE(p.valid);
            const BridgeSample e = eval_curve(c, frac * drup);
            EXPECT_LE(rel(e.force, p.force), b.force) << ratio << " " << s << " " << frac;
            EXPECT_LE(rel(e.volume, p.volume), b.volume) << ratio << " " << s << " " << frac;
        }
    }
}

TEST(BridgeTable, OutsideRangeIsAnErrorNamingTheRange) {
    const BridgeTable t = BridgeTable::build(paper_spec(0));
    try {
        t.curve(10.0, 2.0);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "ratio");
        EXPECT_NE(std::string(e.what()).find("range"), std::string::npos);
    }
    EXPECT_THROW(t.curve(1.5, 100.0), InputError);
    EXPECT_THROW(t.curve(1.5, 0.01), InputError);
}

// The cache returns the identical table, keyed by every parameter, with the bound beside it.
TEST(BridgeTable, CacheRoundTrip) {
    const std::string dir = temp_cache();
    const BridgeTable a = BridgeTable::load_or_build(paper_spec(10), dir);
    ASSERT_FALSE(a.cache_file().empty());
    const BridgeTable b = BridgeTable::load_or_build(paper_spec(10), dir);
    EXPECT_EQ(b.build_seconds(), 0.0); // loaded
    const BridgeCurve ca = a.curve(1.7, 3.3), cb = b.curve(1.7, 3.3);
    EXPECT_EQ(ca.rupture_gap, cb.rupture_gap);
    EXPECT_EQ(ca.force, cb.force);
    EXPECT_EQ(b.error_bound().force, a.error_bound().force);
    std::string meta = a.cache_file();
    meta.replace(meta.size() - 4, 4, ".json");
    std::ifstream in(meta);
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("error_bound").at("force").get<double>(), a.error_bound().force);
    EXPECT_NE(BridgeTable::key(paper_spec(10)), BridgeTable::key(paper_spec(11)));
    std::filesystem::remove_all(dir);
}

namespace {
std::vector<char> file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
} // namespace

// A cache damaged without changing its size (one byte of the nodes flipped) fails the
// checksum its description carries: the table is rebuilt, says so once on stderr, and the
// rebuilt table and its cache file are those of the first build, byte for byte (the build is
// deterministic). Oracle: the bytes written by the first, fresh build.
TEST(BridgeTable, DamagedCacheFailsItsChecksumAndIsRebuilt) {
    const std::string dir = temp_cache(); // this process's own folder
    BridgeTableSpec spec = paper_spec(20);
    spec.ratio_max = 1.5; // a small table: the test builds it twice
    spec.suction_max = 2.5;
    const BridgeTable a = BridgeTable::load_or_build(spec, dir);
    ASSERT_FALSE(a.cache_file().empty());
    const std::vector<char> fresh = file_bytes(a.cache_file());
    std::string meta = a.cache_file();
    meta.replace(meta.size() - 4, 4, ".json");
    {
        std::ifstream in(meta);
        const auto j = nlohmann::json::parse(in);
        EXPECT_EQ(j.at("format_version").get<int>(), 3);
        EXPECT_EQ(j.at("nodes_fnv1a64").get<std::string>().size(), 16u);
    }
    std::vector<char> damaged = fresh;
    damaged[damaged.size() / 2] ^= 0x10; // one bit of one node: same size, plausible value
    std::ofstream(a.cache_file(), std::ios::binary)
        .write(damaged.data(), std::streamsize(damaged.size()));

    testing::internal::CaptureStderr();
    const BridgeTable b = BridgeTable::load_or_build(spec, dir);
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_GT(b.build_seconds(), 0.0) << "rebuilt, not read";
    EXPECT_NE(said.find("checksum"), std::string::npos) << said;
    EXPECT_NE(said.find(a.cache_file()), std::string::npos) << said;
    EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
    EXPECT_EQ(file_bytes(b.cache_file()), fresh) << "the cache is rewritten as built";
    for (double ratio : {1.0, 1.23, 1.5})
        for (double s : {1.72, 2.1, 2.5}) {
            const BridgeCurve ca = a.curve(ratio, s), cb = b.curve(ratio, s);
            EXPECT_EQ(ca.rupture_gap, cb.rupture_gap);
            EXPECT_EQ(ca.force, cb.force);
            EXPECT_EQ(ca.volume, cb.volume);
        }

    // Repaired: the next load reads it, silently.
    testing::internal::CaptureStderr();
    const BridgeTable c = BridgeTable::load_or_build(spec, dir);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_EQ(c.build_seconds(), 0.0);
    std::filesystem::remove_all(dir);
}

TEST(SuctionBridgeLaw, ExactLawMatchesDirectSolveAndIsSymmetric) {
    BridgeLawSpec spec{"exact", 1e4, 0.073, 0.0, 12.5e-6, 40e-6, temp_cache(), 0.2};
    const SuctionBridgeLaw law(spec);
    ASSERT_NE(law.error_bound(), nullptr);
    const auto& b = *law.error_bound();
    const auto p = law.prepare(30e-6, 15e-6), q = law.prepare(15e-6, 30e-6);
    EXPECT_EQ(p.force, q.force);
    BridgeQuery bq;
    bq.r1 = 15e-6;
    bq.r2 = 30e-6;
    bq.suction = 1e4;
    bq.gap = 0;
    const BridgeState s0 = solve_bridge("exact", bq);
    EXPECT_LE(rel(law.rupture_gap(p), s0.rupture_distance), b.rupture);
    for (double f : {0.0, 0.3, 0.7, 0.95}) {
        bq.gap = f * s0.rupture_distance;
        const BridgeState s = solve_bridge("exact", bq);
        const BridgeSample e = law.eval(p, bq.gap);
        EXPECT_LE(rel(e.force, s.force), b.force) << f;
        EXPECT_LE(rel(e.volume, s.volume), b.volume) << f;
    }
    // overlap: the values at contact (spec: D <= 0 -> D = 0)
    EXPECT_EQ(law.eval(p, -1e-7).force, law.eval(p, 0.0).force);
    EXPECT_THROW(law.prepare(5e-6, 20e-6), InputError);
    std::filesystem::remove_all(spec.cache_dir);
}

TEST(SuctionBridgeLaw, ClosedFormLawsMatchTheirDirectFormulas) {
    for (const char* model : {"toroidal", "willett", "rabinovich"}) {
        const SuctionBridgeLaw law({model, 1e4, 0.073, 20.0, 10e-6, 40e-6, "", 0.2});
        EXPECT_EQ(law.error_bound(), nullptr);
        const auto p = law.prepare(12e-6, 33e-6);
        BridgeQuery q;
        q.r1 = 12e-6;
        q.r2 = 33e-6;
        q.suction = 1e4;
        q.theta = deg_to_rad(20);
        for (double f : {0.0, 0.5, 0.9}) {
            q.gap = f * law.rupture_gap(p);
            const BridgeState s = solve_bridge(model, q);
            ASSERT_TRUE(s.exists);
            EXPECT_LT(rel(law.eval(p, q.gap).force, s.force), 1e-6) << model << " " << f;
            EXPECT_LT(rel(law.eval(p, q.gap).volume, s.volume), 1e-6) << model << " " << f;
        }
    }
    EXPECT_THROW(SuctionBridgeLaw({"bogus", 1e4, 0.073, 0.0, 1e-5, 2e-5, "", 0.2}), InputError);
    EXPECT_THROW(SuctionBridgeLaw({"toroidal", -1, 0.073, 0.0, 1e-5, 2e-5, "", 0.2}), InputError);
    EXPECT_THROW(SuctionBridgeLaw({"toroidal", 1e4, 0.073, 90.0, 1e-5, 2e-5, "", 0.2}), InputError);
    EXPECT_THROW(SuctionBridgeLaw({"toroidal", 1e4, 0.073, 0.0, 1e-6, 2e-4, "", 0.2}), InputError);
}

TEST(VolumeBridgeLaw, CurvesMatchDirectVolumeControlledSolves) {
    const double v = 1.2e-15;
    for (const char* model : {"exact", "toroidal", "willett"}) {
        BridgeLawSpec spec{model, 0, 0.073, 0.0, 0, 0, "", 0.2};
        spec.volume_direct = true; // the exact model's reference path (no table)
        const VolumeBridgeLaw law(spec);
        const auto p = law.prepare(25e-6, 20e-6, v);
        BridgeQuery q;
        q.r1 = 20e-6;
        q.r2 = 25e-6;
        q.volume = v;
        for (double f : {0.0, 0.4, 0.8}) {
            q.gap = f * law.rupture_gap(p);
            const BridgeState s = solve_bridge(model, q);
            const BridgeSample e = law.eval(p, q.gap);
            EXPECT_EQ(e.volume, v);
            EXPECT_LT(rel(e.force, s.force), 2e-4) << model << " " << f; // series, degree 15
            if (std::string(model) != "willett") {
                EXPECT_NEAR(law.suction(p, q.gap), s.suction, 1e-4 * std::fabs(s.suction) + 1.0);
            }
        }
        EXPECT_NEAR(law.rupture_gap(p), solve_bridge(model, q).rupture_distance,
                    1e-6 * law.rupture_gap(p));
    }
}

// Very unequal spheres (ratio up to 50) are covered with the same accuracy.
TEST(BridgeTable, RatioFiftyWithinTarget) {
    BridgeTableSpec s;
    s.theta = deg_to_rad(30);
    s.ratio_max = 50;
    s.suction_min = 0.5;
    s.suction_max = 1.5;
    const BridgeTable t = BridgeTable::build(s);
    EXPECT_GE(t.ratio_max(), 50);
    EXPECT_LE(t.error_bound().force, 1e-3);
    EXPECT_LE(t.error_bound().volume, 1e-3);
    EXPECT_LE(t.error_bound().rupture, 1e-3);
    const LaplaceYoungSolver solver({37.0, 0.9, s.theta});
    const BridgeCurve c = t.curve(37.0, 0.9);
    const double gap = 0.6 * solver.rupture().gap;
    EXPECT_LE(rel(eval_curve(c, gap).force, solver.at_gap(gap).force), t.error_bound().force);
}

// Closed forms: their known limits and mutual consistency.
TEST(ClosedForms, LimitsAndConsistency) {
    const double R = 1e-5, g = 0.073, th = deg_to_rad(25);
    EXPECT_NEAR(willett_force(R, 1e-16, 0.0, g, th), 2 * pi * R * g * std::cos(th), 1e-18);
    EXPECT_NEAR(rabinovich_force(R, 1e-16, 0.0, g, th), 2 * pi * R * g * std::cos(th), 1e-18);
    EXPECT_LT(willett_force(R, 1e-16, 1e-6, g, th), willett_force(R, 1e-16, 0.0, g, th));
    EXPECT_DOUBLE_EQ(lian_rupture_distance(8e-18, 0.0), 2e-6);
    EXPECT_DOUBLE_EQ(derjaguin_radius(R, R), R);
    // the suction-based and geometry-based toroidal bridges describe the same state
    const ToroidalBridge a = toroidal_from_suction(0.4, 3.0, th);
    ASSERT_TRUE(a.valid);
    const ToroidalBridge b = toroidal_from_geometry(0.4, a.gap, th);
    EXPECT_NEAR(b.suction, 3.0, 1e-10);
    EXPECT_NEAR(b.force, a.force, 1e-10);
    EXPECT_NEAR(b.volume, a.volume, 1e-12);
    const ToroidalBridge c = toroidal_at_volume(a.volume, a.gap, th);
    EXPECT_NEAR(c.fill, 0.4, 1e-9);
    // stable branch: larger filling angle than the fold
    const ToroidalBridge r = toroidal_rupture(3.0, th);
    EXPECT_GT(toroidal_at_suction(0.5 * r.gap, 3.0, th).fill, r.fill);
}

// The wet step evaluates its stretched bridges four at a time (eval_curve_forces): the same
// operations as eval_curve_force one by one, so the same bits, at every list length, for
// gaps at contact, within the curve and past rupture.
TEST(BridgeCurve, InterleavedEvaluationEqualsOneByOne) {
    Rng rng(3);
    std::vector<BridgeCurve> curves(13);
    for (BridgeCurve& c : curves) {
        c.rupture_gap = rng.uniform(1e-7, 1e-5);
        c.inv_rupture_gap = 1.0 / c.rupture_gap;
        for (double& a : c.force) a = rng.uniform(-1e-4, 1e-4);
    }
    for (std::size_t n = 0; n <= curves.size(); ++n) {
        std::vector<const BridgeCurve*> list;
        std::vector<double> gaps, out(n, -1.0);
        for (std::size_t q = 0; q < n; ++q) {
            list.push_back(&curves[q]);
            gaps.push_back(curves[q].rupture_gap * rng.uniform(-0.2, 1.2));
        }
        eval_curve_forces(list.data(), gaps.data(), out.data(), n);
        for (std::size_t q = 0; q < n; ++q) {
            const double one = eval_curve_force(curves[q], gaps[q]);
            EXPECT_EQ(std::memcmp(&out[q], &one, sizeof(double)), 0) << n << " " << q;
        }
    }
}
