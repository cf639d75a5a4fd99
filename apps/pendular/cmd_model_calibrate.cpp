/// `pendular model-calibrate DEM_OUTDIR...`: fits the model's free parameters to DEM triaxial
/// curves (least squares on q and eps_vol against eps_axial) and writes a scenario with them.
#include "commands.hpp"
#include "core/error.hpp"
#include "io/dem_output.hpp"
#include "io/model_output.hpp"
#include "io/model_scenario.hpp"
#include "model/dem_comparison.hpp"
#include "model_common.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

namespace pendular::cli {
using namespace pendular::core;
using namespace pendular::io;

Runner register_model_calibrate(CLI::App& app) {
    struct Opts {
        std::vector<std::string> dirs;
        std::string outdir = "out/model-calibration", fit;
        ModelOptions model;
        int iterations = 40, points = 30;
        double increment = 5e-4, volume_weight = 1.0;
    };
    auto o = std::make_shared<Opts>();
    auto* sub = app.add_subcommand("model-calibrate",
                                   "Fit the microstructural model to DEM triaxial outputs");
    sub->add_option("DEM_OUTDIR", o->dirs,
                    "DEM output folders (series.csv, summary.json, "
                    "scenario.resolved.toml)")
        ->required();
    sub->add_option("-o,--output", o->outdir, "output folder")->capture_default_str();
    o->model.add_to(sub);
    sub->add_option("--fit", o->fit,
                    "comma-separated parameters (default phi_mu,m,lambda,e_ref,kn0,kp0 and, "
                    "with wet runs, f0,c)");
    sub->add_option("--max-iterations", o->iterations, "Levenberg-Marquardt iterations")
        ->capture_default_str();
    sub->add_option("--points", o->points, "points per curve")->capture_default_str();
    sub->add_option("--increment", o->increment, "model strain increment while fitting")
        ->capture_default_str();
    sub->add_option("--volume-weight", o->volume_weight, "weight of eps_vol residuals")
        ->capture_default_str();
    return [o] {
        io::Parameters p = io::load_model_parameters(o->model.scenario, o->model.sets);
        const model::ModelConfig base = io::model_config_from(p);
        std::vector<model::CalibrationTarget> targets;
        bool any_wet = false;
        for (const auto& d : o->dirs) {
            const model::DemCurves run = io::read_dem_run(d);
            any_wet = any_wet || run.wet;
            targets.push_back(model::calibration_target(run, base, o->points));
        }
        model::CalibrationOptions opt;
        opt.keys =
            o->fit.empty() ? model::default_fit_keys(any_wet) : model::parse_fit_keys(o->fit);
        opt.max_iterations = o->iterations;
        opt.strain_increment = o->increment;
        opt.volume_weight = o->volume_weight;
        const auto t0 = std::chrono::steady_clock::now();
        const model::CalibrationResult res = model::calibrate(base, targets, opt);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // The paper's printed set on the same curves, for the honest comparison.
        // (built-in defaults for what the paper does not print, not the user's scenario)
        const io::Parameters paper = io::load_model_parameters("", {"model.parameter_set=paper"});
        std::vector<model::TargetFit> paper_stats;
        const auto paper_r =
            model::calibration_residuals(io::model_config_from(paper), targets, opt, &paper_stats);
        double paper_cost = 0;
        for (double r : paper_r) paper_cost += 0.5 * r * r;
        // Outputs.
        std::filesystem::create_directories(o->outdir);
        const std::filesystem::path out(o->outdir);
        io::Parameters fitted = p;
        nlohmann::json j;
        for (std::size_t i = 0; i < opt.keys.size(); ++i) {
            const double v = model::scenario_value(opt.keys[i], res.values[i]);
            fitted.set(opt.keys[i], v);
            j["fitted"][opt.keys[i]] = v;
            j["start"][opt.keys[i]] = model::scenario_value(opt.keys[i], res.start[i]);
        }
        if (std::find(opt.keys.begin(), opt.keys.end(), "model.phi_0") == opt.keys.end())
            fitted.set("model.phi_0", fitted.real("model.phi_mu"));
        write_resolved(o->outdir, fitted, "calibrated.toml");
        j["cost_start"] = res.cost_start;
        j["cost"] = res.cost;
        j["iterations"] = res.iterations;
        j["wall_seconds"] = wall;
        j["unidentified"] = res.unidentified;
        j["paper_printed_cost"] = paper_cost;
        std::string md = "# Model calibration\n\nCommand: `pendular model-calibrate";
        for (const auto& d : o->dirs) md += " " + d;
        md += "`\n\n| parameter | start | fitted |\n|---|---|---|\n";
        std::cout << "pendular model-calibrate: " << targets.size() << " curve(s), "
                  << res.iterations << " LM iterations, cost " << res.cost_start << " -> "
                  << res.cost << fmt::format(" ({:.2f} s)\n", wall);
        for (std::size_t i = 0; i < opt.keys.size(); ++i) {
            const double v = model::scenario_value(opt.keys[i], res.values[i]);
            const double s = model::scenario_value(opt.keys[i], res.start[i]);
            std::cout << fmt::format("  {:<22} {:>12.6g}  (start {:.6g})\n", opt.keys[i], v, s);
            md += fmt::format("| {} | {:.6g} | {:.6g} |\n", opt.keys[i], s, v);
        }
        md += "\n| curve | RMS q fitted (Pa) | RMS eps_vol fitted | RMS q paper set (Pa) | RMS "
              "eps_vol paper set |\n|---|---|---|---|---|\n";
        for (std::size_t i = 0; i < res.targets.size(); ++i) {
            const auto& t = res.targets[i];
            const auto& ps = paper_stats[i];
            std::cout << fmt::format("  residual {:<20} RMS q = {:.4g} Pa, RMS eps_vol = {:.4g}"
                                     "   (paper's printed set: {:.4g} Pa, {:.4g}{})\n",
                                     t.name, t.rms_q, t.rms_eps_vol, ps.rms_q, ps.rms_eps_vol,
                                     ps.ok ? "" : ", model failed");
            md += fmt::format("| {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} |\n", t.name, t.rms_q,
                              t.rms_eps_vol, ps.rms_q, ps.rms_eps_vol);
            j["residuals"][t.name] = {{"rms_q", t.rms_q},
                                      {"rms_eps_vol", t.rms_eps_vol},
                                      {"paper_rms_q", ps.rms_q},
                                      {"paper_rms_eps_vol", ps.rms_eps_vol}};
        }
        if (!res.unidentified.empty()) {
            std::string u;
            for (const auto& k : res.unidentified) u += " " + k;
            std::cout << "  not identified by these curves (no sensitivity):" << u << "\n";
            md += "\nNot identified by these curves (zero sensitivity):" + u + "\n";
        }
        md += fmt::format("\nCost 0.5*sum(r^2) of normalised residuals: start {:.5g}, fitted "
                          "{:.5g}, paper's printed set {:.5g}.\n",
                          res.cost_start, res.cost, paper_cost);
        io::write_json(out / "calibration.json", j);
        io::write_text(out / "calibration.md", md);
        std::cout << "  wrote " << (out / "calibrated.toml").string() << "\n";
        return 0;
    };
}

} // namespace pendular::cli
