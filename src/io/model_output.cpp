#include "io/model_output.hpp"

#include "core/error.hpp"

#include <fmt/format.h>
#include <fstream>

namespace pendular::io {
using namespace pendular::core;

void write_text(const std::filesystem::path& path, const std::string& text) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path);
    if (!out) throw InputError(path.string(), "cannot write this file");
    out << text;
}

void write_model_series(const std::filesystem::path& path,
                        const std::vector<model::SeriesRow>& rows) {
    std::string s;
    const auto cols = model::series_columns();
    for (std::size_t i = 0; i < cols.size(); ++i) s += (i ? "," : "") + cols[i];
    s += "\n";
    for (const auto& r : rows) {
        s += r.stage;
        for (double v : model::series_values(r)) s += fmt::format(",{:.10g}", v);
        s += "\n";
    }
    write_text(path, s);
}

nlohmann::json model_summary_json(const model::TestSummary& s) {
    return {
        {"q_peak", s.q_peak},
        {"eps_axial_at_q_peak", s.eps_axial_at_q_peak},
        {"friction_angle_peak", s.friction_angle_peak},
        {"friction_angle_peak_intergranular", s.friction_angle_peak_intergranular},
        {"cap_anisotropy_final", s.cap_anisotropy_final},
        {"sigma_cap_initial_mean", s.sigma_cap_initial_mean},
        {"void_ratio_initial", s.void_ratio_initial},
        {"saturation_initial", s.saturation_initial},
        {"saturation_final", s.saturation_final},
        {"eps_vol_final", s.eps_vol_final},
        {"q_final", s.q_final},
        {"increments", s.increments},
        {"halvings", s.halvings},
    };
}

void write_json(const std::filesystem::path& path, const nlohmann::json& j) {
    write_text(path, j.dump(2) + "\n");
}

} // namespace pendular::io
