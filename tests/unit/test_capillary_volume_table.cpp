// The exact volume-controlled law's table (VolumeBridgeTable) against direct constant-volume
// solves, and the VolumeBridgeLaw built on it against its reference path and the suction law.
#include "capillary/bridge_law.hpp"
#include "capillary/volume_bridge_table.hpp"
#include "core/error.hpp"
#include "support/cache_dir.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <vector>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::capillary;

namespace {

double rel(double a, double b) {
    return std::fabs(a / b - 1.0);
}

// The test's own cache folder (support/test_main.cpp): each test builds the tables it uses
// and loads only what it wrote itself.
std::string temp_cache() {
    return test::cache_dir("volume-law");
}

// A small table (ratios 1-1.3, V/R1^3 0.03-0.1, coarse steps so that it builds in about a
// second) shared by the tests of this file; its bound is measured, whatever the target.
VolumeTableSpec small_spec() {
    VolumeTableSpec s;
    s.theta = 0.2;
    s.ratio_max = 1.3;
    s.volume_min = 0.03;
    s.volume_max = 0.1;
    s.ratio_step = 0.15;
    s.target_error = 2e-3;
    return s;
}
const VolumeBridgeTable& small_table() {
    static const VolumeBridgeTable t = VolumeBridgeTable::build(small_spec());
    return t;
}

// Two spheres of the paper's sample, and a law whose table covers their contact volumes.
constexpr double r_small = 20e-6, r_large = 24e-6, du = 1e4, gamma_w = 0.073;
BridgeLawSpec pair_spec(const std::string& cache) {
    BridgeLawSpec s{"exact", du, gamma_w, 10.0, r_small, r_large, cache, 0.2};
    s.volume_min = 4e-16; // m^3: V/R1^3 from 0.029 (R1 = 24 um) to 0.15 (R1 = 20 um)
    s.volume_max = 1.2e-15;
    s.volume_table_target = 2e-3; // no refinement: builds in a few seconds
    return s;
}

} // namespace

// The written bound holds at off-grid points that are not the cell centres it was measured at,
// for the force (away from the last 1 %), the suction and the rupture distance.
TEST(VolumeBridgeTable, InterpolationWithinMeasuredBound) {
    const VolumeBridgeTable& t = small_table();
    const VolumeTableErrorBound& b = t.error_bound();
    EXPECT_GT(b.checks, 20);
    ASSERT_EQ(b.force_by_volume.size(), static_cast<std::size_t>(t.volume_nodes() - 1));
    EXPECT_EQ(*std::max_element(b.force_by_volume.begin(), b.force_by_volume.end()), b.force);
    // a coarse grid (ratio step 0.15): still within a few 1e-3 (the paper's table, step 0.1, meets
    // 1e-3: bench_capillary BM_VolumeTableBuildPaperSample)
    EXPECT_LE(b.force, 5e-3);
    EXPECT_LE(b.rupture, 5e-3);
    const std::vector<double> fr{0.0, 0.13, 0.37, 0.71, 0.93, 0.99};
    for (double ratio : {1.03, 1.21})
        for (double v : {0.033, 0.061, 0.093}) {
            const auto direct = solve_volume_controlled_curve(ratio, t.theta(), v, fr);
            const BridgeCurve c = t.curve(ratio, v);
            EXPECT_LE(rel(c.rupture_gap, direct[0].rupture_gap), b.rupture) << ratio << " " << v;
            double s_scale = 0;
            for (const auto& d : direct) s_scale = std::max(s_scale, std::fabs(d.suction));
            for (std::size_t k = 0; k < fr.size(); ++k) {
                ASSERT_TRUE(direct[k].valid);
                const BridgeSample e = eval_curve(c, fr[k] * direct[k].rupture_gap);
                EXPECT_LE(rel(e.force, direct[k].bridge.force), b.force)
                    << "ratio " << ratio << " v " << v << " D/Drup " << fr[k];
                EXPECT_LE(std::fabs(e.volume - direct[k].suction), b.suction * s_scale)
                    << "ratio " << ratio << " v " << v << " D/Drup " << fr[k];
            }
        }
}

// The cache returns the identical table with its bound; a damaged cache is rebuilt, not read.
TEST(VolumeBridgeTable, CacheRoundTripAndDamagedCache) {
    const std::string dir = test::cache_dir("volume-table");
    std::filesystem::remove_all(dir);
    const VolumeBridgeTable a = VolumeBridgeTable::load_or_build(small_spec(), dir);
    ASSERT_FALSE(a.cache_file().empty());
    EXPECT_GT(a.build_seconds(), 0.0);
    const VolumeBridgeTable b = VolumeBridgeTable::load_or_build(small_spec(), dir);
    EXPECT_EQ(b.build_seconds(), 0.0); // loaded
    const BridgeCurve ca = a.curve(1.2, 0.05), cb = b.curve(1.2, 0.05);
    EXPECT_EQ(ca.rupture_gap, cb.rupture_gap);
    EXPECT_EQ(ca.force, cb.force);
    EXPECT_EQ(b.error_bound().force, a.error_bound().force);
    EXPECT_EQ(b.error_bound().force_by_volume, a.error_bound().force_by_volume);
    // One byte too many: the data no longer match the metadata.
    std::ofstream(a.cache_file(), std::ios::binary | std::ios::app).put('x');
    const VolumeBridgeTable c = VolumeBridgeTable::load_or_build(small_spec(), dir);
    EXPECT_GT(c.build_seconds(), 0.0); // rebuilt
    EXPECT_EQ(c.curve(1.2, 0.05).force, ca.force);
    // One byte flipped, the size unchanged: the checksum in the description catches it.
    std::vector<char> bytes;
    {
        std::ifstream in(c.cache_file(), std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::vector<char> fresh = bytes;
    bytes[bytes.size() / 3] ^= 0x01;
    std::ofstream(c.cache_file(), std::ios::binary)
        .write(bytes.data(), std::streamsize(bytes.size()));
    testing::internal::CaptureStderr();
    const VolumeBridgeTable d = VolumeBridgeTable::load_or_build(small_spec(), dir);
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_GT(d.build_seconds(), 0.0); // rebuilt
    EXPECT_NE(said.find("checksum"), std::string::npos) << said;
    EXPECT_EQ(d.curve(1.2, 0.05).force, ca.force);
    {
        std::ifstream in(d.cache_file(), std::ios::binary);
        EXPECT_EQ(
            std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()),
            fresh)
            << "the cache is rewritten as built";
    }
    std::filesystem::remove_all(dir);
}

// Outside the covered range: an InputError that names the value and the range.
TEST(VolumeBridgeTable, OutOfRangeIsAnErrorNamingTheRange) {
    const VolumeBridgeTable& t = small_table();
    try {
        (void)t.curve(1.2, 0.5 * t.volume_min());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "volume");
        EXPECT_NE(std::string(e.what()).find(fmt::format("{}", t.volume_min())), std::string::npos)
            << e.what();
    }
    EXPECT_THROW((void)t.curve(1.2 * t.ratio_max(), 0.05), InputError);
}

// The law: its table cached with the bound in JSON; prepare/eval agree with the reference path
// (volume_direct) within that bound; the volume is conserved exactly; outside the range the
// error names the volume in m^3 and the range.
TEST(VolumeBridgeLaw, TableAgreesWithDirectPathAndConservesVolume) {
    const std::string cache = temp_cache();
    const VolumeBridgeLaw law(pair_spec(cache));
    ASSERT_NE(law.table(), nullptr);
    const VolumeTableErrorBound& b = law.table()->error_bound();
    {
        std::ifstream meta(
            std::filesystem::path(law.table()->cache_file()).replace_extension(".json"));
        ASSERT_TRUE(meta);
        nlohmann::json j;
        meta >> j;
        EXPECT_EQ(j.at("error_bound").at("force").get<double>(), b.force);
        EXPECT_EQ(j.at("error_bound").at("rupture").get<double>(), b.rupture);
    }
    // Loaded from the cache: the same table.
    const VolumeBridgeLaw again(pair_spec(cache));
    EXPECT_EQ(again.table()->build_seconds(), 0.0);
    EXPECT_EQ(again.table()->cache_file(), law.table()->cache_file());

    BridgeLawSpec ds = pair_spec(cache);
    ds.volume_direct = true;
    const VolumeBridgeLaw direct(ds);
    EXPECT_EQ(direct.table(), nullptr);
    for (double v : {5e-16, 9e-16}) {
        const auto p = law.prepare(r_large, r_small, v);
        const auto q = direct.prepare(r_small, r_large, v);
        const auto p2 = again.prepare(r_small, r_large, v);
        EXPECT_EQ(p2.curve.force, p.curve.force);
        EXPECT_LE(rel(VolumeBridgeLaw::rupture_gap(p), VolumeBridgeLaw::rupture_gap(q)), b.rupture);
        const double rup = VolumeBridgeLaw::rupture_gap(q);
        double s_scale = 0;
        for (double f = 0; f <= 1.0; f += 0.1)
            s_scale = std::max(s_scale, std::fabs(direct.suction(q, f * rup)));
        for (double f : {-0.1, 0.0, 0.2, 0.5, 0.8, 0.95, 0.99}) {
            const double gap = f * rup;
            const BridgeSample e = VolumeBridgeLaw::eval(p, gap);
            EXPECT_EQ(e.volume, v); // conserved exactly
            EXPECT_LE(rel(e.force, VolumeBridgeLaw::eval(q, gap).force), b.force) << v << " " << f;
            EXPECT_LE(std::fabs(law.suction(p, gap) - direct.suction(q, gap)),
                      b.suction * s_scale + 1e-9)
                << v << " " << f;
        }
    }
    try {
        (void)law.prepare(r_small, r_large, 1e-14);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "volume");
        const std::string m = e.what();
        EXPECT_NE(m.find("1e-14 m^3"), std::string::npos) << m;
        EXPECT_NE(m.find("range"), std::string::npos) << m;
    }
    // The exact table needs the radius range (no silent fallback to the slow path).
    EXPECT_THROW(VolumeBridgeLaw({"exact", du, gamma_w, 0.0, 0, 0, cache, 0.2}), InputError);
}

// The same physical state seen by both laws: the suction law's bridge at gap D has volume V; the
// volume law's bridge of volume V at that gap has the same force and the imposed suction.
TEST(VolumeBridgeLaw, AgreesWithSuctionLawAtTheSameState) {
    const std::string cache = temp_cache();
    const BridgeLawSpec spec = pair_spec(cache);
    const SuctionBridgeLaw sl(spec);
    const VolumeBridgeLaw vl(spec);
    const auto sp = sl.prepare(r_small, r_large);
    const double tol_f = vl.table()->error_bound().force + sl.error_bound()->force;
    for (double f : {0.0, 0.3, 0.6}) {
        const double gap = f * SuctionBridgeLaw::rupture_gap(sp);
        const BridgeSample s = SuctionBridgeLaw::eval(sp, gap);
        const auto vp = vl.prepare(r_small, r_large, s.volume);
        EXPECT_GT(VolumeBridgeLaw::rupture_gap(vp), gap);
        EXPECT_LE(rel(VolumeBridgeLaw::eval(vp, gap).force, s.force), tol_f) << f;
        // the volume table's suction bound (relative to the curve's largest |suction|), plus
        // 1e-3 du for the suction table's volume error (V ~ du^-1/2 to du^-1 here)
        double s_scale = 0;
        for (double g = 0; g <= 1.0; g += 0.05)
            s_scale =
                std::max(s_scale, std::fabs(vl.suction(vp, g * VolumeBridgeLaw::rupture_gap(vp))));
        EXPECT_NEAR(vl.suction(vp, gap), du,
                    vl.table()->error_bound().suction * s_scale + 1e-3 * du)
            << f;
    }
}
