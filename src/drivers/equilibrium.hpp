#pragma once
/// Quasi-static equilibrium criterion (spec section 4).
#include "drivers/simulation.hpp"

namespace pendular::drivers {

/// Unbalanced force: mean resultant force on the spheres / mean contact force (sphere-sphere
/// and sphere-wall contacts), as YADE's unbalancedForce. 0 when nothing touches.
double unbalanced_force(const Simulation& sim);

} // namespace pendular::drivers
