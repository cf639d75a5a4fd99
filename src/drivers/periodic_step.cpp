// The step of a periodic cell (Simulation::advance_periodic) and its faces' loads.
#include "drivers/simulation.hpp"

#include "core/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::drivers {
using namespace pendular::core;

void Simulation::periodic_loads() {
    // Love-Weber: sigma V = sum f (x) l over the pairs that touch or that a bridge pulls (the
    // load is the force on j of every pass). The servo's stiffness of face a: an affine change
    // dH_aa moves a pair's spheres apart by n_a l_a dH_aa / H_aa along n, so the force on the
    // face changes by sum kn (n_a l_a)^2 / H_aa^2 times dH_aa.
    refresh_loads();
    constexpr std::size_t block = 64, terms = 6;
    const std::size_t n_pairs = pairs.size(), n_blocks = (n_pairs + block - 1) / block;
    block_loads_.assign(n_blocks * terms, 0.0);
    const ContactTable& t = pairs;
    const ParticleStore& p = particles;
    const ContactForcePass& law = *contact;
#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < n_blocks; ++b) {
        double sum[terms] = {0, 0, 0, 0, 0, 0};
        for (std::size_t c = b * block; c < std::min(n_pairs, (b + 1) * block); ++c) {
            const bool touching = t.gap[c] < 0.0;
            if (!touching && !(t.f_cap[c] > 0.0)) continue;
            const double ri = p.radius[t.i[c]], rj = p.radius[t.j[c]];
            const Vec3 l = t.branch(c, p.radius);
            const double kn = touching ? law.normal_stiffness(ri, rj, -t.gap[c]) : 0.0;
            for (int a = 0; a < 3; ++a) {
                sum[a] += t.load[c].force[a] * l[a];
                const double arm = t.normal[c][a] * l[a];
                sum[3 + a] += kn * arm * arm;
            }
        }
        std::copy(sum, sum + terms, block_loads_.begin() + std::ptrdiff_t(b * terms));
    }
    double total[terms] = {0, 0, 0, 0, 0, 0};
    for (std::size_t b = 0; b < n_blocks; ++b) // block order: any thread count
        for (std::size_t k = 0; k < terms; ++k) total[k] += block_loads_[b * terms + k];
    for (int a = 0; a < 3; ++a) {
        const double h = walls.length(a);
        for (int side = 0; side < 2; ++side) {
            walls.force[2 * a + side] = total[a] / h;
            // Both faces of an axis move by the servo's correction: each takes half.
            walls.stiffness[2 * a + side] = 2.0 * total[3 + a] / (h * h);
        }
    }
}

void Simulation::advance_periodic() {
    // The pairs with the images of the cell now, moving at the rate the spheres' velocities
    // carry (a stage may have set the walls' velocities for this step since).
    pairs.update_shifts(walls.cell_matrix(), walls.cell.flow_rate);
    compute_pair_forces();
    periodic_loads();
    servo_walls();
    // The cell's new rate: the spheres get the change of the mean flow at their reduced
    // coordinates (YADE's homothetic velocity update), so that they follow the cell.
    PeriodicCell& cell = walls.cell;
    const Mat3 h = walls.cell_matrix(), rate = walls.cell_rate();
    const MeanFlow flow = walls.mean_flow();
    const Mat3 rate_change = rate - cell.flow_rate;
    const Vec3 origin_change = flow.origin_velocity - cell.flow_origin_velocity;
    if (rate_change != Mat3::Zero() || origin_change != Vec3::Zero()) {
        MeanFlow change;
        change.gradient = rate_change * h.inverse();
        change.origin = flow.origin;
        change.origin_velocity = origin_change;
        const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) particles.v[i] += change.at(particles.x[i]);
        cell.flow_rate = rate;
        cell.flow_origin_velocity = flow.origin_velocity;
    }
    leapfrog_step(particles, dt, damping, integrate_balance_, flow);
    // The cell deforms at the same rate.
    for (int k = 0; k < WallSet::count; ++k) walls.position[k] += walls.velocity[k] * dt;
    cell.tilt[0] += rate(0, 1) * dt;
    cell.tilt[1] += rate(0, 2) * dt;
    cell.tilt[2] += rate(1, 2) * dt;
}

} // namespace pendular::drivers
