#pragma once
/// fabric/*.csv: one file per snapshot, one row per theta bin (contacts and menisci).
#include "analysis/fabric.hpp"

#include <string>

namespace pendular::io {
using namespace pendular::analysis;

/// Writes a snapshot: theta_min, theta_max, theta_mid (deg), then for contacts and menisci
/// the count, P(n) (isotropic = 1) with its standard error, and <F.l>_n / mean.
void write_fabric_csv(const std::string& path, const FabricSnapshot& f, double eps_axial);

} // namespace pendular::io
