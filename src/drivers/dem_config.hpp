#pragma once
/// The paper's DEM experiment as a plain configuration (spec sections 1-5). No file or string
/// parsing here: the scenario reader (io/dem_scenario) fills this struct, and the run layer
/// (run/experiment) turns it into a Simulation and its Protocol.
#include "contact/contact_params.hpp"
#include "drivers/sample_generator.hpp"

#include <string>
#include <vector>

namespace pendular {

/// Everything a DEM run needs (SI units, angles in degrees).
struct DemConfig {
    CloudParams cloud;        ///< random sample (ignored when packing_file is set)
    std::string packing_file; ///< load spheres "x y z r" instead of generating
    std::string contact_law = "linear-coulomb";
    ContactParams contact;            ///< friction_angle = the shearing friction
    double compaction_friction = 0.2; ///< friction during radius growth (deg)
    double damping = 0.2;             ///< Cundall local damping (-)
    // capillary (the capillary pass is added by the wet-law layer when mode != "dry")
    std::string capillary_mode = "dry";
    double suction = 1e4;           ///< Pa
    double surface_tension = 0.073; ///< N/m
    double contact_angle = 0.0;     ///< deg
    std::string capillary_model = "exact";
    double creation_gap = 0.0; ///< m: bridges created up to this gap at wetting
    // protocol
    double compaction_stress = 1.5e4;   ///< Pa
    double confining_pressure = 1.5e4;  ///< Pa
    double axial_strain_rate = 0.0;     ///< 1/s; 0 = adaptive
    double final_axial_strain = 0.15;   ///< -
    double unbalanced_tolerance = 0.01; ///< -
    double stress_tolerance = 0.01;     ///< relative wall-stress tolerance of servo stages (-)
    // numerics
    double timestep_safety = 0.5; ///< fraction of the critical step (-)
    double time_step = 0.0;       ///< s; 0 = automatic
    double verlet_skin = 0.1;     ///< Verlet skin as a fraction of the mean radius (-)
    bool density_scaling = false; ///< equalise the spheres' critical steps by scaling inertia
    double servo_gain = 0.25;     ///< wall servo gain (-)
    long max_stage_steps = 20000000;
    int check_every = 50; ///< steps between checks (-)
};

} // namespace pendular
