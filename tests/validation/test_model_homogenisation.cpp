// Static hypothesis and elastic limit of the model against closed forms; capillary stress of an
// isotropic structure; triaxial path bookkeeping (constant lateral stress, water content).
#include "model/assembly.hpp"
#include "model/capillary_force.hpp"
#include "model/homogenisation.hpp"
#include "model/loading_path.hpp"
#include "model/quadrature.hpp"
#include "support/model_fixtures.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace pendular;
using namespace pendular::model;

namespace {
/// Triaxial rows a run writes at least: one every output_every increments (plus the first).
long triaxial_rows(const TestResult& r) {
    return std::count_if(r.rows.begin(), r.rows.end(),
                         [](const SeriesRow& row) { return row.stage == "triaxial"; });
}
long expected_triaxial_rows(const ModelConfig& cfg) {
    return static_cast<long>(cfg.final_axial_strain / cfg.strain_increment) / cfg.output_every;
}
} // namespace

TEST(ModelHomogenisation, StaticHypothesisForcesReproduceTheStressExactly) {
    // (N/V) sum_a w_a f^a (x) l^a = sigma for f^a = sigma A^-1 l^a, any fabric (paper eq. 38).
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int pts : {21, 33, 37}) {
        const SphereRule rule = bazant_oh(pts);
        std::vector<double> lengths;
        for (std::size_t a = 0; a < rule.normals.size(); ++a)
            lengths.push_back(4.5e-5 * (1.0 + 0.3 * u(rng))); // anisotropic fabric
        Mat3 s;
        s << 3e4, 2e3, -1e3, 2e3, 1.5e4, 5e2, -1e3, 5e2, 2e4;
        const double rho = 3.0 / std::pow(4.5e-5, 3);
        const Mat3 ainv = fabric_tensor(rule, lengths, rho).inverse();
        std::vector<Vec3> forces;
        for (std::size_t a = 0; a < rule.normals.size(); ++a)
            forces.push_back(static_force(s, ainv, lengths[a] * rule.normals[a]));
        const Mat3 back = stress_from_forces(rule, forces, lengths, rho);
        EXPECT_LT((back - s).norm(), 1e-10 * s.norm()) << rule.name;
    }
}

TEST(ModelHomogenisation, IsotropicElasticLimitWithLinearContacts) {
    // Linear contacts (n = 0), isotropic fabric l, isotropic stress p: f_n = 3 p / (rho l),
    // delta_n = df_n / kn, eps = (delta_n / l) I, so the bulk modulus is K = rho l^2 kn / 9.
    ModelConfig cfg = test::model_test_config();
    cfg.wet = false;
    cfg.stiffness_exponent = 0.0;
    cfg.initial_pressure = 1.5e4;
    Assembly a(cfg);
    const double l = 2 * cfg.grain_radius, rho = cfg.contact_density / (l * l * l);
    const double dp = 10.0; // Pa: small, so that the geometry update is negligible
    a.commit(a.evaluate((cfg.initial_pressure + dp) * Mat3::Identity()));
    const double k_closed = rho * l * l * cfg.kn0 / 9.0;
    EXPECT_NEAR(dp / a.strain().trace(), k_closed, 1e-6 * k_closed);
    // isotropic: no deviatoric strain, no plastic plane
    EXPECT_LT(std::abs(a.strain()(0, 0) - a.strain()(1, 1)), 1e-10 * a.strain().trace());
    EXPECT_EQ(a.plastic_planes(), 0);
}

TEST(ModelHomogenisation, CapillaryStressOfAnIsotropicStructure) {
    // sigma_cap = -(rho F l / 3) I for equal lengths l and forces F (eq. 39).
    ModelConfig cfg = test::model_test_config();
    cfg.wet = true;
    cfg.saturation_initial = 0.2;
    Assembly a(cfg);
    const double l = 2 * cfg.grain_radius, rho = cfg.contact_density / (l * l * l);
    const double f = capillary_fmax(cfg.f0, cfg.s0, 0.2);
    const Mat3 cap = a.capillary_stress();
    EXPECT_NEAR(cap(0, 0), -rho * f * l / 3.0, 1e-9 * rho * f * l);
    EXPECT_NEAR(cap(1, 1), cap(2, 2), 1e-12 * std::abs(cap(0, 0)));
    EXPECT_NEAR(cap(0, 1), 0.0, 1e-12 * std::abs(cap(0, 0)));
    // the default parameters give the DEM's 3.6 kPa (paper fig. 14) within 2 %
    EXPECT_NEAR(-cap.trace() / 3.0, 3600.0, 72.0);
    // intergranular stress sigma* = sigma - sigma_cap
    EXPECT_NEAR(a.intergranular_stress()(0, 0), a.stress()(0, 0) - cap(0, 0), 1e-9);
}

TEST(ModelLoadingPath, WaterContentControlKeepsSrTimesEConstant) {
    ModelConfig cfg = test::model_test_config();
    cfg.final_axial_strain = 0.06;
    cfg.output_every = 5;
    const TestResult r = run_test(cfg);
    // the loops below check every row: there must be the rows of the whole path
    ASSERT_GE(triaxial_rows(r), expected_triaxial_rows(cfg));
    const double se0 = r.rows.front().saturation * r.rows.front().void_ratio;
    double sr_min = 1, sr_max = 0;
    for (const auto& row : r.rows) {
        EXPECT_NEAR(row.saturation * row.void_ratio, se0, 1e-12 * se0);
        sr_min = std::min(sr_min, row.saturation);
        sr_max = std::max(sr_max, row.saturation);
    }
    EXPECT_GT(sr_max - sr_min, 1e-3); // Sr does change (dilatancy)
    cfg.water_control = WaterControl::ConstantSr;
    const TestResult constant = run_test(cfg);
    ASSERT_GE(triaxial_rows(constant), expected_triaxial_rows(cfg));
    for (const auto& row : constant.rows) EXPECT_DOUBLE_EQ(row.saturation, cfg.saturation_initial);
}

TEST(ModelLoadingPath, TriaxialKeepsLateralStressAndShearFree) {
    ModelConfig cfg = test::model_test_config();
    cfg.final_axial_strain = 0.05;
    Assembly a(cfg);
    std::vector<SeriesRow> rows;
    isotropic_path(a, cfg.confining_pressure, rows);
    const TestSummary s = triaxial_path(a, rows);
    EXPECT_NEAR(a.stress()(0, 0), cfg.confining_pressure, 1e-9);
    EXPECT_NEAR(a.stress()(2, 2), cfg.confining_pressure, 1e-9);
    EXPECT_DOUBLE_EQ(a.stress()(0, 1), 0.0);
    EXPECT_NEAR(rows.back().eps_axial, 0.05, 1e-10);
    EXPECT_GT(s.q_peak, 0.0);
    // the capillary stress separates (fabric changes) but stays close to isotropic
    EXPECT_GT(s.cap_anisotropy_final, 0.0);
    EXPECT_LT(s.cap_anisotropy_final, 0.1);
}

TEST(ModelLoadingPath, DrySampleHasNoCapillaryStress) {
    ModelConfig cfg = test::model_test_config();
    cfg.wet = false;
    cfg.final_axial_strain = 0.02;
    const TestResult r = run_test(cfg);
    ASSERT_GE(triaxial_rows(r), expected_triaxial_rows(cfg));
    for (const auto& row : r.rows) {
        EXPECT_DOUBLE_EQ(row.cap_s1, 0.0);
        EXPECT_DOUBLE_EQ(row.sigma_star_1, row.sigma_1);
    }
}

TEST(ModelHomogenisation, TangentComplianceMatchesFiniteDifferences) {
    // The 6x6 compliance assembled from the plane compliances predicts the strain of a small
    // stress increment, elastic (isotropic state) and elastoplastic (during the triaxial).
    ModelConfig cfg = test::model_test_config();
    cfg.final_axial_strain = 0.01;
    Assembly a(cfg);
    std::vector<SeriesRow> rows;
    for (int stage = 0; stage < 2; ++stage) {
        if (stage == 1) triaxial_path(a, rows);
        const auto c = a.tangent_compliance();
        // isotropic state: an isotropic increment (elastic; virgin planes slide under any
        // shear, a cone the tangent cannot represent); triaxial: a general loading increment
        Mat3 ds = 3.0 * Mat3::Identity(); // Pa
        if (stage == 1) ds << 1.0, 0.5, 0.2, 0.5, 6.0, -0.3, 0.2, -0.3, 0.5;
        // subtract the response to the unchanged stress (the explicit update of tan(phi_p)
        // after the last increment makes loading planes slide a little at constant stress)
        const Trial t0 = a.evaluate(a.stress());
        Trial t = a.evaluate(a.stress() + ds);
        t.d_strain -= t0.d_strain;
        Eigen::Matrix<double, 6, 1> dsv, dev;
        dsv << ds(0, 0), ds(1, 1), ds(2, 2), ds(1, 2), ds(0, 2), ds(0, 1);
        dev << t.d_strain(0, 0), t.d_strain(1, 1), t.d_strain(2, 2), 2 * t.d_strain(1, 2),
            2 * t.d_strain(0, 2), 2 * t.d_strain(0, 1);
        EXPECT_LT((c * dsv - dev).norm(), 0.02 * dev.norm()) << "stage " << stage;
        EXPECT_GT(c(1, 1), 0.0);
    }
}
