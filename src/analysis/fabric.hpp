#pragma once
/// Fabric: orientation distributions of contacts and menisci (paper figs 8, 9; spec
/// section 5). theta is the angle of the interaction normal from the axial direction Y,
/// folded into [0, 90] deg (a normal and its opposite are the same direction).
#include "drivers/simulation.hpp"

#include <vector>

namespace pendular::analysis {
using namespace pendular::drivers;

/// A histogram over theta with equal-angle bins.
struct OrientationHistogram {
    std::vector<double> theta_edges; ///< bin edges (deg), size bins+1, from 0 to 90
    std::vector<long> count;         ///< interactions per bin
    /// P(n): fraction per bin divided by the bin's fraction of the hemisphere's solid angle,
    /// so an isotropic fabric is 1 in every bin.
    std::vector<double> density;
    /// Statistical (Poisson) standard error of `density`.
    std::vector<double> density_error;
    /// <F.l>_n: mean of F.l in the bin divided by the mean over all interactions (0 if empty).
    std::vector<double> mean_fl;
    long total = 0;
};

/// Histogram of unit normals `n` with weights `fl` (F.l, N m) about axis `axis`.
OrientationHistogram orientation_histogram(const std::vector<Vec3>& n,
                                           const std::vector<double>& fl, int bins = 18,
                                           int axis = 1);

/// Fabric of the current state: contacts (touching sphere-sphere pairs, F.l from the contact
/// force) and menisci (bridges, F.l from the capillary force magnitude).
struct FabricSnapshot {
    OrientationHistogram contacts;
    OrientationHistogram menisci;
};
FabricSnapshot fabric_snapshot(const Simulation& sim, int bins = 18);

} // namespace pendular::analysis
