#pragma once
/// CellGrid: uniform binning of sphere centres for O(N) candidate-pair search.
#include "core/math.hpp"

#include <cstdint>
#include <vector>

namespace pendular::neighbor {
using namespace pendular::core;

/// Spheres binned into cubic cells of side >= the largest interaction cutoff.
class CellGrid {
public:
    /// Bins `x` into cells of side at least `cell_size` (m) covering the points' bounding box.
    void build(const std::vector<Vec3>& x, double cell_size);
    /// Candidate pairs (i < j, sorted by (i, j)) whose centre distance is below
    /// r_i + r_j + extra (m). Not const: keeps the threads' lists between calls.
    void pairs_within(const std::vector<Vec3>& x, const std::vector<double>& radius, double extra,
                      std::vector<std::uint32_t>& out_i, std::vector<std::uint32_t>& out_j);
    /// Cell index of a point along each axis.
    Eigen::Vector3i cell_of(const Vec3& p) const;
    /// Number of cells along each axis.
    const Eigen::Vector3i& dims() const { return dims_; }

private:
    Vec3 origin_ = Vec3::Zero();
    double inv_size_ = 1.0;
    Eigen::Vector3i dims_{1, 1, 1};
    std::vector<std::uint32_t> cell_start_; ///< CSR offsets, size n_cells+1
    std::vector<std::uint32_t> cell_items_; ///< sphere indices, ascending within a cell
    /// Per-thread pair lists of pairs_within, kept so that their memory is reused (fresh
    /// memory for ~10 million pairs faults in page by page: a third of a large rebuild).
    std::vector<std::vector<std::uint32_t>> part_i_, part_j_, found_;
};

} // namespace pendular::neighbor
