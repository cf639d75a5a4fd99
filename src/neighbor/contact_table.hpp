#pragma once
/// ContactTable: one record per candidate pair (i < j), struct of arrays. Holds the geometry of
/// the current step, the history that must survive neighbour rebuilds (shear spring, bridge
/// state) and the per-interaction outputs (contact and capillary forces) that the gather pass
/// sums per sphere and the stress/fabric analyses read directly.
#include "core/math.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace pendular::neighbor {
using namespace pendular::core;

/// What a pair applies to its two spheres in the current step: the sum of every pass's force
/// on j (on i it is the opposite) and what the torques derive from. One aligned cache line per
/// pair: the gather reads nothing else.
struct alignas(64) PairLoad {
    Vec3 force = Vec3::Zero();     ///< total force on j (N)
    Vec3 n_cross_f = Vec3::Zero(); ///< normal x contact force (N): the torque on a sphere is
                                   ///< -arm * n_cross_f, arm = radius - half_overlap
    double half_overlap = 0.0;     ///< half the overlap (m); 0 when the pair does not touch
    double unused = 0.0;           ///< pads the record to 64 bytes (never written: checkpoints
                                   ///< hold no uninitialised bytes)
};

/// Per-pair state. Index c addresses the same pair in every array.
struct ContactTable {
    // --- pair
    std::vector<std::uint32_t> i; ///< first sphere (i < j)
    std::vector<std::uint32_t> j; ///< second sphere
    // --- geometry of the current step (GeometryPass)
    std::vector<Vec3> normal; ///< unit normal from i to j
    std::vector<double> gap;  ///< surface gap (m); negative = overlap
    // --- history (merged across rebuilds)
    std::vector<Vec3> shear; ///< elastic shear force on j (N), in the contact plane
    /// Rolling-resistance moment on j (N m; on i the opposite): one per pair once a contact
    /// law with rolling resistance has run (track_rolling), empty otherwise (24 bytes a pair
    /// that no other law reads).
    std::vector<Vec3> rolling;
    std::vector<std::uint8_t> bridge;       ///< 1 while a liquid bridge joins the pair
    std::vector<double> bridge_volume;      ///< liquid volume of the bridge (m^3)
    std::vector<double> rupture_gap;        ///< gap at which the bridge breaks (m)
    std::vector<double> f_cap_contact;      ///< the bridge's force at contact and overlap (N)
    std::vector<std::uint32_t> bridge_slot; ///< index of the bridge's law state in its pass
    // --- outputs of the current step
    std::vector<double> f_cap;  ///< capillary attraction (N, >= 0); force on j is -f_cap*normal
    std::vector<PairLoad> load; ///< resultant of all passes on the pair's spheres
    // --- periodic cell: the pairs that reach across the boundary (sorted), and their images
    /// Pairs whose j is an image of a sphere: x_j + H n - x_i is the branch vector, n the
    /// pair's image (set at each rebuild; empty without a periodic cell).
    std::vector<std::uint32_t> cross_pair;
    std::vector<std::array<std::int32_t, 3>> cross_image;
    /// The cell's matrix H and its rate dH/dt for the current step (set before the passes):
    /// a crossing pair's image is shifted by H n and moves at dH/dt n.
    Mat3 cell_h = Mat3::Zero(), cell_h_rate = Mat3::Zero();
    /// H n and dH/dt n of crossing pair k (index in cross_pair).
    Vec3 cross_shift(std::size_t k) const { return cell_h * image(k); }
    Vec3 cross_shift_rate(std::size_t k) const { return cell_h_rate * image(k); }
    Vec3 image(std::size_t k) const {
        return Vec3(cross_image[k][0], cross_image[k][1], cross_image[k][2]);
    }
    // --- per-sphere CSR index for the deterministic gather (rebuilt with the list)
    std::vector<std::uint32_t> csr_offset; ///< size n_spheres+1
    /// Pairs of each sphere, ascending: entry = 2 c + 1 if the sphere is the pair's j, 2 c if i.
    std::vector<std::uint32_t> csr_contact;
    /// Lowest and highest pair index of each sphere (from the CSR; first > last: no pair). A
    /// pass that sums forces per sphere itself uses them to find the spheres whose pairs all
    /// fall in one thread's range.
    std::vector<std::uint32_t> first_pair, last_pair;
    /// Incremented whenever first_pair / last_pair are recomputed: a pass that caches what it
    /// derived from them (the contact pass's sphere owners) knows when to derive it again.
    std::uint64_t index_version = 0;
    /// Pair index of a CSR entry.
    static std::uint32_t csr_pair(std::uint32_t entry) { return entry >> 1; }
    /// True if the sphere of a CSR entry is the pair's j.
    static bool csr_is_j(std::uint32_t entry) { return entry & 1u; }

    /// False after a step whose contact pass summed the sphere forces itself without storing
    /// the pairs' loads (Simulation::update_diagnostics() stores them again).
    bool loads_current = true;
    /// True when the contact law applies rolling moments (`rolling`): the gather adds them.
    bool rolling_moments = false;
    /// Throws std::logic_error if the loads are stale (an analysis read them too early).
    void require_loads() const;
    /// Contact force on j (N), without the capillary part (on i it is the opposite).
    Vec3 contact_force(std::size_t c) const {
        if (!loads_current) require_loads();
        return load[c].force + f_cap[c] * normal[c];
    }
    /// Branch vector x_j - x_i (m), from the gap and the radii.
    Vec3 branch(std::size_t c, const std::vector<double>& radius) const {
        return (gap[c] + radius[i[c]] + radius[j[c]]) * normal[c];
    }
    /// Incremented by every merge_pairs: passes that keep per-pair state elsewhere (the
    /// capillary law states) re-sort it into pair order when this changes.
    std::uint64_t generation = 0;

    /// Number of pairs.
    std::size_t size() const { return i.size(); }
    /// Index in cross_pair of the first crossing pair at or after pair c.
    std::size_t first_crossing(std::size_t c) const;
    /// Gives every pair a rolling moment (zero for the pairs that had none): a contact law
    /// with rolling resistance calls it before it reads them.
    void track_rolling() {
        if (rolling.size() != size()) rolling.resize(size(), Vec3::Zero());
    }
    /// Resizes every per-pair array (new entries zeroed; `rolling` only when tracked).
    void resize(std::size_t n);
    /// Rebuilds the CSR index for `n_spheres` spheres (and first_pair / last_pair).
    void build_csr(std::size_t n_spheres);
    /// Recomputes first_pair / last_pair from the CSR (after reading a checkpoint).
    void index_pair_ranges();
    /// Replaces the pair list with `pairs` (sorted by (i, j)), carrying over the history of pairs
    /// present in both lists (merge on (i, j)); pairs that left the list lose their history.
    void merge_pairs(const std::vector<std::uint32_t>& new_i,
                     const std::vector<std::uint32_t>& new_j, std::size_t n_spheres);
    /// Approximate memory per pair (bytes).
    static constexpr std::size_t bytes_per_pair() {
        return 3 * sizeof(std::uint32_t) + 2 * sizeof(Vec3) + sizeof(PairLoad) +
               5 * sizeof(double) + 1 + 2 * 4;
    }

private:
    /// Scratch of merge_pairs (kept between rebuilds: no allocation once the sizes settle).
    std::vector<std::uint32_t> merge_from_;
    std::vector<Vec3> scratch_vec3_;
    std::vector<double> scratch_real_;
    std::vector<std::uint8_t> scratch_byte_;
    std::vector<std::uint32_t> scratch_index_;
};

} // namespace pendular::neighbor
