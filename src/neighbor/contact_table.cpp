#include "neighbor/contact_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace pendular::neighbor {

namespace {
constexpr std::uint32_t no_pair = 0xFFFFFFFFu;

/// Makes room for n elements with a sixteenth to spare: the pair count drifts up and down from
/// rebuild to rebuild, and an array that grew by one pair each time would be reallocated each
/// time (past glibc's 32 MB mmap threshold, 400 000 spheres here, every reallocation is a
/// fresh mapping whose pages fault in one by one: 0.4 s of a rebuild).
template <class T> void reserve_with_slack(std::vector<T>& v, std::size_t n) {
    if (v.capacity() < n) v.reserve(n + n / 16);
}

/// v[c] <- old v[from[c]] (or `zero` for a new pair), built in `scratch` and swapped in: the
/// old storage becomes the scratch of the next array of the same type, so that rebuilds reuse
/// memory instead of allocating (and page-faulting) a new table every time.
template <class T>
void remap(std::vector<T>& v, std::vector<T>& scratch, const std::vector<std::uint32_t>& from,
           const T& zero) {
    reserve_with_slack(scratch, from.size());
    scratch.resize(from.size());
    for (std::size_t c = 0; c < from.size(); ++c)
        scratch[c] = from[c] != no_pair ? v[from[c]] : zero;
    v.swap(scratch);
}
} // namespace

void ContactTable::resize(std::size_t n) {
    i.resize(n);
    j.resize(n);
    normal.resize(n, Vec3::Zero());
    gap.resize(n, 0.0);
    shear.resize(n, Vec3::Zero());
    if (!rolling.empty()) rolling.resize(n, Vec3::Zero());
    bridge.resize(n, 0);
    bridge_volume.resize(n, 0.0);
    rupture_gap.resize(n, 0.0);
    f_cap_contact.resize(n, 0.0);
    bridge_slot.resize(n, 0);
    f_cap.resize(n, 0.0);
    load.resize(n);
}

std::size_t ContactTable::first_crossing(std::size_t c) const {
    return std::size_t(std::lower_bound(cross_pair.begin(), cross_pair.end(), c) -
                       cross_pair.begin());
}

void ContactTable::build_csr(std::size_t n_spheres) {
    csr_offset.assign(n_spheres + 1, 0);
    for (std::size_t c = 0; c < size(); ++c) {
        ++csr_offset[i[c] + 1];
        ++csr_offset[j[c] + 1];
    }
    for (std::size_t s = 0; s < n_spheres; ++s) csr_offset[s + 1] += csr_offset[s];
    csr_contact.resize(csr_offset[n_spheres]);
    std::vector<std::uint32_t> fill(csr_offset.begin(), csr_offset.end() - 1);
    for (std::size_t c = 0; c < size(); ++c) {
        csr_contact[fill[i[c]]++] = static_cast<std::uint32_t>(2 * c);
        csr_contact[fill[j[c]]++] = static_cast<std::uint32_t>(2 * c + 1);
    }
    index_pair_ranges();
}

void ContactTable::index_pair_ranges() {
    const std::size_t n = csr_offset.empty() ? 0 : csr_offset.size() - 1;
    reserve_with_slack(first_pair, n);
    reserve_with_slack(last_pair, n);
    first_pair.resize(n);
    last_pair.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
        const std::uint32_t b = csr_offset[s], e = csr_offset[s + 1];
        // Entries are in ascending pair order.
        first_pair[s] = b < e ? csr_pair(csr_contact[b]) : 1;
        last_pair[s] = b < e ? csr_pair(csr_contact[e - 1]) : 0;
    }
    ++index_version;
}

void ContactTable::require_loads() const {
    if (!loads_current)
        throw std::logic_error("the pairs' loads are stale: call Simulation::update_diagnostics() "
                               "after a step before reading contact forces");
}

void ContactTable::merge_pairs(const std::vector<std::uint32_t>& new_i,
                               const std::vector<std::uint32_t>& new_j, std::size_t n_spheres) {
    // Both lists are sorted by (i, j): a two-pointer walk finds the surviving pairs.
    reserve_with_slack(merge_from_, new_i.size());
    merge_from_.resize(new_i.size());
    std::size_t o = 0;
    const std::size_t n_old = size();
    for (std::size_t c = 0; c < new_i.size(); ++c) {
        const std::uint64_t key = (std::uint64_t(new_i[c]) << 32) | new_j[c];
        while (o < n_old && ((std::uint64_t(i[o]) << 32) | j[o]) < key) ++o;
        const bool kept = o < n_old && ((std::uint64_t(i[o]) << 32) | j[o]) == key;
        merge_from_[c] = kept ? static_cast<std::uint32_t>(o) : no_pair;
    }
    remap(normal, scratch_vec3_, merge_from_, Vec3::Zero().eval());
    remap(shear, scratch_vec3_, merge_from_, Vec3::Zero().eval());
    if (!rolling.empty()) remap(rolling, scratch_vec3_, merge_from_, Vec3::Zero().eval());
    remap(gap, scratch_real_, merge_from_, 0.0);
    remap(bridge_volume, scratch_real_, merge_from_, 0.0);
    remap(rupture_gap, scratch_real_, merge_from_, 0.0);
    remap(f_cap_contact, scratch_real_, merge_from_, 0.0);
    remap(f_cap, scratch_real_, merge_from_, 0.0);
    remap(bridge, scratch_byte_, merge_from_, std::uint8_t{0});
    remap(bridge_slot, scratch_index_, merge_from_, std::uint32_t{0});
    reserve_with_slack(load, new_i.size());
    load.assign(new_i.size(), PairLoad{}); // outputs of the next step
    reserve_with_slack(i, new_i.size());
    reserve_with_slack(j, new_j.size());
    i = new_i;
    j = new_j;
    ++generation;
    build_csr(n_spheres);
}

} // namespace pendular::neighbor
