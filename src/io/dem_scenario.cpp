#include "io/dem_scenario.hpp"

#include "io/stage_list.hpp"

#include "contact/registry.hpp"
#include "core/error.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace pendular::io {
using namespace pendular::core;

DemConfig to_dem_config(const Parameters& p) {
    DemConfig c;
    c.cloud.spheres = static_cast<std::size_t>(p.integer("sample.spheres"));
    c.cloud.grading.d_min = p.real("sample.d_min");
    c.cloud.grading.d_max = p.real("sample.d_max");
    c.cloud.grading.table = p.table("sample.grading");
    c.cloud.grading.by_mass = p.string("sample.grading_basis") == "mass";
    if (c.cloud.grading.by_mass && c.cloud.grading.table.empty())
        throw InputError("sample.grading_basis",
                         "\"mass\" applies to a grading table (sample.grading = [[d, F], ...]); "
                         "the log-uniform grading is by number: allowed \"number\"");
    c.cloud.density = p.real("sample.density");
    c.cloud.seed = static_cast<std::uint64_t>(p.integer("sample.seed"));
    c.cloud.cloud_solid_fraction = p.real("sample.cloud_solid_fraction");
    c.packing_file = p.string("sample.packing_file");
    if (c.cloud.grading.d_max < c.cloud.grading.d_min)
        throw InputError("sample.d_max", fmt::format("{:g} m must be >= sample.d_min = {:g} m",
                                                     c.cloud.grading.d_max, c.cloud.grading.d_min));
    c.periodic = p.string("boundary.kind") == "periodic";
    const char* const shear_keys[3] = {"boundary.shear_rate_xy", "boundary.shear_rate_xz",
                                       "boundary.shear_rate_yz"};
    for (int k = 0; k < 3; ++k) {
        c.shear_rate[std::size_t(k)] = p.real(shear_keys[k]);
        if (!c.periodic && c.shear_rate[std::size_t(k)] != 0.0)
            throw InputError(shear_keys[k], "shears the periodic cell: it needs boundary.kind = "
                                            "\"periodic\" (walls are driven by the stages)");
    }
    c.contact_law = p.string("contact.law");
    c.contact.young_modulus = p.real("contact.young_modulus");
    c.contact.wall_young_modulus = p.real("contact.wall_young_modulus");
    // Each law's own keys: read for the chosen law; under another law, refused when set to
    // anything but the default (a resolved scenario lists every key at its value).
    const auto& laws = contact::contact_laws();
    const auto chosen = std::find_if(laws.begin(), laws.end(),
                                     [&](const auto& law) { return law.name == c.contact_law; });
    std::string own_keys;
    for (const auto& k : chosen->parameters) {
        c.contact.*k.member = p.real(k.key);
        own_keys += std::string(", ") + k.key;
    }
    for (const auto& law : laws)
        for (const auto& k : law.parameters)
            if (&law != &*chosen && p.is_set(k.key) && p.real(k.key) != k.default_value)
                throw InputError(k.key,
                                 fmt::format("applies to contact.law = \"{}\" only; \"{}\" "
                                             "takes its stiffnesses from contact.young_modulus{}: "
                                             "remove it",
                                             law.name, c.contact_law, own_keys));
    if (c.contact.wall_poisson_ratio < 0.0 && c.contact.wall_poisson_ratio != -1.0)
        throw InputError("contact.wall_poisson_ratio",
                         fmt::format("{:g} is not a Poisson ratio of the walls: allowed -1 (the "
                                     "grains' contact.poisson_ratio) or [0, 0.5]",
                                     c.contact.wall_poisson_ratio));
    c.contact.friction_angle = p.real("contact.friction_angle");
    c.contact.wall_friction_angle = p.real("contact.wall_friction_angle");
    c.compaction_friction = p.real("contact.compaction_friction_angle");
    const std::string damping_model = p.string("contact.damping_model");
    // As a law's keys: refused under another damping model when set to anything but the
    // default (a resolved scenario lists every key).
    const auto refuse_unless = [&](const std::string& key, const std::string& model) {
        const auto& spec = *std::find_if(dem_fields().begin(), dem_fields().end(),
                                         [&](const FieldSpec& f) { return f.key == key; });
        if (damping_model != model && p.is_set(key) &&
            p.real(key) != std::get<double>(spec.default_value))
            throw InputError(key, fmt::format("applies to contact.damping_model = \"{}\" only, "
                                              "not \"{}\": remove it",
                                              model, damping_model));
    };
    refuse_unless("contact.damping", "local");
    refuse_unless("contact.restitution", "viscous");
    c.damping = damping_model == "local" ? p.real("contact.damping") : 0.0;
    c.contact.restitution = damping_model == "viscous" ? p.real("contact.restitution") : 0.0;
    c.contact.rolling_friction = p.real("contact.rolling_friction");
    c.capillary_mode = p.string("capillary.mode");
    c.suction = p.real("capillary.suction");
    c.surface_tension = p.real("capillary.surface_tension");
    c.contact_angle = p.real("capillary.contact_angle");
    c.capillary_model = p.string("capillary.model");
    c.creation_gap = p.real("capillary.creation_gap");
    c.rupture_liquid = p.string("capillary.rupture_liquid");
    if (c.rupture_liquid == "redistribute" && c.capillary_mode != "volume")
        throw InputError("capillary.rupture_liquid",
                         fmt::format("\"redistribute\" conserves the water of volume-controlled "
                                     "bridges: it needs capillary.mode = \"volume\", not \"{}\" "
                                     "(under suction control the suction is imposed and water "
                                     "comes and goes with it); allowed here: \"lost\"",
                                     c.capillary_mode));
    c.wall_bridges = p.boolean("capillary.wall_bridges");
    if (c.wall_bridges && c.capillary_mode != "suction")
        throw InputError("capillary.wall_bridges",
                         fmt::format("sphere-wall menisci are suction-controlled: they need "
                                     "capillary.mode = \"suction\", not \"{}\"",
                                     c.capillary_mode));
    if (c.wall_bridges && c.periodic)
        throw InputError("capillary.wall_bridges",
                         "a periodic cell has no walls for menisci: it needs boundary.kind = "
                         "\"walls\"");
    if (c.wall_bridges && c.capillary_model != "exact")
        throw InputError("capillary.wall_bridges",
                         fmt::format("sphere-wall menisci are solved exactly (the sphere-plane "
                                     "Laplace-Young bridge): they need capillary.model = "
                                     "\"exact\", not \"{}\"",
                                     c.capillary_model));
    c.compaction_stress = p.real("protocol.compaction_stress");
    c.confining_pressure = p.real("protocol.confining_pressure");
    c.axial_strain_rate = p.real("protocol.axial_strain_rate");
    c.final_axial_strain = p.real("protocol.final_axial_strain");
    c.unbalanced_tolerance = p.real("protocol.unbalanced_tolerance");
    c.stress_tolerance = p.real("protocol.stress_tolerance");
    c.max_stage_steps = p.integer("protocol.max_stage_steps");
    c.timestep_safety = p.real("numerics.timestep_safety");
    c.time_step = p.real("numerics.time_step");
    c.verlet_skin = p.real("numerics.verlet_skin");
    c.density_scaling = p.boolean("numerics.density_scaling");
    c.servo_gain = p.real("numerics.servo_gain");
    c.check_every = static_cast<int>(p.integer("numerics.check_every"));
    c.stages = to_stage_configs(p, c);
    return c;
}

DemConfig default_dem_config() {
    static const DemConfig defaults = to_dem_config(Parameters(dem_fields()));
    return defaults;
}

OutputConfig default_output_config() {
    return to_output_config(Parameters(dem_fields()));
}

OutputConfig to_output_config(const Parameters& p) {
    OutputConfig o;
    o.every = p.integer("output.every");
    o.fabric_strains = p.real_list("output.fabric_strains");
    o.packing_file = p.string("output.packing_file");
    o.vtk_every = p.integer("output.vtk.every");
    o.energy = p.boolean("output.energy");
    o.checkpoint_every = p.integer("output.checkpoint.every");
    o.checkpoint_seconds = p.real("output.checkpoint.seconds");
    o.checkpoint_keep = p.integer("output.checkpoint.keep");
    // A capillary key, read by the run's recorder only: it reports, it changes no physics.
    o.funicular_saturation = p.real("capillary.funicular_saturation");
    o.capillary_split = p.boolean("output.capillary_split");
    if (o.energy && p.string("boundary.kind") == "periodic")
        throw InputError("output.energy",
                         "the energy balance does not count the work of a periodic cell's "
                         "deformation yet: it needs boundary.kind = \"walls\"");
    if (o.energy && p.boolean("capillary.wall_bridges"))
        throw InputError("capillary.wall_bridges",
                         "with output.energy = true: the energy balance does not count the "
                         "work of the sphere-wall menisci yet; set one of them false");
    if (o.capillary_split) {
        if (p.string("capillary.mode") == "dry")
            throw InputError("output.capillary_split",
                             "splits the capillary stress of the bridges: it needs a wet run "
                             "(capillary.mode = \"suction\" or \"volume\"), not \"dry\"");
        if (p.string("capillary.model") != "exact")
            throw InputError("output.capillary_split",
                             fmt::format("integrates the exact bridge's meridian profile: it "
                                         "needs capillary.model = \"exact\", not the closed "
                                         "form \"{}\"",
                                         p.string("capillary.model")));
        if (p.boolean("capillary.wall_bridges"))
            throw InputError("output.capillary_split",
                             "splits the sphere-sphere bridges' capillary stress: the menisci at "
                             "the walls (capillary.wall_bridges = true) have no split yet; set "
                             "one of them false");
    }
    return o;
}

} // namespace pendular::io
