#pragma once
/// Leapfrog (velocity Verlet in kick-drift form) integration of sphere translations and
/// rotations with Cundall's local non-viscous damping (spec section 2).
#include "core/particle_store.hpp"
#include "core/periodic_cell.hpp"
#include "core/thread_balance.hpp"

#include <functional>

namespace pendular::core {

/// A force (or torque) component after Cundall's damping: F (1 - damping sign(F v_mid)).
/// Branch-free: the sign of F v changes at random from sphere to sphere, so a branch here
/// mispredicts about half the time (measured: 18 % of a step before).
inline double cundall_damped(double force, double v_mid, double damping) {
    const double s = force * v_mid;
    const double sign = double(s > 0.0) - double(s < 0.0);
    return force * (1.0 - damping * sign);
}

/// Advances velocities by dt*F/m and positions by dt*v (the explicit second-order scheme of
/// the paper, section 3). Cundall damping scales each force component by
/// (1 - damping * sign(F_k * v_k)) with v evaluated at mid-step, so it removes energy only
/// when the force does work. Spheres carry no orientation: no rolling resistance is modelled.
/// `balance` sizes the threads' ranges of spheres (it does not change the result).
void leapfrog_step(ParticleStore& p, double dt, double damping, ThreadBalance& balance);

/// The same in a periodic cell: Cundall damping acts on the velocities less the cell's mean
/// flow (the fluctuations), as YADE's NewtonIntegrator does in a periodic cell.
void leapfrog_step(ParticleStore& p, double dt, double damping, ThreadBalance& balance,
                   const MeanFlow& flow);

/// The same, each thread first calling `before(first, last)` on the spheres [first, last) it
/// is about to update, in the same parallel region (the step adds the sphere-wall forces so,
/// without a serial pass or a region of their own). The ranges are disjoint.
void leapfrog_step(ParticleStore& p, double dt, double damping, ThreadBalance& balance,
                   const std::function<void(std::size_t, std::size_t)>& before);

/// leapfrog_step's part for thread `thread` of `threads`, for a caller that runs the parallel
/// region itself (balance.prepare() before it, balance.update(threads) after).
void leapfrog_team(ParticleStore& p, double dt, double damping, ThreadBalance& balance, int thread,
                   int threads, const std::function<void(std::size_t, std::size_t)>& before,
                   const MeanFlow* flow = nullptr);

} // namespace pendular::core
