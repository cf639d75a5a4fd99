// The DEM scenario: defaults are the spec's, bad input names the key and the range, the
// CLI exits non-zero with a one-line message.
#include "core/error.hpp"
#include "io/dem_scenario.hpp"
#include "io/model_scenario.hpp"
#include "support/cli.hpp"

#include <algorithm>
#include <filesystem>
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

namespace {
/// The field of the InputError that converting `toml` (with --set `sets`) throws, "" if none.
std::string stage_error(const std::string& toml, const std::vector<std::string>& sets = {}) {
    io::Parameters p(io::dem_fields());
    try {
        p.load_string(toml);
        for (const auto& s : sets) p.apply_set(s);
        (void)io::to_dem_config(p);
    } catch (const InputError& e) {
        return e.field();
    }
    return "";
}
} // namespace

TEST(DemScenario, StageListIsReadResolvedAndRoundTrips) {
    io::Parameters p(io::dem_fields());
    p.load_string(R"(
[protocol]
confining_pressure = 20000.0
final_axial_strain = 0.1
[capillary]
mode = "dry"
[[stage]]
kind = "isotropic"
[[stage]]
kind = "triaxial"
axis = "z"
strain = -0.05
[[stage]]
kind = "hold"
steps = 100
)");
    p.apply_set("stage[2].rate=0.25");
    const DemConfig c = io::to_dem_config(p);
    ASSERT_EQ(c.stages.size(), 3u);
    EXPECT_EQ(c.stages[0].kind, drivers::StageKind::isotropic);
    EXPECT_EQ(c.stages[0].stress, 20000.0); // protocol.confining_pressure
    EXPECT_EQ(c.stages[1].axis, 2);
    EXPECT_EQ(c.stages[1].strain, -0.05);
    EXPECT_EQ(c.stages[1].lateral_stress, 20000.0);
    EXPECT_EQ(c.stages[1].rate, 0.25);
    EXPECT_EQ(c.stages[2].steps, 100);
    // The resolved scenario carries the list: read back, the same configuration.
    io::Parameters back(io::dem_fields());
    back.load_string(p.to_toml());
    EXPECT_EQ(io::to_dem_config(back), c);
    // Without a list: none (the paper's protocol is made from the protocol.* keys).
    EXPECT_TRUE(io::default_dem_config().stages.empty());
}

TEST(DemScenario, BadStageListsNameTheEntryAndKey) {
    const std::string dry = "[capillary]\nmode = \"dry\"\n";
    EXPECT_EQ(stage_error(dry + "[[stage]]\nstrain = 0.1\n"), "stage[1].kind");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"shear\"\n"), "stage[1].kind");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"isotropic\"\n[[stage]]\nkind = "
                                "\"triaxial\"\nstrian = 0.1\n"),
              "stage[2].strian");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"isotropic\"\nstrain = 0.1\n"),
              "stage[1].strain"); // not read by an isotropic stage
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"triaxial\"\nstrain = 0.0\n"),
              "stage[1].strain");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"triaxial\"\nstrain = 0.9\n"),
              "stage[1].strain");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"triaxial\"\naxis = \"w\"\n"), "stage[1].axis");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"cyclic\"\n"), "stage[1].amplitude");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"hold\"\nsteps = 10\ntime = 1.0\n"),
              "stage[1].time");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"wetting\"\n"), "stage[1].kind");
    EXPECT_EQ(stage_error("[[stage]]\nkind = \"isotropic\"\n"), "stage") // wet, no wetting
        << "a wet run without a wetting stage";
    EXPECT_EQ(stage_error("stage = 3\n"), "stage");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"isotropic\"\n", {"stage[2].stress=1e4"}),
              "stage[2].stress");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"isotropic\"\n", {"stage[1].stress=-5"}),
              "stage[1].stress");
    EXPECT_EQ(stage_error(dry + "[[stage]]\nkind = \"isotropic\"\n"), "");
}

// Every scenario shipped in examples/ reads without error (syntax, keys, values): a broken
// comment line in one of them once stopped the paper's programme at its first command.
TEST(DemScenario, EveryExampleScenarioReads) {
    namespace fs = std::filesystem;
    int read = 0;
    for (const auto& entry :
         fs::recursive_directory_iterator(fs::path(PENDULAR_SOURCE_DIR) / "examples")) {
        if (entry.path().extension() != ".toml") continue;
        const bool model = entry.path().parent_path().filename() == "model";
        Parameters p(model ? model_fields() : dem_fields());
        if (entry.path().filename() == "paper_printed_literal.toml") { // refused, on purpose
            EXPECT_THROW(p.load_file(entry.path()), InputError);
            continue;
        }
        EXPECT_NO_THROW({
            p.load_file(entry.path());
            if (!model) {
                (void)to_dem_config(p);
                (void)to_output_config(p);
            }
        }) << entry.path();
        ++read;
    }
    EXPECT_GT(read, 20);
}
