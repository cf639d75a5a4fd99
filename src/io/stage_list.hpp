#pragma once
/// The scenario's stage list: [[stage]] tables run in order, each a `kind` and the keys that
/// kind reads; a key a stage omits takes its protocol.* value. Without [[stage]] tables the
/// run is the paper's protocol, made from the protocol.* keys.
#include "drivers/dem_config.hpp"
#include "io/parameters.hpp"

#include <string>
#include <vector>

namespace pendular::io {

/// The declarations of the [[stage]] keys ("stage[].kind", ...), part of dem_fields().
std::vector<FieldSpec> stage_fields();

/// What a stage kind reads, for the reference and the checks.
struct StageKindInfo {
    std::string kind;              ///< "triaxial", ...
    std::vector<std::string> keys; ///< the keys it reads besides kind
    std::string doc;               ///< one line
};
const std::vector<StageKindInfo>& stage_kinds();

/// The run's stages: the [[stage]] tables of `p` with every key resolved against the
/// protocol.* values already in `c` (and checked: a key the kind does not read, a wet run
/// without a wetting stage, ...); empty when there are none (the paper's protocol, which
/// run::paper_stages makes from the protocol.* keys).
std::vector<drivers::StageConfig> to_stage_configs(const Parameters& p,
                                                   const drivers::DemConfig& c);

/// The markdown reference of the stage kinds (`pendular reference run`).
std::string stage_kinds_reference();

} // namespace pendular::io
