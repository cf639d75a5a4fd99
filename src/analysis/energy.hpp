#pragma once
/// The energy balance of a run (YADE's energy tracker is the model users know): the work put
/// in by the walls and the capillary forces against what the sample stores (kinetic and
/// elastic energy) and what it dissipates (Coulomb slides, damping).
#include "drivers/simulation.hpp"

namespace pendular::analysis {
using namespace pendular::drivers;

/// The terms of the balance at one instant (J). Work and dissipation are cumulative since the
/// start of the run (drivers/energy_ledger.hpp); the stored energies are the state's.
struct EnergyBalance {
    double kinetic = 0.0; ///< (1/2) sum m v^2 + I w^2, inertial (scaled) masses
    double elastic = 0.0; ///< springs of the sphere-sphere and sphere-wall contacts
    double boundary_work = 0.0;
    double capillary_work = 0.0;
    double friction = 0.0;
    double damping = 0.0;
    /// Work in minus energy stored and dissipated (J). Zero up to the time-integration error,
    /// except for the energy that radius growth gives the sample (no term records it).
    double residual() const {
        return boundary_work + capillary_work - kinetic - elastic - friction - damping;
    }
};

/// Kinetic energy of the spheres (J), translation and rotation, with the half-step velocities.
double kinetic_energy(const ParticleStore& p);

/// The balance of `sim` now (its ledger is zero unless sim.track_energy).
EnergyBalance energy_balance(const Simulation& sim);

} // namespace pendular::analysis
