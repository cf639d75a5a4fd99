#include "neighbor/neighbor_list.hpp"

#include "neighbor/periodic_pairs.hpp"

#include <fmt/format.h>
#include <stdexcept>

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
    a.put(h_build_);
    a.put(cut_build_);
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
    a.get(h_build_);
    a.get(cut_build_);
}

bool NeighborList::must_rebuild(const ParticleStore& p, const WallSet& walls) const {
    if (!valid_ || x_build_.size() != p.size()) return true;
    if (walls.periodic()) {
        affine_ = walls.cell_matrix() * h_build_.inverse();
        for (int a = 0; a < 3; ++a) origin_[a] = walls.position[2 * a];
        half_allowance_ = 0.5 * (skin_ - (affine_ - Mat3::Identity()).norm() * cut_build_);
        return !(half_allowance_ > 0.0);
    }
    const double half = 0.5 * skin_;
    for (int k = 0; k < WallSet::count; ++k)
        if (std::abs(walls.position[k] - wall_build_[k]) > half) return true;
    return false;
}

std::size_t NeighborList::count_beyond(const ParticleStore& p, std::size_t first,
                                       std::size_t last) const {
    // Counts the spheres beyond the limit (an integer sum, which vectorises; a max does not
    // without -ffinite-math-only); raw pointers for the same reason.
    if (h_build_(0, 0) != 0.0) { // periodic
        const Vec3 o_build(wall_build_[0], wall_build_[2], wall_build_[4]);
        std::size_t beyond = 0;
        for (std::size_t i = first; i < last; ++i) {
            const Vec3 affine = origin_ + affine_ * (x_build_[i] - o_build);
            const double moved =
                (p.x[i] - affine).norm() + std::max(0.0, p.radius[i] - r_build_[i]);
            beyond += moved > half_allowance_ ? 1 : 0;
        }
        return beyond;
    }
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
    if (walls.periodic()) {
        periodic_candidates(p, walls, extra);
    } else {
        grid_.build(p.x, 2.0 * r_max + extra);
        grid_.pairs_within(p.x, p.radius, extra, scratch_i_, scratch_j_);
        h_build_.setZero();
    }
    if (free_range() < range_) drop_free_pairs(p, walls, table);
    table.merge_pairs(scratch_i_, scratch_j_, p.size());
    table.cross_pair.clear();
    table.cross_image.clear();
    if (walls.periodic()) {
        for (std::size_t c = 0; c < scratch_image_.size(); ++c)
            if (scratch_image_[c] != std::array<std::int32_t, 3>{0, 0, 0}) {
                table.cross_pair.push_back(static_cast<std::uint32_t>(c));
                table.cross_image.push_back(scratch_image_[c]);
            }
    }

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
    for (std::size_t i = 0; i < (walls.periodic() ? 0 : p.size()); ++i) {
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

void NeighborList::periodic_candidates(const ParticleStore& p, const WallSet& walls, double extra) {
    const double r_max = p.size() ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
    const double cut = 2.0 * r_max + extra;
    const Vec3 widths = walls.cell_widths();
    for (int a = 0; a < 3; ++a)
        if (!(widths[a] > 2.0 * cut))
            throw std::runtime_error(fmt::format(
                "periodic cell: its width across {} ({:.4g} m) must stay larger than twice the "
                "largest centre-to-centre interaction range (2 x {:.4g} m: the largest sphere's "
                "diameter, the rupture distance of the bridges and the Verlet skin): use more "
                "spheres, a smaller numerics.verlet_skin or less shear",
                "xyz"[a], widths[a], cut));
    const Mat3 h = walls.cell_matrix();
    const Vec3 origin(walls.position[0], walls.position[2], walls.position[4]);
    periodic_pairs_within(p.x, p.radius, extra, h, origin, scratch_i_, scratch_j_, scratch_cross_,
                          cross_image_);
    scratch_image_.assign(scratch_i_.size(), {0, 0, 0});
    for (std::size_t k = 0; k < scratch_cross_.size(); ++k)
        scratch_image_[scratch_cross_[k]] = cross_image_[k];
    h_build_ = h;
    cut_build_ = cut;
}

void NeighborList::drop_free_pairs(const ParticleStore& p, const WallSet& walls,
                                   const ContactTable& table) {
    // Both lists sorted by (i, j): a two-pointer walk finds each candidate's old bridge flag.
    const double free_limit = free_range() + skin_;
    const bool periodic = walls.periodic();
    const Mat3 h = periodic ? walls.cell_matrix() : Mat3::Zero();
    const std::size_t n_old = table.size();
    std::size_t kept = 0, o = 0;
    for (std::size_t c = 0; c < scratch_i_.size(); ++c) {
        const std::uint32_t i = scratch_i_[c], j = scratch_j_[c];
        const std::uint64_t key = (std::uint64_t(i) << 32) | j;
        while (o < n_old && ((std::uint64_t(table.i[o]) << 32) | table.j[o]) < key) ++o;
        const bool bridged = o < n_old && table.i[o] == i && table.j[o] == j && table.bridge[o];
        Vec3 d = p.x[j] - p.x[i];
        if (periodic) {
            const auto& n = scratch_image_[c];
            d += h * Vec3(n[0], n[1], n[2]);
        }
        const double gap = d.norm() - p.radius[i] - p.radius[j];
        if (bridged || gap < free_limit) {
            scratch_i_[kept] = i;
            scratch_j_[kept] = j;
            if (periodic) scratch_image_[kept] = scratch_image_[c];
            ++kept;
        }
    }
    scratch_i_.resize(kept);
    scratch_j_.resize(kept);
    if (periodic) scratch_image_.resize(kept);
}

bool NeighborList::update(const ParticleStore& p, const WallSet& walls, ContactTable& table,
                          WallContacts& wc) {
    if (!needs_rebuild(p, walls)) return false;
    rebuild(p, walls, table, wc);
    return true;
}

} // namespace pendular::neighbor
