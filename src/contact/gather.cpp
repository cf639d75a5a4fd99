#include "contact/gather.hpp"

namespace pendular::contact {

namespace {
/// The gather with or without the rolling moments, chosen once: a flag read per CSR entry
/// (it could alias the stores) cost the wet step half its time again.
template <bool rolling>
void gather(ParticleStore& p, const ContactTable& t, std::size_t first, std::size_t last) {
    for (std::size_t s = first; s < last; ++s) {
        Vec3 f = Vec3::Zero();
        Vec3 tq = Vec3::Zero();
        for (std::uint32_t k = t.csr_offset[s]; k < t.csr_offset[s + 1]; ++k) {
            const std::uint32_t e = t.csr_contact[k];
            const std::uint32_t c = ContactTable::csr_pair(e);
            const PairLoad& l = t.load[c];
            // Force on j, its opposite on i; a sign computed, not selected (GCC turned the
            // select into a branch, which mispredicts every other entry: which side a sphere
            // is on changes at random, and each miss also stalls the loads of the next ones).
            const double sign = double(2 * int(e & 1u) - 1);
            f += sign * l.force;
            // Torque of the contact force about the centre: arm along the normal to the
            // contact point, radius minus half the overlap.
            tq -= (p.radius[s] - l.half_overlap) * l.n_cross_f;
            // A rolling-resistance moment on j, its opposite on i (a pair that does not
            // touch carries none).
            if constexpr (rolling)
                if (l.half_overlap > 0.0) tq += sign * t.rolling[c];
        }
        p.f[s] = f;
        p.torque[s] = tq;
    }
}
} // namespace

void gather_pair_forces(ParticleStore& p, const ContactTable& t, ThreadBalance& balance) {
    const bool rolling = t.rolling_moments;
    balanced_for(balance, p.size(), [&](std::size_t first, std::size_t last) {
        if (rolling)
            gather<true>(p, t, first, last);
        else
            gather<false>(p, t, first, last);
    });
}

} // namespace pendular::contact
