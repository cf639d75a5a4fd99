#include "drivers/energy_ledger.hpp"

#include "core/integrator.hpp"

namespace pendular::drivers {
using namespace pendular::core;

namespace {
/// Power of Cundall's damping on one component (W): (F - F_damped) v, v the centred velocity.
/// F_damped is what the integrator applied (the same function on the same inputs).
double damping_power(double force, double v_before, double v_after, double inv_mass, double dt,
                     double damping) {
    const double applied = cundall_damped(force, v_before + 0.5 * dt * force * inv_mass, damping);
    return (force - applied) * 0.5 * (v_before + v_after);
}
} // namespace

void account_step(EnergyLedger& ledger, const ParticleStore& p, const ContactTable& pairs,
                  const WallSet& walls, const WallContacts& wall_contacts, double dt,
                  double damping, const StepEnergyInputs& in) {
    const std::size_t n = p.size();
    double damping_power_sum = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a) {
            damping_power_sum +=
                damping_power(p.f[i][a], in.v_before[i][a], p.v[i][a], p.inv_mass[i], dt, damping);
            damping_power_sum += damping_power(p.torque[i][a], in.w_before[i][a], p.w[i][a],
                                               p.inv_inertia[i], dt, damping);
        }
    ledger.damping_dissipation += dt * damping_power_sum;

    if (in.capillary) {
        // The attraction -f_cap n on j and +f_cap n on i, central: no torque.
        double power = 0.0;
        for (std::size_t c = 0; c < pairs.size(); ++c) {
            const double f = pairs.f_cap[c];
            if (f == 0.0) continue;
            const std::size_t i = pairs.i[c], j = pairs.j[c];
            const Vec3 dv = 0.5 * (p.v[j] + in.v_before[j] - p.v[i] - in.v_before[i]);
            power -= f * pairs.normal[c].dot(dv);
        }
        ledger.capillary_work += dt * power;
    }

    double wall_friction = 0.0;
    for (const double w : wall_contacts.friction_power) wall_friction += w;
    ledger.friction_dissipation += in.slip_dissipation + dt * wall_friction;

    // The spheres push each wall with walls.force (the step's, before the move); the wall moves
    // inward by inward_sign * velocity * dt, centred between this move and the last one.
    for (int k = 0; k < WallSet::count; ++k) {
        const double v = 0.5 * (ledger.wall_velocity[std::size_t(k)] + walls.velocity[k]);
        ledger.boundary_work += walls.force[k] * WallSet::inward_sign(k) * v * dt;
        ledger.wall_velocity[std::size_t(k)] = walls.velocity[k];
    }
}

} // namespace pendular::drivers
