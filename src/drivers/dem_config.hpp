#pragma once
/// The paper's DEM experiment as a plain configuration (spec sections 1-5). No file or string
/// parsing here: the scenario reader (io/dem_scenario) fills this struct, and the run layer
/// (run/experiment) turns it into a Simulation and its Protocol.
#include "contact/contact_params.hpp"
#include "drivers/sample_generator.hpp"
#include "drivers/stage_kind.hpp"

#include <array>
#include <string>
#include <vector>

namespace pendular::drivers {
using namespace pendular::contact;

/// One stage of the run, every key resolved (io/stage_list.cpp reads the scenario's
/// [[stage]] tables, or makes the paper's protocol from the protocol.* keys when there are
/// none). Which members a kind reads: docs/stress-paths.md.
struct StageConfig {
    StageKind kind = StageKind::triaxial; ///< what the stage does
    int axis{};                           ///< 0, 1, 2: x, y, z
    double stress{};           ///< Pa: the kind's target stress (p for constant_p, true_triaxial)
    double lateral_stress{};   ///< Pa
    double strain{};           ///< axial strain target (-), negative in extension
    double rate{};             ///< axial strain rate, or suction's d ln(s)/dt (1/s); 0 = adaptive
    double b{};                ///< true_triaxial's (s2 - s3) / (s1 - s3)
    double amplitude{};        ///< cyclic's axial strain amplitude (-)
    double stress_amplitude{}; ///< cyclic's deviator amplitude (Pa), instead of a strain one
    long cycles{};             ///< cyclic's number of cycles
    long steps{};              ///< hold: steps (0 = not by steps)
    double time{};             ///< hold: simulated seconds (0 = not by time)
    double suction{};          ///< suction stage: target suction (Pa)
    bool operator==(const StageConfig&) const = default;
};

/// Everything a DEM run needs (SI units, angles in degrees). Every member is a scenario key of
/// `pendular run`, whose default, unit, range and meaning are declared once, in
/// io/dem_fields.cpp: start from io::default_dem_config() (the members are zero-initialised
/// only so that none is indeterminate; they are not defaults).
struct DemConfig {
    CloudParams cloud;                  ///< random sample (ignored when packing_file is set)
    std::string packing_file;           ///< load spheres "x y z r" instead of generating
    bool periodic{};                    ///< boundary.kind = "periodic"
    std::array<double, 3> shear_rate{}; ///< periodic cell: du_x/dy, du_x/dz, du_y/dz (1/s)
    std::string contact_law;
    ContactParams contact;        ///< friction_angle = the shearing friction
    double compaction_friction{}; ///< friction during radius growth (deg)
    double damping{};             ///< Cundall local damping (-)
    // capillary (the capillary pass is added by the wet-law layer when mode != "dry")
    std::string capillary_mode;
    double suction{};         ///< Pa
    double surface_tension{}; ///< N/m
    double contact_angle{};   ///< deg
    std::string capillary_model;
    double creation_gap{};      ///< m: bridges created up to this gap at wetting
    std::string rupture_liquid; ///< "lost" | "redistribute" (volume control)
    bool wall_bridges{};        ///< sphere-wall menisci (suction control, exact model)
    // protocol
    double compaction_stress{};      ///< Pa
    double confining_pressure{};     ///< Pa
    double axial_strain_rate{};      ///< 1/s; 0 = adaptive
    double final_axial_strain{};     ///< -
    double unbalanced_tolerance{};   ///< -
    double stress_tolerance{};       ///< relative wall-stress tolerance of servo stages (-)
    std::vector<StageConfig> stages; ///< the run's stages, in order; empty = the paper's
    // numerics
    double timestep_safety{}; ///< fraction of the critical step (-)
    double time_step{};       ///< s; 0 = automatic
    double verlet_skin{};     ///< Verlet skin as a fraction of the mean radius (-)
    bool density_scaling{};   ///< equalise the spheres' critical steps by scaling inertia
    double servo_gain{};      ///< wall servo gain (-)
    long max_stage_steps{};   ///< a stage running longer stops the run
    int check_every{};        ///< steps between checks (-)
    bool operator==(const DemConfig&) const = default;
};

} // namespace pendular::drivers
