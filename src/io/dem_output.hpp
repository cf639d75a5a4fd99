#pragma once
/// Reader of a DEM output folder (`pendular run -o OUTDIR`: series.csv, summary.json,
/// scenario.resolved.toml) for the model's calibration and comparison. Robust to missing
/// files and columns: the triaxial rows are those with stage == "triaxial" if the column
/// exists, otherwise the rows with eps_axial > 0 and the row before them; strains are taken
/// relative to the first triaxial row.
#include "model/dem_comparison.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace pendular::io {

/// Reads one DEM output folder; throws InputError naming the file and what is missing.
model::DemCurves read_dem_run(const std::filesystem::path& dir);

/// Minimal CSV table: header names and numeric columns (non-numeric cells kept as text).
struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    /// Column index or -1.
    int column(const std::string& name) const;
};
/// Reads a CSV file with a header row.
CsvTable read_csv(const std::filesystem::path& path);

} // namespace pendular::io
