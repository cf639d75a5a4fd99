#pragma once
/// Leapfrog (velocity Verlet in kick-drift form) integration of sphere translations and
/// rotations with Cundall's local non-viscous damping (spec section 2).
#include "core/particle_store.hpp"
#include "core/thread_balance.hpp"

namespace pendular {

/// Advances velocities by dt*F/m and positions by dt*v (the explicit second-order scheme of
/// the paper, section 3). Cundall damping scales each force component by
/// (1 - damping * sign(F_k * v_k)) with v evaluated at mid-step, so it removes energy only
/// when the force does work. Spheres carry no orientation: no rolling resistance is modelled.
/// `balance` sizes the threads' ranges of spheres (it does not change the result).
void leapfrog_step(ParticleStore& p, double dt, double damping, ThreadBalance& balance);

/// Critical time step (s) of the stiffest mass-spring pair: min over spheres of
/// sqrt(m_i / (2 E r_i)), the sphere against a wall (Kn = 2 E R, the stiffest contact a
/// sphere can have), using the inertial (scaled) mass.
double critical_time_step(const ParticleStore& p, double young_modulus);

} // namespace pendular
