#include "drivers/simulation.hpp"

#include "contact/gather.hpp"
#include "contact/wall_contact.hpp"
#include "core/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace pendular::drivers {
using namespace pendular::core;
using namespace pendular::contact;

void Simulation::refresh_neighbors() {
    double range = contact->range(particles), wall_range = 0.0;
    double free_range = contact->free_range(particles);
    for (const auto& pass : extra_passes) {
        range = std::max(range, pass->range(particles));
        free_range = std::max(free_range, pass->free_range(particles));
        wall_range = std::max(wall_range, pass->wall_range(particles));
    }
    neighbors.set_range(range);
    neighbors.set_free_range(trim_free_pairs ? free_range : range);
    neighbors.set_wall_range(wall_range);
    neighbors.invalidate();
}

void Simulation::compute_pair_forces() {
    neighbors.update(particles, walls, pairs, wall_contacts);
    if (sums_in_contact_pass()) {
        SummedStepHooks hooks;
        hooks.pair_forces = summed_pair_forces();
        contact->compute_summed(particles, pairs, dt, hooks);
    } else {
        contact->compute(particles, pairs, dt);
        for (auto& pass : extra_passes) pass->compute(particles, pairs, dt);
        gather_pair_forces(particles, pairs, gather_balance_);
    }
}

void Simulation::compute_forces() {
    if (walls.periodic()) {
        pairs.cell_h = walls.cell_matrix();
        pairs.cell_h_rate = walls.cell.flow_rate;
        contact->track_cell_loads(sums_in_contact_pass());
        compute_pair_forces();
        periodic_loads();
        return;
    }
    compute_pair_forces();
    wall_contacts.size_outputs();
    for (auto& pass : extra_passes) pass->compute_walls(particles, walls, wall_contacts);
    apply_wall_contacts(particles, walls, wall_contacts, *contact, dt);
}

void Simulation::refresh_loads() {
    if (pairs.loads_current) return;
    contact->refresh_loads(particles, pairs);
    for (const auto& pass : extra_passes) pass->add_to_loads(pairs);
}

void Simulation::update_diagnostics() {
    refresh_loads();
    for (auto& pass : extra_passes) pass->update_diagnostics(particles, pairs);
}

void Simulation::advance() {
    // The wall forces of each thread's spheres are added just before it updates them (the same
    // sums as compute_forces(), without a serial pass); the walls' totals after.
    const ContactForcePass& law = *contact;
    const auto add_walls = [&](std::size_t first, std::size_t last) {
        add_wall_forces(particles, walls, wall_contacts, law, first, last, dt);
    };
    contact->track_slip(track_energy);
    if (track_energy) {
        v_before_ = particles.v;
        w_before_ = particles.w;
    }
    if (walls.periodic()) {
        advance_periodic();
        time += dt;
        ++step;
        return;
    }
    if (sums_in_contact_pass()) {
        advance_summed(add_walls);
    } else {
        compute_pair_forces();
        wall_contacts.size_outputs();
        for (auto& pass : extra_passes) pass->compute_walls(particles, walls, wall_contacts);
        leapfrog_step(particles, dt, damping, integrate_balance_, add_walls);
    }
    sum_wall_loads(walls, wall_contacts);
    move_walls();
    if (track_energy)
        account_step(energy, particles, pairs, walls, wall_contacts, dt, damping,
                     {v_before_, w_before_, contact->slip_dissipation(),
                      contact->dashpot_dissipation(), !extra_passes.empty()});
    time += dt;
    ++step;
}

void Simulation::advance_summed(const std::function<void(std::size_t, std::size_t)>& add_walls,
                                const MeanFlow* flow,
                                const std::function<void(std::size_t, std::size_t)>& prepare) {
    // One parallel region for the displacement check, the pairs with their sums and the
    // integration: on a 2-core VM each fork and join cost 5-8 us of a 0.35 ms step.
    int used = 1;
    // Each thread takes the pass's sums of the spheres it is about to update, then their wall
    // forces.
    const auto forces = [&](std::size_t first, std::size_t last) {
        contact->publish_sums(particles, first, last);
        add_walls(first, last);
    };
    SummedStepHooks hooks;
    hooks.after = [&](int thread, int threads) {
        if (thread == 0) used = threads;
        leapfrog_team(particles, dt, damping, integrate_balance_, thread, threads, forces, flow);
    };
    hooks.pair_forces = summed_pair_forces();
    hooks.prepare = prepare;
    integrate_balance_.prepare(omp_get_max_threads());
    if (neighbors.wall_range() > 0.0) {
        // Wall menisci: their forces (serial) come before the region, on the lists of the
        // step, as in the step of separate passes.
        neighbors.update(particles, walls, pairs, wall_contacts);
        wall_contacts.size_outputs();
        for (auto& pass : extra_passes) pass->compute_walls(particles, walls, wall_contacts);
        contact->compute_summed(particles, pairs, dt, hooks);
        integrate_balance_.update(used);
        return;
    }
    // The same decisions as neighbors.update(): a rebuild when must_rebuild() holds, else the
    // spheres' displacements counted in the region.
    if (neighbors.must_rebuild(particles, walls))
        neighbors.rebuild(particles, walls, pairs, wall_contacts);
    else
        hooks.check = [&](std::size_t first, std::size_t last) {
            return neighbors.count_beyond(particles, first, last);
        };
    wall_contacts.size_outputs();
    if (!contact->compute_summed(particles, pairs, dt, hooks)) {
        // A sphere moved beyond half the skin: rebuild, then the step without the check (and
        // without `prepare`, done).
        hooks.check = nullptr;
        hooks.prepare = nullptr;
        neighbors.rebuild(particles, walls, pairs, wall_contacts);
        wall_contacts.size_outputs();
        contact->compute_summed(particles, pairs, dt, hooks);
    }
    integrate_balance_.update(used);
}

void Simulation::move_walls() {
    // Each wall moves before the next one's servo reads its face (the area).
    for (int k = 0; k < WallSet::count; ++k) {
        servo_wall(k);
        walls.position[k] += walls.velocity[k] * dt;
    }
}

void Simulation::servo_walls() {
    for (int k = 0; k < WallSet::count; ++k) servo_wall(k);
}

void Simulation::servo_wall(int k) {
    if (walls.control[k] != WallControl::Stress) return;
    // Move by the displacement that would cancel the force error if the packing responded with
    // its current contact stiffness (YADE's TriaxialStressController servo), damped by `gain`
    // and capped per step.
    const double target = walls.target_stress[k] * walls.area(k);
    const double error = walls.force[k] - target; // > 0: too much stress, move out
    double out = walls.stiffness[k] > 0.0 ? servo.gain * error / walls.stiffness[k]
                                          : -servo.max_displacement;
    out = std::clamp(out, -servo.max_displacement, servo.max_displacement);
    walls.velocity[k] = -WallSet::inward_sign(k) * out / dt;
}

} // namespace pendular::drivers
