#pragma once
/// Parameters every contact law is built from (SI units, angles in degrees as in scenarios).
namespace pendular::contact {

/// Material constants of the contact law (spec section 2, paper eq. 10 and table 1). Scenario
/// keys contact.*: their defaults are declared once, in io/dem_fields.cpp (the members are
/// zero-initialised only so that none is indeterminate; io::default_dem_config().contact holds
/// the defaults).
struct ContactParams {
    double young_modulus{};       ///< E (Pa): Kn = 2 E R1 R2 / (R1 + R2)
    double stiffness_ratio{};     ///< alpha = Kt / Kn (-)
    double friction_angle{};      ///< phi (deg), sphere-sphere Coulomb friction
    double wall_friction_angle{}; ///< sphere-wall friction (deg); 0 = frictionless walls
    bool operator==(const ContactParams&) const = default;
};

} // namespace pendular::contact
