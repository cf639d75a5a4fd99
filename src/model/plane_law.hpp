#pragma once
/// The contact-plane law of Chang & Hicher (spec section 2; paper eqs. for k_n, k_t, the
/// stress-dilatancy relation, the Mohr-Coulomb yield function and the hyperbolic hardening).
/// Local components are ordered (n, s, t); compression positive: f_n > 0 pushes the grains
/// together, delta_n > 0 is an approach.
#include "core/math.hpp"

namespace pendular::model {
using namespace pendular::core;

/// Constants of the plane law that do not change during a test.
struct PlaneConstants {
    double kn0 = 3e5;            ///< normal stiffness constant kn0 (N/m)
    double kt0 = 1.5e5;          ///< tangential stiffness constant kt0 (N/m)
    double exponent = 0.3;       ///< n of kn = kn0 (f_n / (Gg l^2))^n (-); 0 gives a linear law
    double grain_modulus = 3e10; ///< Gg (Pa)
    double kp0 = 30.0;           ///< hardening stiffness kp0 (N/m)
    double tan_phi0 = 0.364;     ///< tan(phi_0) of the stress-dilatancy relation (-)
    double force_floor = 1e-9;   ///< f_n floor for the stiffness and the yield test (N)
};

/// Normal stiffness kn = kn0 (f_n / (Gg l^2))^n (N/m), f_n floored (paper, Chang 1989 form).
double normal_stiffness(const PlaneConstants& pc, double fn, double length);
/// Tangential stiffness kt = kt0 (f_n / (Gg l^2))^n (N/m).
double tangential_stiffness(const PlaneConstants& pc, double fn, double length);

/// Hyperbolic hardening kappa(Dp) = kp0 tan(phi_p) Dp / (|f_n| tan(phi_p) + kp0 Dp) (-).
double hardening_kappa(double kp0, double tan_phi_p, double slip, double fn);
/// dkappa/dDp at (Dp, f_n) (1/m).
double hardening_slope(double kp0, double tan_phi_p, double slip, double fn);
/// Inverse of the hardening law on the yield surface T = f_n kappa(Dp): the plastic sliding
/// Dp (m) at which the stress ratio r = T / f_n is reached,
/// Dp = r f_n tan(phi_p) / (kp0 (tan(phi_p) - r)). For r >= tan(phi_p) the plane slides
/// without bound: a steep linear continuation is returned (continuous, increasing).
double sliding_for_ratio(double kp0, double tan_phi_p, double ratio, double fn);
/// Yield function F = T - f_n kappa (N); F <= 0 is admissible.
double yield_function(double shear, double fn, double kappa);

/// History of one contact plane (local components n, s, t).
struct PlaneState {
    Vec3 force = Vec3::Zero();   ///< contact force (N)
    Vec3 elastic = Vec3::Zero(); ///< cumulated elastic relative displacement (m)
    Vec3 plastic = Vec3::Zero(); ///< cumulated plastic relative displacement (m)
    double slip = 0.0;           ///< cumulated plastic sliding Dp (m)
    bool loading = false;        ///< plastic in the last accepted update
    /// Total relative displacement (m).
    Vec3 displacement() const { return elastic + plastic; }
};

/// Force-driven update of one plane (the static hypothesis gives the force): elastic part
/// d(delta^e) = K^e(f_mid)^-1 df; plastic sliding from the hardening law on the yield surface
/// (sliding_for_ratio), increasing only; tangential flow along the shear force (normality);
/// normal flow d(delta_n^p) = (tan(phi_0) - T/f_n) dDp (stress-dilatancy, contraction while
/// T/f_n < tan(phi_0)).
PlaneState update_plane(const PlaneConstants& pc, const PlaneState& old, const Vec3& force,
                        double length, double tan_phi_p);

/// Elastic stiffness K^e = diag(kn, kt, kt) in the local frame (N/m).
Mat3 elastic_stiffness(const PlaneConstants& pc, double fn, double length);

/// Elastoplastic compliance of a loading plane, d(delta) = C df (m/N):
/// C = (K^e)^-1 + m a^T / h, with a = dF/df the yield gradient, m the flow direction
/// (tan(phi_0) - T/f_n, f_s/T, f_t/T) and h = f_n dkappa/dDp the hardening modulus.
Mat3 elastoplastic_compliance(const PlaneConstants& pc, const PlaneState& s, double length,
                              double tan_phi_p);

/// Elastoplastic tangent K^ep = K^e - (K^e m)(a^T K^e) / (a . K^e m + h) (N/m), the inverse of
/// elastoplastic_compliance (consistency condition dF = 0).
Mat3 elastoplastic_tangent(const PlaneConstants& pc, const PlaneState& s, double length,
                           double tan_phi_p);

} // namespace pendular::model
