#pragma once
/// O(N^2) reference neighbour search: the oracle the cell grid is tested against.
#include "core/math.hpp"

#include <cstdint>
#include <vector>

namespace pendular::neighbor {
using namespace pendular::core;

/// All pairs (i < j, sorted) with centre distance below r_i + r_j + extra (m).
void brute_force_pairs(const std::vector<Vec3>& x, const std::vector<double>& radius, double extra,
                       std::vector<std::uint32_t>& out_i, std::vector<std::uint32_t>& out_j);

} // namespace pendular::neighbor
