/// `pendular model`: one triaxial test of the Chang-Hicher microstructural model.
#include "commands.hpp"
#include "io/model_output.hpp"
#include "io/model_scenario.hpp"
#include "model_common.hpp"
#include "python_figure.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

namespace pendular::cli {
using namespace pendular::io;

Runner register_model(CLI::App& app) {
    struct Opts {
        std::string scenario, outdir = "out/model";
        std::vector<std::string> sets;
        bool no_figures = false, quiet = false, reference = false;
    };
    auto o = std::make_shared<Opts>();
    auto* sub = app.add_subcommand(
        "model", "Run the microstructural model (isotropic path, then drained triaxial)");
    sub->add_option("scenario", o->scenario, "scenario TOML (default: built-in parameters)");
    sub->add_option("-o,--output", o->outdir, "output folder")->capture_default_str();
    sub->add_option("--set", o->sets, "override a key: --set model.phi_mu=25 (repeatable)");
    sub->add_flag("--no-figures", o->no_figures, "skip the PNG figure");
    sub->add_flag("--quiet", o->quiet, "no summary on stdout");
    sub->add_flag("--print-reference", o->reference,
                  "print the scenario key reference (markdown) and exit");
    return [o] {
        if (o->reference) {
            std::cout << io::markdown_reference(io::model_fields());
            return 0;
        }
        io::Parameters p = io::load_model_parameters(o->scenario, o->sets);
        const model::ModelConfig cfg = io::model_config_from(p);
        const auto t0 = std::chrono::steady_clock::now();
        const model::TestResult res = model::run_test(cfg);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::filesystem::create_directories(o->outdir);
        const std::filesystem::path out(o->outdir);
        io::write_model_series(out / "series.csv", res.rows);
        auto j = io::model_summary_json(res.summary);
        j["wall_seconds"] = wall;
        j["parameter_set"] = p.string("model.parameter_set");
        j["capillary_mode"] = p.string("capillary.mode");
        j["confining_pressure"] = cfg.confining_pressure;
        j["quadrature"] = model::bazant_oh(cfg.quadrature_points).name;
        io::write_json(out / "summary.json", j);
        write_resolved(o->outdir, p);
        if (!o->no_figures) {
            std::filesystem::create_directories(out / "figures");
            run_python_figure(
                "model_triaxial",
                {(out / "series.csv").string(), (out / "figures" / "model_triaxial.png").string()});
        }
        if (!o->quiet)
            std::cout << fmt::format(
                "pendular model: {} ({}), sigma_3 = {:.4g} Pa: q_peak = {:.4g} Pa at eps_axial = "
                "{:.4g}, phi_peak = {:.2f} deg, eps_vol(end) = {:.4g}, Sr {:.4g} -> {:.4g}, "
                "sigma_cap mean(0) = {:.4g} Pa, cap anisotropy(end) = {:.3g}; {:.3f} s -> {}\n",
                p.string("model.parameter_set"), cfg.wet ? "wet" : "dry", cfg.confining_pressure,
                res.summary.q_peak, res.summary.eps_axial_at_q_peak,
                res.summary.friction_angle_peak, res.summary.eps_vol_final,
                res.summary.saturation_initial, res.summary.saturation_final,
                res.summary.sigma_cap_initial_mean, res.summary.cap_anisotropy_final, wall,
                o->outdir);
        return 0;
    };
}

} // namespace pendular::cli
