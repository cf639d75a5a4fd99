// Every accepted key does something. Each declared key of `pendular run` (dem_fields()) and of
// `pendular model` (model_fields()) is set to a valid value other than its default, derived
// from its declaration; the configuration the engine uses must then differ from the default
// one, and for `pendular run` so must what the engine builds from it (the simulation, the
// stages' settings, the run control). A key declared for a capability that does not exist yet
// must be rejected with an error naming it. A new key that is declared but not wired fails here.
#include "contact/registry.hpp"
#include "core/error.hpp"
#include "io/dem_scenario.hpp"
#include "io/model_scenario.hpp"
#include "io/stage_list.hpp"
#include "run/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <set>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::io;
using namespace pendular::run;

namespace {

/// A valid value other than the declared default, derived from the declaration alone: the
/// other boolean, another choice, the integer next to the default, a real 1 % away from the
/// default (1 % of the range from a zero default), the list without its last value. Free
/// strings and tables have no range to derive a valid value from: see the special cases.
FieldValue other_value(const FieldSpec& f) {
    // -1 means "the grains' value"; the other values allowed are a Poisson ratio's [0, 0.5].
    if (f.key == "contact.wall_poisson_ratio") return 0.3;
    switch (f.type) {
    case FieldType::Boolean:
        return !std::get<bool>(f.default_value);
    case FieldType::String: {
        const auto& d = std::get<std::string>(f.default_value);
        for (const auto& c : f.choices)
            if (c != d) return c;
        return d + "other";
    }
    case FieldType::Integer: {
        const auto d = std::get<std::int64_t>(f.default_value);
        return double(d + 1) <= f.max ? d + 1 : d - 1;
    }
    case FieldType::Real: {
        const double d = std::get<double>(f.default_value);
        const double span = std::isfinite(f.max) ? f.max - f.min : 1.0;
        const double up = d != 0 ? d * 1.01 : f.min + 0.01 * span;
        return up <= f.max ? up : d * 0.99;
    }
    case FieldType::RealList: {
        auto v = std::get<std::vector<double>>(f.default_value);
        if (v.size() > 1)
            v.pop_back();
        else
            v = {0.5 * (f.min + (std::isfinite(f.max) ? f.max : f.min + 2.0))};
        return v;
    }
    case FieldType::Table2:
        break;
    }
    ADD_FAILURE() << f.key << ": no generic value for this type; add a special case";
    return f.default_value;
}

std::string sum_of(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return fmt::format("{}", s);
}

/// What the engine builds from a run configuration, full precision: the sample, the laws and
/// numerics of the simulation, every stage's settings, and the run control.
std::string engine_view(const DemConfig& c) {
    const Simulation sim = build_simulation(c);
    const Protocol protocol = build_protocol(c);
    const RunControl rc = make_run_control(c);
    const ParticleStore& p = sim.particles;
    std::vector<double> x, y, z;
    for (const auto& xi : p.x) {
        x.push_back(xi[0]);
        y.push_back(xi[1]);
        z.push_back(xi[2]);
    }
    std::string s = fmt::format(
        "spheres {} density {}; x {} y {} z {}; radius {}; mass {}; inv_mass {}; inv_inertia {}; "
        "mass_scale {}; walls {} {} {} {} {} {}; periodic {} shear rates {} {} {}\n",
        p.size(), p.density, sum_of(x), sum_of(y), sum_of(z), sum_of(p.radius), sum_of(p.mass),
        sum_of(p.inv_mass), sum_of(p.inv_inertia), sum_of(sim.mass_scale), sim.walls.position[0],
        sim.walls.position[1], sim.walls.position[2], sim.walls.position[3], sim.walls.position[4],
        sim.walls.position[5], sim.walls.cell.on, sim.walls.cell.shear_rate[0],
        sim.walls.cell.shear_rate[1], sim.walls.cell.shear_rate[2]);
    const ContactParams& cp = sim.contact->params();
    double wall_k = 0.0;
    const double wall_f = sim.contact->wall_normal(p.radius[0], 1e-3 * p.radius[0], wall_k);
    s += fmt::format("contact E {} alpha {} phi {} phi_wall {} nu {} E_wall {} nu_wall {}; "
                     "critical step {}; wall force {} stiffness {}; dashpot ratio {}; rolling {}; "
                     "damping {}; skin {}; servo {} {}\n",
                     cp.young_modulus, cp.stiffness_ratio, cp.friction_angle,
                     cp.wall_friction_angle, cp.poisson_ratio, cp.wall_young_modulus,
                     cp.wall_poisson_ratio, sim.contact->critical_time_step(p), wall_f, wall_k,
                     sim.contact->dashpot_ratio(), cp.rolling_friction, sim.damping,
                     sim.neighbors.skin(), sim.servo.gain, sim.servo.max_displacement);
    for (const auto& stage : protocol.stages())
        s += fmt::format("stage {}: {}; {}\n", stage->name(), stage->target(), stage->settings());
    s += fmt::format("control: check_every {} max_stage_steps {} dt_safety {} fixed_dt {}\n",
                     rc.check_every, rc.max_stage_steps, rc.dt_safety, rc.fixed_dt);
    return s;
}

/// A small packing file (two spheres in a box) for sample.packing_file, which must exist.
std::string packing_file() {
    const auto path = std::filesystem::path(::testing::TempDir()) / "pendular_every_key.txt";
    std::ofstream out(path);
    out << "# box -1e-4 -1e-4 -1e-4 1e-4 1e-4 1e-4\n";
    out << "-3e-5 0 0 2e-5\n3e-5 0 0 2.5e-5\n";
    return path.string();
}

/// A grading table inside the default bounds: sample.grading accepts a table or the name
/// "log-uniform" (its default); a valid table cannot be derived from the declaration.
const Table2 grading_table{{3e-5, 0.0}, {5e-5, 0.4}, {8e-5, 1.0}};

} // namespace

TEST(EveryKey, RunKeysChangeTheEngineConfiguration) {
    const std::vector<FieldSpec>& fields = dem_fields();
    const DemConfig base = default_dem_config();
    const OutputConfig base_output = default_output_config();
    EXPECT_EQ(base, to_dem_config(Parameters(fields)));
    const std::string base_view = engine_view(base);

    // Keys handled explicitly (each with its reason); every other key takes other_value().
    const std::set<std::string> special{"sample.packing_file", "sample.grading",
                                        "sample.grading_basis", "contact.law"};
    std::set<std::string> declared;
    for (const auto& f : fields) declared.insert(f.key);
    for (const auto& k : special) EXPECT_TRUE(declared.count(k)) << k << " is no longer declared";

    for (const FieldSpec& f : fields) {
        if (f.key.find("[].") != std::string::npos) continue; // [[stage]] keys: below
        SCOPED_TRACE(f.key);
        Parameters p(fields);
        // The reference the key's effect is measured against: the defaults, except where the
        // key acts only in combination with another one.
        DemConfig reference = base;
        std::string reference_view = base_view;
        if (f.key == "contact.law") {
            // A law it does not know is refused when the simulation is built (the other
            // registered laws take other_value() below).
            DemConfig c = base;
            c.contact_law = "no-such-law";
            try {
                (void)build_simulation(c);
                ADD_FAILURE() << "an unknown contact law was accepted";
            } catch (const InputError& e) {
                EXPECT_EQ(e.field(), "contact.law");
            }
        }
        // A law's own key acts under its law (the reference is that law at its defaults), and
        // is refused under another law when it is set to anything but its default.
        const auto law_of = std::find_if(
            contact::contact_laws().begin(), contact::contact_laws().end(), [&](const auto& l) {
                return std::any_of(l.parameters.begin(), l.parameters.end(),
                                   [&](const auto& k) { return f.key == k.key; });
            });
        if (f.key == "contact.restitution") {
            // Sets the dashpots of damping_model = "viscous"; refused under another model.
            Parameters elsewhere(fields);
            elsewhere.set(f.key, other_value(f));
            try {
                (void)to_dem_config(elsewhere);
                ADD_FAILURE() << f.key << " accepted under the local damping";
            } catch (const InputError& e) {
                EXPECT_EQ(e.field(), f.key);
            }
            Parameters viscous(fields);
            viscous.set("contact.damping_model", std::string("viscous"));
            reference = to_dem_config(viscous);
            reference_view = engine_view(reference);
            p.set("contact.damping_model", std::string("viscous"));
        }
        if (f.key.rfind("boundary.shear_rate_", 0) == 0) {
            // Shears the periodic cell; refused with walls.
            Parameters elsewhere(fields);
            elsewhere.set(f.key, other_value(f));
            try {
                (void)to_dem_config(elsewhere);
                ADD_FAILURE() << f.key << " accepted with walls";
            } catch (const InputError& e) {
                EXPECT_EQ(e.field(), f.key);
            }
            Parameters periodic(fields);
            periodic.set("boundary.kind", std::string("periodic"));
            reference = to_dem_config(periodic);
            reference_view = engine_view(reference);
            p.set("boundary.kind", std::string("periodic"));
        }
        if (f.key == "capillary.wall_bridges") {
            // Sphere-wall menisci have a narrower pendular range than sphere-sphere bridges:
            // at the default 10 kPa a meniscus on the smallest default sphere would pass 60
            // deg, which is refused naming the suction; the key acts at 20 kPa.
            Parameters at_default(fields);
            at_default.set(f.key, true);
            try {
                (void)engine_view(to_dem_config(at_default));
                ADD_FAILURE() << f.key << " accepted outside the walls' pendular range";
            } catch (const InputError& e) {
                EXPECT_EQ(e.field(), "capillary.suction");
                EXPECT_NE(std::string(e.what()).find("at the walls"), std::string::npos)
                    << e.what();
            }
            Parameters drier(fields);
            drier.set("capillary.suction", 2e4);
            reference = to_dem_config(drier);
            reference_view = engine_view(reference);
            p.set("capillary.suction", 2e4);
        }
        if (f.key == "capillary.rupture_liquid") {
            // Redistribution conserves volume-controlled water; refused under suction control.
            Parameters elsewhere(fields);
            elsewhere.set(f.key, std::string("redistribute"));
            try {
                (void)to_dem_config(elsewhere);
                ADD_FAILURE() << f.key << " accepted under suction control";
            } catch (const InputError& e) {
                EXPECT_EQ(e.field(), f.key);
            }
            Parameters volume(fields);
            volume.set("capillary.mode", std::string("volume"));
            reference = to_dem_config(volume);
            reference_view = engine_view(reference);
            p.set("capillary.mode", std::string("volume"));
        }
        if (law_of != contact::contact_laws().end()) {
            const std::string other_law = law_of->name == base.contact_law
                                              ? contact::contact_law_names().back()
                                              : base.contact_law;
            Parameters elsewhere(fields);
            elsewhere.set("contact.law", other_law);
            elsewhere.set(f.key, other_value(f));
            try {
                (void)to_dem_config(elsewhere);
                ADD_FAILURE() << f.key << " accepted under " << other_law;
            } catch (const InputError& e) {
                EXPECT_EQ(e.field(), f.key);
            }
            Parameters with_law(fields);
            with_law.set("contact.law", law_of->name);
            reference = to_dem_config(with_law);
            reference_view = engine_view(reference);
            p.set("contact.law", law_of->name);
        }
        if (f.key == "sample.packing_file") {
            p.set(f.key, packing_file()); // the file must exist
        } else if (f.key == "sample.grading") {
            p.set(f.key, grading_table);
        } else if (f.key == "sample.grading_basis") {
            // The basis of a grading table's fractions: it acts only with a table (the
            // log-uniform default is by number by definition), so both runs use one.
            Parameters with_table(fields);
            with_table.set("sample.grading", grading_table);
            reference = to_dem_config(with_table);
            reference_view = engine_view(reference);
            p.set("sample.grading", grading_table);
            p.set(f.key, other_value(f));
        } else {
            EXPECT_TRUE(!special.count(f.key) || f.key == "contact.law");
            p.set(f.key, other_value(f));
        }
        const DemConfig c = to_dem_config(p);
        const OutputConfig o = to_output_config(p);
        const bool in_run = c != reference, in_output = o != base_output;
        EXPECT_TRUE(in_run || in_output) << "the key reaches neither DemConfig nor OutputConfig";
        // The runner reads OutputConfig itself (series, fabric, packing, VTK and checkpoint
        // periods); the run configuration must also reach what the engine builds.
        if (in_run) {
            EXPECT_NE(engine_view(c), reference_view) << "converted but never read";
        }
    }
}

// Every [[stage]] key that a kind reads changes that stage (its settings or target), and a key
// that a kind does not read is refused naming the entry and the key.
TEST(EveryKey, StageKeysChangeTheirStage) {
    const std::vector<FieldSpec>& fields = dem_fields();
    const auto spec_of = [&](const std::string& key) {
        return *std::find_if(fields.begin(), fields.end(),
                             [&](const FieldSpec& f) { return f.key == "stage[]." + key; });
    };
    std::set<std::string> read_somewhere;
    for (const StageKindInfo& kind : stage_kinds()) {
        SCOPED_TRACE(kind.kind);
        // A suction stage comes after the wetting stage, in a run with suction control.
        const bool after_wetting = kind.kind == "suction";
        const std::string table = after_wetting ? "stage[2]." : "stage[1].";
        const auto config = [&](const Parameters::ListEntry& entry) {
            Parameters p(fields);
            p.set("capillary.mode",
                  std::string(kind.kind == "wetting" || after_wetting ? "suction" : "dry"));
            if (after_wetting)
                p.set_list("stage", {{{"kind", std::string("wetting")}}, entry});
            else
                p.set_list("stage", {entry});
            return to_dem_config(p);
        };
        Parameters::ListEntry base{{"kind", kind.kind}};
        if (kind.kind == "cyclic") base["amplitude"] = 0.01; // required
        if (kind.kind == "suction") base["suction"] = 2e4;   // required
        const std::string base_view = engine_view(config(base));
        for (const std::string& key : kind.keys) {
            SCOPED_TRACE(key);
            read_somewhere.insert(key);
            Parameters::ListEntry entry = base;
            entry[key] = key == "amplitude" ? FieldValue(0.02) : other_value(spec_of(key));
            if (key == "stress_amplitude") { // the deviator's amplitude replaces the strain's
                entry.erase("amplitude");
                entry[key] = 5e3;
            }
            EXPECT_NE(engine_view(config(entry)), base_view) << "read by no stage";
        }
        for (const FieldSpec& f : fields) {
            if (f.key.rfind("stage[].", 0) != 0) continue;
            const std::string key = f.key.substr(8);
            if (key == "kind" ||
                std::find(kind.keys.begin(), kind.keys.end(), key) != kind.keys.end())
                continue;
            Parameters::ListEntry entry = base;
            entry[key] = other_value(f);
            try {
                (void)config(entry);
                ADD_FAILURE() << key << " accepted by a " << kind.kind << " stage";
            } catch (const InputError& e) {
                EXPECT_EQ(e.field(), table + key);
            }
        }
    }
    for (const FieldSpec& f : fields) {
        if (f.key.rfind("stage[].", 0) == 0 && f.key != "stage[].kind") {
            EXPECT_TRUE(read_somewhere.count(f.key.substr(8))) << f.key << " is read by no kind";
        }
    }
}

TEST(EveryKey, ModelKeysChangeTheModelConfiguration) {
    const std::vector<FieldSpec> fields = model_fields();
    const model::ModelConfig base = default_model_config();
    {
        Parameters p(fields);
        apply_parameter_set(p);
        EXPECT_EQ(base, model_config_from(p));
    }
    for (const FieldSpec& f : fields) {
        SCOPED_TRACE(f.key);
        Parameters p(fields);
        if (f.key == "model.quadrature_points")
            p.set(f.key, std::int64_t{33}); // rules exist for 21, 33 and 37 points only
        else
            p.set(f.key, other_value(f));
        apply_parameter_set(p); // as `pendular model` does (model.parameter_set acts here)
        EXPECT_NE(model_config_from(p), base) << "the key does not reach ModelConfig";
    }
}
