#pragma once
/// NeighborList: Verlet list with a skin over the cell grid. Rebuilt only when some sphere has
/// moved (plus grown) by more than half the skin, or a wall by more than half the skin, since
/// the last build; history in the ContactTable survives the rebuild (merge on (i, j)).
#include "core/archive.hpp"
#include "core/particle_store.hpp"
#include "core/wall_set.hpp"
#include "neighbor/cell_grid.hpp"
#include "neighbor/contact_table.hpp"
#include "neighbor/wall_contacts.hpp"

#include <algorithm>
#include <limits>

namespace pendular::neighbor {
using namespace pendular::core;

/// Verlet-list manager of the pair and sphere-wall candidate lists.
class NeighborList {
public:
    /// @param skin  Verlet skin (m)
    explicit NeighborList(double skin = 0.0) : skin_(skin) {}
    /// Sets the skin (m).
    void set_skin(double skin) { skin_ = skin; }
    double skin() const { return skin_; }
    /// Sets the interaction range beyond contact (m): the largest gap at which any pair
    /// interacts (the capillary rupture gap; 0 for dry contacts).
    void set_range(double range) { range_ = range; }
    double range() const { return range_; }
    /// Sets the range (m) for pairs without a bridge: the largest gap at which a pass acts on
    /// a pair that no bridge joins (0 when bridges form only at contact; the creation gap while
    /// wetting). Such pairs are listed within this range plus the skin, bridged ones within
    /// range() plus the skin: a pair farther than the skin cannot touch before the next
    /// rebuild, so the pairs left out carry no force. Default: range().
    void set_free_range(double range) { free_range_ = range; }
    double free_range() const { return std::min(free_range_, range_); }
    /// Largest sphere-wall gap (m) at which a force acts (sphere-wall menisci; 0 = contact):
    /// the wall candidates reach it plus the skin.
    void set_wall_range(double range) { wall_range_ = range; }
    double wall_range() const { return wall_range_; }
    /// True when the displacement criterion requires a rebuild: must_rebuild(), or some
    /// sphere beyond count_beyond()'s limit.
    bool needs_rebuild(const ParticleStore& p, const WallSet& walls) const;
    /// True when a rebuild is due whatever the spheres did: no valid lists, another number of
    /// spheres, or a wall moved by more than half the skin since the last build (serial, cheap).
    bool must_rebuild(const ParticleStore& p, const WallSet& walls) const;
    /// Number of spheres of [first, last) that moved plus grew by more than half the skin
    /// since the last build. Meaningful only when must_rebuild() is false; no parallel region
    /// of its own (each thread of the caller's region counts its range).
    std::size_t count_beyond(const ParticleStore& p, std::size_t first, std::size_t last) const;
    /// Rebuilds the candidate lists, merging the pair history.
    void rebuild(const ParticleStore& p, const WallSet& walls, ContactTable& table,
                 WallContacts& wall_contacts);
    /// Rebuilds if needed; returns true if it did.
    bool update(const ParticleStore& p, const WallSet& walls, ContactTable& table,
                WallContacts& wall_contacts);
    /// Number of rebuilds so far.
    long rebuilds() const { return rebuilds_; }
    /// Forces the next update() to rebuild (after a change of range, radii or positions).
    void invalidate() { valid_ = false; }
    /// Writes the build state (ranges, positions, radii and walls at the last build, validity,
    /// rebuild counter) so that a restarted run rebuilds at the same steps with the same lists.
    void save(ArchiveWriter& a) const;
    /// Reads what save() wrote.
    void load(ArchiveReader& a);

private:
    double skin_ = 0.0;
    double range_ = 0.0;
    double free_range_ = std::numeric_limits<double>::infinity();
    double wall_range_ = 0.0;
    bool valid_ = false;
    long rebuilds_ = 0;
    std::vector<Vec3> x_build_;
    std::vector<double> r_build_;
    std::array<double, 6> wall_build_{};
    // Periodic cell: the cell at the last build and the largest listed centre distance. Between
    // builds a sphere's displacement is measured from where the cell's affine deformation took
    // it (a crossing pair's image moves with the cell); the spheres' allowance is what the
    // deformation leaves of the skin over a listed pair.
    Mat3 h_build_ = Mat3::Zero();
    double cut_build_ = 0.0;
    mutable Mat3 affine_ = Mat3::Identity(); ///< H H_build^-1 (must_rebuild sets it)
    mutable Vec3 origin_ = Vec3::Zero();     ///< the cell's origin now
    mutable double half_allowance_ = 0.0;    ///< largest non-affine displacement (m)
    CellGrid grid_;
    std::vector<std::uint32_t> scratch_i_, scratch_j_;
    std::vector<std::uint32_t> scratch_cross_;
    std::vector<std::array<std::int32_t, 3>> scratch_image_, cross_image_;
    /// The periodic cell's candidate pairs into scratch_i_/j_ and their images (every pair's,
    /// in scratch_image_); throws if the cell is too thin for the range.
    void periodic_candidates(const ParticleStore& p, const WallSet& walls, double extra);
    /// Drops from scratch_i_/j_ (and scratch_image_ in a periodic cell) the pairs beyond
    /// free_range() + skin that no bridge joins in `table` (the list before the rebuild).
    void drop_free_pairs(const ParticleStore& p, const WallSet& walls, const ContactTable& table);
    // The previous sphere-wall candidates, while the new list takes over their history.
    std::vector<std::uint32_t> old_sphere_;
    std::vector<std::uint8_t> old_wall_;
    std::vector<Vec3> old_rolling_;
    std::vector<std::uint8_t> old_bridge_;
};

} // namespace pendular::neighbor
