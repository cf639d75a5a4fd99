#include "model/model_config.hpp"

#include "core/error.hpp"
#include "core/math.hpp"

#include <cmath>
#include <fmt/format.h>

namespace pendular::model {
using namespace pendular::core;

namespace {
/// Throws InputError unless lo <= v < hi (finite): a half-open domain bound.
void require_below(const std::string& field, double v, double lo, double hi,
                   const std::string& unit = "") {
    if (!std::isfinite(v) || v < lo || v >= hi)
        throw InputError(field, fmt::format("value {} is outside the model's domain [{}, {}){}", v,
                                            lo, hi, unit.empty() ? "" : " " + unit));
}
void require_non_negative(const std::string& field, double v, const std::string& unit = "") {
    if (!std::isfinite(v) || v < 0)
        throw InputError(field,
                         fmt::format("value {} must be >= 0{}", v, unit.empty() ? "" : " " + unit));
}
} // namespace

void ModelConfig::validate() const {
    // The model's own domain: outside it the equations lose their meaning (a zero stiffness,
    // tan(90 deg), a negative saturation). Not the scenario's ranges: those are declared once in
    // io/model_scenario.cpp, checked where the values enter, and lie inside this domain. The
    // quadrature count is checked by the rule itself (bazant_oh).
    require_positive("model.contact_density", contact_density);
    require_positive("model.grain_radius (sample.d_min/d_max)", grain_radius, "m");
    require_positive("model.branch_length_ratio", branch_length_ratio);
    require_positive("model.kn0", kn0, "N/m");
    require_positive("model.kt_ratio", kt_ratio);
    require_below("model.stiffness_exponent", stiffness_exponent, 0.0, 1.0);
    require_positive("model.grain_modulus", grain_modulus, "Pa");
    require_positive("model.kp0", kp0, "N/m");
    require_positive("model.phi_mu", phi_mu, "rad");
    require_below("model.phi_mu", rad_to_deg(phi_mu), 0.0, 90.0, "deg");
    require_below("model.phi_0", rad_to_deg(phi_0), 0.0, 90.0, "deg");
    require_non_negative("model.m", m);
    require_non_negative("model.lambda", lambda);
    require_positive("model.e_ref", e_ref);
    require_positive("model.p_ref", p_ref, "Pa");
    require_positive("model.force_floor_ratio", force_floor_ratio);
    require_non_negative("model.f0", f0, "N");
    require_below("model.s0", s0, 0.0, 1.0);
    require_positive("model.s0", s0);
    require_non_negative("model.c", c);
    require_in_range("model.saturation_initial", saturation_initial, 0.0, 1.0);
    require_positive("model.void_ratio_initial", void_ratio_initial);
    require_positive("model.initial_pressure", initial_pressure, "Pa");
    require_positive("protocol.confining_pressure", confining_pressure, "Pa");
    require_positive("protocol.final_axial_strain", final_axial_strain);
    require_positive("model.strain_increment", strain_increment);
    require_positive("model.isotropic_increment", isotropic_increment, "Pa");
    require_non_negative("model.max_halvings", max_halvings);
    require_positive("model.output_every", output_every);
}

} // namespace pendular::model
