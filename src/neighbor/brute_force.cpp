#include "neighbor/brute_force.hpp"

namespace pendular::neighbor {

void brute_force_pairs(const std::vector<Vec3>& x, const std::vector<double>& radius, double extra,
                       std::vector<std::uint32_t>& out_i, std::vector<std::uint32_t>& out_j) {
    out_i.clear();
    out_j.clear();
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = i + 1; j < x.size(); ++j) {
            const double cut = radius[i] + radius[j] + extra;
            if ((x[j] - x[i]).squaredNorm() < cut * cut) {
                out_i.push_back(static_cast<std::uint32_t>(i));
                out_j.push_back(static_cast<std::uint32_t>(j));
            }
        }
}

} // namespace pendular::neighbor
