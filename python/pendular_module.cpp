/// The Python module `pendular` (pybind11): scenarios with the CLI's validation, DEM runs
/// stage by stage or N steps at a time (GIL released), zero-copy NumPy views of the particle
/// and interaction arrays, the analyses, the bridge solver and the microstructural model.
#include "analysis/fabric.hpp"
#include "analysis/record.hpp"
#include "analysis/sample_state.hpp"
#include "analysis/stress.hpp"
#include "capillary/bridge_model_registry.hpp"
#include "capillary/limits.hpp"
#include "core/error.hpp"
#include "io/field_spec.hpp"
#include "io/model_scenario.hpp"
#include "model/loading_path.hpp"
#include "run/dem_runner.hpp"

#include <atomic>
#include <cmath>
#include <csignal>
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace py = pybind11;
using namespace pendular;
using namespace pendular::core;
using namespace pendular::analysis;
using namespace pendular::io;
using namespace pendular::run;

namespace {

/// A Python value as TOML text, so that it goes through Parameters::apply_set (the same
/// validation and messages as `--set`).
std::string to_toml_value(const py::handle& v) {
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long long>());
    if (py::isinstance<py::float_>(v)) return fmt::format("{:.17g}", v.cast<double>());
    if (py::isinstance<py::str>(v)) {
        std::string s = v.cast<std::string>(), out = "\"";
        for (char c : s) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        return out + "\"";
    }
    if (py::isinstance<py::sequence>(v)) {
        std::string out = "[";
        for (const auto& item : v.cast<py::sequence>())
            out += (out.size() > 1 ? ", " : "") + to_toml_value(item);
        return out + "]";
    }
    throw InputError("python", "cannot convert a " +
                                   std::string(py::str(v.get_type().attr("__name__"))) +
                                   " to a scenario value");
}

/// Keyword names: dots may be written as "__" (sample__spheres=150).
std::string key_of(std::string k) {
    for (std::size_t p; (p = k.find("__")) != std::string::npos;) k.replace(p, 2, ".");
    return k;
}

io::Parameters make_params(const std::vector<io::FieldSpec>& specs, const std::string& file,
                           const py::dict& values) {
    io::Parameters p(specs);
    if (!file.empty()) p.load_file(file);
    for (const auto& [k, v] : values) {
        const std::string key = k.cast<std::string>();
        if (key == "stages") {
            // stages=[{"kind": "isotropic"}, {"kind": "triaxial", "strain": 0.1}]: the
            // scenario's [[stage]] tables, replacing the file's (the same checks).
            std::string text;
            for (const auto& stage : v.cast<py::sequence>()) {
                text += "[[stage]]\n";
                for (const auto& [sk, sv] : stage.cast<py::dict>())
                    text += sk.cast<std::string>() + " = " + to_toml_value(sv) + "\n";
            }
            p.load_string(text.empty() ? "stage = []\n" : text, "stages");
            continue;
        }
        p.apply_set(key_of(key) + "=" + to_toml_value(v));
    }
    return p;
}

/// (n, 3) view of a Vec3 array (3 packed doubles each), kept alive by `base`.
py::array vec3_view(std::vector<Vec3>& v, py::handle base) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    return py::array_t<double>({py::ssize_t(v.size()), py::ssize_t(3)},
                               {py::ssize_t(sizeof(Vec3)), py::ssize_t(sizeof(double))},
                               v.empty() ? nullptr : v.data()->data(), base);
}

template <class T> py::array view(std::vector<T>& v, py::handle base) {
    return py::array_t<T>({py::ssize_t(v.size())}, {py::ssize_t(sizeof(T))}, v.data(), base);
}

py::array mat3(const Mat3& m) {
    py::array_t<double> a({3, 3});
    auto r = a.mutable_unchecked<2>();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
    return a;
}

py::array vec3(const Vec3& v) {
    py::array_t<double> a(3);
    for (int k = 0; k < 3; ++k) a.mutable_at(k) = v[k];
    return a;
}

py::dict histogram(const OrientationHistogram& h) {
    py::dict d;
    d["theta_edges"] = h.theta_edges;
    d["count"] = h.count;
    d["density"] = h.density;
    d["density_error"] = h.density_error;
    d["mean_fl"] = h.mean_fl;
    d["total"] = h.total;
    return d;
}

py::object json_to_py(const nlohmann::json& j) {
    return py::module_::import("json").attr("loads")(j.dump());
}

/// Python handle of a run: the run::DemRunner plus the views' base object.
struct PyRun {
    std::unique_ptr<run::DemRunner> run;
    /// The simulation, its pairs' loads stored (a dry step leaves them to be stored on demand).
    Simulation& sim() {
        run->simulation().refresh_loads();
        return run->simulation();
    }
};

/// Raised by Ctrl-C while the engine runs without the GIL (Python's own handler cannot run).
std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) {
    g_stop.store(true);
}

/// Runs the engine without the GIL. Ctrl-C stops it after a checkpoint and raises
/// KeyboardInterrupt (continue with Run.resume(outdir)).
RunEnd advance_released(PyRun& r, std::size_t stages, long steps) {
    g_stop.store(false);
    RunEnd end;
    {
        auto previous = std::signal(SIGINT, on_sigint);
        py::gil_scoped_release release;
        try {
            end = r.run->advance(stages, steps);
        } catch (...) {
            std::signal(SIGINT, previous);
            throw;
        }
        std::signal(SIGINT, previous);
    }
    if (end == RunEnd::Stopped) {
        PyErr_SetString(PyExc_KeyboardInterrupt,
                        ("stopped after writing " + r.run->last_checkpoint().string() +
                         "; continue with pendular.Run.resume(outdir)")
                            .c_str());
        throw py::error_already_set();
    }
    return end;
}

} // namespace

PYBIND11_MODULE(pendular, m) {
    m.doc() = "pendular: DEM and microstructural simulation of wet granular materials";
    m.attr("__version__") = PENDULAR_VERSION_STRING;
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const NumericalError& e) {
            PyErr_SetString(PyExc_ArithmeticError, e.what());
        } catch (const OutputError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });

    m.def(
        "scenario",
        [](const std::string& file, py::kwargs kw) {
            return make_params(io::dem_fields(), file, kw).to_toml();
        },
        py::arg("file") = "",
        "Validates a DEM scenario (TOML file and/or keywords, dots as '__') like `pendular run`; "
        "returns the resolved scenario as TOML text. ValueError carries the CLI's message.");
    m.def(
        "keys",
        [] {
            py::dict d;
            for (const auto& f : io::dem_fields()) d[py::str(f.key)] = f.unit + " | " + f.doc;
            return d;
        },
        "Every DEM scenario key with its unit and documentation.");

    py::enum_<RunEnd>(m, "RunEnd")
        .value("complete", RunEnd::Complete)
        .value("steps", RunEnd::Steps)
        .value("stopped", RunEnd::Stopped);

    py::class_<PyRun>(m, "Run", R"doc(A DEM run into an output folder, as `pendular run`.

Run(outdir, scenario="", threads=0, **keys): keys as keywords with '__' for dots
(sample__spheres=150) or a dict: Run(outdir, **{"sample.spheres": 150}); stages=[{"kind":
"isotropic"}, {"kind": "triaxial", "strain": 0.1}] gives the [[stage]] list
(docs/stress-paths.md).
Array properties are zero-copy views into the engine (valid until the next run call, which
may reallocate them); `branches` and `contact_forces` are computed copies.)doc")
        .def(py::init([](const std::string& outdir, const std::string& scenario, int threads,
                         py::kwargs kw) {
                 run::DemRunnerOptions o;
                 o.threads = threads;
                 o.stop = &g_stop;
                 auto r = std::make_unique<PyRun>();
                 r->run = std::make_unique<run::DemRunner>(
                     make_params(io::dem_fields(), scenario, kw), outdir, o);
                 return r;
             }),
             py::arg("outdir"), py::arg("scenario") = "", py::arg("threads") = 0)
        .def_static(
            "resume",
            [](const std::string& outdir, int threads) {
                run::DemRunnerOptions o;
                o.threads = threads;
                o.stop = &g_stop;
                auto r = std::make_unique<PyRun>();
                r->run = run::DemRunner::resume(outdir, o);
                return r;
            },
            py::arg("outdir"), py::arg("threads") = 0,
            "Continues the run in outdir from its newest valid checkpoint.")
        .def(
            "run_stage",
            [](PyRun& r) {
                const std::string name = r.run->stage_name();
                advance_released(r, r.run->cursor().stage + 1, -1);
                return name;
            },
            "Runs the current stage to its end; returns its name.")
        .def(
            "run_steps", [](PyRun& r, long n) { return advance_released(r, SIZE_MAX, n); },
            py::arg("n"), "Runs n steps (crossing stage ends as needed).")
        .def(
            "run",
            [](PyRun& r) {
                advance_released(r, SIZE_MAX, -1);
                return json_to_py(r.run->finish());
            },
            "Runs to the end; writes and returns the summary.")
        .def(
            "finish", [](PyRun& r) { return json_to_py(r.run->finish()); },
            "Writes summary.json (and a last ParaView frame); returns the summary.")
        .def(
            "checkpoint", [](PyRun& r) { return r.run->checkpoint(); },
            "Writes a checkpoint now; returns its path.")
        .def_property_readonly("complete", [](PyRun& r) { return r.run->complete(); })
        .def_property_readonly(
            "stage", [](PyRun& r) { return r.run->stage_name(); },
            "running (or next) stage; '' when complete")
        .def_property_readonly("stages",
                               [](PyRun& r) {
                                   std::vector<std::string> s;
                                   for (const auto& st : r.run->protocol().stages())
                                       s.push_back(st->name());
                                   return s;
                               })
        .def_property_readonly("step", [](PyRun& r) { return r.sim().step; })
        .def_property_readonly(
            "time", [](PyRun& r) { return r.sim().time; }, "s")
        .def_property_readonly(
            "dt", [](PyRun& r) { return r.sim().dt; }, "s")
        .def_property_readonly("outdir", [](PyRun& r) { return r.run->outdir(); })
        .def_property_readonly("outputs", [](PyRun& r) { return r.run->outputs(); })
        // --- particle arrays (views)
        .def_property_readonly(
            "positions",
            [](py::object self) { return vec3_view(self.cast<PyRun&>().sim().particles.x, self); },
            "(N, 3) sphere centres, m (view)")
        .def_property_readonly(
            "velocities",
            [](py::object self) { return vec3_view(self.cast<PyRun&>().sim().particles.v, self); },
            "(N, 3) m/s (view)")
        .def_property_readonly(
            "forces",
            [](py::object self) { return vec3_view(self.cast<PyRun&>().sim().particles.f, self); },
            "(N, 3) resultant force of the last step, N (view)")
        .def_property_readonly(
            "radii",
            [](py::object self) { return view(self.cast<PyRun&>().sim().particles.radius, self); },
            "(N,) m (view)")
        // --- interaction arrays
        .def_property_readonly(
            "pair_i", [](py::object self) { return view(self.cast<PyRun&>().sim().pairs.i, self); },
            "first sphere of each candidate pair (view)")
        .def_property_readonly(
            "pair_j", [](py::object self) { return view(self.cast<PyRun&>().sim().pairs.j, self); },
            "second sphere (view)")
        .def_property_readonly(
            "normals",
            [](py::object self) { return vec3_view(self.cast<PyRun&>().sim().pairs.normal, self); },
            "(P, 3) unit normal from i to j (view)")
        .def_property_readonly(
            "gaps", [](py::object self) { return view(self.cast<PyRun&>().sim().pairs.gap, self); },
            "surface gap, m; negative = overlap (view)")
        .def_property_readonly(
            "capillary_forces",
            [](py::object self) { return view(self.cast<PyRun&>().sim().pairs.f_cap, self); },
            "capillary attraction, N (view)")
        .def_property_readonly(
            "bridge_volumes",
            [](py::object self) {
                return view(self.cast<PyRun&>().sim().pairs.bridge_volume, self);
            },
            "bridge liquid volume, m^3 (view)")
        .def_property_readonly(
            "bridges",
            [](py::object self) { return view(self.cast<PyRun&>().sim().pairs.bridge, self); },
            "1 where a bridge joins the pair (view)")
        .def_property_readonly(
            "contact_forces",
            [](PyRun& r) {
                const auto& t = r.sim().pairs;
                std::vector<Vec3> f(t.size());
                for (std::size_t c = 0; c < t.size(); ++c) f[c] = t.contact_force(c);
                py::array_t<double> a({py::ssize_t(t.size()), py::ssize_t(3)});
                if (!f.empty()) std::memcpy(a.mutable_data(), f.data(), f.size() * sizeof(Vec3));
                return a;
            },
            "(P, 3) contact force on j without the capillary part, N (computed copy)")
        .def_property_readonly(
            "branches",
            [](PyRun& r) {
                const auto& t = r.sim().pairs;
                py::array_t<double> a({py::ssize_t(t.size()), py::ssize_t(3)});
                auto w = a.mutable_unchecked<2>();
                for (std::size_t c = 0; c < t.size(); ++c) {
                    const Vec3 b = t.branch(c, r.sim().particles.radius);
                    for (int k = 0; k < 3; ++k) w(c, k) = b[k];
                }
                return a;
            },
            "(P, 3) branch vectors x_j - x_i at the last force computation, m (computed copy)")
        .def_property_readonly(
            "walls",
            [](PyRun& r) {
                const auto& w = r.sim().walls;
                py::dict d;
                d["position"] = std::vector<double>(w.position.begin(), w.position.end());
                d["force"] = std::vector<double>(w.force.begin(), w.force.end());
                std::vector<double> s;
                for (int k = 0; k < WallSet::count; ++k) s.push_back(w.stress(k));
                d["stress"] = s;
                return d;
            },
            "wall positions (m), forces (N) and stresses (Pa), wall k = 2 axis + side")
        // --- analyses
        .def(
            "stress",
            [](PyRun& r) {
                const LoveWeberStress s = love_weber_stress(r.sim());
                py::dict d;
                d["contact"] = mat3(s.contact);
                d["contact_pairs"] = mat3(s.contact_pairs);
                d["capillary"] = mat3(s.capillary);
                d["wall"] = vec3(wall_stress(r.sim().walls));
                return d;
            },
            "Love-Weber contact and capillary stress tensors and the wall stresses, Pa")
        .def(
            "state",
            [](PyRun& r) {
                const SampleState s = sample_state(r.sim());
                py::dict d;
                d["volume"] = s.volume;
                d["solid_volume"] = s.solid_volume;
                d["porosity"] = s.porosity;
                d["coordination"] = s.coordination;
                d["n_contacts"] = s.n_contacts;
                d["n_wall_contacts"] = s.n_wall_contacts;
                d["n_menisci"] = s.n_menisci;
                d["water_volume"] = s.water_volume;
                d["saturation"] = s.saturation;
                return d;
            },
            "porosity, coordination, counts, water volume and degree of saturation Sr")
        .def(
            "fabric",
            [](PyRun& r, int bins) {
                const FabricSnapshot f = fabric_snapshot(r.sim(), bins);
                py::dict d;
                d["contacts"] = histogram(f.contacts);
                d["menisci"] = histogram(f.menisci);
                return d;
            },
            py::arg("bins") = 18, "orientation histograms of contacts and menisci")
        .def(
            "record",
            [](PyRun& r) {
                const Record rec = make_record(r.sim(), r.run->stage_name(), 0.0, 0.0, 0.0);
                py::dict d;
                d["q"] = rec.q;
                d["p"] = rec.p;
                d["alpha"] = rec.alpha;
                d["additivity_error"] = rec.additivity_error;
                if (!r.sim().track_energy) return d;
                const EnergyBalance& e = rec.energy;
                d["E_kinetic"] = e.kinetic;
                d["E_elastic"] = e.elastic;
                d["W_boundary"] = e.boundary_work;
                d["W_capillary"] = e.capillary_work;
                d["D_friction"] = e.friction;
                d["D_damping"] = e.damping;
                d["energy_residual"] = e.residual();
                return d;
            },
            "deviator, mean stress, capillary anisotropy and additivity error of the state, and "
            "with output.energy the energy balance terms (J)");

    m.def(
        "solve_bridge",
        [](double r1, double r2, double gap, double suction, double gamma, double theta_deg,
           double volume, const std::string& model) {
            capillary::BridgeQuery q;
            q.r1 = r1;
            q.r2 = r2;
            q.gap = gap;
            q.suction = suction;
            q.gamma = gamma;
            capillary::require_contact_angle("theta", theta_deg);
            q.theta = deg_to_rad(theta_deg);
            q.volume = volume;
            const capillary::BridgeState s = capillary::solve_bridge(model, q);
            py::dict d;
            d["exists"] = s.exists;
            d["force"] = s.force;
            d["volume"] = s.volume;
            d["rupture_distance"] = s.rupture_distance;
            d["filling_angle_1"] = s.filling_angle_1;
            d["filling_angle_2"] = s.filling_angle_2;
            d["neck_radius"] = s.neck_radius;
            d["suction"] = s.suction;
            return d;
        },
        py::arg("r1"), py::arg("r2"), py::arg("gap"), py::arg("suction") = 0.0,
        py::arg("gamma") = 0.073, py::arg("theta") = 0.0, py::arg("volume") = 0.0,
        py::arg("model") = "exact",
        "One liquid bridge (SI, theta in degrees), as `pendular bridge`: suction control, or "
        "volume control with volume > 0.");

    m.def(
        "run_model",
        [](const std::string& file, py::kwargs kw) {
            const io::Parameters p = make_params(io::model_fields(), file, kw);
            const model::ModelConfig cfg = io::model_config_from(p);
            model::TestResult res;
            {
                py::gil_scoped_release release;
                res = model::run_test(cfg);
            }
            py::dict cols;
            auto col = [&](const char* name, auto get) {
                std::vector<double> v;
                for (const auto& row : res.rows) v.push_back(get(row));
                cols[name] = py::array_t<double>(py::ssize_t(v.size()), v.data());
            };
            col("eps_axial", [](const model::SeriesRow& r) { return r.eps_axial; });
            col("eps_vol", [](const model::SeriesRow& r) { return r.eps_vol; });
            col("void_ratio", [](const model::SeriesRow& r) { return r.void_ratio; });
            col("q", [](const model::SeriesRow& r) { return r.q; });
            col("p", [](const model::SeriesRow& r) { return r.p; });
            col("sigma_1", [](const model::SeriesRow& r) { return r.sigma_1; });
            col("sigma_3", [](const model::SeriesRow& r) { return r.sigma_3; });
            col("saturation", [](const model::SeriesRow& r) { return r.saturation; });
            std::vector<std::string> stages;
            for (const auto& row : res.rows) stages.push_back(row.stage);
            cols["stage"] = stages;
            py::dict summary;
            summary["q_peak"] = res.summary.q_peak;
            summary["eps_axial_at_q_peak"] = res.summary.eps_axial_at_q_peak;
            summary["friction_angle_peak"] = res.summary.friction_angle_peak;
            summary["void_ratio_initial"] = res.summary.void_ratio_initial;
            summary["eps_vol_final"] = res.summary.eps_vol_final;
            py::dict out;
            out["series"] = cols;
            out["summary"] = summary;
            return out;
        },
        py::arg("file") = "",
        "The microstructural model's triaxial test (`pendular model`): keys as keywords "
        "(model__phi_mu=25); returns {'series': columns, 'summary': headline numbers}.");
}
