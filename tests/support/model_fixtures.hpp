#pragma once
// Model configurations for tests.
#include "io/model_scenario.hpp"

namespace pendular::test {
using namespace pendular::io;

/// The model's default configuration (the scenario's declared defaults) with the grain radius
/// the model tests were written for, R = 22.5 um (2R = the paper's d50 rounded; the scenario
/// derives R = sqrt(d_min d_max) / 2 = 22.36 um from the grading bounds).
inline model::ModelConfig model_test_config() {
    model::ModelConfig c = io::default_model_config();
    c.grain_radius = 2.25e-5;
    return c;
}

} // namespace pendular::test
