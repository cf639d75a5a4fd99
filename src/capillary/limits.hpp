#pragma once
/// The admissible ranges of the capillary layer, each defined once.
///
/// Users (the scenario key capillary.contact_angle, `pendular bridge --theta`, the Python
/// module's solve_bridge) are held to the user range, checked where the value enters. The
/// Laplace-Young solver and its tables check their own, wider domain as a precondition: no
/// user value reaches its bound, it only guards direct library calls.
#include "core/error.hpp"
#include "core/math.hpp"

#include <cmath>
#include <fmt/format.h>
#include <string>

namespace pendular::capillary {
using namespace pendular::core;

/// Largest contact angle users may set, deg: theta in [0, contact_angle_max_deg]. The range
/// over which the solver and the tables are tested (docs/physics.md).
inline constexpr double contact_angle_max_deg = 60.0;

/// The solver's own domain, deg: theta in [0, solver_contact_angle_limit_deg) (the meniscus
/// meets the spheres at the filling angle plus theta; at 90 deg it no longer bridges them).
/// A precondition of the solver and the tables, not a user range.
inline constexpr double solver_contact_angle_limit_deg = 90.0;

/// Largest radius ratio R2/R1 of a bridge, and r_max/r_min of a run's sample, that the bridge
/// laws and the volume-controlled table support (docs/physics.md).
inline constexpr double radius_ratio_max = 50.0;

/// User input: throws InputError naming `field` unless theta_deg is finite and in
/// [0, contact_angle_max_deg] deg.
inline void require_contact_angle(const std::string& field, double theta_deg) {
    if (!std::isfinite(theta_deg) || theta_deg < 0 || theta_deg > contact_angle_max_deg)
        throw InputError(field, fmt::format("contact angle must lie in [0, {:g}] deg, got {:g} deg",
                                            contact_angle_max_deg, theta_deg));
}

/// Solver precondition: throws InputError naming `field` unless theta_rad is finite and in
/// [0, solver_contact_angle_limit_deg) (in radians here).
inline void require_solver_contact_angle(const std::string& field, double theta_rad) {
    if (!std::isfinite(theta_rad) || theta_rad < 0 ||
        theta_rad >= deg_to_rad(solver_contact_angle_limit_deg))
        throw InputError(field, fmt::format("contact angle must lie in the solver's domain [0, "
                                            "{:g}) deg, got {:g} deg",
                                            solver_contact_angle_limit_deg, rad_to_deg(theta_rad)));
}

} // namespace pendular::capillary
