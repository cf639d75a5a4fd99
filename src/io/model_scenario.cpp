#include "io/model_scenario.hpp"

#include "core/error.hpp"
#include "core/math.hpp"
#include "model/quadrature.hpp"

#include <cmath>
#include <limits>

namespace pendular::io {
using namespace pendular::core;

namespace {
FieldSpec real(std::string key, std::string unit, double def, double lo, double hi, bool lo_ex,
               std::string doc) {
    return {std::move(key), FieldType::Real, std::move(unit), def, lo, hi, lo_ex, {},
            std::move(doc)};
}
FieldSpec integer(std::string key, double def, double lo, double hi, std::string doc) {
    return {std::move(key), FieldType::Integer, "-", std::int64_t(def), lo, hi, false, {},
            std::move(doc)};
}
FieldSpec choice(std::string key, std::string def, std::vector<std::string> choices,
                 std::string doc) {
    return {std::move(key), FieldType::String,  "-",           std::move(def), 0, 0,
            false,          std::move(choices), std::move(doc)};
}
constexpr double inf = std::numeric_limits<double>::infinity();
} // namespace

std::vector<FieldSpec> model_fields() {
    return {
        // shared with the DEM (interface.md), same defaults
        choice("capillary.mode", "suction", {"dry", "suction", "volume"},
               "dry: no capillary forces; suction or volume: wet (the model is water-content "
               "or constant-Sr controlled, see model.water_control)"),
        real("protocol.confining_pressure", "Pa", 1.5e4, 0, 1e9, true,
             "lateral stress during the triaxial"),
        real("protocol.final_axial_strain", "-", 0.15, 0, 0.5, true, "end of the triaxial"),
        real("sample.d_min", "m", 2.5e-5, 0, 1, true, "smallest diameter; R = sqrt(d_min d_max)/2"),
        real("sample.d_max", "m", 8e-5, 0, 1, true, "largest diameter; R = sqrt(d_min d_max)/2"),
        // model
        choice("model.parameter_set", "default", {"default", "paper"},
               "default: our consistent set (docs/model.md); paper: the paper's printed values "
               "for every key not set explicitly"),
        integer("model.quadrature_points", 37, 21, 37,
                "hemisphere directions of the Bazant-Oh rule: 21, 33 or 37"),
        real("model.contact_density", "-", 3.0, 0, 100, true, "normalised contact number N l0^3/V"),
        real("model.branch_length_ratio", "-", 1.0, 0.5, 3.0, false, "initial l0 / (2R)"),
        real("model.kn0", "N/m", 3e5, 0, 1e12, true, "kn = kn0 (f_n/(Gg l^2))^n"),
        real("model.kt_ratio", "-", 0.5, 0, 10, true, "kt0 / kn0"),
        real("model.stiffness_exponent", "-", 0.3, 0, 0.99, false,
             "n of the stiffness power law (0: linear contacts)"),
        real("model.grain_modulus", "Pa", 3e10, 0, 1e13, true, "Gg in the stiffness law"),
        real("model.kp0", "N/m", 250.0, 0, 1e12, true, "hardening stiffness kp0"),
        real("model.phi_mu", "deg", 27.0, 0.1, 80, false, "inter-particle friction angle"),
        real("model.phi_0", "deg", 27.0, 0, 80, false,
             "stress-dilatancy angle (default: equal to model.phi_mu)"),
        real("model.m", "-", 2.0, 0, 20, false, "interlocking exponent in (e_c/e)^m"),
        real("model.lambda", "-", 0.05, 0, 2, false, "slope of the critical state line"),
        real("model.e_ref", "-", 0.8, 0, 5, true, "critical void ratio at p_ref"),
        real("model.p_ref", "Pa", 1e4, 0, 1e9, true, "reference mean stress of the CSL"),
        choice("model.csl_log", "log10", {"log10", "ln"}, "logarithm of the critical state line"),
        real("model.force_floor_ratio", "-", 1e-3, 0, 1, true,
             "f_n floor of the stiffness law, relative to the initial mean normal force"),
        real("model.f0", "N", 1.8e-4, 0, 10, false, "capillary force constant F_0"),
        real("model.s0", "-", 0.01, 0, 0.999, true, "saturation S_0 of the F_max(Sr) peak"),
        real("model.c", "-", 4.0, 0, 100, false, "decay constant in exp(-c D/R)"),
        real("model.saturation_initial", "-", 0.2, 0, 1, false, "Sr at the start of the test"),
        choice("model.water_control", "water_content", {"water_content", "constant_sr"},
               "wet tests: Sr e = const (the paper) or Sr = const (suction-like)"),
        choice("model.branch_update", "elastic", {"elastic", "elastic_plastic"},
               "branch length from elastic normal displacement (the paper) or also plastic"),
        real("model.void_ratio_initial", "-", 0.626, 0, 5, true,
             "void ratio at model.initial_pressure (porosity 0.385)"),
        real("model.initial_pressure", "Pa", 1.5e4, 0, 1e9, true,
             "isotropic stress at which e0 is given (then isotropic path to the confining "
             "pressure)"),
        real("model.strain_increment", "-", 1e-4, 1e-7, 1e-2, false, "axial strain increment"),
        real("model.isotropic_increment", "Pa", 1e3, 0, inf, true, "isotropic stress increment"),
        integer("model.max_halvings", 12, 0, 30, "halvings allowed for a failing increment"),
        integer("model.output_every", 10, 1, 1e9, "increments between series rows"),
    };
}

std::vector<std::pair<std::string, FieldValue>> paper_parameter_values() {
    return {
        {"model.kn0", 300.0},              // printed "300 N/m"
        {"model.kt_ratio", 0.5},           // table II (the text says 0.4 is typical)
        {"model.stiffness_exponent", 0.3}, // printed n = 30 is impossible; 0.3 is our reading
        {"model.phi_mu", 20.0},
        {"model.lambda", 0.05},
        {"model.m", 0.5},
        {"model.kp0", 300.0}, // text: kp0 = kn0
        {"model.c", 4.0},
        {"model.s0", 0.01},
        {"model.f0", 0.045},
        {"model.void_ratio_initial", 0.38}, // printed "initial void ratio 0.38"
        {"sample.d_min", 4.5e-5},           // 2R = d50 = 0.045 mm
        {"sample.d_max", 4.5e-5},
    };
}

void apply_parameter_set(Parameters& p) {
    if (p.string("model.parameter_set") != "paper") return;
    for (const auto& [key, value] : paper_parameter_values())
        if (!p.is_set(key)) p.set(key, value);
}

model::ModelConfig model_config_from(const Parameters& p) {
    model::ModelConfig c;
    c.wet = p.string("capillary.mode") != "dry";
    c.confining_pressure = p.real("protocol.confining_pressure");
    c.final_axial_strain = p.real("protocol.final_axial_strain");
    c.grain_radius = 0.5 * std::sqrt(p.real("sample.d_min") * p.real("sample.d_max"));
    c.quadrature_points = static_cast<int>(p.integer("model.quadrature_points"));
    c.contact_density = p.real("model.contact_density");
    c.branch_length_ratio = p.real("model.branch_length_ratio");
    c.kn0 = p.real("model.kn0");
    c.kt_ratio = p.real("model.kt_ratio");
    c.stiffness_exponent = p.real("model.stiffness_exponent");
    c.grain_modulus = p.real("model.grain_modulus");
    c.kp0 = p.real("model.kp0");
    c.phi_mu = deg_to_rad(p.real("model.phi_mu"));
    c.phi_0 = p.is_set("model.phi_0") ? deg_to_rad(p.real("model.phi_0")) : c.phi_mu;
    c.m = p.real("model.m");
    c.lambda = p.real("model.lambda");
    c.e_ref = p.real("model.e_ref");
    c.p_ref = p.real("model.p_ref");
    c.log10_csl = p.string("model.csl_log") == "log10";
    c.force_floor_ratio = p.real("model.force_floor_ratio");
    c.f0 = p.real("model.f0");
    c.s0 = p.real("model.s0");
    c.c = p.real("model.c");
    c.saturation_initial = p.real("model.saturation_initial");
    c.water_control = p.string("model.water_control") == "constant_sr"
                          ? model::WaterControl::ConstantSr
                          : model::WaterControl::WaterContent;
    c.branch_update = p.string("model.branch_update") == "elastic_plastic"
                          ? model::BranchUpdate::ElasticPlastic
                          : model::BranchUpdate::Elastic;
    c.void_ratio_initial = p.real("model.void_ratio_initial");
    c.initial_pressure = p.real("model.initial_pressure");
    c.strain_increment = p.real("model.strain_increment");
    c.isotropic_increment = p.real("model.isotropic_increment");
    c.max_halvings = static_cast<int>(p.integer("model.max_halvings"));
    c.output_every = static_cast<int>(p.integer("model.output_every"));
    // Cross-field and set checks; every single value was checked against its declaration.
    if (p.real("sample.d_max") < p.real("sample.d_min"))
        throw InputError("sample.d_max", "must be >= sample.d_min");
    (void)model::bazant_oh(c.quadrature_points); // 21, 33 or 37: the rules' own check
    return c;
}

model::ModelConfig default_model_config() {
    static const model::ModelConfig defaults = [] {
        Parameters p(model_fields());
        apply_parameter_set(p);
        return model_config_from(p);
    }();
    return defaults;
}

Parameters load_model_parameters(const std::string& scenario,
                                 const std::vector<std::string>& sets) {
    Parameters p(model_fields());
    if (!scenario.empty()) p.load_file(scenario);
    for (const auto& s : sets) p.apply_set(s);
    apply_parameter_set(p);
    // phi_0 follows phi_mu unless set: record the value actually used.
    if (!p.is_set("model.phi_0")) p.set("model.phi_0", p.real("model.phi_mu"));
    return p;
}

} // namespace pendular::io
