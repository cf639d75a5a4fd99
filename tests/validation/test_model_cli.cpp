// The model CLI end to end on a fake DEM output folder (made from the model itself in the DEM's
// format): model, model-compare (report + figures), model-calibrate (scenario), bad input.
#include "support/cli.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {
/// Exact exit status (a child killed by signal n gives 128 + n, never 0).
int sh(const std::string& cmd) {
    return pendular::test::run_system(cmd);
}
std::string slurp(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}
/// Writes a DEM-like folder: series.csv with a preparation row then triaxial rows taken from a
/// model run (q perturbed by 3 %), summary.json and scenario.resolved.toml.
void fake_dem(const fs::path& dir, const fs::path& model_out, bool wet) {
    fs::create_directories(dir);
    std::ifstream in(model_out / "series.csv");
    std::string line;
    std::getline(in, line);
    std::ofstream out(dir / "series.csv");
    out << "step,time,stage,eps_axial,eps_vol,porosity,saturation,q,p,wall_xx,wall_zz\n";
    out << "0,0,compaction,0,0,0.40," << (wet ? 0.2 : 0.0) << ",0,15000,15000,15000\n";
    int k = 1;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string cell;
        std::vector<std::string> c;
        while (std::getline(ss, cell, ',')) c.push_back(cell);
        if (c[0] != "triaxial") continue;
        const double e = std::stod(c[5]);
        out << k << "," << k << ",triaxial," << c[2] << "," << c[4] << "," << e / (1 + e) << ","
            << c[10] << "," << 1.03 * std::stod(c[6]) << "," << c[7] << ",15000,15000\n";
        ++k;
    }
    std::ofstream(dir / "summary.json") << "{\"spheres\": 10000}\n";
    std::ofstream(dir / "scenario.resolved.toml")
        << "[protocol]\nconfining_pressure = 15000.0\n[capillary]\nmode = \""
        << (wet ? "suction" : "dry") << "\"\n";
}
} // namespace

TEST(ModelCli, ModelCompareAndCalibrateOnFakeDemOutput) {
    const fs::path bin = PENDULAR_BINARY;
    const fs::path tmp = fs::temp_directory_path() / "pendular_test_model_cli";
    fs::remove_all(tmp);
    ASSERT_EQ(sh(bin.string() + " model --quiet -o " + (tmp / "m_dry").string() +
                 " --set capillary.mode=dry --set model.strain_increment=5e-4"),
              0);
    ASSERT_EQ(sh(bin.string() + " model --quiet --no-figures -o " + (tmp / "m_wet").string() +
                 " --set model.strain_increment=5e-4"),
              0);
    EXPECT_TRUE(fs::exists(tmp / "m_dry" / "summary.json"));
    EXPECT_TRUE(fs::exists(tmp / "m_dry" / "scenario.resolved.toml"));
    const std::string summary = slurp(tmp / "m_dry" / "summary.json");
    for (const char* key :
         {"q_peak", "eps_axial_at_q_peak", "friction_angle_peak", "cap_anisotropy_final"})
        EXPECT_NE(summary.find(key), std::string::npos) << key;
    const std::string header = slurp(tmp / "m_dry" / "series.csv").substr(0, 400);
    for (const char* col : {"eps_axial", "eps_vol", "void_ratio", "q", "p", "sigma_1", "sigma_3",
                            "saturation", "cap_s1", "cap_s2", "sigma_star_1", "plastic_planes"})
        EXPECT_NE(header.find(col), std::string::npos) << col;
    fake_dem(tmp / "dem_dry", tmp / "m_dry", false);
    fake_dem(tmp / "dem_wet", tmp / "m_wet", true);
    ASSERT_EQ(sh(bin.string() + " model-compare " + (tmp / "dem_dry").string() + " " +
                 (tmp / "dem_wet").string() + " -o " + (tmp / "cmp").string() + " > " +
                 (tmp / "cmp.log").string()),
              0);
    const std::string report = slurp(tmp / "cmp" / "report.md");
    EXPECT_NE(report.find("dem_dry"), std::string::npos);
    EXPECT_NE(report.find("RMS"), std::string::npos);
    EXPECT_TRUE(fs::exists(tmp / "cmp" / "runs" / "dem_wet_model.csv"));
    const bool figures = sh("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") == 0;
    if (figures) {
        for (const char* f :
             {"fig11_dry.png", "fig12_saturation.png", "fig13_wet.png", "fig14_capillary.png"})
            EXPECT_TRUE(fs::exists(tmp / "cmp" / "figures" / f)) << f;
        EXPECT_TRUE(fs::exists(tmp / "m_dry" / "figures" / "model_triaxial.png"));
    }
    ASSERT_EQ(sh(bin.string() + " model-calibrate " + (tmp / "dem_dry").string() +
                 " --fit phi_mu,kp0 --max-iterations 8 --increment 1e-3 -o " +
                 (tmp / "cal").string() + " > " + (tmp / "cal.log").string()),
              0);
    EXPECT_TRUE(fs::exists(tmp / "cal" / "calibrated.toml"));
    EXPECT_NE(slurp(tmp / "cal.log").find("model.phi_mu"), std::string::npos);
    // the calibrated scenario runs
    EXPECT_EQ(sh(bin.string() + " model --quiet --no-figures " +
                 (tmp / "cal" / "calibrated.toml").string() + " -o " + (tmp / "m_cal").string()),
              0);
    fs::remove_all(tmp);
    // Reported as skipped (after every other check has run) rather than passing silently.
    if (!figures) GTEST_SKIP() << "the figures were not checked: matplotlib is not importable";
}

TEST(ModelCli, BadValueExitsTwoNamingTheKey) {
    const fs::path bin = PENDULAR_BINARY;
    const fs::path log = fs::temp_directory_path() / "pendular_test_model_bad.log";
    EXPECT_EQ(sh(bin.string() + " model --no-figures --set model.kn0=-3 -o /tmp/pendular_bad 2> " +
                 log.string()),
              2);
    EXPECT_NE(slurp(log).find("model.kn0"), std::string::npos);
    EXPECT_EQ(sh(bin.string() + " model-calibrate /nonexistent/dir 2> " + log.string()), 2);
    EXPECT_NE(slurp(log).find("/nonexistent/dir"), std::string::npos);
}
