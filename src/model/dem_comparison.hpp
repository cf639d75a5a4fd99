#pragma once
/// The model against DEM runs: the triaxial curves read from a DEM output folder, the model
/// set-up that reproduces a run's path, the calibration targets made from them, and the
/// measures of agreement (peaks, RMS of the deviator difference). No file reading here: the
/// reader is io/dem_output.
#include "model/calibration.hpp"
#include "model/loading_path.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace pendular::model {

/// The triaxial part of one DEM run (strains relative to the first triaxial row).
struct DemCurves {
    std::string name;              ///< folder name
    std::filesystem::path dir;     ///< folder
    double confining_pressure = 0; ///< Pa (scenario, else lateral wall stress)
    bool wet = false;              ///< capillary.mode != "dry" (else saturation > 0)
    double saturation_initial = 0; ///< Sr at the start of the triaxial (-)
    double porosity_initial = 0;   ///< porosity at the start of the triaxial (-)
    std::vector<double> eps_axial, eps_vol, q, saturation; ///< per triaxial row
    std::vector<double> cap_s1, cap_s2;                    ///< if present (Pa)
    /// Void ratio at the start of the triaxial.
    double void_ratio_initial() const { return porosity_initial / (1.0 - porosity_initial); }
};

/// The model set-up reproducing a DEM run's triaxial path: confining pressure, initial void
/// ratio (from the DEM porosity at the start of the triaxial, given at the confining pressure,
/// so no isotropic stage), dry or wet with the DEM's initial Sr, final strain of the DEM curve.
ModelConfig model_path_for(const DemCurves& run, ModelConfig base);

/// The triaxial rows of a model run.
std::vector<SeriesRow> triaxial_rows(const std::vector<SeriesRow>& rows);

/// A calibration target: the DEM curve resampled at `points` strains evenly spaced over its
/// range, with the model path of the run.
CalibrationTarget calibration_target(const DemCurves& run, const ModelConfig& base, int points);

/// The parameters fitted when the user names none: phi_mu, m, lambda, e_ref, kn0, kp0 and,
/// when any curve is wet, f0 and c (full "model." keys).
std::vector<std::string> default_fit_keys(bool any_wet);

/// Parses a comma-separated list of fit parameters ("phi_mu,kn0" or full keys) into full keys;
/// throws InputError naming an unknown one.
std::vector<std::string> parse_fit_keys(const std::string& list);

/// A fitted value in scenario units (degrees for the angles phi_mu and phi_0, SI otherwise).
double scenario_value(const std::string& key, double si_value);

/// The peak of a curve: largest q and the strain where it is reached.
struct Peak {
    double q = 0;   ///< Pa
    double eps = 0; ///< -
};
Peak peak_of(const std::vector<double>& eps_axial, const std::vector<double>& q);

/// RMS over the DEM rows of (model q interpolated at the DEM strain - DEM q), Pa.
double rms_q_difference(const DemCurves& run, const std::vector<SeriesRow>& model_rows);

} // namespace pendular::model
