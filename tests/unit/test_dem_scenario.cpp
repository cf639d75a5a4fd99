// The DEM scenario: defaults are the spec's, bad input names the key and the range, the
// CLI exits non-zero with a one-line message.
#include "core/error.hpp"
#include "io/dem_scenario.hpp"
#include "support/cli.hpp"

#include <algorithm>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::io;

namespace {
std::string error_of(const std::string& assignment) {
    io::Parameters p(io::dem_fields());
    try {
        p.apply_set(assignment);
        (void)io::to_dem_config(p);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
std::pair<int, std::string> run_cli(const std::string& args) {
    const test::CliResult r = test::run_cli(args);
    return {r.status, r.out};
}
/// True when `out` is exactly one line: one newline, at its end.
bool one_line(const std::string& out) {
    return !out.empty() && out.back() == '\n' && std::count(out.begin(), out.end(), '\n') == 1;
}
} // namespace

TEST(DemScenario, DefaultsAreTheSpecs) {
    io::Parameters p(io::dem_fields());
    const DemConfig c = io::to_dem_config(p);
    EXPECT_EQ(c.cloud.spheres, 10000u);
    EXPECT_DOUBLE_EQ(c.cloud.grading.d_min, 2.5e-5);
    EXPECT_DOUBLE_EQ(c.cloud.grading.d_max, 8e-5);
    EXPECT_DOUBLE_EQ(c.contact.young_modulus, 1.5e8);
    EXPECT_DOUBLE_EQ(c.contact.stiffness_ratio, 0.5);
    EXPECT_DOUBLE_EQ(c.contact.friction_angle, 30.0);
    EXPECT_DOUBLE_EQ(c.compaction_friction, 0.2);
    EXPECT_DOUBLE_EQ(c.damping, 0.2);
    EXPECT_DOUBLE_EQ(c.compaction_stress, 1.5e4);
    EXPECT_DOUBLE_EQ(c.final_axial_strain, 0.15);
    EXPECT_DOUBLE_EQ(c.unbalanced_tolerance, 0.01);
}

TEST(DemScenario, BadValuesNameKeyAndRange) {
    EXPECT_NE(error_of("contact.young_modulus=-1").find("contact.young_modulus"),
              std::string::npos);
    EXPECT_NE(error_of("contact.young_modulus=-1").find("(0, 1e+13] Pa"), std::string::npos);
    EXPECT_NE(error_of("capillary.contact_angle=75").find("[0, 60] deg"), std::string::npos);
    EXPECT_NE(error_of("sample.spheres=1").find("sample.spheres"), std::string::npos);
    EXPECT_NE(error_of("sample.d_max=1e-5").find("sample.d_max"), std::string::npos);
    EXPECT_NE(error_of("contact.frictionangle=3").find("unknown key"), std::string::npos);
    EXPECT_NE(error_of("capillary.suction=-3").find("capillary.suction"), std::string::npos);
    // A by-mass basis would do nothing to the log-uniform grading: refused, not ignored.
    EXPECT_NE(error_of("sample.grading_basis=\"mass\"").find("sample.grading_basis"),
              std::string::npos);
    EXPECT_EQ(error_of("sample.grading_basis=\"number\""), "");
}

TEST(DemScenario, CliRejectsBadInputWithOneLine) {
    auto [rc, out] = run_cli("run --quiet --set contact.damping=1.5 -o /tmp/pendular-test-bad");
    EXPECT_EQ(rc, 2);
    EXPECT_TRUE(one_line(out)) << out;
    EXPECT_EQ(out.rfind("pendular: error: ", 0), 0u) << out;
    EXPECT_NE(out.find("contact.damping"), std::string::npos) << out;
    EXPECT_NE(out.find("[0, 0.99]"), std::string::npos) << out;
    auto [rc2, out2] = run_cli("run /nonexistent/scenario.toml --quiet");
    EXPECT_EQ(rc2, 2);
    EXPECT_TRUE(one_line(out2)) << out2;
    EXPECT_EQ(out2.rfind("pendular: error: ", 0), 0u) << out2;
    EXPECT_NE(out2.find("cannot open"), std::string::npos) << out2;
}

TEST(DemScenario, UnstableTimeStepIsRejected) {
    auto [rc, out] = run_cli("run --quiet --set sample.spheres=50 --set numerics.time_step=1e-5 "
                             "-o /tmp/pendular-test-dt");
    EXPECT_EQ(rc, 2) << out;
    EXPECT_NE(out.find("numerics.time_step"), std::string::npos) << out;
    EXPECT_NE(out.find("critical time step"), std::string::npos) << out;
}
