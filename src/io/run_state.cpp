#include "io/run_state.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace pendular::io {

namespace {

enum Tag : std::uint32_t {
    tag_particles = 0x50415254, // "PART"
    tag_walls = 0x57414c4c,     // "WALL"
    tag_pairs = 0x50414952,     // "PAIR"
    tag_stages = 0x53544147,    // "STAG"
    tag_passes = 0x50415353,    // "PASS"
};

template <class F> void for_particle_arrays(ParticleStore& p, F&& f) {
    f(p.x), f(p.v), f(p.w), f(p.f), f(p.torque);
    f(p.radius), f(p.mass), f(p.inv_mass), f(p.inv_inertia);
}

template <class F> void for_pair_arrays(ContactTable& t, F&& f) {
    f(t.i), f(t.j), f(t.normal), f(t.gap), f(t.shear), f(t.rolling), f(t.bridge),
        f(t.bridge_volume);
    f(t.rupture_gap), f(t.f_cap_contact), f(t.bridge_slot), f(t.f_cap), f(t.load), f(t.csr_offset);
    f(t.csr_contact), f(t.cross_pair), f(t.cross_image);
}

/// Refuses a state whose arrays disagree with each other (sizes, sphere and pair indices, the
/// CSR index): a checkpoint damaged before its checksum was computed, or edited by hand. The
/// steps index every one of them unchecked, so such a state would read out of bounds.
void check_consistent(const Simulation& sim, const std::string& what) {
    auto bad = [&](const std::string& why) {
        return InputError("--resume", what + ": damaged checkpoint (" + why + ")");
    };
    const ParticleStore& p = sim.particles;
    const std::size_t n = p.size();
    for (std::size_t size : {p.v.size(), p.w.size(), p.f.size(), p.torque.size(), p.radius.size(),
                             p.mass.size(), p.inv_mass.size(), p.inv_inertia.size()})
        if (size != n) throw bad("particle arrays of different sizes");
    if (!sim.mass_scale.empty() && sim.mass_scale.size() != n)
        throw bad("mass scaling of another sphere count");
    const ContactTable& t = sim.pairs;
    const std::size_t m = t.size();
    for (std::size_t size : {t.j.size(), t.normal.size(), t.gap.size(), t.shear.size(),
                             t.rolling.empty() ? m : t.rolling.size(), t.bridge.size(),
                             t.bridge_volume.size(), t.rupture_gap.size(), t.f_cap_contact.size(),
                             t.bridge_slot.size(), t.f_cap.size(), t.load.size()})
        if (size != m) throw bad("pair arrays of different sizes");
    for (std::size_t c = 0; c < m; ++c)
        if (!(t.i[c] < t.j[c] && t.j[c] < n)) throw bad(fmt::format("pair {}'s spheres", c));
    // No index at all before the first neighbour build (a run stopped before its first step).
    const bool no_index = t.csr_offset.empty() && t.csr_contact.empty() && m == 0;
    if (!no_index &&
        (t.csr_offset.size() != n + 1 || t.csr_offset.front() != 0 ||
         t.csr_offset.back() != t.csr_contact.size() || t.csr_contact.size() != 2 * m ||
         !std::is_sorted(t.csr_offset.begin(), t.csr_offset.end())))
        throw bad("pair index of each sphere");
    for (std::uint32_t entry : t.csr_contact)
        if (ContactTable::csr_pair(entry) >= m) throw bad("pair index of each sphere");
    if (t.cross_image.size() != t.cross_pair.size() ||
        !std::is_sorted(t.cross_pair.begin(), t.cross_pair.end()) ||
        (!t.cross_pair.empty() && t.cross_pair.back() >= m) ||
        (!t.cross_pair.empty() && !sim.walls.periodic()))
        throw bad("pairs across the periodic boundary");
    const WallContacts& w = sim.wall_contacts;
    if (w.wall.size() != w.size() || w.force.size() != w.size() || w.overlap.size() != w.size() ||
        w.rolling.size() != w.size() || w.bridge.size() != w.size() || w.f_cap.size() != w.size())
        throw bad("wall contact arrays of different sizes");
    for (std::size_t k = 0; k < w.size(); ++k)
        if (w.sphere[k] >= n || w.wall[k] >= WallSet::count ||
            (k > 0 && w.sphere[k] < w.sphere[k - 1]))
            throw bad(fmt::format("wall contact {}", k));
}

} // namespace

std::uint64_t state_hash(const Simulation& sim) {
    const auto& p = sim.particles;
    std::uint64_t h = fnv1a64(p.x.data(), p.x.size() * sizeof(Vec3));
    h = fnv1a64(p.v.data(), p.v.size() * sizeof(Vec3), h);
    h = fnv1a64(p.w.data(), p.w.size() * sizeof(Vec3), h);
    h = fnv1a64(p.radius.data(), p.radius.size() * sizeof(double), h);
    h = fnv1a64(sim.walls.position.data(), sizeof(sim.walls.position), h);
    return fnv1a64(&sim.step, sizeof sim.step, h);
}

void save_run_state(ArchiveWriter& a, const Simulation& sim_c, const Protocol& protocol,
                    const ProtocolCursor& cursor) {
    // The for_* helpers take non-const references so that save and load share one list.
    auto& sim = const_cast<Simulation&>(sim_c);
    sim.pairs.require_loads();
    auto put = [&](auto& v) { a.put_vector(v); };
    a.put<std::uint32_t>(tag_particles);
    for_particle_arrays(sim.particles, put);
    a.put(sim.particles.density);
    a.put_vector(sim.mass_scale);
    a.put<std::uint32_t>(tag_walls);
    a.put(sim.walls);
    a.put<std::uint32_t>(tag_pairs);
    for_pair_arrays(sim.pairs, put);
    a.put(sim.pairs.generation);
    a.put_vector(sim.wall_contacts.sphere);
    a.put_vector(sim.wall_contacts.wall);
    a.put_vector(sim.wall_contacts.force);
    a.put_vector(sim.wall_contacts.overlap);
    a.put_vector(sim.wall_contacts.rolling);
    a.put_vector(sim.wall_contacts.bridge);
    a.put_vector(sim.wall_contacts.f_cap);
    sim.neighbors.save(a);
    a.put(sim.contact->params());
    a.put(sim.servo);
    a.put(sim.damping);
    a.put(sim.dt);
    a.put(sim.time);
    a.put(sim.step);
    a.put<std::uint8_t>(sim.track_energy);
    a.put(sim.energy);
    a.put<std::uint32_t>(tag_stages);
    a.put<std::uint64_t>(cursor.stage);
    a.put<std::uint8_t>(cursor.begun);
    a.put(cursor.first_step);
    a.put(cursor.stats);
    a.put<std::uint64_t>(protocol.stages().size());
    for (const auto& s : protocol.stages()) {
        a.put_string(s->name());
        s->save(a);
    }
    a.put<std::uint32_t>(tag_passes);
    a.put<std::uint64_t>(sim.extra_passes.size());
    for (const auto& pass : sim.extra_passes) {
        a.put_string(pass->name());
        pass->save(a);
    }
}

void load_run_state(ArchiveReader& a, Simulation& sim, Protocol& protocol, ProtocolCursor& cursor) {
    auto get = [&](auto& v) { a.get_vector(v); };
    a.expect(tag_particles, "particles");
    const std::size_t n_before = sim.particles.size();
    for_particle_arrays(sim.particles, get);
    if (sim.particles.size() != n_before)
        throw InputError("--resume", fmt::format("{}: the checkpoint holds {} spheres, the "
                                                 "scenario {}: not the same run",
                                                 a.what(), sim.particles.size(), n_before));
    a.get(sim.particles.density);
    a.get_vector(sim.mass_scale);
    a.expect(tag_walls, "walls");
    a.get(sim.walls);
    a.expect(tag_pairs, "pairs");
    for_pair_arrays(sim.pairs, get);
    sim.pairs.loads_current = true; // saved by save_run_state, which requires them current
    a.get(sim.pairs.generation);
    a.get_vector(sim.wall_contacts.sphere);
    a.get_vector(sim.wall_contacts.wall);
    a.get_vector(sim.wall_contacts.force);
    a.get_vector(sim.wall_contacts.overlap);
    a.get_vector(sim.wall_contacts.rolling);
    a.get_vector(sim.wall_contacts.bridge);
    a.get_vector(sim.wall_contacts.f_cap);
    check_consistent(sim, a.what());
    sim.pairs.index_pair_ranges();
    sim.neighbors.load(a);
    {
        // The pass was built from the checkpoint's scenario: parameters that ask for another
        // kind of pass (dashpots, rolling) or lie outside their ranges are a damaged file.
        const ContactParams params = a.get<ContactParams>();
        const ContactParams& built = sim.contact->params();
        const bool finite = std::isfinite(params.young_modulus) && params.young_modulus > 0.0 &&
                            std::isfinite(params.restitution) && params.restitution <= 1.0 &&
                            std::isfinite(params.rolling_friction) &&
                            std::isfinite(params.poisson_ratio) && params.poisson_ratio <= 0.5;
        if (!finite || params.dashpots() != built.dashpots() ||
            params.rolling() != built.rolling() || (params.dashpots() && params.restitution < 1e-3))
            throw InputError("--resume", a.what() + ": damaged checkpoint (contact parameters do "
                                                    "not match its scenario)");
        sim.contact->configure(params);
    }
    a.get(sim.servo);
    a.get(sim.damping);
    a.get(sim.dt);
    a.get(sim.time);
    a.get(sim.step);
    sim.track_energy = a.get<std::uint8_t>() != 0;
    a.get(sim.energy);
    a.expect(tag_stages, "stages");
    cursor.stage = a.get<std::uint64_t>();
    cursor.begun = a.get<std::uint8_t>() != 0;
    a.get(cursor.first_step);
    a.get(cursor.stats);
    const auto n_stages = a.get<std::uint64_t>();
    if (n_stages != protocol.stages().size() || cursor.stage > n_stages)
        throw InputError("--resume", fmt::format("{}: the checkpoint's protocol has {} stages, "
                                                 "the scenario's {}: not the same run",
                                                 a.what(), n_stages, protocol.stages().size()));
    sim.extra_passes.clear();
    for (std::size_t k = 0; k < n_stages; ++k) {
        Stage& s = *protocol.stages()[k];
        const std::string name = a.get_string();
        if (name != s.name())
            throw InputError("--resume", fmt::format("{}: stage {} is '{}' in the checkpoint, "
                                                     "'{}' in the scenario: not the same run",
                                                     a.what(), k, name, s.name()));
        const bool begun = k < cursor.stage || (k == cursor.stage && cursor.begun);
        s.load(a, sim, begun);
    }
    a.expect(tag_passes, "passes");
    const auto n_passes = a.get<std::uint64_t>();
    if (n_passes != sim.extra_passes.size())
        throw InputError("--resume", fmt::format("{}: {} force passes in the checkpoint, {} "
                                                 "rebuilt from the scenario",
                                                 a.what(), n_passes, sim.extra_passes.size()));
    for (auto& pass : sim.extra_passes) {
        const std::string name = a.get_string();
        if (name != pass->name())
            throw InputError("--resume", a.what() + ": pass '" + name + "' does not match");
        pass->load(a);
    }
}

} // namespace pendular::io
