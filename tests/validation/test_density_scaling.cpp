// Density scaling (spec section 2): a quasi-static result must not depend on it. The same
// small sample sheared with and without scaling gives the same deviator and volumetric
// strain within the scatter of a 150-sphere sample (both runs start from one prepared sample).
#include "analysis/record.hpp"
#include "drivers/equilibrium.hpp"
#include "io/dem_scenario.hpp"
#include "io/packing_file.hpp"
#include "run/experiment.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::drivers;
using namespace pendular::analysis;
using namespace pendular::io;
using namespace pendular::run;

namespace {
struct Curve {
    double q_mean = 0.0;  ///< mean deviator over 1-2 % axial strain (Pa)
    double eps_vol = 0.0; ///< volumetric strain at the end (-)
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
        const std::string file = ::testing::TempDir() + "pendular_density_scaling_packing.txt";
        DemConfig c = config(false);
        Simulation sim = build_simulation(c);
        build_protocol(c).run(sim, make_run_control(c), 2); // growth + friction switch
        write_packing(file, sim.particles, sim.walls);
        return file;
    }();
    return path;
}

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
    // (stick-slip); 15 % on the mean over 1-2 % strain and 0.3 % on eps_vol bound it.
    EXPECT_NEAR(scaled.q_mean / plain.q_mean, 1.0, 0.15)
        << "q " << scaled.q_mean << " vs " << plain.q_mean;
    EXPECT_NEAR(scaled.eps_vol, plain.eps_vol, 3e-3);
    EXPECT_LT(scaled.steps, plain.steps) << "scaling must pay off";
}
