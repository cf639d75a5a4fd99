#pragma once
/// ForcePass: the only virtual interface of a step, called once per pass, never per contact.
/// A pass reads the particle state and writes its own slots of the ContactTable.
#include "core/archive.hpp"
#include "core/particle_store.hpp"
#include "core/wall_set.hpp"
#include "neighbor/contact_table.hpp"
#include "neighbor/wall_contacts.hpp"

#include <string>

namespace pendular::contact {
using namespace pendular::core;
using namespace pendular::neighbor;

class SummedPairForces;

/// One force computation over all pairs (contact law, capillary law, ...).
class ForcePass {
public:
    virtual ~ForcePass() = default;
    /// Computes this pass's outputs for every pair of `table` for a step of `dt` (s).
    virtual void compute(const ParticleStore& p, ContactTable& table, double dt) = 0;
    /// Largest gap (m) at which this pass acts on a pair (sets the neighbour cutoff).
    virtual double range(const ParticleStore&) const { return 0.0; }
    /// Largest gap (m) at which it acts on a pair that no liquid bridge joins (the neighbour
    /// list leaves out farther pairs without a bridge); default: range().
    virtual double free_range(const ParticleStore& p) const { return range(p); }
    /// Largest sphere-wall gap (m) at which it acts on a sphere (sets the wall candidates).
    virtual double wall_range(const ParticleStore&) const { return 0.0; }
    /// Its sphere-wall forces for the step: writes wall_contacts.f_cap (attractive, N), which
    /// the wall contact step adds (after wall_contacts.size_outputs()); default: none.
    virtual void compute_walls(const ParticleStore&, const WallSet&, WallContacts&) {}
    /// Its pair forces in the form the contact pass adds up itself (contact_force_pass.hpp),
    /// when it can give them so for the next step; null: it runs compute() after the contact
    /// pass and the loads are gathered.
    virtual SummedPairForces* summed_forces() { return nullptr; }
    /// Adds its forces of the last step to the pairs' loads, after the contact pass stored
    /// its own on demand (a step that summed them in the contact pass stored none).
    virtual void add_to_loads(ContactTable&) const {}
    /// Refreshes outputs that the step does not need but analyses read (e.g. bridge volumes).
    virtual void update_diagnostics(const ParticleStore&, ContactTable&) {}
    /// Name for logs and errors.
    virtual std::string name() const = 0;
    /// Writes the pass's own state that affects later steps (checkpoints); default: none.
    virtual void save(ArchiveWriter&) const {}
    /// Reads what save() wrote.
    virtual void load(ArchiveReader&) {}
};

} // namespace pendular::contact
