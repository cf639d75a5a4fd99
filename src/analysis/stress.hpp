#pragma once
/// Stress measures of a sample (spec section 5, paper eqs 6, 7, 20-23). Compression positive.
#include "core/math.hpp"
#include "drivers/simulation.hpp"

namespace pendular::analysis {
using namespace pendular::core;
using namespace pendular::drivers;

/// Love-Weber stress tensors (Pa) over the volume V enclosed by the walls.
struct LoveWeberStress {
    Mat3 contact = Mat3::Zero();       ///< sigma_cont: sphere-sphere and sphere-wall contacts
    Mat3 contact_pairs = Mat3::Zero(); ///< the sphere-sphere part of sigma_cont
    Mat3 capillary = Mat3::Zero();     ///< sigma_cap: liquid bridges (negative: tensile)
};

/// sigma = (1/V) sum over interactions (once each) of f (x) l, f the force on j and l = x_j -
/// x_i; sphere-wall contacts enter with l from the sphere centre to the contact point.
LoveWeberStress love_weber_stress(const Simulation& sim);

/// Wall stress (Pa): diagonal, mean of the two opposite walls' force / current face area.
Vec3 wall_stress(const WallSet& walls);

} // namespace pendular::analysis
