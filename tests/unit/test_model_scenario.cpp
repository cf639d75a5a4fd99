// Model scenario keys: defaults shared with the DEM, bad values rejected naming the key, the
// paper's printed parameter set, the resolved scenario round trip.
#include "core/error.hpp"
#include "io/model_scenario.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::io;

namespace {
std::string error_of(const std::vector<std::string>& sets) {
    try {
        model_config_from(load_model_parameters("", sets));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(ModelScenario, SharedKeysHaveTheDemDefaults) {
    Parameters p = load_model_parameters("", {});
    EXPECT_EQ(p.string("capillary.mode"), "suction");
    EXPECT_DOUBLE_EQ(p.real("protocol.confining_pressure"), 1.5e4);
    EXPECT_DOUBLE_EQ(p.real("protocol.final_axial_strain"), 0.15);
    EXPECT_DOUBLE_EQ(p.real("sample.d_min"), 2.5e-5);
    EXPECT_DOUBLE_EQ(p.real("sample.d_max"), 8e-5);
    const auto c = model_config_from(p);
    EXPECT_TRUE(c.wet);
    EXPECT_NEAR(2 * c.grain_radius, std::sqrt(2.5e-5 * 8e-5), 1e-15); // d50 = 44.7 um
    EXPECT_DOUBLE_EQ(c.phi_0, c.phi_mu);
    EXPECT_FALSE(model_config_from(load_model_parameters("", {"capillary.mode=dry"})).wet);
}

TEST(ModelScenario, BadValuesAreRejectedNamingTheKey) {
    struct Case {
        std::string set, key;
    };
    for (const Case& c :
         std::vector<Case>{{"model.kn0=-300", "model.kn0"},
                           {"model.stiffness_exponent=30", "model.stiffness_exponent"},
                           {"model.quadrature_points=25", "model.quadrature_points"},
                           {"model.phi_mu=95", "model.phi_mu"},
                           {"model.s0=1.5", "model.s0"},
                           {"capillary.mode=wet", "capillary.mode"},
                           {"model.water_control=suction", "model.water_control"},
                           {"protocol.confining_pressure=0", "protocol.confining_pressure"},
                           {"model.nonsense=1", "model.nonsense"},
                           {"sample.d_max=1e-5", "sample.d_max"}}) {
        const std::string m = error_of({c.set});
        EXPECT_NE(m.find(c.key), std::string::npos) << c.set << ": '" << m << "'";
    }
}

TEST(ModelScenario, PaperSetAppliesPrintedValuesUnlessSet) {
    Parameters p = load_model_parameters("", {"model.parameter_set=paper", "model.m=0.7"});
    EXPECT_DOUBLE_EQ(p.real("model.kn0"), 300.0);
    EXPECT_DOUBLE_EQ(p.real("model.f0"), 0.045);
    EXPECT_DOUBLE_EQ(p.real("model.void_ratio_initial"), 0.38);
    EXPECT_DOUBLE_EQ(p.real("model.phi_mu"), 20.0);
    EXPECT_DOUBLE_EQ(p.real("model.phi_0"), 20.0);
    EXPECT_DOUBLE_EQ(p.real("model.m"), 0.7);                  // the user's value wins
    EXPECT_DOUBLE_EQ(p.real("model.stiffness_exponent"), 0.3); // n = 30 is inadmissible
}

TEST(ModelScenario, ResolvedScenarioRoundTrip) {
    Parameters p = load_model_parameters("", {"model.kn0=2e5", "capillary.mode=dry"});
    Parameters q(model_fields());
    q.load_string(p.to_toml(), "resolved");
    const auto a = model_config_from(p), b = model_config_from(q);
    EXPECT_DOUBLE_EQ(a.kn0, b.kn0);
    EXPECT_EQ(a.wet, b.wet);
    EXPECT_DOUBLE_EQ(a.phi_0, b.phi_0);
    EXPECT_DOUBLE_EQ(a.grain_radius, b.grain_radius);
}
