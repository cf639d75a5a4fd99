#include "neighbor/contact_table.hpp"

namespace pendular {

void ContactTable::resize(std::size_t n) {
    i.resize(n);
    j.resize(n);
    normal.resize(n, Vec3::Zero());
    gap.resize(n, 0.0);
    shear.resize(n, Vec3::Zero());
    bridge.resize(n, 0);
    bridge_volume.resize(n, 0.0);
    rupture_gap.resize(n, 0.0);
    f_cap_contact.resize(n, 0.0);
    bridge_slot.resize(n, 0);
    f_cap.resize(n, 0.0);
    load.resize(n);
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
}

void ContactTable::merge_pairs(const std::vector<std::uint32_t>& new_i,
                               const std::vector<std::uint32_t>& new_j, std::size_t n_spheres) {
    ContactTable next;
    next.resize(new_i.size());
    next.i = new_i;
    next.j = new_j;
    // Both lists are sorted by (i, j): a two-pointer walk finds the surviving pairs.
    std::size_t o = 0;
    const std::size_t n_old = size();
    for (std::size_t c = 0; c < next.size(); ++c) {
        const std::uint64_t key = (std::uint64_t(new_i[c]) << 32) | new_j[c];
        while (o < n_old && ((std::uint64_t(i[o]) << 32) | j[o]) < key) ++o;
        if (o < n_old && ((std::uint64_t(i[o]) << 32) | j[o]) == key) {
            next.normal[c] = normal[o];
            next.gap[c] = gap[o];
            next.shear[c] = shear[o];
            next.bridge[c] = bridge[o];
            next.bridge_volume[c] = bridge_volume[o];
            next.rupture_gap[c] = rupture_gap[o];
            next.f_cap_contact[c] = f_cap_contact[o];
            next.bridge_slot[c] = bridge_slot[o];
            next.f_cap[c] = f_cap[o];
        }
    }
    next.generation = generation + 1;
    *this = std::move(next);
    build_csr(n_spheres);
}

} // namespace pendular
