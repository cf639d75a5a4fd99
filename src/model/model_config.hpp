#pragma once
/// ModelConfig: every parameter of the Chang-Hicher microstructural model as a plain struct
/// (SI units; angles in radians here, degrees only in scenario files). The model code takes
/// this struct; the scenario keys that fill it are declared once in io/model_scenario.cpp.
#include "core/math.hpp"

#include <string>

namespace pendular::model {
using namespace pendular::core;

/// Which quantity stays constant in a wet test (spec section 4).
enum class WaterControl {
    WaterContent, ///< Sr e = const (the paper's model tests)
    ConstantSr    ///< Sr = const (suction-like, beyond the paper)
};

/// Which relative displacements change the branch length l^a (spec section 4).
enum class BranchUpdate {
    Elastic,       ///< l^a = l0 - delta_n^e (the paper's version)
    ElasticPlastic ///< l^a = l0 - delta_n^e - delta_n^p (ours: dilatancy opens gaps)
};

/// Parameters of the model, all SI. Every member comes from a scenario key of `pendular model`
/// (io/model_scenario.cpp declares them once, defaults, units and ranges included; start from
/// io::default_model_config()). The members are zero-initialised only so that none is
/// indeterminate: they are not defaults.
struct ModelConfig {
    // --- structure (spec 1)
    int quadrature_points{};      ///< hemisphere directions of the Bazant-Oh rule: 21, 33 or 37
    double contact_density{};     ///< normalised contact number N l0^3 / V (-)
    double grain_radius{};        ///< mean grain radius R, 2R = d50 (m)
    double branch_length_ratio{}; ///< initial branch length l0 / (2R) (-)
    // --- plane law (spec 2)
    double kn0{};                ///< normal stiffness constant kn0 (N/m)
    double kt_ratio{};           ///< kt0 / kn0 (-)
    double stiffness_exponent{}; ///< n in kn = kn0 (f_n / (Gg l^2))^n (-)
    double grain_modulus{};      ///< Gg (Pa)
    double kp0{};                ///< plastic hardening stiffness kp0 (N/m)
    double phi_mu{};             ///< inter-particle friction angle phi_mu (rad)
    double phi_0{};              ///< stress-dilatancy angle phi_0 (rad)
    double m{};                  ///< interlocking exponent m (-)
    double lambda{};             ///< slope of the critical state line (-)
    double e_ref{};              ///< critical void ratio at p_ref (-)
    double p_ref{};              ///< reference mean stress of the critical state line (Pa)
    bool log10_csl{};            ///< base of the logarithm in e_c: 10 (true) or e (false)
    double force_floor_ratio{};  ///< f_n floor for stiffness, relative to the initial mean (-)
    // --- capillary (spec 4)
    bool wet{};                  ///< capillary forces on
    double f0{};                 ///< F_0 (N)
    double s0{};                 ///< S_0 (-)
    double c{};                  ///< decay constant c in exp(-c D / R) (-)
    double saturation_initial{}; ///< Sr at the start of the test (-)
    WaterControl water_control{};
    BranchUpdate branch_update{};
    // --- loading path
    double void_ratio_initial{};  ///< e at the initial isotropic pressure (-)
    double initial_pressure{};    ///< isotropic pressure at which e0 is given (Pa)
    double confining_pressure{};  ///< lateral stress during the triaxial (Pa)
    double final_axial_strain{};  ///< end of the triaxial (-)
    double strain_increment{};    ///< axial strain increment (-)
    double isotropic_increment{}; ///< isotropic stress increment (Pa)
    int max_halvings{};           ///< sub-step halvings allowed when an increment fails
    int output_every{};           ///< increments between series rows

    /// Preconditions of the model's own domain (positive stiffnesses, lengths and increments,
    /// n in [0, 1), Sr in [0, 1], ...), for direct callers such as the calibration; throws
    /// InputError naming the field. The ranges users see are the scenario's, checked where the
    /// values enter (io/model_scenario.cpp); they lie inside this domain.
    void validate() const;

    bool operator==(const ModelConfig&) const = default;
};

} // namespace pendular::model
