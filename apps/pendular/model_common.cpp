#include "model_common.hpp"

#include "io/model_output.hpp"

#include <filesystem>

namespace pendular::cli {
using namespace pendular::io;

void ModelOptions::add_to(CLI::App* sub) {
    sub->add_option("--scenario", scenario, "model scenario (TOML) giving the parameters");
    sub->add_option("--set", sets, "override a key: --set model.phi_mu=25 (repeatable)");
}

void write_resolved(const std::string& outdir, const io::Parameters& p, const std::string& name) {
    io::write_text(std::filesystem::path(outdir) / name, p.to_toml());
}

} // namespace pendular::cli
