#pragma once
/// Candidate pairs in a periodic cell: the spheres binned on a grid of the cell's reduced
/// coordinates (s = H^-1 (x - o), wrapped into [0, 1)), each grid cell at least the cutoff
/// wide across every axis, the 27 neighbouring grid cells visited across the boundary.
#include "core/math.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace pendular::neighbor {
using namespace pendular::core;

/// The pairs (i < j, sorted by (i, j)) whose centre distance across the cell's boundary is
/// below r_i + r_j + extra (m), for a cell x = origin + h s (h upper triangular, every
/// perpendicular width at least twice the largest such distance, so that a pair has one image
/// at most). Positions need not lie in the cell. cross_pair / cross_image: the pairs whose
/// branch vector is x_j + h n - x_i with an image n != 0 (sorted by pair).
void periodic_pairs_within(const std::vector<Vec3>& x, const std::vector<double>& radius,
                           double extra, const Mat3& h, const Vec3& origin,
                           std::vector<std::uint32_t>& out_i, std::vector<std::uint32_t>& out_j,
                           std::vector<std::uint32_t>& cross_pair,
                           std::vector<std::array<std::int32_t, 3>>& cross_image);

/// The same by testing every pair against the 27 images of the cell nearest to it (the tests'
/// oracle).
void periodic_pairs_brute_force(const std::vector<Vec3>& x, const std::vector<double>& radius,
                                double extra, const Mat3& h, const Vec3& origin,
                                std::vector<std::uint32_t>& out_i,
                                std::vector<std::uint32_t>& out_j,
                                std::vector<std::uint32_t>& cross_pair,
                                std::vector<std::array<std::int32_t, 3>>& cross_image);

} // namespace pendular::neighbor
