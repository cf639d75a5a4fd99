#include "run/experiment.hpp"

#include "contact/registry.hpp"
#include "drivers/stages.hpp"
#include "drivers/wetting.hpp"
#include "io/packing_file.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::run {
using namespace pendular::contact;
using namespace pendular::drivers;
using namespace pendular::io;

Simulation build_simulation(const DemConfig& config) {
    Simulation sim;
    if (config.packing_file.empty()) {
        generate_cloud(config.cloud, sim.particles, sim.walls);
    } else {
        read_packing(config.packing_file, config.cloud.density, sim.particles, sim.walls);
    }
    ContactParams contact = config.contact;
    contact.friction_angle = config.compaction_friction;
    sim.contact = make_contact_pass(config.contact_law, contact);
    sim.damping = config.damping;
    auto& p = sim.particles;
    double r_mean = 0.0, r_max = 0.0;
    for (double r : p.radius) {
        r_mean += r;
        r_max = std::max(r_max, r);
    }
    r_mean /= double(p.size());
    if (config.density_scaling) {
        // Heavier small spheres so that every sphere has the critical step of the largest
        // (YADE's NewtonIntegrator densityScaling does the same per body).
        sim.mass_scale.resize(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double s = r_max / p.radius[i];
            sim.mass_scale[i] = s * s;
        }
        p.update_mass(sim.mass_scale);
    }
    sim.neighbors.set_skin(config.verlet_skin * r_mean);
    sim.servo.gain = config.servo_gain;
    // Cap the servo so a wall never moves more than 1e-4 of a mean radius per step.
    sim.servo.max_displacement = 1e-4 * r_mean;
    sim.walls.fix_all();
    return sim;
}

Protocol build_protocol(const DemConfig& c) {
    Protocol protocol;
    if (c.packing_file.empty())
        protocol.add(std::make_unique<RadiusGrowth>(c.compaction_stress, c.compaction_friction,
                                                    c.unbalanced_tolerance, c.stress_tolerance));
    protocol.add(std::make_unique<StressHold>(StageKind::friction, c.compaction_stress,
                                              c.contact.friction_angle, c.unbalanced_tolerance,
                                              c.stress_tolerance));
    if (c.capillary_mode != "dry") {
        capillary::CapillaryPassSpec spec;
        spec.mode = c.capillary_mode;
        spec.law.model = c.capillary_model;
        spec.law.suction = c.suction;
        spec.law.gamma = c.surface_tension;
        spec.law.theta_deg = c.contact_angle;
        if (c.packing_file.empty()) {
            // Fail before the preparation, on the grading's radii (checked again on the
            // final radii when the wetting stage builds the pass).
            const auto& g = c.cloud.grading;
            spec.law.r_min = 0.5 * (g.table.empty() ? g.d_min : g.table.front()[0]);
            spec.law.r_max = 0.5 * (g.table.empty() ? g.d_max : g.table.back()[0]);
            capillary::check_pendular_range(spec.law);
        }
        protocol.add(std::make_unique<Wetting>(spec, c.creation_gap, c.compaction_stress,
                                               c.unbalanced_tolerance, c.stress_tolerance));
    }
    protocol.add(std::make_unique<StressHold>(StageKind::isotropic, c.confining_pressure,
                                              c.contact.friction_angle, c.unbalanced_tolerance,
                                              c.stress_tolerance));
    protocol.add(std::make_unique<TriaxialCompression>(
        c.confining_pressure, c.axial_strain_rate, c.final_axial_strain, c.unbalanced_tolerance));
    return protocol;
}

RunControl make_run_control(const DemConfig& c) {
    RunControl rc;
    rc.check_every = c.check_every;
    rc.max_stage_steps = c.max_stage_steps;
    rc.dt_safety = c.timestep_safety;
    rc.fixed_dt = c.time_step;
    return rc;
}

} // namespace pendular::run
