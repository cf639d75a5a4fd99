#pragma once
/// ContactForcePass: the ForcePass of a contact law (always the first pass of a step).
#include "contact/contact_params.hpp"
#include "neighbor/force_pass.hpp"

namespace pendular {

/// A contact-force pass: also computes each pair's geometry (normal, gap) for later passes.
class ContactForcePass : public ForcePass {
public:
    /// Rebuilds the law from new parameters (e.g. the friction switch between stages).
    virtual void configure(const ContactParams& params) = 0;
    /// Parameters in use.
    virtual const ContactParams& params() const = 0;
    /// compute(), then each sphere's pair forces and torques summed into p.f and p.torque in
    /// the pass itself (the same sums as gather_pair_forces, to the bit), without storing the
    /// pairs' loads: for a step where no later pass adds to them. Leaves t.loads_current false.
    virtual void compute_summed(ParticleStore& p, ContactTable& t, double dt) = 0;
    /// Stores every pair's load as compute() would have, from the pair table that
    /// compute_summed() left (normal, gap, shear spring); sets t.loads_current.
    virtual void refresh_loads(const ParticleStore& p, ContactTable& t) const = 0;
};

} // namespace pendular
