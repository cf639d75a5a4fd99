#include "io/dem_scenario.hpp"
#include "io/stage_list.hpp"

#include "capillary/limits.hpp"
#include "contact/registry.hpp"

#include <algorithm>

namespace pendular::io {

namespace {
using T = FieldType;
} // namespace

// The single declaration of the DEM scenario: key, type, unit, default, min, max,
// min exclusive, choices, doc. Defaults are the paper's values (docs/physics.md).
const std::vector<FieldSpec>& dem_fields() {
    // clang-format off
    static const std::vector<FieldSpec> fields = [] {
    std::vector<FieldSpec> shared = {
        {"sample.spheres", T::Integer, "-", std::int64_t{10000}, 2, 1e8, false, {}, "number of spheres"},
        {"sample.d_min", T::Real, "m", 2.5e-5, 0, 1, true, {}, "smallest diameter of the grading"},
        {"sample.d_max", T::Real, "m", 8e-5, 0, 1, true, {}, "largest diameter of the grading"},
        {"sample.grading", T::Table2, "-", std::string("log-uniform"), 0, 0, false, {"log-uniform"}, "\"log-uniform\" (by number on [d_min, d_max]) or rows [diameter m, cumulative fraction]"},
        {"sample.grading_basis", T::String, "-", std::string("number"), 0, 0, false, {"number", "mass"}, "whether a grading table's fractions are by number or by mass"},
        {"sample.density", T::Real, "kg/m^3", 2600.0, 0, 1e5, true, {}, "grain density"},
        {"sample.seed", T::Integer, "-", std::int64_t{1}, 0, 9.0e18, false, {}, "random seed"},
        {"sample.packing_file", T::String, "-", std::string(""), 0, 0, false, {}, "load spheres (x y z r per line, m, optionally followed by vx vy vz, m/s) instead of generating; the paper's protocol then skips radius growth"},
        {"sample.cloud_solid_fraction", T::Real, "-", 0.25, 0.01, 0.45, false, {}, "solid fraction of the random cloud before radius growth"},
        {"boundary.kind", T::String, "-", std::string("walls"), 0, 0, false, {"walls", "periodic"}, "six rigid servo walls, or a periodic cell whose faces the same stages drive (docs/periodic-cell.md)"},
        {"boundary.shear_rate_xy", T::Real, "1/s", 0.0, -1e6, 1e6, false, {}, "periodic cell: prescribed velocity gradient du_x/dy"},
        {"boundary.shear_rate_xz", T::Real, "1/s", 0.0, -1e6, 1e6, false, {}, "periodic cell: prescribed velocity gradient du_x/dz"},
        {"boundary.shear_rate_yz", T::Real, "1/s", 0.0, -1e6, 1e6, false, {}, "periodic cell: prescribed velocity gradient du_y/dz"},
        {"contact.law", T::String, "-", contact::contact_law_names().front(), 0, 0, false, contact::contact_law_names(), "contact law (docs/contact-laws.md)"},
        {"contact.young_modulus", T::Real, "Pa", 1.5e8, 0, 1e13, true, {}, "linear-coulomb: E in Kn = 2 E R1 R2 / (R1 + R2); hertz-mindlin: the grains' Young's modulus"},
        {"contact.wall_young_modulus", T::Real, "Pa", 0.0, 0, 1e20, false, {}, "E of the walls, as contact.young_modulus for the law; 0 = the grains' contact.young_modulus"},
        {"contact.friction_angle", T::Real, "deg", 30.0, 0, 89, false, {}, "shearing friction"},
        {"contact.compaction_friction_angle", T::Real, "deg", 0.2, 0, 89, false, {}, "friction during radius growth"},
        {"contact.wall_friction_angle", T::Real, "deg", 0.0, 0, 89, false, {}, "sphere-wall friction (0 = frictionless walls)"},
        {"contact.damping_model", T::String, "-", std::string("local"), 0, 0, false, {"local", "viscous", "none"}, "Cundall's local damping (the paper's), viscous dashpots at the contacts, or none"},
        {"contact.damping", T::Real, "-", 0.2, 0, 0.99, false, {}, "Cundall local damping coefficient (damping_model = \"local\")"},
        {"contact.restitution", T::Real, "-", 0.5, 1e-3, 1, false, {}, "restitution of a head-on collision that sets the dashpots (damping_model = \"viscous\"; below 1e-3 a Hertz contact barely separates)"},
        {"contact.rolling_friction", T::Real, "-", 0.0, 0, 1, false, {}, "rolling resistance coefficient mu_r: moment limit mu_r R* Fn (0 = none)"},
        {"capillary.mode", T::String, "-", std::string("suction"), 0, 0, false, {"dry", "suction", "volume"}, "no water, imposed suction, or constant bridge volumes"},
        {"capillary.suction", T::Real, "Pa", 1e4, 0, 1e8, true, {}, "du = ua - uw"},
        {"capillary.surface_tension", T::Real, "N/m", 0.073, 0, 1, true, {}, "gamma"},
        {"capillary.contact_angle", T::Real, "deg", 0.0, 0, capillary::contact_angle_max_deg, false, {}, "theta"},
        {"capillary.model", T::String, "-", std::string("exact"), 0, 0, false, {"exact", "toroidal", "willett", "rabinovich"}, "bridge force/volume model"},
        {"capillary.creation_gap", T::Real, "m", 0.0, 0, 1e-3, false, {}, "at wetting, bridges are created on pairs closer than this gap (0 = contacts only)"},
        {"capillary.rupture_liquid", T::String, "-", std::string("lost"), 0, 0, false, {"lost", "redistribute"}, "capillary.mode = \"volume\": the liquid of a bridge that breaks is lost (the paper) or goes to the two spheres' films, from which new bridges take theirs (water conserved; docs/unsaturated.md)"},
        {"capillary.funicular_saturation", T::Real, "-", 0.3, 0, 1, true, {}, "Sr above which the run is said to leave the pendular regime: a warning, once, in the log and summary.json (docs/unsaturated.md)"},
        {"capillary.wall_bridges", T::Boolean, "-", false, 0, 0, false, {}, "menisci between spheres and walls, the exact sphere-plane bridge (suction control; the paper has none; docs/unsaturated.md)"},
        {"protocol.compaction_stress", T::Real, "Pa", 1.5e4, 0, 1e9, true, {}, "stress reached by radius growth"},
        {"protocol.confining_pressure", T::Real, "Pa", 1.5e4, 0, 1e9, true, {}, "lateral stress during shearing"},
        {"protocol.axial_strain_rate", T::Real, "1/s", 0.0, 0, 1e6, false, {}, "axial strain rate; 0 = adaptive, keeping the unbalanced force below the tolerance"},
        {"protocol.final_axial_strain", T::Real, "-", 0.15, 0, 0.5, true, {}, "axial strain at which the triaxial test ends"},
        {"protocol.unbalanced_tolerance", T::Real, "-", 0.01, 0, 1, true, {}, "quasi-static criterion on the unbalanced force"},
        {"protocol.stress_tolerance", T::Real, "-", 0.01, 0, 0.5, true, {}, "relative wall-stress tolerance of the servo stages"},
        {"protocol.max_stage_steps", T::Integer, "-", std::int64_t{20000000}, 1, 1e12, false, {}, "a stage running longer stops the run with a diagnostic"},
        {"numerics.timestep_safety", T::Real, "-", 0.5, 0, 1, true, {}, "time step as a fraction of the critical step"},
        {"numerics.time_step", T::Real, "s", 0.0, 0, 1, false, {}, "fixed time step (0 = automatic); rejected above the critical step"},
        {"numerics.verlet_skin", T::Real, "-", 0.1, 0, 5, true, {}, "Verlet skin as a fraction of the mean radius"},
        {"numerics.density_scaling", T::Boolean, "-", false, 0, 0, false, {}, "scale inertia so every sphere has the largest sphere's critical step (quasi-static)"},
        {"numerics.servo_gain", T::Real, "-", 0.25, 0, 1, true, {}, "wall servo gain"},
        {"numerics.check_every", T::Integer, "steps", std::int64_t{50}, 1, 1e6, false, {}, "steps between equilibrium and blow-up checks"},
        {"output.every", T::Integer, "steps", std::int64_t{0}, 0, 1e12, false, {}, "series period; 0 = automatic (every 0.05 % axial strain while shearing)"},
        {"output.fabric_strains", T::RealList, "-", std::vector<double>{0, 0.03, 0.07, 0.15}, 0, 1, false, {}, "axial strains of the fabric snapshots"},
        {"output.packing_file", T::String, "-", std::string(""), 0, 0, false, {}, "write the prepared sample (x y z r per line) after preparation"},
        {"output.capillary_split", T::Boolean, "-", false, 0, 0, false, {}, "series columns of the capillary stress split into the liquid pressure, the liquid-gas interfaces and the contact lines (exact model; docs/unsaturated.md)"},
        {"output.energy", T::Boolean, "-", false, 0, 0, false, {}, "energy balance columns in series.csv (work, stored and dissipated energy, J); costs about half a dry step, a wet step's worth when wet"},
        {"output.vtk.every", T::Integer, "steps", std::int64_t{0}, 0, 1e12, false, {}, "ParaView output period (0 = off)"},
        {"output.checkpoint.every", T::Integer, "steps", std::int64_t{0}, 0, 1e12, false, {}, "checkpoint period (0 = automatic: every 50000 steps)"},
        {"output.checkpoint.seconds", T::Real, "s", 600.0, 0, 1e9, false, {}, "also checkpoint after this much wall time since the last one (0 = off)"},
        {"output.checkpoint.keep", T::Integer, "-", std::int64_t{2}, 1, 1000, false, {}, "checkpoints kept in OUTDIR (the oldest are deleted)"},
    };
        // clang-format on
        // Each law's own keys, from the registry, after the shared contact.* keys.
        auto at = std::find_if(shared.begin(), shared.end(),
                               [](const FieldSpec& f) { return f.key == "contact.damping"; }) +
                  1;
        for (const auto& law : contact::contact_laws())
            for (const auto& k : law.parameters)
                at = shared.insert(at, FieldSpec{k.key,
                                                 T::Real,
                                                 k.unit,
                                                 k.default_value,
                                                 k.min,
                                                 k.max,
                                                 k.min_exclusive,
                                                 {},
                                                 law.name + " only: " + k.doc}) +
                     1;
        for (auto& f : stage_fields()) shared.push_back(std::move(f));
        return shared;
    }();
    return fields;
}

} // namespace pendular::io
