#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace pendular::neighbor {

void NeighborList::save(ArchiveWriter& a) const {
    a.put(skin_);
    a.put(range_);
    a.put(free_range_);
    a.put(wall_range_);
    a.put<std::uint8_t>(valid_);
    a.put(rebuilds_);
    a.put_vector(x_build_);
    a.put_vector(r_build_);
    a.put(wall_build_);
}

void NeighborList::load(ArchiveReader& a) {
    a.get(skin_);
    a.get(range_);
    a.get(free_range_);
    a.get(wall_range_);
    valid_ = a.get<std::uint8_t>() != 0;
    a.get(rebuilds_);
    a.get_vector(x_build_);
    a.get_vector(r_build_);
    a.get(wall_build_);
}

bool NeighborList::must_rebuild(const ParticleStore& p, const WallSet& walls) const {
    if (!valid_ || x_build_.size() != p.size()) return true;
    const double half = 0.5 * skin_;
    for (int k = 0; k < WallSet::count; ++k)
        if (std::abs(walls.position[k] - wall_build_[k]) > half) return true;
    return false;
}

std::size_t NeighborList::count_beyond(const ParticleStore& p, std::size_t first,
                                       std::size_t last) const {
    // Counts the spheres beyond the limit (an integer sum, which vectorises; a max does not
    // without -ffinite-math-only); raw pointers for the same reason.
    const double half = 0.5 * skin_;
    const double* __restrict x = p.x.data()->data();
    const double* __restrict x0 = x_build_.data()->data();
    const double* __restrict r = p.radius.data();
    const double* __restrict r0 = r_build_.data();
    std::size_t beyond = 0;
    for (std::size_t i = first; i < last; ++i) {
        const double dx = x[3 * i] - x0[3 * i], dy = x[3 * i + 1] - x0[3 * i + 1],
                     dz = x[3 * i + 2] - x0[3 * i + 2];
        const double moved = std::sqrt(dx * dx + dy * dy + dz * dz) + std::max(0.0, r[i] - r0[i]);
        beyond += moved > half ? 1 : 0;
    }
    return beyond;
}

bool NeighborList::needs_rebuild(const ParticleStore& p, const WallSet& walls) const {
    if (must_rebuild(p, walls)) return true;
    const std::size_t n = p.size();
    std::size_t beyond = 0;
#pragma omp parallel reduction(+ : beyond)
    {
        const std::size_t t = std::size_t(omp_get_thread_num());
        const std::size_t nt = std::size_t(omp_get_num_threads());
        beyond += count_beyond(p, n * t / nt, n * (t + 1) / nt);
    }
    return beyond > 0;
}

void NeighborList::rebuild(const ParticleStore& p, const WallSet& walls, ContactTable& table,
                           WallContacts& wc) {
    const double r_max = p.size() ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
    const double extra = range_ + skin_;
    grid_.build(p.x, 2.0 * r_max + extra);
    grid_.pairs_within(p.x, p.radius, extra, scratch_i_, scratch_j_);
    if (free_range() < range_) drop_free_pairs(p, table);
    table.merge_pairs(scratch_i_, scratch_j_, p.size());

    // Sphere-wall candidates: within the wall range (menisci) plus the skin of the wall plane.
    // The candidates that stay keep their rolling moment and meniscus (both lists sorted by
    // sphere, wall).
    old_sphere_.swap(wc.sphere);
    old_wall_.swap(wc.wall);
    old_rolling_.swap(wc.rolling);
    old_bridge_.swap(wc.bridge);
    if (old_rolling_.size() != old_sphere_.size())
        old_rolling_.assign(old_sphere_.size(), Vec3::Zero());
    if (old_bridge_.size() != old_sphere_.size()) old_bridge_.assign(old_sphere_.size(), 0);
    wc.sphere.clear();
    wc.wall.clear();
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (int k = 0; k < WallSet::count; ++k) {
            const int a = WallSet::axis_of(k);
            const double g =
                WallSet::inward_sign(k) * (p.x[i][a] - walls.position[k]) - p.radius[i];
            if (g < wall_range_ + skin_) {
                wc.sphere.push_back(static_cast<std::uint32_t>(i));
                wc.wall.push_back(static_cast<std::uint8_t>(k));
            }
        }
    }
    wc.force.assign(wc.sphere.size(), 0.0);
    wc.overlap.assign(wc.sphere.size(), 0.0);
    wc.rolling.assign(wc.sphere.size(), Vec3::Zero());
    wc.bridge.assign(wc.sphere.size(), 0);
    wc.f_cap.assign(wc.sphere.size(), 0.0);
    for (std::size_t c = 0, o = 0; c < wc.sphere.size(); ++c) {
        const auto key = [](std::uint32_t s, std::uint8_t w) { return std::uint64_t(s) * 8 + w; };
        const std::uint64_t k = key(wc.sphere[c], wc.wall[c]);
        while (o < old_sphere_.size() && key(old_sphere_[o], old_wall_[o]) < k) ++o;
        if (o < old_sphere_.size() && key(old_sphere_[o], old_wall_[o]) == k) {
            wc.rolling[c] = old_rolling_[o];
            wc.bridge[c] = old_bridge_[o];
        }
    }

    x_build_ = p.x;
    r_build_ = p.radius;
    wall_build_ = walls.position;
    valid_ = true;
    ++rebuilds_;
}

void NeighborList::drop_free_pairs(const ParticleStore& p, const ContactTable& table) {
    // Both lists sorted by (i, j): a two-pointer walk finds each candidate's old bridge flag.
    const double free_limit = free_range() + skin_;
    const std::size_t n_old = table.size();
    std::size_t kept = 0, o = 0;
    for (std::size_t c = 0; c < scratch_i_.size(); ++c) {
        const std::uint32_t i = scratch_i_[c], j = scratch_j_[c];
        const std::uint64_t key = (std::uint64_t(i) << 32) | j;
        while (o < n_old && ((std::uint64_t(table.i[o]) << 32) | table.j[o]) < key) ++o;
        const bool bridged = o < n_old && table.i[o] == i && table.j[o] == j && table.bridge[o];
        const double gap = (p.x[j] - p.x[i]).norm() - p.radius[i] - p.radius[j];
        if (bridged || gap < free_limit) {
            scratch_i_[kept] = i;
            scratch_j_[kept] = j;
            ++kept;
        }
    }
    scratch_i_.resize(kept);
    scratch_j_.resize(kept);
}

bool NeighborList::update(const ParticleStore& p, const WallSet& walls, ContactTable& table,
                          WallContacts& wc) {
    if (!needs_rebuild(p, walls)) return false;
    rebuild(p, walls, table, wc);
    return true;
}

} // namespace pendular::neighbor
