// Fabric histograms: an isotropic set of directions is flat within its statistical error,
// and a fabric concentrated along Y shows up in the first bins.
#include "analysis/fabric.hpp"
#include "core/rng.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::analysis;

TEST(Fabric, IsotropicDirectionsAreFlat) {
    Rng rng(42);
    std::vector<Vec3> n;
    std::vector<double> fl;
    for (int k = 0; k < 200000; ++k) {
        Vec3 v(rng.normal(), rng.normal(), rng.normal());
        n.push_back(v.normalized());
        fl.push_back(1.0 + 0.5 * rng.uniform());
    }
    const auto h = orientation_histogram(n, fl, 18, 1);
    double chi2 = 0.0;
    for (std::size_t b = 0; b < h.count.size(); ++b) {
        // Each bin within 4 standard errors of 1 (P(fail) ~ 1e-3 over 18 bins).
        EXPECT_NEAR(h.density[b], 1.0, 4.0 * h.density_error[b]) << "bin " << b;
        EXPECT_NEAR(h.mean_fl[b], 1.0, 0.02) << "bin " << b;
        chi2 += std::pow((h.density[b] - 1.0) / h.density_error[b], 2);
    }
    EXPECT_LT(chi2, 42.3); // chi-square, 18 dof, p = 0.001
}

TEST(Fabric, AxialFabricPeaksAtSmallTheta) {
    std::vector<Vec3> n = {Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0.1, 0.99, 0).normalized(),
                           Vec3(1, 0, 0)};
    std::vector<double> fl = {2, 2, 2, 1};
    const auto h = orientation_histogram(n, fl, 9, 1);
    EXPECT_EQ(h.count[0], 3);
    EXPECT_EQ(h.count[8], 1);
    EXPECT_NEAR(h.mean_fl[0], 2.0 / 1.75, 1e-12);
    EXPECT_GT(h.density[0], h.density[8]);
}
