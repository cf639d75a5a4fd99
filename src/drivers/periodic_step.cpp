// The step of a periodic cell (Simulation::advance_periodic) and its faces' loads.
#include "drivers/simulation.hpp"

#include "core/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::drivers {
using namespace pendular::core;

void Simulation::periodic_loads() {
    // Love-Weber: sigma V = sum f (x) l over the pairs that touch or that a bridge pulls (the
    // force on j of every pass). The servo's stiffness of face a: an affine change dH_aa moves
    // a pair's spheres apart by n_a l_a dH_aa / H_aa along n, so the force on the face changes
    // by sum kn (n_a l_a)^2 / H_aa^2 times dH_aa. The summed contact pass adds the terms up
    // per block of pairs itself; from the stored loads, the same terms in the same order (the
    // reference the tests hold it against).
    constexpr std::size_t block = 64, terms = 6;
    const std::vector<double>* blocks = &contact->block_cell_loads();
    if (!sums_in_contact_pass()) {
        const std::size_t n_pairs = pairs.size(), n_blocks = (n_pairs + block - 1) / block;
        block_loads_.assign(n_blocks * terms, 0.0);
        const ContactTable& t = pairs;
        const ParticleStore& p = particles;
        const ContactForcePass& law = *contact;
#pragma omp parallel for schedule(static)
        for (std::size_t b = 0; b < n_blocks; ++b) {
            double term[terms][block];
            std::size_t lanes = 0;
            for (std::size_t c = b * block; c < std::min(n_pairs, (b + 1) * block); ++c) {
                const bool touching = t.gap[c] < 0.0;
                if (!touching && !(t.f_cap[c] > 0.0)) continue;
                const double ri = p.radius[t.i[c]], rj = p.radius[t.j[c]];
                const double dist = (ri + rj) + t.gap[c];
                const double kn = touching ? law.normal_stiffness(ri, rj, -t.gap[c]) : 0.0;
                for (int a = 0; a < 3; ++a) {
                    const double arm = t.normal[c][a] * dist, lever = t.normal[c][a] * arm;
                    term[a][lanes] = t.load[c].force[a] * arm;
                    term[3 + a][lanes] = kn * lever * lever;
                }
                ++lanes;
            }
            for (std::size_t k = 0; k < terms; ++k)
                block_loads_[b * terms + k] = cell_lane_sum(term[k], lanes);
        }
        blocks = &block_loads_;
    }
    double total[terms] = {0, 0, 0, 0, 0, 0};
    for (std::size_t b = 0; b < blocks->size() / terms; ++b) // block order: any thread count
        for (std::size_t k = 0; k < terms; ++k) total[k] += (*blocks)[b * terms + k];
    for (int a = 0; a < 3; ++a) {
        const double h = walls.length(a);
        for (int side = 0; side < 2; ++side) {
            walls.force[2 * a + side] = total[a] / h;
            // Both faces of an axis move by the servo's correction: each takes half.
            walls.stiffness[2 * a + side] = 2.0 * total[3 + a] / (h * h);
        }
    }
}

MeanFlow Simulation::flow_change(const MeanFlow& now) const {
    MeanFlow change;
    change.origin = now.origin;
    change.gradient = (walls.cell_rate() - walls.cell.flow_rate) * walls.cell_matrix().inverse();
    change.origin_velocity = now.origin_velocity - walls.cell.flow_origin_velocity;
    return change;
}

void Simulation::add_flow_change(const MeanFlow& change, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) particles.v[i] += change.at(particles.x[i]);
}

void Simulation::advance_periodic() {
    // The cell's rate changed (the servo, a stage): the spheres get the change of the mean
    // flow at their place (YADE's homothetic velocity update), so that they follow the cell;
    // the pairs' images move at the new rate.
    const MeanFlow flow = walls.mean_flow();
    const MeanFlow change = flow_change(flow);
    const bool changed = change.gradient != Mat3::Zero() || change.origin_velocity != Vec3::Zero();
    walls.cell.flow_rate = walls.cell_rate();
    walls.cell.flow_origin_velocity = flow.origin_velocity;
    pairs.cell_h = walls.cell_matrix();
    pairs.cell_h_rate = walls.cell.flow_rate;
    const bool summed = sums_in_contact_pass();
    contact->track_cell_loads(summed);
    if (summed) {
        const auto no_walls = [](std::size_t, std::size_t) {};
        const auto prepare = [&](std::size_t first, std::size_t last) {
            add_flow_change(change, first, last);
        };
        advance_summed(no_walls, &flow,
                       changed ? std::function<void(std::size_t, std::size_t)>(prepare)
                               : std::function<void(std::size_t, std::size_t)>());
    } else {
        if (changed) add_flow_change(change, 0, particles.size());
        compute_pair_forces();
        leapfrog_step(particles, dt, damping, integrate_balance_, flow);
    }
    periodic_loads();
    // The cell deforms at the step's rate; the servo then sets the next step's.
    const Mat3 rate = walls.cell_rate();
    for (int k = 0; k < WallSet::count; ++k) walls.position[k] += walls.velocity[k] * dt;
    walls.cell.tilt[0] += rate(0, 1) * dt;
    walls.cell.tilt[1] += rate(0, 2) * dt;
    walls.cell.tilt[2] += rate(1, 2) * dt;
    servo_walls();
}

} // namespace pendular::drivers
