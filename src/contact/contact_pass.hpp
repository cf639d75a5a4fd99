#pragma once
/// ContactPass<Law>: drives a sphere-sphere contact law over the ContactTable. Updates the
/// pair geometry, rotates the shear spring with the contact plane (objectivity), evaluates
/// the inlined law, writes each pair's own slot: race-free and deterministic under OpenMP.
///
/// Speed: pairs go by blocks of 64. The geometry (normal, gap) of every pair of the block is
/// computed first; the touching pairs are then listed without a branch (touching and separated
/// pairs interleave at random, and a branch on the gap mispredicts about every other pair),
/// their inputs copied into block-local arrays, one per component, and the branch-free kernel
/// runs on several of them at once (SIMD: 8 with AVX-512); a last loop writes the results back
/// (reading the pair and sphere arrays in place in the kernel, strided or by vector gathers,
/// was slower). Measurements and dead ends: docs/decisions/simd-contact-pass.md.
#include "contact/contact_force_pass.hpp"
#include "core/plain_vec3.hpp"
#include "core/thread_balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pendular {

/// Contact pass for any law with
/// `PlainVec3 eval(r1, r2, overlap, n, du, PlainVec3& shear)` returning the force on j.
template <class Law> class ContactPass final : public ContactForcePass {
public:
    explicit ContactPass(const ContactParams& params) : params_(params), law_(params) {}
    void configure(const ContactParams& params) override {
        params_ = params;
        law_ = Law(params);
    }
    const ContactParams& params() const override { return params_; }
    std::string name() const override { return "contact"; }

    void compute(const ParticleStore& p, ContactTable& t, double dt) override {
        const std::size_t n_pairs = t.size();
        const std::size_t n_blocks = (n_pairs + block - 1) / block;
        balanced_for(balance_, n_blocks, [&](std::size_t first, std::size_t last) {
            for (std::size_t b = first; b < last; ++b) {
                const std::size_t begin = b * block;
                const std::size_t count = std::min(block, n_pairs - begin);
                Geometry g;
                Lanes l;
                gather_positions(p, t, begin, count, g);
                geometry_kernel(count, g);
                const std::size_t touching = gather_touching(p, t, begin, count, g, l);
                kernel(law_, dt, touching, l);
                scatter(g, l, begin, count, touching, t);
            }
        });
    }

private:
    static constexpr std::size_t block = 64;
    using V = PlainVec3;

    /// Geometry of every pair of a block, one array per component.
    struct Geometry {
        double d[3][block]; ///< x_j - x_i in; unit normal out
        double ri[block], rj[block];
        double gap[block];            ///< out
        std::uint8_t touching[block]; ///< out: gap < 0
        std::uint8_t pair_of[block];  ///< out: pair (in the block) of lane k
    };

    /// Inputs and outputs of the touching pairs of a block, packed (lane k = pair pair_of[k]).
    struct Lanes {
        double n[3][block];     ///< unit normal
        double v_rel[3][block]; ///< v_j - v_i
        double wi[3][block], wj[3][block];
        double ri[block], rj[block];
        double overlap[block];
        double n_old[3][block]; ///< normal of the previous step
        double shear[3][block]; ///< shear spring, in and out
        double force[3][block]; ///< out: force on j
        double n_cross_f[3][block];
    };

    static void gather_positions(const ParticleStore& p, const ContactTable& t, std::size_t begin,
                                 std::size_t count, Geometry& g) {
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t c = begin + k, i = t.i[c], j = t.j[c];
            for (int a = 0; a < 3; ++a) g.d[a][k] = p.x[j][a] - p.x[i][a];
            g.ri[k] = p.radius[i];
            g.rj[k] = p.radius[j];
        }
    }

    static void geometry_kernel(std::size_t count, Geometry& g) {
#pragma GCC ivdep
        for (std::size_t k = 0; k < count; ++k) {
            const V d = V::lane(g.d, k);
            const double dist = std::sqrt(dot(d, d));
            const double gap = dist - g.ri[k] - g.rj[k];
            ((1.0 / dist) * d).to_lane(g.d, k);
            g.gap[k] = gap;
            g.touching[k] = gap < 0.0;
        }
    }

    /// Packs the touching pairs' inputs into lanes; returns how many there are. Branch-free:
    /// touching and separated pairs interleave at random.
    static std::size_t gather_touching(const ParticleStore& p, const ContactTable& t,
                                       std::size_t begin, std::size_t count, Geometry& g,
                                       Lanes& l) {
        std::size_t m = 0;
        for (std::size_t k = 0; k < count; ++k) {
            g.pair_of[m] = static_cast<std::uint8_t>(k);
            m += g.touching[k];
        }
        for (std::size_t q = 0; q < m; ++q) {
            const std::size_t k = g.pair_of[q], c = begin + k, i = t.i[c], j = t.j[c];
            for (int a = 0; a < 3; ++a) {
                l.n[a][q] = g.d[a][k];
                l.v_rel[a][q] = p.v[j][a] - p.v[i][a];
                l.wi[a][q] = p.w[i][a];
                l.wj[a][q] = p.w[j][a];
                l.n_old[a][q] = t.normal[c][a];
                l.shear[a][q] = t.shear[c][a];
            }
            l.ri[q] = g.ri[k];
            l.rj[q] = g.rj[k];
            l.overlap[q] = -g.gap[k];
        }
        return m;
    }

    static void kernel(const Law& law_ref, double dt, std::size_t count, Lanes& l) {
        // Not `omp simd`: GCC 12 turns the loop's small structs into per-lane arrays under it
        // and then gives up. `ivdep` tells it that the lanes are independent (it cannot prove
        // that the law's parameters are not among the outputs).
        const Law law = law_ref;
#pragma GCC ivdep
        for (std::size_t k = 0; k < count; ++k) {
            const V n = V::lane(l.n, k);
            const V wi = V::lane(l.wi, k), wj = V::lane(l.wj, k);
            // Rotate the spring with the contact plane: tilt of the normal, then the mean spin
            // about it; project onto the new plane and keep the magnitude (a zero spring stays
            // zero).
            V s = V::lane(l.shear, k);
            const double s_norm2 = dot(s, s);
            s = s - cross(s, cross(V::lane(l.n_old, k), n));
            s = s - cross(s, (0.5 * dt * dot(wi + wj, n)) * n);
            s = s - dot(s, n) * n;
            const double s_new2 = dot(s, s);
            s = (s_new2 > 0.0 ? std::sqrt(s_norm2 / s_new2) : 1.0) * s;
            // Tangential displacement of the contact point; arms = radius - overlap / 2 (the
            // gather uses the same arms for the torques).
            const double overlap = l.overlap[k];
            const V vrel = V::lane(l.v_rel, k) - (l.rj[k] - 0.5 * overlap) * cross(wj, n) -
                           (l.ri[k] - 0.5 * overlap) * cross(wi, n);
            const V du = dt * (vrel - dot(vrel, n) * n);
            const V f = law.eval(l.ri[k], l.rj[k], overlap, n, du, s);
            s.to_lane(l.shear, k);
            f.to_lane(l.force, k);
            cross(n, f).to_lane(l.n_cross_f, k);
        }
    }

    /// Writes every pair's geometry, and its spring and load: the kernel's for touching pairs,
    /// zero for the others (their shear history ends).
    static void scatter(const Geometry& g, const Lanes& l, std::size_t begin, std::size_t count,
                        std::size_t touching, ContactTable& t) {
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t c = begin + k;
            for (int a = 0; a < 3; ++a) t.normal[c][a] = g.d[a][k];
            t.gap[c] = g.gap[k];
            t.shear[c].setZero();
            t.load[c] = PairLoad{};
        }
        for (std::size_t q = 0; q < touching; ++q) {
            const std::size_t c = begin + g.pair_of[q];
            PairLoad& load = t.load[c];
            for (int a = 0; a < 3; ++a) {
                t.shear[c][a] = l.shear[a][q];
                load.force[a] = l.force[a][q];
                load.n_cross_f[a] = l.n_cross_f[a][q];
            }
            load.half_overlap = 0.5 * l.overlap[q];
        }
    }

    ContactParams params_;
    Law law_;
    ThreadBalance balance_; ///< per-thread ranges of blocks (results do not depend on them)
};

} // namespace pendular
