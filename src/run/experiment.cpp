#include "run/experiment.hpp"

#include "contact/registry.hpp"
#include "drivers/axial_loading.hpp"
#include "drivers/stages.hpp"
#include "drivers/stress_targets.hpp"
#include "drivers/suction_path.hpp"
#include "drivers/wetting.hpp"
#include "io/packing_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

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
    if (config.periodic) {
        sim.walls.cell.on = true;
        sim.walls.cell.shear_rate = config.shear_rate;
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

std::unique_ptr<Stage> build_stage(const StageConfig& s, const DemConfig& c) {
    const StageKind kind = s.kind;
    switch (kind) {
    case StageKind::growth:
        return std::make_unique<RadiusGrowth>(s.stress, c.compaction_friction,
                                              c.unbalanced_tolerance, c.stress_tolerance);
    case StageKind::friction:
    case StageKind::isotropic:
        return std::make_unique<StressHold>(kind, s.stress, c.contact.friction_angle,
                                            c.unbalanced_tolerance, c.stress_tolerance);
    case StageKind::wetting: {
        capillary::CapillaryPassSpec spec;
        spec.mode = c.capillary_mode;
        spec.law.model = c.capillary_model;
        spec.law.suction = c.suction;
        spec.law.gamma = c.surface_tension;
        spec.law.theta_deg = c.contact_angle;
        spec.redistribute = c.rupture_liquid == "redistribute";
        spec.wall_bridges = c.wall_bridges;
        for (const StageConfig& later : c.stages)
            if (later.kind == StageKind::suction) {
                const double lo = spec.law.suction_low > 0.0 ? spec.law.suction_low : c.suction;
                spec.law.suction_low = std::min(lo, later.suction);
                spec.law.suction_high = std::max({spec.law.suction_high, c.suction, later.suction});
            }
        if (c.packing_file.empty()) {
            // Fail before the preparation, on the grading's radii (checked again on the
            // final radii when the wetting stage builds the pass).
            const auto& g = c.cloud.grading;
            spec.law.r_min = 0.5 * (g.table.empty() ? g.d_min : g.table.front()[0]);
            spec.law.r_max = 0.5 * (g.table.empty() ? g.d_max : g.table.back()[0]);
            capillary::check_pendular_range(spec.law);
            if (spec.wall_bridges)
                capillary::check_wall_pendular_range(spec.law, spec.law.suction,
                                                     "capillary.suction");
            for (std::size_t k = 0; k < c.stages.size(); ++k)
                if (c.stages[k].kind == StageKind::suction) {
                    capillary::BridgeLawSpec at_target = spec.law;
                    at_target.suction = c.stages[k].suction;
                    const std::string field = fmt::format("stage[{}].suction", k + 1);
                    capillary::check_pendular_range(at_target, field);
                    if (spec.wall_bridges)
                        capillary::check_wall_pendular_range(spec.law, at_target.suction, field);
                }
        }
        return std::make_unique<Wetting>(spec, c.creation_gap, s.stress, c.unbalanced_tolerance,
                                         c.stress_tolerance);
    }
    case StageKind::triaxial:
    case StageKind::oedometric:
    case StageKind::constant_p:
    case StageKind::true_triaxial:
    case StageKind::cyclic: {
        AxialLoadingSpec a;
        a.kind = kind;
        a.axis = s.axis;
        a.lateral_stress = s.lateral_stress;
        a.mean_stress = s.stress;
        a.b = s.b;
        a.strain = s.strain;
        a.rate = s.rate;
        a.amplitude = s.amplitude;
        a.stress_amplitude = s.stress_amplitude;
        a.cycles = s.cycles;
        a.unbalanced_tol = c.unbalanced_tolerance;
        return std::make_unique<AxialLoading>(a);
    }
    case StageKind::suction: {
        SuctionPathSpec p;
        p.target = s.suction;
        p.rate = s.rate;
        p.unbalanced_tol = c.unbalanced_tolerance;
        p.stress_tol = c.stress_tolerance;
        return std::make_unique<SuctionPath>(p);
    }
    case StageKind::unload:
    case StageKind::hold: {
        StressTargetsSpec t;
        t.kind = kind;
        t.axis = s.axis;
        t.axial = s.stress;
        t.lateral = s.lateral_stress;
        t.steps = s.steps;
        t.time = s.time;
        t.unbalanced_tol = c.unbalanced_tolerance;
        t.stress_tol = c.stress_tolerance;
        return std::make_unique<StressTargets>(t);
    }
    }
    throw std::logic_error("unhandled stage kind");
}

std::vector<StageConfig> paper_stages(const DemConfig& c) {
    const auto stage = [](StageKind kind, double stress) {
        StageConfig s;
        s.kind = kind;
        s.axis = 1;
        s.stress = stress;
        return s;
    };
    std::vector<StageConfig> out;
    if (c.packing_file.empty()) out.push_back(stage(StageKind::growth, c.compaction_stress));
    out.push_back(stage(StageKind::friction, c.compaction_stress));
    if (c.capillary_mode != "dry") out.push_back(stage(StageKind::wetting, c.compaction_stress));
    out.push_back(stage(StageKind::isotropic, c.confining_pressure));
    StageConfig t = stage(StageKind::triaxial, 0.0);
    t.lateral_stress = c.confining_pressure;
    t.strain = c.final_axial_strain;
    t.rate = c.axial_strain_rate;
    out.push_back(t);
    return out;
}

Protocol build_protocol(const DemConfig& c) {
    Protocol protocol;
    for (const StageConfig& s : c.stages.empty() ? paper_stages(c) : c.stages)
        protocol.add(build_stage(s, c));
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
