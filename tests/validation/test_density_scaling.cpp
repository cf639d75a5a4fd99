// Density scaling (spec section 2): a quasi-static result must not depend on it. The same
// small sample sheared with and without scaling gives the same deviator and the same
// volumetric strain curve within the scatter of that comparison on 150-sphere samples (both
// runs start from one prepared sample).
#include "analysis/record.hpp"
#include "drivers/equilibrium.hpp"
#include "io/dem_scenario.hpp"
#include "io/packing_file.hpp"
#include "run/experiment.hpp"
#include "support/cache_dir.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using namespace pendular;
using namespace pendular::drivers;
using namespace pendular::analysis;
using namespace pendular::io;
using namespace pendular::run;

namespace {
struct Curve {
    double q_mean = 0.0;  ///< mean deviator over 1-2 % axial strain (Pa)
    double eps_vol = 0.0; ///< volumetric strain at the end (-)
    /// volumetric strain at the first record past each 0.2 % of axial strain, 0.2-2 % (-)
    std::vector<double> eps_vol_curve;
    long steps = 0;
};

DemConfig config(bool scaling) {
    DemConfig c = io::default_dem_config();
    c.cloud.spheres = 150;
    c.cloud.seed = 3;
    c.capillary_mode = "dry";
    c.density_scaling = scaling;
    c.final_axial_strain = 0.02;
    return c;
}

/// One prepared sample shared by both runs, so that only the scaling differs.
std::string prepared_packing() {
    static const std::string path = [] {
        // In the process's own folder (support/test_main.cpp), removed at its end.
        const std::string file = test::cache_dir() + "/density_scaling_packing.txt";
        DemConfig c = config(false);
        Simulation sim = build_simulation(c);
        build_protocol(c).run(sim, make_run_control(c), 2); // growth + friction switch
        write_packing(file, sim.particles, sim.walls);
        return file;
    }();
    return path;
}

constexpr double curve_step = 0.002; // axial strain between the curve's points

Curve shear(bool scaling) {
    DemConfig c = config(scaling);
    c.packing_file = prepared_packing();
    Simulation sim = build_simulation(c);
    Protocol protocol = build_protocol(c);
    RunControl rc = make_run_control(c);
    Curve out;
    int n = 0;
    rc.on_record = [&](const Simulation& s, const Stage& stage, bool) {
        const double eps = stage.axial_strain(s);
        if (stage.kind() == StageKind::triaxial && eps >= 0.01) {
            out.q_mean +=
                s.walls.axis_stress(1) - 0.5 * (s.walls.axis_stress(0) + s.walls.axis_stress(2));
            ++n;
        }
        out.eps_vol = stage.volumetric_strain(s);
        if (stage.kind() == StageKind::triaxial &&
            eps >= curve_step * double(out.eps_vol_curve.size() + 1))
            out.eps_vol_curve.push_back(out.eps_vol);
    };
    const RunStats stats = protocol.run(sim, rc);
    out.q_mean /= n;
    out.steps = stats.steps;
    return out;
}
} // namespace

TEST(DensityScaling, QuasiStaticResultUnchanged) {
    const Curve plain = shear(false);
    const Curve scaled = shear(true);
    // Scatter of a 150-sphere sample: the deviator fluctuates by about 10 % around its mean
    // (stick-slip); 15 % on the mean over 1-2 % strain bounds it. (Measured scaled / plain over
    // seeds 1-6: 1.008, 1.348, 1.051 (this seed), 1.003, 1.037, 1.097: one sample in six is
    // further off, so this scatter gives no tighter bound.)
    EXPECT_NEAR(scaled.q_mean / plain.q_mean, 1.0, 0.15)
        << "q " << scaled.q_mean << " vs " << plain.q_mean;
    // The whole volumetric strain curve (10 points, 0.2-2 % axial strain), RMS of scaled -
    // plain. Measured over seeds 1-6, the same comparison on each seed's own sample: 3.1e-4,
    // 6.7e-4, 4.6e-4 (this seed), 3.9e-4, 2.9e-4, 2.0e-4, mean 3.8e-4, sigma 1.6e-4; the
    // tolerance is mean + 3 sigma = 8.8e-4. For scale: eps_vol at 2 % is -5.1e-3 on average
    // with a seed-to-seed sigma of 4.2e-3, so a change of the curve by a fifth of the sample
    // variability is detected (the old check, 3e-3 on the end value alone, passed any curve
    // within 60 % of the mean).
    ASSERT_EQ(plain.eps_vol_curve.size(), 10u);
    ASSERT_EQ(scaled.eps_vol_curve.size(), 10u);
    double sum2 = 0.0;
    for (std::size_t k = 0; k < 10; ++k) {
        const double d = scaled.eps_vol_curve[k] - plain.eps_vol_curve[k];
        sum2 += d * d;
    }
    const double rms = std::sqrt(sum2 / 10.0);
    EXPECT_LT(rms, 8.8e-4) << "eps_vol curves, RMS difference";
    EXPECT_LT(scaled.steps, plain.steps) << "scaling must pay off";
}
