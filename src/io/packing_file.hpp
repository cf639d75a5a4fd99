#pragma once
/// Plain-text packing files: one sphere per line "x y z radius" (SI units), as YADE's
/// SpherePack text format; '#' lines are comments. pendular writes the box as a comment
/// "# box xmin ymin zmin xmax ymax zmax" and reads it back when present.
#include "core/particle_store.hpp"
#include "core/wall_set.hpp"

#include <string>

namespace pendular::io {
using namespace pendular::core;

/// Reads spheres (and the box, else the spheres' bounding box) from `path`. Errors name the
/// file and line (malformed numbers, radius <= 0, fewer than 2 spheres) or, for two spheres
/// that coincide or overlap by more than half the smaller radius, both lines and the overlap.
void read_packing(const std::string& path, double density, ParticleStore& p, WallSet& walls);

/// Writes the spheres and the box to `path`.
void write_packing(const std::string& path, const ParticleStore& p, const WallSet& walls);

} // namespace pendular::io
