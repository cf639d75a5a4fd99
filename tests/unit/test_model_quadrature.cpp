// Bazant-Oh spherical rules: weights, unit directions, exactness on even monomials, and the
// degree at which each rule stops being exact.
#include "core/error.hpp"
#include "model/quadrature.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::model;

namespace {
/// Largest error of the rule over all even monomials of total degree 2n.
double max_error_at_degree(const SphereRule& r, int two_n) {
    double worst = 0;
    const int n = two_n / 2;
    for (int a = 0; a <= n; ++a)
        for (int b = 0; a + b <= n; ++b) {
            const int c = n - a - b;
            worst = std::max(worst, std::abs(rule_even_monomial(r, a, b, c) -
                                             sphere_mean_even_monomial(a, b, c)));
        }
    return worst;
}
} // namespace

TEST(ModelQuadrature, ExactMeansOfMonomials) {
    EXPECT_DOUBLE_EQ(sphere_mean_even_monomial(1, 0, 0), 1.0 / 3.0);
    EXPECT_DOUBLE_EQ(sphere_mean_even_monomial(2, 0, 0), 1.0 / 5.0);
    EXPECT_DOUBLE_EQ(sphere_mean_even_monomial(1, 1, 0), 1.0 / 15.0);
    EXPECT_DOUBLE_EQ(sphere_mean_even_monomial(1, 1, 1), 1.0 / 105.0);
}

TEST(ModelQuadrature, RulesAreExactUpToTheirDegree) {
    for (int pts : {21, 33, 37}) {
        const SphereRule r = bazant_oh(pts);
        ASSERT_EQ(static_cast<int>(r.normals.size()), pts) << r.name;
        double sum = 0;
        for (std::size_t i = 0; i < r.normals.size(); ++i) {
            EXPECT_NEAR(r.normals[i].norm(), 1.0, 1e-14);
            EXPECT_GT(r.weights[i], 0.0);
            sum += r.weights[i];
        }
        EXPECT_NEAR(sum, 1.0, 1e-14) << r.name;
        for (int d = 0; d <= r.degree; d += 2)
            EXPECT_LT(max_error_at_degree(r, d), 1e-14) << r.name << " degree " << d;
    }
}

TEST(ModelQuadrature, RulesFailJustAboveTheirDegree) {
    // A test without a failing mode is a defect: each rule must miss the next even degree.
    EXPECT_GT(max_error_at_degree(bazant_oh(21), 10), 1e-5);
    EXPECT_GT(max_error_at_degree(bazant_oh(33), 12), 1e-5);
    // Our 2x37 rule is degree 11 like the published digits; its degree-12 error (max over
    // monomials of degree 12) is 2.40e-4 (scripts/derive_quadrature.py).
    EXPECT_NEAR(max_error_at_degree(bazant_oh(37), 12), 2.40e-4, 0.01e-4);
}

TEST(ModelQuadrature, PublishedTwelveDigitsOf21PointRule) {
    // Bazant & Oh (1986) table 1: half-sphere weights 0.0265214244093, 0.0199301476312,
    // 0.0250712367487 and direction cosine 0.387907304067 (12 digits): our solution of the
    // moment equations agrees to the printed digits.
    const SphereRule r = bazant_oh(21);
    EXPECT_NEAR(r.weights[0] / 2, 0.0265214244093, 1e-13);
    EXPECT_NEAR(r.weights[3] / 2, 0.0199301476312, 1e-13);
    EXPECT_NEAR(r.weights[9] / 2, 0.0250712367487, 1e-13);
    double l = 1;
    for (std::size_t i = 9; i < 21; ++i) l = std::min(l, std::abs(r.normals[i].x()));
    EXPECT_NEAR(l, 0.387907304067, 1e-12);
}

TEST(ModelQuadrature, RejectsOtherPointCounts) {
    try {
        bazant_oh(25);
        FAIL() << "25 points accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "model.quadrature_points");
    }
}
