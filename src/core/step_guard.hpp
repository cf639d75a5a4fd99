#pragma once
/// Step guard: detects NaN and blow-up on the sphere state and stops the run with a diagnostic
/// naming the step, the sphere and the quantity (checked every N steps, not per contact).
#include "core/particle_store.hpp"

namespace pendular::core {

/// Throws NumericalError if some position, velocity or force is not finite, or if a sphere
/// moves more than a tenth of its radius in one step (dt * |v| > 0.1 r: the time step is too
/// large or the contact law exploded).
void check_state(const ParticleStore& p, long step, double dt);

} // namespace pendular::core
