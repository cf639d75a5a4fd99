#pragma once
/// Simulation: the DEM state and one time step (neighbours, force passes, gather, walls,
/// integration). No global state: several simulations can live side by side.
#include "contact/contact_force_pass.hpp"
#include "core/particle_store.hpp"
#include "core/thread_balance.hpp"
#include "core/wall_set.hpp"
#include "drivers/energy_ledger.hpp"
#include "neighbor/contact_table.hpp"
#include "neighbor/neighbor_list.hpp"
#include "neighbor/wall_contacts.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace pendular::drivers {
using namespace pendular::core;
using namespace pendular::neighbor;
using namespace pendular::contact;

/// Gains of the wall stress servo.
struct ServoParams {
    double gain = 0.25;            ///< fraction of the stiffness-predicted correction per step
    double max_displacement = 0.0; ///< largest wall displacement per step (m); set at setup
};

/// A DEM sample in a box of six walls and the step that advances it.
class Simulation {
public:
    ParticleStore particles;
    WallSet walls;
    ContactTable pairs;
    WallContacts wall_contacts;
    NeighborList neighbors;
    std::unique_ptr<ContactForcePass> contact;            ///< always first: computes geometry
    std::vector<std::unique_ptr<ForcePass>> extra_passes; ///< e.g. the capillary pass
    ServoParams servo;
    std::vector<double> mass_scale; ///< density scaling factor per sphere (empty: none)
    double damping = 0.2;           ///< Cundall local damping coefficient (-)
    double dt = 0.0;                ///< time step (s)
    double time = 0.0;              ///< simulated time (s)
    long step = 0;                  ///< steps done
    /// Steps sum the sphere forces inside the contact pass, the capillary forces included
    /// (SummedPairForces), and leave the pairs' loads unstored until update_diagnostics();
    /// false: the passes one after the other, storing the loads, and the gather (the same
    /// bits, slower: the reference the tests hold the fast step against).
    bool sum_in_contact_pass = true;
    /// false: pairs without a bridge are listed out to the bridges' rupture range like the
    /// bridged ones (NeighborList::set_free_range), as the reference for the tests.
    bool trim_free_pairs = true;
    /// Whether each step adds its work and dissipation to `energy` (the energy balance:
    /// a copy of the velocities and a pass over spheres and pairs per step).
    bool track_energy = false;
    EnergyLedger energy; ///< work and dissipation since the start (when tracked)

    /// Recomputes the neighbour range from the passes and forces a rebuild (after a change of
    /// radii, laws or passes).
    void refresh_neighbors();
    /// One time step.
    void advance();
    /// Forces of the current configuration without moving anything (for analyses at t = 0).
    void compute_forces();
    /// Brings every analysis-only output of the passes up to date (call before measuring):
    /// the pairs' loads, bridge volumes.
    void update_diagnostics();
    /// Stores the pairs' loads if the last step left them unstored (see sum_in_contact_pass).
    void refresh_loads();

private:
    /// The extra pass's forces for the contact pass's sums (null: none, or it cannot).
    SummedPairForces* summed_pair_forces() const {
        return extra_passes.size() == 1 ? extra_passes.front()->summed_forces() : nullptr;
    }
    /// Whether the contact pass sums the sphere forces itself (see sum_in_contact_pass).
    bool sums_in_contact_pass() const {
        return sum_in_contact_pass && (extra_passes.empty() || summed_pair_forces() != nullptr);
    }
    /// A step in a periodic cell (drivers/periodic_step.cpp): the change of the mean flow given
    /// to the spheres, the pairs with their images, the integration with damping on the
    /// fluctuations, the cell's stress as its faces' forces, its deformation, the servo.
    void advance_periodic();
    /// The periodic cell's faces: force sigma_aa V / H_aa and the stiffness of the pairs
    /// against an affine change of H_aa (walls.force, walls.stiffness), summed in blocks of
    /// pairs in pair order (any thread count: the same bits).
    void periodic_loads();
    /// The change of the cell's mean flow since the velocities last took it (the walls' or
    /// the shear's rate changed), from the cell's mean flow `now`: zero if none.
    /// `add_flow_change` gives it to spheres [first, last).
    MeanFlow flow_change(const MeanFlow& now) const;
    void add_flow_change(const MeanFlow& change, std::size_t first, std::size_t last);
    /// The stress servo's wall velocities (walls under stress control), without moving them:
    /// the periodic cell's faces, all from the same cell.
    void servo_walls();
    /// Wall k's velocity from the servo if it is under stress control.
    void servo_wall(int k);
    /// Neighbours and the sphere-sphere forces (the passes and their sums), without the walls.
    void compute_pair_forces();
    /// advance()'s forces and integration for a step summed in the contact pass, in one
    /// parallel region; `add_walls(first, last)` adds the wall forces of spheres [first, last).
    void advance_summed(const std::function<void(std::size_t, std::size_t)>& add_walls,
                        const MeanFlow* flow = nullptr,
                        const std::function<void(std::size_t, std::size_t)>& prepare = {});
    void move_walls();
    ThreadBalance gather_balance_, integrate_balance_; ///< threads' sphere ranges
    std::vector<Vec3> v_before_, w_before_; ///< velocities before the step (energy balance)
    std::vector<double> block_loads_;       ///< periodic_loads' per-block terms (reference path)
};

} // namespace pendular::drivers
