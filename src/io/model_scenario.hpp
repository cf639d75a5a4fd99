#pragma once
/// Scenario keys of `pendular model` (declared once, with units, defaults, ranges and docs)
/// and their conversion to the model's plain ModelConfig.
#include "io/field_spec.hpp"
#include "io/parameters.hpp"
#include "model/model_config.hpp"

#include <string>
#include <vector>

namespace pendular::io {

/// Every key `pendular model` reads: the shared ones (capillary.mode,
/// protocol.confining_pressure, protocol.final_axial_strain, sample.d_min, sample.d_max, with
/// the DEM's defaults) and the model.* keys.
std::vector<FieldSpec> model_fields();

/// The paper's printed parameter values (table II and text) as scenario assignments, applied by
/// model.parameter_set = "paper" to every key the user did not set. Where a printed value is
/// inadmissible (n = 30) the consistent reading is used instead: see docs/model.md.
std::vector<std::pair<std::string, FieldValue>> paper_parameter_values();

/// Applies model.parameter_set (defaults or "paper") to the keys the user did not set.
void apply_parameter_set(Parameters& p);

/// Converts validated parameters to the model configuration (degrees -> radians,
/// R = sqrt(d_min d_max) / 2, i.e. the d50 of the log-uniform grading; phi_0 = phi_mu unless
/// set).
model::ModelConfig model_config_from(const Parameters& p);

/// The default model configuration: model_config_from of the declared defaults (the only
/// source of defaults; ModelConfig carries none of its own).
model::ModelConfig default_model_config();

/// Parameters with the model fields, loaded from `scenario` (if not empty) and the --set list,
/// with the parameter set applied.
Parameters load_model_parameters(const std::string& scenario, const std::vector<std::string>& sets);

} // namespace pendular::io
