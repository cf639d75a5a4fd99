#pragma once
/// Calibration of the model on triaxial curves: Levenberg-Marquardt least
/// squares on q(eps_axial) and eps_vol(eps_axial) of one or more tests (the paper's own
/// procedure, plastic parameters from the DEM curves). Hand-written LM with forward
/// finite-difference Jacobian, in transformed variables (log for positive parameters).
#include "model/model_config.hpp"

#include <string>
#include <vector>

namespace pendular::model {

/// One measured triaxial curve and the model configuration that reproduces its path
/// (confining pressure, initial void ratio, initial saturation, dry or wet).
struct CalibrationTarget {
    std::string name;              ///< label (e.g. the DEM output folder)
    ModelConfig path;              ///< the model set-up of this test (fitted values overwritten)
    std::vector<double> eps_axial; ///< sample strains (-)
    std::vector<double> q;         ///< deviator at those strains (Pa)
    std::vector<double> eps_vol;   ///< volumetric strain at those strains (-)
};

/// A fitted parameter: scenario key, accessor into ModelConfig, bounds and transformation.
struct FitParameter {
    std::string key;            ///< e.g. "model.phi_mu"
    double ModelConfig::*field; ///< the field (SI; angles in rad)
    double lo, hi;              ///< bounds (SI)
    bool log_scale;             ///< fit log(value)
};

/// The table of parameters that can be fitted (one row each): phi_mu, m, lambda, e_ref, kn0,
/// kp0, f0, c, phi_0.
const std::vector<FitParameter>& fit_parameter_table();
/// Looks up a row by key (with or without the "model." prefix); throws InputError.
const FitParameter& fit_parameter(const std::string& key);

/// Options of the fit.
struct CalibrationOptions {
    std::vector<std::string> keys;   ///< parameters to fit
    int max_iterations = 40;         ///< LM iterations
    double strain_increment = 5e-4;  ///< model increment used while fitting (-)
    double volume_weight = 1.0;      ///< weight of the eps_vol residuals relative to q
    bool phi0_follows_phi_mu = true; ///< phi_0 = phi_mu when phi_0 is not fitted (paper)
};

/// Per-target residual statistics.
struct TargetFit {
    std::string name;
    double rms_q = 0;       ///< RMS of q_model - q (Pa)
    double rms_eps_vol = 0; ///< RMS of eps_vol_model - eps_vol (-)
    bool ok = true;         ///< the model ran to the end
};

/// Result of the fit.
struct CalibrationResult {
    ModelConfig fitted;              ///< the common parameter set (path fields of the first target)
    std::vector<double> values;      ///< fitted values, SI, in the order of options.keys
    std::vector<double> start;       ///< start values, SI
    double cost_start = 0, cost = 0; ///< 0.5 * sum of squared normalised residuals
    int iterations = 0;
    std::vector<TargetFit> targets;
    std::vector<std::string> unidentified; ///< keys whose Jacobian column vanished
};

/// Normalised residuals of the model with parameters `cfg` (fitted fields) on all targets:
/// (q_model - q) / max|q| and volume_weight (eps_vol_model - eps_vol) / max(max|eps_vol|, 1e-3),
/// interpolated at the target strains. A failed model run gives residuals of 10.
std::vector<double> calibration_residuals(const ModelConfig& cfg,
                                          const std::vector<CalibrationTarget>& targets,
                                          const CalibrationOptions& opt,
                                          std::vector<TargetFit>* stats = nullptr);

/// Fits options.keys starting from `start` (only the fitted fields are read from it).
CalibrationResult calibrate(const ModelConfig& start, const std::vector<CalibrationTarget>& targets,
                            const CalibrationOptions& options);

/// Linear interpolation of y(x) at xi (x increasing); clamps outside the range.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xi);

} // namespace pendular::model
