/// `pendular model-compare DEM_OUTDIR...`: runs the model on the paths of DEM triaxials (dry at
/// the DEM's confining pressures, wet with the DEM's initial Sr) and writes the paper's
/// figures 11-14 (DEM and model on the same axes) and a markdown report of the agreement.
#include "commands.hpp"
#include "io/dem_output.hpp"
#include "io/model_output.hpp"
#include "io/model_scenario.hpp"
#include "model/dem_comparison.hpp"
#include "model_common.hpp"
#include "python_figure.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

namespace pendular::cli {
using namespace pendular::io;

Runner register_model_compare(CLI::App& app) {
    struct Opts {
        std::vector<std::string> dirs;
        std::string outdir = "out/model-compare";
        ModelOptions model;
        bool no_figures = false;
    };
    auto o = std::make_shared<Opts>();
    auto* sub = app.add_subcommand(
        "model-compare", "Run the model on the paths of DEM triaxials; figures 11-14 and report");
    sub->add_option("DEM_OUTDIR", o->dirs, "DEM output folders")->required();
    sub->add_option("-o,--output", o->outdir, "output folder")->capture_default_str();
    o->model.add_to(sub);
    sub->add_flag("--no-figures", o->no_figures, "skip the PNG figures");
    return [o] {
        io::Parameters p = io::load_model_parameters(o->model.scenario, o->model.sets);
        const model::ModelConfig base = io::model_config_from(p);
        const std::filesystem::path out(o->outdir);
        std::filesystem::create_directories(out / "runs");
        write_resolved(o->outdir, p);
        std::string md = "# Microstructural model against the DEM\n\nCommand: `pendular "
                         "model-compare";
        for (const auto& d : o->dirs) md += " " + d;
        if (!o->model.scenario.empty()) md += " --scenario " + o->model.scenario;
        for (const auto& s : o->model.sets) md += " --set " + s;
        md += "`  \nModel parameter set: `" + p.string("model.parameter_set") +
              "` (resolved values in scenario.resolved.toml).\n\n"
              "| run | mode | sigma_3 (kPa) | Sr0 DEM | e0 | q_peak DEM (kPa) | eps at peak DEM | "
              "q_peak model (kPa) | eps at peak model | RMS dq (kPa) | RMS dq / q_peak DEM | "
              "eps_vol end DEM | eps_vol end model | cap. anisotropy end (model) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        nlohmann::json js = nlohmann::json::array();
        std::vector<std::string> fig_args{o->outdir};
        for (const auto& d : o->dirs) {
            const model::DemCurves run = io::read_dem_run(d);
            const model::ModelConfig cfg = model::model_path_for(run, base);
            const model::TestResult res = model::run_test(cfg);
            const auto rows = model::triaxial_rows(res.rows);
            std::string name = run.name;
            std::string csv = "eps_axial,q,eps_vol,saturation,cap_s1,cap_s2\n";
            for (std::size_t i = 0; i < run.eps_axial.size(); ++i)
                csv += fmt::format("{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n", run.eps_axial[i],
                                   run.q[i], run.eps_vol[i], run.saturation[i],
                                   run.cap_s1.empty() ? NAN : run.cap_s1[i],
                                   run.cap_s2.empty() ? NAN : run.cap_s2[i]);
            io::write_text(out / "runs" / (name + "_dem.csv"), csv);
            io::write_model_series(out / "runs" / (name + "_model.csv"), rows);
            std::vector<double> me, mq, mv;
            for (const auto& r : rows) {
                me.push_back(r.eps_axial);
                mq.push_back(r.q);
                mv.push_back(r.eps_vol);
            }
            const double rms = model::rms_q_difference(run, rows);
            const model::Peak pd = model::peak_of(run.eps_axial, run.q),
                              pm = model::peak_of(me, mq);
            md += fmt::format("| {} | {} | {:.4g} | {:.3g} | {:.4g} | {:.4g} | {:.3g} | {:.4g} | "
                              "{:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} |\n",
                              name, run.wet ? "wet" : "dry", 1e-3 * run.confining_pressure,
                              run.saturation_initial, cfg.void_ratio_initial, 1e-3 * pd.q, pd.eps,
                              1e-3 * pm.q, pm.eps, 1e-3 * rms, pd.q > 0 ? rms / pd.q : NAN,
                              run.eps_vol.back(), mv.back(), res.summary.cap_anisotropy_final);
            js.push_back({{"run", name},
                          {"wet", run.wet},
                          {"confining_pressure", run.confining_pressure},
                          {"saturation_initial", run.saturation_initial},
                          {"void_ratio_initial", cfg.void_ratio_initial},
                          {"q_peak_dem", pd.q},
                          {"eps_axial_at_q_peak_dem", pd.eps},
                          {"q_peak_model", pm.q},
                          {"eps_axial_at_q_peak_model", pm.eps},
                          {"rms_q", rms},
                          {"cap_anisotropy_final_model", res.summary.cap_anisotropy_final},
                          {"sigma_cap_initial_mean_model", res.summary.sigma_cap_initial_mean}});
            fig_args.push_back(name + (run.wet ? ":wet" : ":dry"));
            std::cout << fmt::format("pendular model-compare: {} ({}, {:.4g} kPa): q_peak DEM "
                                     "{:.4g} kPa at {:.3g}, model {:.4g} kPa at {:.3g}; RMS dq "
                                     "{:.3g} kPa\n",
                                     name, run.wet ? "wet" : "dry", 1e-3 * run.confining_pressure,
                                     1e-3 * pd.q, pd.eps, 1e-3 * pm.q, pm.eps, 1e-3 * rms);
        }
        md += "\nFigures (figures/): fig11_dry.png (q and eps_vol, dry), fig12_saturation.png "
              "(Sr), fig13_wet.png (q and eps_vol, wet), fig14_capillary.png (model principal "
              "capillary stresses, DEM ones when present).\n";
        io::write_text(out / "report.md", md);
        io::write_json(out / "comparison.json", js);
        if (!o->no_figures) run_python_figure("model_compare", fig_args);
        std::cout << "  wrote " << (out / "report.md").string() << "\n";
        return 0;
    };
}

} // namespace pendular::cli
