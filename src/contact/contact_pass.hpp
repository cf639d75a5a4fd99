#pragma once
/// ContactPass<Law>: drives a sphere-sphere contact law over the ContactTable. Updates the
/// pair geometry, rotates the shear spring with the contact plane (objectivity), evaluates
/// the inlined law, writes each pair's own slot: race-free and deterministic under OpenMP.
///
/// Speed: pairs go by blocks of 64. A copy loop gathers what the kernel needs into
/// block-local arrays, one per component (structure of arrays); the kernel loop, branch-free,
/// then runs on several pairs at once (SIMD: 8 with AVX-512); a last loop writes the results
/// back (the kernel reading the pair arrays in place, 3 or 8 doubles apart, was slower). Every
/// pair goes through the whole kernel and the result is masked to zero where the spheres do
/// not touch: touching and non-touching pairs interleave at random in a packing, and a branch
/// on the gap mispredicts about every other pair. Measurements and dead ends:
/// docs/decisions/simd-contact-pass.md.
#include "contact/contact_force_pass.hpp"
#include "core/plain_vec3.hpp"

#include <algorithm>
#include <cmath>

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
#pragma omp parallel for schedule(static)
        for (std::size_t b = 0; b < n_blocks; ++b) {
            const std::size_t begin = b * block;
            const std::size_t count = std::min(block, n_pairs - begin);
            Lanes lanes;
            gather(p, t, begin, count, lanes);
            kernel(law_, dt, count, lanes);
            scatter(lanes, begin, count, t);
        }
    }

private:
    static constexpr std::size_t block = 64;
    using V = PlainVec3;

    /// Per-block inputs and outputs, one array per component.
    struct Lanes {
        double d[3][block];     ///< x_j - x_i in; normal out
        double v_rel[3][block]; ///< v_j - v_i
        double wi[3][block], wj[3][block];
        double ri[block], rj[block];
        double n_old[3][block]; ///< normal of the previous step
        double shear[3][block]; ///< shear spring, in and out
        double gap[block];      ///< out
        double force[3][block]; ///< out: force on j
        double n_cross_f[3][block];
        double half_overlap[block];
    };

    static void gather(const ParticleStore& p, const ContactTable& t, std::size_t begin,
                       std::size_t count, Lanes& l) {
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t c = begin + k, i = t.i[c], j = t.j[c];
            for (int a = 0; a < 3; ++a) {
                l.d[a][k] = p.x[j][a] - p.x[i][a];
                l.v_rel[a][k] = p.v[j][a] - p.v[i][a];
                l.wi[a][k] = p.w[i][a];
                l.wj[a][k] = p.w[j][a];
                l.n_old[a][k] = t.normal[c][a];
                l.shear[a][k] = t.shear[c][a];
            }
            l.ri[k] = p.radius[i];
            l.rj[k] = p.radius[j];
        }
    }

    static void kernel(const Law& law_ref, double dt, std::size_t count, Lanes& l) {
        // Not `omp simd`: GCC 12 turns the loop's small structs into per-lane arrays under it
        // and then gives up. `ivdep` tells it that the lanes are independent (it cannot prove
        // that the law's parameters are not among the outputs).
        const Law law = law_ref;
#pragma GCC ivdep
        for (std::size_t k = 0; k < count; ++k) {
            const V d = V::lane(l.d, k);
            const double dist = std::sqrt(dot(d, d));
            const double gap = dist - l.ri[k] - l.rj[k];
            const V n = (1.0 / dist) * d;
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
            const double overlap = -gap;
            const V vrel = V::lane(l.v_rel, k) - (l.rj[k] - 0.5 * overlap) * cross(wj, n) -
                           (l.ri[k] - 0.5 * overlap) * cross(wi, n);
            const V du = dt * (vrel - dot(vrel, n) * n);
            V f = law.eval(l.ri[k], l.rj[k], overlap, n, du, s);
            // Not touching: no force, and the shear history ends.
            const double touching = gap < 0.0 ? 1.0 : 0.0;
            f = touching * f;
            n.to_lane(l.d, k);
            l.gap[k] = gap;
            (touching * s).to_lane(l.shear, k);
            f.to_lane(l.force, k);
            cross(n, f).to_lane(l.n_cross_f, k);
            l.half_overlap[k] = touching * 0.5 * overlap;
        }
    }

    static void scatter(const Lanes& l, std::size_t begin, std::size_t count, ContactTable& t) {
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t c = begin + k;
            PairLoad& load = t.load[c];
            for (int a = 0; a < 3; ++a) {
                t.normal[c][a] = l.d[a][k];
                t.shear[c][a] = l.shear[a][k];
                load.force[a] = l.force[a][k];
                load.n_cross_f[a] = l.n_cross_f[a][k];
            }
            t.gap[c] = l.gap[k];
            load.half_overlap = l.half_overlap[k];
        }
    }

    ContactParams params_;
    Law law_;
};

} // namespace pendular
