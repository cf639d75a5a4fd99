#pragma once
/// Deterministic gather: each sphere sums the forces of its pairs in a fixed (CSR) order, so the
/// result is bitwise identical for any thread count.
#include "core/particle_store.hpp"
#include "core/thread_balance.hpp"
#include "neighbor/contact_table.hpp"

namespace pendular::contact {
using namespace pendular::core;
using namespace pendular::neighbor;

/// Sets p.f and p.torque to the sum of the contact and capillary forces of every pair;
/// `balance` sizes the threads' sphere ranges (it does not change the result).
void gather_pair_forces(ParticleStore& p, const ContactTable& t, ThreadBalance& balance);

} // namespace pendular::contact
