#include "neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace pendular::neighbor {

Eigen::Vector3i CellGrid::cell_of(const Vec3& p) const {
    Eigen::Vector3i c;
    for (int a = 0; a < 3; ++a) {
        int k = static_cast<int>(std::floor((p[a] - origin_[a]) * inv_size_));
        c[a] = std::clamp(k, 0, dims_[a] - 1);
    }
    return c;
}

void CellGrid::build(const std::vector<Vec3>& x, double cell_size) {
    Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
    if (!x.empty()) {
        lo = hi = x[0];
        for (const auto& p : x) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    }
    origin_ = lo;
    // Cap the cell count (a few spheres per cell at least) to bound memory for sparse clouds.
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], cell_size});
    const double max_cells_per_axis = std::max(1.0, std::cbrt(double(x.size())) * 2.0 + 1.0);
    const double size = std::max(cell_size, extent / max_cells_per_axis);
    inv_size_ = 1.0 / size;
    for (int a = 0; a < 3; ++a)
        dims_[a] = std::max(1, static_cast<int>(std::floor((hi[a] - lo[a]) * inv_size_)) + 1);
    const std::size_t n_cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
    cell_start_.assign(n_cells + 1, 0);
    std::vector<std::uint32_t> cell(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto c = cell_of(x[i]);
        cell[i] =
            static_cast<std::uint32_t>((std::size_t(c[2]) * dims_[1] + c[1]) * dims_[0] + c[0]);
        ++cell_start_[cell[i] + 1];
    }
    for (std::size_t k = 0; k < n_cells; ++k) cell_start_[k + 1] += cell_start_[k];
    cell_items_.resize(x.size());
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < x.size(); ++i)
        cell_items_[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
}

void CellGrid::pairs_within(const std::vector<Vec3>& x, const std::vector<double>& radius,
                            double extra, std::vector<std::uint32_t>& out_i,
                            std::vector<std::uint32_t>& out_j) {
    out_i.clear();
    out_j.clear();
    const std::size_t n = x.size();
    if (n == 0) return;
    const double* __restrict xs = x.data()->data();
    const double* __restrict r = radius.data();
    const std::uint32_t* __restrict items = cell_items_.data();
    // Each thread lists the pairs of a contiguous range of spheres; the ranges are joined in
    // order, so the list is the same for any thread count.
    std::size_t team = 1;
#pragma omp parallel
    {
        const std::size_t t = std::size_t(omp_get_thread_num());
        const std::size_t nt = std::size_t(omp_get_num_threads());
#pragma omp single
        {
            team = nt;
            if (part_i_.size() < nt) {
                part_i_.resize(nt);
                part_j_.resize(nt);
                found_.resize(nt);
            }
        }
        std::vector<std::uint32_t>& oi = part_i_[t];
        std::vector<std::uint32_t>& oj = part_j_[t];
        std::vector<std::uint32_t>& found = found_[t];
        oi.clear();
        oj.clear();
        for (std::size_t i = n * t / nt; i < n * (t + 1) / nt; ++i) {
            const auto c = cell_of(x[i]);
            const double xi = xs[3 * i], yi = xs[3 * i + 1], zi = xs[3 * i + 2];
            const double ri = r[i] + extra;
            std::size_t m = 0;
            for (int dz = -1; dz <= 1; ++dz) {
                const int cz = c[2] + dz;
                if (cz < 0 || cz >= dims_[2]) continue;
                for (int dy = -1; dy <= 1; ++dy) {
                    const int cy = c[1] + dy;
                    if (cy < 0 || cy >= dims_[1]) continue;
                    // The three cells along x are contiguous in the item list.
                    const int cx0 = std::max(c[0] - 1, 0), cx1 = std::min(c[0] + 1, dims_[0] - 1);
                    const std::size_t row = (std::size_t(cz) * dims_[1] + cy) * dims_[0];
                    const std::uint32_t first = cell_start_[row + cx0];
                    const std::uint32_t last = cell_start_[row + cx1 + 1];
                    if (found.size() < m + (last - first)) found.resize(2 * (m + last - first));
                    std::uint32_t* __restrict out = found.data();
                    // Branch-free: near and far candidates interleave at random.
                    for (std::uint32_t s = first; s < last; ++s) {
                        const std::uint32_t jj = items[s];
                        const double dx = xs[3 * jj] - xi, dy2 = xs[3 * jj + 1] - yi,
                                     dz2 = xs[3 * jj + 2] - zi;
                        const double cut = ri + r[jj];
                        out[m] = jj;
                        m += (jj > i) & (dx * dx + dy2 * dy2 + dz2 * dz2 < cut * cut);
                    }
                }
            }
            std::sort(found.begin(), found.begin() + std::ptrdiff_t(m));
            for (std::size_t k = 0; k < m; ++k) {
                oi.push_back(static_cast<std::uint32_t>(i));
                oj.push_back(found[k]);
            }
        }
    }
    for (std::size_t t = 0; t < team; ++t) {
        out_i.insert(out_i.end(), part_i_[t].begin(), part_i_[t].end());
        out_j.insert(out_j.end(), part_j_[t].begin(), part_j_[t].end());
    }
}

} // namespace pendular::neighbor
