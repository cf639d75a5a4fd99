#pragma once
/// Argument helpers shared by the model subcommands (model, model-calibrate, model-compare).
#include "io/parameters.hpp"

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace pendular::cli {
using namespace pendular::io;

/// Common options: --scenario FILE and --set key=value (repeatable).
struct ModelOptions {
    std::string scenario;
    std::vector<std::string> sets;
    /// Registers --scenario and --set on `sub`.
    void add_to(CLI::App* sub);
};

/// Writes OUTDIR/scenario.resolved.toml (or `name`) for the parameters.
void write_resolved(const std::string& outdir, const io::Parameters& p,
                    const std::string& name = "scenario.resolved.toml");

} // namespace pendular::cli
