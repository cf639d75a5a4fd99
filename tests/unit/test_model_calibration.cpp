// Calibration: the Levenberg-Marquardt fit recovers known parameters from synthetic curves
// made by the model itself, starting from perturbed values; the DEM reader selects the
// triaxial rows with and without a stage column.
#include "core/error.hpp"
#include "io/dem_output.hpp"
#include "model/calibration.hpp"
#include "model/loading_path.hpp"
#include "support/model_fixtures.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::io;
using namespace pendular::model;

namespace {
CalibrationTarget synthetic(const ModelConfig& truth, double sigma3, bool wet = false) {
    ModelConfig c = truth;
    c.wet = wet;
    c.confining_pressure = c.initial_pressure = sigma3;
    c.strain_increment = 5e-4;
    c.output_every = 1;
    CalibrationTarget t;
    t.name = "synthetic";
    t.path = c;
    const TestResult r = run_test(c);
    std::vector<double> e, q, v;
    for (const auto& row : r.rows)
        if (row.stage == "triaxial") {
            e.push_back(row.eps_axial);
            q.push_back(row.q);
            v.push_back(row.eps_vol);
        }
    for (int i = 1; i <= 30; ++i) {
        const double x = 0.15 * i / 30;
        t.eps_axial.push_back(x);
        t.q.push_back(interpolate(e, q, x));
        t.eps_vol.push_back(interpolate(e, v, x));
    }
    return t;
}
} // namespace

TEST(ModelCalibration, RecoversKnownParametersFromPerturbedStart) {
    ModelConfig truth = test::model_test_config();
    const std::vector<CalibrationTarget> targets{synthetic(truth, 1.5e4), synthetic(truth, 6e4)};
    ModelConfig start = truth;
    start.phi_mu *= 1.12;
    start.m *= 0.8;
    start.kp0 *= 1.5;
    start.e_ref *= 0.95;
    start.phi_0 = start.phi_mu;
    CalibrationOptions opt;
    opt.keys = {"phi_mu", "m", "kp0", "e_ref"};
    const CalibrationResult res = calibrate(start, targets, opt);
    EXPECT_LT(res.cost, 1e-6 * res.cost_start);
    EXPECT_NEAR(res.fitted.phi_mu, truth.phi_mu, 0.01 * truth.phi_mu);
    EXPECT_NEAR(res.fitted.m, truth.m, 0.02 * truth.m);
    EXPECT_NEAR(res.fitted.kp0, truth.kp0, 0.02 * truth.kp0);
    EXPECT_NEAR(res.fitted.e_ref, truth.e_ref, 0.01 * truth.e_ref);
    for (const auto& t : res.targets) EXPECT_LT(t.rms_q, 1e-3 * 1.5e4);
}

TEST(ModelCalibration, RecoversCapillaryConstantsFromWetCurves) {
    // F_0 and c from wet curves (c matters once gaps open: branch lengths with dilatancy).
    ModelConfig truth = test::model_test_config();
    truth.branch_update = BranchUpdate::ElasticPlastic;
    const std::vector<CalibrationTarget> targets{synthetic(truth, 1.5e4, true),
                                                 synthetic(truth, 3e4, true)};
    ModelConfig start = truth;
    start.f0 *= 1.15;
    start.c *= 0.8;
    CalibrationOptions opt;
    opt.keys = {"f0", "c"};
    const CalibrationResult res = calibrate(start, targets, opt);
    // The f0-c valley is curved and c acts only through the lateral gaps: LM stops at about
    // 1 % of the start cost (measured: f0 within 0.8 %, c within 4.2 %).
    EXPECT_LT(res.cost, 0.02 * res.cost_start);
    EXPECT_NEAR(res.fitted.f0, truth.f0, 0.02 * truth.f0);
    EXPECT_NEAR(res.fitted.c, truth.c, 0.10 * truth.c);
}

TEST(ModelCalibration, UnknownParameterNamesAreRejected) {
    EXPECT_THROW(fit_parameter("phi_nu"), InputError);
    EXPECT_EQ(fit_parameter("kn0").key, "model.kn0");
}

TEST(ModelDemReader, SelectsTriaxialRowsWithAndWithoutStageColumn) {
    const auto dir = std::filesystem::temp_directory_path() / "pendular_test_dem_reader";
    std::filesystem::create_directories(dir);
    {
        std::ofstream f(dir / "series.csv");
        f << "step,stage,eps_axial,eps_vol,porosity,saturation,q,wall_xx,wall_zz\n"
             "0,compaction,0,0,0.40,0.2,0,15000,15000\n"
             "1,triaxial,0.0,0.0,0.385,0.21,0,15000,15000\n"
             "2,triaxial,0.01,0.002,0.384,0.21,20000,15000,15000\n"
             "3,triaxial,0.02,0.001,0.385,0.21,25000,15000,15000\n";
    }
    auto run = io::read_dem_run(dir);
    ASSERT_EQ(run.eps_axial.size(), 3u);
    EXPECT_DOUBLE_EQ(run.q[2], 25000);
    EXPECT_DOUBLE_EQ(run.confining_pressure, 15000);
    EXPECT_NEAR(run.void_ratio_initial(), 0.385 / 0.615, 1e-12);
    EXPECT_TRUE(run.wet); // no scenario: Sr > 0
    {
        std::ofstream f(dir / "series.csv");
        f << "step,eps_axial,eps_vol,porosity,saturation,q\n"
             "0,0,0,0.40,0,0\n"
             "1,0,0,0.39,0,1\n"
             "2,0.01,0.003,0.389,0,20000\n";
        std::ofstream t(dir / "scenario.resolved.toml");
        t << "[protocol]\nconfining_pressure = 30000.0\n[capillary]\nmode = \"dry\"\n";
    }
    run = io::read_dem_run(dir);
    ASSERT_EQ(run.eps_axial.size(), 2u); // the row before eps_axial > 0, then that row
    EXPECT_DOUBLE_EQ(run.confining_pressure, 30000);
    EXPECT_FALSE(run.wet);
    EXPECT_DOUBLE_EQ(run.porosity_initial, 0.39);
    {
        // A [[stage]] list's triaxial stage sets its own lateral stress: the last one counts.
        std::ofstream t(dir / "scenario.resolved.toml");
        t << "[protocol]\nconfining_pressure = 30000.0\n[capillary]\nmode = \"dry\"\n"
             "[[stage]]\nkind = \"triaxial\"\nlateral_stress = 20000.0\n"
             "[[stage]]\nkind = \"unload\"\nlateral_stress = 5000.0\n"
             "[[stage]]\nkind = \"triaxial\"\nlateral_stress = 45000.0\n";
    }
    run = io::read_dem_run(dir);
    EXPECT_DOUBLE_EQ(run.confining_pressure, 45000);
    std::filesystem::remove_all(dir);
}
