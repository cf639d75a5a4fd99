#pragma once
/// VtkWriter: ParaView output of a DEM run (VTK XML PolyData, ASCII). Per frame, in
/// OUTDIR/vtk/: spheres_<step>.vtp (points with radius, velocity, force, coordination),
/// interactions_<step>.vtp (one line per touching or bridged pair between the two centres:
/// contact_force on j, capillary_force, bridge_volume, kind 1 = contact, 2 = meniscus,
/// 3 = both) and walls_<step>.vtp (six quads with their normal stress and force). The time
/// collections OUTDIR/spheres.pvd, interactions.pvd and walls.pvd list every frame, so that
/// ParaView opens each as one series.
#include "core/archive.hpp"
#include "drivers/simulation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace pendular::io {
using namespace pendular::core;
using namespace pendular::drivers;

/// Interaction kinds in interactions_*.vtp.
enum VtkInteractionKind : int { vtk_contact = 1, vtk_meniscus = 2 };

/// Writes frames and keeps the .pvd collections up to date.
class VtkWriter {
public:
    explicit VtkWriter(std::filesystem::path outdir);
    /// Writes the frame of the current state (overwrites a frame of the same step) and
    /// rewrites the three collections.
    void write(const Simulation& sim);
    /// Frames written so far (step, time).
    const std::vector<std::pair<long, double>>& frames() const { return frames_; }
    /// The three .pvd paths.
    std::vector<std::filesystem::path> collections() const;
    /// Frame list (checkpoints).
    void save(ArchiveWriter& a) const { a.put_vector(frames_); }
    void load(ArchiveReader& a) { a.get_vector(frames_); }

private:
    void write_collections() const;
    std::filesystem::path outdir_;
    std::vector<std::pair<long, double>> frames_;
};

} // namespace pendular::io
