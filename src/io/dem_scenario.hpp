#pragma once
/// The DEM scenario: every `pendular run` parameter declared once, and the conversion of
/// validated Parameters into a DemConfig.
#include "drivers/dem_config.hpp"
#include "io/parameters.hpp"

#include <vector>

namespace pendular::io {

/// Declarations of every `pendular run` parameter (interface.md's keys and more).
const std::vector<FieldSpec>& dem_fields();

/// Output settings that are not physics.
struct OutputConfig {
    long every = 0;                     ///< steps between series rows; 0 = automatic
    std::vector<double> fabric_strains; ///< axial strains of the fabric snapshots (-)
    std::string packing_file;           ///< write the prepared sample here ("" = no)
    long vtk_every = 0;                 ///< ParaView output period (steps; 0 = off)
    long checkpoint_every = 0;          ///< checkpoint period (steps; 0 = automatic)
    double checkpoint_seconds = 600.0;  ///< wall-time checkpoint period (s; 0 = off)
    long checkpoint_keep = 2;           ///< checkpoints kept
};

/// Converts validated parameters to the run configuration (cross-field checks included).
DemConfig to_dem_config(const Parameters& params);
/// Output settings from validated parameters.
OutputConfig to_output_config(const Parameters& params);

} // namespace pendular::io
