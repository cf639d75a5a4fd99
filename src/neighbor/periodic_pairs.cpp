#include "neighbor/periodic_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace pendular::neighbor {

namespace {

/// A sphere's reduced coordinates wrapped into [0, 1) and the lattice cell it lies in.
struct Reduced {
    std::vector<Vec3> w;
    std::vector<Eigen::Vector3i> q;
};

Reduced reduce(const std::vector<Vec3>& x, const Mat3& h, const Vec3& origin) {
    const Mat3 inv = h.inverse();
    Reduced r;
    r.w.resize(x.size());
    r.q.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec3 s = inv * (x[i] - origin);
        for (int a = 0; a < 3; ++a) {
            int q = static_cast<int>(std::floor(s[a]));
            double w = s[a] - q;
            if (w >= 1.0) { // s just below an integer: s - floor(s) rounds to 1
                w -= 1.0;
                ++q;
            }
            r.w[i][a] = std::max(w, 0.0);
            r.q[i][a] = q;
        }
    }
    return r;
}

struct Found {
    std::uint32_t j;
    std::array<std::int32_t, 3> image;
};

void join(std::vector<std::vector<std::uint32_t>>& part_i, std::vector<std::vector<Found>>& part_j,
          std::vector<std::uint32_t>& out_i, std::vector<std::uint32_t>& out_j,
          std::vector<std::uint32_t>& cross_pair,
          std::vector<std::array<std::int32_t, 3>>& cross_image) {
    out_i.clear();
    out_j.clear();
    cross_pair.clear();
    cross_image.clear();
    for (std::size_t t = 0; t < part_i.size(); ++t)
        for (std::size_t k = 0; k < part_i[t].size(); ++k) {
            const Found& f = part_j[t][k];
            if (f.image != std::array<std::int32_t, 3>{0, 0, 0}) {
                cross_pair.push_back(static_cast<std::uint32_t>(out_i.size()));
                cross_image.push_back(f.image);
            }
            out_i.push_back(part_i[t][k]);
            out_j.push_back(f.j);
        }
}

} // namespace

void periodic_pairs_within(const std::vector<Vec3>& x, const std::vector<double>& radius,
                           double extra, const Mat3& h, const Vec3& origin,
                           std::vector<std::uint32_t>& out_i, std::vector<std::uint32_t>& out_j,
                           std::vector<std::uint32_t>& cross_pair,
                           std::vector<std::array<std::int32_t, 3>>& cross_image) {
    const std::size_t n = x.size();
    const Reduced red = reduce(x, h, origin);
    const double r_max = n ? *std::max_element(radius.begin(), radius.end()) : 0.0;
    const double cut = 2.0 * r_max + extra;
    // Grid cells at least `cut` wide across each axis (the width of the cell over the count),
    // a few spheres per cell at most on average.
    const double volume = std::abs(h.determinant());
    Eigen::Vector3i dims;
    const int cap = std::max(1, static_cast<int>(std::cbrt(double(n)) * 2.0 + 1.0));
    for (int a = 0; a < 3; ++a) {
        const double width = volume / h.col((a + 1) % 3).cross(h.col((a + 2) % 3)).norm();
        dims[a] = std::clamp(static_cast<int>(std::floor(width / cut)), 1, cap);
    }
    const std::size_t n_cells = std::size_t(dims[0]) * dims[1] * dims[2];
    std::vector<std::uint32_t> start(n_cells + 1, 0), items(n), cell(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t c = 0;
        for (int a = 2; a >= 0; --a)
            c = c * std::size_t(dims[a]) +
                std::size_t(std::min(dims[a] - 1, static_cast<int>(red.w[i][a] * dims[a])));
        cell[i] = static_cast<std::uint32_t>(c);
        ++start[c + 1];
    }
    for (std::size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) items[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
    }
    // Each thread lists the pairs of a contiguous range of spheres, joined in order: the same
    // list for any thread count.
    std::vector<std::vector<std::uint32_t>> part_i(static_cast<std::size_t>(omp_get_max_threads()));
    std::vector<std::vector<Found>> part_j(part_i.size());
#pragma omp parallel
    {
        const std::size_t t = std::size_t(omp_get_thread_num());
        const std::size_t nt = std::size_t(omp_get_num_threads());
        if (t < part_i.size()) {
            std::vector<Found> found;
            for (std::size_t i = n * t / nt; i < n * (t + 1) / nt; ++i) {
                Eigen::Vector3i c;
                std::size_t rest = cell[i];
                for (int a = 0; a < 3; ++a) {
                    c[a] = int(rest % std::size_t(dims[a]));
                    rest /= std::size_t(dims[a]);
                }
                found.clear();
                for (int dz = -1; dz <= 1; ++dz)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            const int d[3] = {dx, dy, dz};
                            Eigen::Vector3i cc, e;
                            for (int a = 0; a < 3; ++a) {
                                int k = c[a] + d[a];
                                e[a] = k < 0 ? -1 : (k >= dims[a] ? 1 : 0);
                                cc[a] = k - e[a] * dims[a];
                            }
                            const std::size_t cell_j =
                                (std::size_t(cc[2]) * dims[1] + cc[1]) * dims[0] + cc[0];
                            for (std::uint32_t s = start[cell_j]; s < start[cell_j + 1]; ++s) {
                                const std::uint32_t j = items[s];
                                if (j <= i) continue;
                                const Vec3 dr = h * (red.w[j] + e.cast<double>() - red.w[i]);
                                const double cut_ij = radius[i] + radius[j] + extra;
                                if (dr.squaredNorm() < cut_ij * cut_ij) {
                                    const Eigen::Vector3i img = e + red.q[i] - red.q[j];
                                    found.push_back({j, {img[0], img[1], img[2]}});
                                }
                            }
                        }
                std::sort(found.begin(), found.end(),
                          [](const Found& a, const Found& b) { return a.j < b.j; });
                for (const Found& f : found) {
                    part_i[t].push_back(static_cast<std::uint32_t>(i));
                    part_j[t].push_back(f);
                }
            }
        }
    }
    join(part_i, part_j, out_i, out_j, cross_pair, cross_image);
}

void periodic_pairs_brute_force(const std::vector<Vec3>& x, const std::vector<double>& radius,
                                double extra, const Mat3& h, const Vec3& origin,
                                std::vector<std::uint32_t>& out_i,
                                std::vector<std::uint32_t>& out_j,
                                std::vector<std::uint32_t>& cross_pair,
                                std::vector<std::array<std::int32_t, 3>>& cross_image) {
    (void)origin; // images depend on the lattice only
    const Mat3 inv = h.inverse();
    std::vector<std::vector<std::uint32_t>> part_i(1);
    std::vector<std::vector<Found>> part_j(1);
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = i + 1; j < x.size(); ++j) {
            const Vec3 d0 = x[j] - x[i];
            const Vec3 s = inv * d0;
            const double cut = radius[i] + radius[j] + extra;
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const Eigen::Vector3i img(int(-std::round(s[0])) + dx,
                                                  int(-std::round(s[1])) + dy,
                                                  int(-std::round(s[2])) + dz);
                        if ((d0 + h * img.cast<double>()).squaredNorm() < cut * cut) {
                            part_i[0].push_back(static_cast<std::uint32_t>(i));
                            part_j[0].push_back(
                                {static_cast<std::uint32_t>(j), {img[0], img[1], img[2]}});
                        }
                    }
        }
    join(part_i, part_j, out_i, out_j, cross_pair, cross_image);
}

} // namespace pendular::neighbor
