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
/// was slower). With AVX2 the copies read each sphere's or pair's 3-vector as one 256-bit row
/// and transpose four rows into the component arrays (core/simd_rows.hpp): a third of the
/// loads, the same values. Measurements and dead ends: docs/decisions/simd-contact-pass.md.
///
/// Two ways to hand the forces to the spheres: compute() stores each pair's load for the later
/// passes and the gather; compute_summed(), for a step with no later pass (dry), adds them to
/// the spheres in the pass itself and stores no load (refresh_loads() stores them on demand).
/// Storing the loads and reading them back was a fifth of a dry step on one thread. The sums
/// go into the pass's own 64-byte row per sphere (256-bit adds; copied into p.f by
/// publish_sums()): the scalar adds were 75 instructions per touching pair.
#include "contact/contact_force_pass.hpp"
#include "contact/contact_law.hpp"
#include "contact/rolling_resistance.hpp"
#include "core/lane_mask.hpp"
#include "core/plain_vec3.hpp"
#include "core/simd_rows.hpp"
#include "core/spin_barrier.hpp"
#include "core/thread_balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <omp.h>
#include <stdexcept>
#include <vector>

namespace pendular::contact {
using namespace pendular::core;

/// Contact pass for any law of the ContactLaw contract (contact/contact_law.hpp), with or
/// without viscous dashpots (contact/dashpot.hpp) and rolling resistance
/// (contact/rolling_resistance.hpp): each combination is its own instantiation, so that the
/// plain law runs the plain kernel.
template <ContactLaw Law, bool dashpots = false, bool rolling = false>
class ContactPass final : public ContactForcePass {
public:
    explicit ContactPass(const ContactParams& params) : params_(params), law_(params) {
        configure(params);
    }
    void configure(const ContactParams& params) override {
        if (params.dashpots() != dashpots || params.rolling() != rolling)
            throw std::logic_error("contact pass: dashpots and rolling resistance are chosen "
                                   "when the pass is built (make_contact_pass)");
        params_ = params;
        law_ = Law(params);
        if constexpr (dashpots) gamma_ = Law::dashpot_ratio(params.restitution);
        roll_.mu_r = params.rolling_friction;
    }
    double dashpot_ratio() const override { return gamma_; }
    const ContactParams& params() const override { return params_; }
    std::string name() const override { return "contact"; }

    void compute(const ParticleStore& p, ContactTable& t, double dt) override {
        reset_slip(t);
        t.rolling_moments = rolling;
        if constexpr (rolling) t.track_rolling();
        balanced_for(balance_, blocks(t), [&](std::size_t first, std::size_t last) {
            for (std::size_t b = first; b < last; ++b) run_block(p, t, dt, b, nullptr);
        });
        t.loads_current = true;
    }

    /// Sums in the pass: each thread adds the forces of its touching pairs straight into the
    /// spheres whose first pair lies in its own range of pairs, in pair order, as the gather
    /// would. The few spheres whose pairs straddle two threads' ranges (about 4 % of 10 000 on
    /// two threads) get the rest of their sum after a barrier, in the same order, from the
    /// loads that their pairs in the later ranges alone store. One thread or several: the same
    /// bits. The region also runs the step's hooks: each thread's displacement count before
    /// the pairs (with the zeroing of its sums), the integration after a barrier once every
    /// sum is complete.
    using ContactForcePass::compute_summed;
    bool compute_summed(ParticleStore& p, ContactTable& t, double dt,
                        const SummedStepHooks& hooks) override {
        const std::size_t n = p.size(), n_blocks = blocks(t);
        if (t.first_pair.size() != n || t.csr_offset.size() != n + 1)
            throw std::logic_error("contact pass: the pair table is not indexed for these "
                                   "spheres (rebuild the neighbour lists first)");
        const int max_threads = omp_get_max_threads();
        reset_slip(t);
        t.rolling_moments = rolling;
        if constexpr (rolling) t.track_rolling();
        balance_.prepare(max_threads);
        owner_.resize(n);
        acc_.resize(n);
        shared_.resize(std::size_t(max_threads));
        beyond_.assign(std::size_t(max_threads), 0);
        last_foreign_.resize(std::size_t(max_threads));
        bool new_owners = plan_splits(t, n, n_blocks, max_threads);
        SummedPairForces* const pair_forces = hooks.pair_forces;
        if (pair_forces) pair_forces->begin_summed(p, t, max_threads);
        int used = 1;
        bool stopped = false;
#pragma omp parallel
        {
            const int th = omp_get_thread_num(), nt = omp_get_num_threads();
            if (th == 0) used = nt;
            if (nt != max_threads) { // a smaller team than planned (never, in practice)
#pragma omp barrier
#pragma omp single
                new_owners = plan_splits(t, n, n_blocks, nt);
            }
            const std::size_t s_first = n * std::size_t(th) / std::size_t(nt);
            const std::size_t s_last = n * std::size_t(th + 1) / std::size_t(nt);
            if (hooks.prepare) hooks.prepare(s_first, s_last);
            if (hooks.check) beyond_[std::size_t(th)] = hooks.check(s_first, s_last);
            std::fill(acc_.data() + s_first, acc_.data() + s_last, SphereSum{});
            if (new_owners) {
                std::vector<std::uint32_t>& shared = shared_[std::size_t(th)];
                shared.clear();
                for (std::size_t s = s_first; s < s_last; ++s) {
                    bool straddling = false;
                    owner_[s] = owner(t, s, straddling);
                    if (straddling) shared.push_back(std::uint32_t(s));
                }
            }
            barrier_.wait(nt);
            // Spheres that an earlier thread owns and that have pairs in my range are
            // straddling spheres (a pair's spheres are owned by its thread or an earlier
            // one); past the last of them, a block's spheres are all mine.
            if (new_owners) {
                std::int64_t last = -1;
                for (const auto& list : shared_)
                    for (const std::uint32_t sphere : list)
                        if (owner_[sphere] < th) last = std::max(last, std::int64_t(sphere));
                last_foreign_[std::size_t(th)] = last;
            }
            std::size_t beyond = 0; // every thread adds the same counts: all stop or none
            for (int u = 0; u < nt; ++u) beyond += beyond_[std::size_t(u)];
            if (beyond > 0) {
                if (th == 0) stopped = true;
            } else {
                const double start = omp_get_wtime();
                const std::int64_t last_foreign = last_foreign_[std::size_t(th)];
                const Sums sums{acc_.data(), owner_.data(), std::uint16_t(th), last_foreign};
                const std::size_t first = block_split_[std::size_t(th)];
                const std::size_t last = block_split_[std::size_t(th) + 1];
                for (std::size_t b = first; b < last; ++b)
                    run_block(p, t, dt, b, &sums, pair_forces, th);
                balance_.record(th, last - first, omp_get_wtime() - start);
                barrier_.wait(nt);
                // The straddling spheres, shared out evenly (they gather near the first
                // ranges).
                for (int u = 0; u < nt; ++u) {
                    const auto& list = shared_[std::size_t(u)];
                    const std::size_t k0 = list.size() * std::size_t(th) / std::size_t(nt);
                    const std::size_t k1 = list.size() * std::size_t(th + 1) / std::size_t(nt);
                    for (std::size_t k = k0; k < k1; ++k) {
                        const std::uint32_t s = list[k];
                        sum_straddling(p, t, s, first_pair_of(t, std::size_t(owner_[s]) + 1),
                                       pair_forces != nullptr);
                    }
                }
                barrier_.wait(nt);
                if (hooks.after)
                    hooks.after(th, nt); // publishes the sums of the spheres it updates
                else
                    publish_sums(p, s_first, s_last);
            }
        }
        if (stopped) return false;
        if (pair_forces) pair_forces->end_summed(p, t);
        balance_.update(used);
        t.loads_current = dashpots; // a dashpot's force is not in the table: loads stored
        return true;
    }

    void publish_sums(ParticleStore& p, std::size_t first, std::size_t last) const override {
        std::size_t s = first;
#if defined(PENDULAR_SIMD_ROWS)
        // Rows stored whole: a row's lane 3 (zero) lands on the next sphere's first component,
        // which that sphere's own store then overwrites; the range's last sphere goes below, so
        // nothing past the range is written.
        for (; s + 1 < last; ++s) {
            _mm256_storeu_pd(p.f[s].data(), _mm256_load_pd(acc_[s].f));
            _mm256_storeu_pd(p.torque[s].data(), _mm256_load_pd(acc_[s].t));
        }
#endif
        for (; s < last; ++s) {
            const SphereSum& a = acc_[s];
            p.f[s] = Vec3(a.f[0], a.f[1], a.f[2]);
            p.torque[s] = Vec3(a.t[0], a.t[1], a.t[2]);
        }
    }

    void track_slip(bool on) override {
        track_slip_ = on;
        block_slip_.clear();
        block_dashpot_.clear();
    }
    double slip_dissipation() const override {
        double sum = 0.0;
        for (const double e : block_slip_) sum += e; // block order: any thread count
        return sum;
    }
    void track_cell_loads(bool on) override {
        track_cell_ = on;
        block_cell_.clear();
    }
    const std::vector<double>& block_cell_loads() const override {
        return block_cell_;
    }
    double dashpot_dissipation() const override {
        double sum = 0.0;
        for (const double e : block_dashpot_) sum += e;
        return sum;
    }
    double wall_normal(double r, double overlap, double& stiffness) const override {
        return law_.wall_normal(r, overlap, stiffness);
    }
    double normal_stiffness(double r1, double r2, double overlap) const override {
        return law_.normal_stiffness(r1, r2, overlap);
    }
    double wall_energy(double r, double overlap) const override {
        return law_.wall_energy(r, overlap);
    }
    double critical_time_step(const ParticleStore& p) const override {
        double dt = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < p.size(); ++i)
            dt = std::min(dt, law_.critical_step(p.radius[i], p.inv_mass[i]));
        return dt;
    }

    double elastic_energy(const ParticleStore& p, const ContactTable& t) const override {
        double sum = 0.0;
        for (std::size_t c = 0; c < t.size(); ++c)
            if (t.gap[c] < 0.0) {
                const double r1 = p.radius[t.i[c]], r2 = p.radius[t.j[c]], overlap = -t.gap[c];
                sum += law_.elastic_energy(r1, r2, overlap, plain(t.shear[c]));
                if constexpr (rolling) {
                    const double kr = roll_.stiffness(law_.normal_stiffness(r1, r2, overlap),
                                                      RollingResistance::rolling_radius(r1, r2));
                    if (kr > 0.0) sum += 0.5 * t.rolling[c].squaredNorm() / kr;
                }
            }
        return sum;
    }

    std::size_t scratch_bytes() const override {
        std::size_t shared = 0;
        for (const auto& list : shared_) shared += list.capacity() * sizeof(std::uint32_t);
        return acc_.capacity() * sizeof(SphereSum) + owner_.capacity() * sizeof(std::uint16_t) +
               shared;
    }

    void refresh_loads(const ParticleStore& p, ContactTable& t) const override {
        const std::size_t n_pairs = t.size();
#pragma omp parallel for schedule(static)
        for (std::size_t c = 0; c < n_pairs; ++c) t.load[c] = load_from_table(p, t, c);
        t.loads_current = true;
    }

private:
    static constexpr std::size_t block = 64;
    static constexpr std::size_t cell_terms = 6;
    using V = PlainVec3;
    /// owner_ of a sphere with no pair.
    static constexpr std::uint16_t no_pairs = 0xFFFF;

    /// Geometry of every pair of a block, one array per component.
    struct Geometry {
        double d[3][block]; ///< x_j - x_i in; unit normal out
        double ri[block], rj[block];
        double gap[block];           ///< out
        std::uint8_t pair_of[block]; ///< out: pair (in the block) of lane k
        std::uint64_t touching; ///< out: bit k set if pair k is a lane (touches; wet: or is pulled)
    };

    struct Empty {};
    /// The dashpots' lanes: inverse masses in, the tangential dashpot force and the power of
    /// both dashpots out.
    struct DashpotLanes {
        double inv_mi[block], inv_mj[block];
        double force_t[3][block];
        double power_n[block], power_t[block];
    };
    /// The rolling spring's lanes: the moment on j (in and out), its stiffness and limit.
    struct RollingLanes {
        double moment[3][block];
        double kr[block], limit[block], limit2[block], m2[block]; ///< m2 = |trial moment|^2
    };
    /// Inputs and outputs of the touching pairs of a block, packed (lane k = pair pair_of[k]).
    struct Lanes {
        double n[3][block];     ///< unit normal
        double v_rel[3][block]; ///< v_j - v_i
        double wi[3][block], wj[3][block];
        double ri[block], rj[block];
        double overlap[block];
        double previous_overlap[block]; ///< -gap of the previous step (laws that read it)
        double n_old[3][block];         ///< normal of the previous step
        double shear[3][block];         ///< shear spring, in and out
        double force[3][block];         ///< out: force on j
        double n_cross_f[3][block];
        double tqi[3][block], tqj[3][block];     ///< out (summed pass): arm (n x f) of i, of j
        double fn[block], cap[block], s2[block]; ///< normal force, Coulomb cap, |spring|^2
        double attraction[block];     ///< a later pass's attraction (N, SummedPairForces), wet only
        double cap2[block];           ///< cap^2
        std::uint8_t slide_of[block]; ///< lane of the k-th sliding pair
        [[no_unique_address]] std::conditional_t<dashpots, DashpotLanes, Empty> dash;
        [[no_unique_address]] std::conditional_t<rolling, RollingLanes, Empty> roll;
    };

    /// A sphere's force and torque while the summed pass adds them up: one aligned cache line,
    /// each 3-vector a 256-bit row (lane 3 stays zero), so that adding a pair's force or torque
    /// is one load, one add and one store instead of three each.
    struct alignas(64) SphereSum {
        double f[4] = {0, 0, 0, 0};
        double t[4] = {0, 0, 0, 0};
    };
    /// Where run_block adds the forces of the spheres that thread `me` owns (compute_summed).
    struct Sums {
        SphereSum* acc;
        const std::uint16_t* owner;
        std::uint16_t me;
        std::int64_t last_foreign; ///< highest sphere owned by an earlier thread (-1: none)
    };

    static std::size_t blocks(const ContactTable& t) {
        return (t.size() + block - 1) / block;
    }
    static V plain(const Vec3& a) {
        return {a.x(), a.y(), a.z()};
    }
    /// a where keep holds, else zero (a select, not a product: a may be NaN).
    static V kept(bool keep, V a) {
        return {keep ? a.x : 0.0, keep ? a.y : 0.0, keep ? a.z : 0.0};
    }

    /// The threads' ranges of blocks (block_split_[u]: thread u's first; u = nt: the number
    /// of blocks). Keeps the current ranges, and with them the sphere owners, while the
    /// balance's ranges stay within a few blocks of them and the pair table is the same:
    /// working out the owners took as long as the straddling spheres' sums.
    /// Returns true if the owners must be worked out again.
    bool plan_splits(const ContactTable& t, std::size_t n_spheres, std::size_t n_blocks, int nt) {
        const std::size_t m = std::size_t(nt) + 1;
        const std::size_t tolerance = std::max<std::size_t>(1, n_blocks / 256);
        bool keep = owners_table_ == &t && owners_index_ == t.index_version &&
                    owners_pairs_ == t.size() && owners_spheres_ == n_spheres &&
                    block_split_.size() == m && block_split_.back() == n_blocks;
        for (int u = 1; keep && u < nt; ++u) {
            const std::size_t wanted = balance_.begin(n_blocks, u, nt), now = block_split_[u];
            keep = (wanted > now ? wanted - now : now - wanted) <= tolerance;
        }
        if (keep) return false;
        block_split_.resize(m);
        for (int u = 0; u < nt + 1; ++u)
            block_split_[std::size_t(u)] = balance_.begin(n_blocks, u, nt);
        owners_table_ = &t;
        owners_index_ = t.index_version;
        owners_pairs_ = t.size();
        owners_spheres_ = n_spheres;
        return true;
    }

    /// The thread whose range of pairs holds the first pair of sphere s (`no_pairs` if it has
    /// none); `straddling` is set if its last pair lies in a later thread's range.
    std::uint16_t owner(const ContactTable& t, std::size_t s, bool& straddling) const {
        const std::uint32_t lo = t.first_pair[s], hi = t.last_pair[s];
        if (lo > hi) return no_pairs;
        // Threads' ranges are few and sorted, and lo mostly grows with s: a short scan.
        std::size_t u = 0;
        while (first_pair_of(t, u + 1) <= lo) ++u;
        straddling = hi >= first_pair_of(t, u + 1);
        return std::uint16_t(u);
    }

    /// First pair of thread u's range (u = nt: the number of pairs).
    std::size_t first_pair_of(const ContactTable& t, std::size_t u) const {
        return std::min(t.size(), block_split_[u] * block);
    }

    /// One block of 64 pairs: geometry, law, pair table; then either the pairs' loads stored
    /// (sums == nullptr) or the forces added to the spheres this thread owns. With
    /// `pair_forces` (summed only), the later pass's attractions at the block's gaps join the
    /// lanes: its pairs that do not touch run the kernel too, with no contact force, and every
    /// lane's force on j becomes the contact force minus f n (what the later pass would have
    /// subtracted from the stored load), so that the sums are the gather's to the bit.
    void run_block(const ParticleStore& p, ContactTable& t, double dt, std::size_t b,
                   const Sums* sums, SummedPairForces* pair_forces = nullptr,
                   int thread = 0) const {
        const std::size_t begin = b * block;
        const std::size_t count = std::min(block, t.size() - begin);
        Geometry g;
        Lanes l;
        gather_positions(p, t, begin, count, g);
        const std::size_t cross = t.cross_pair.empty() ? 0 : t.first_crossing(begin);
        if (cross < t.cross_pair.size()) add_image_shifts(t, begin, count, cross, g);
        geometry_kernel(count, g);
        double attraction[block];
        // The callee reads the first `count` gaps only, which geometry_kernel wrote (GCC's
        // portable build cannot see that through the virtual call).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
        if (pair_forces) pair_forces->block_forces(p, t, begin, count, g.gap, attraction, thread);
#pragma GCC diagnostic pop
        const std::size_t touching =
            gather_touching(p, t, begin, count, g, l, pair_forces ? attraction : nullptr);
        if (cross < t.cross_pair.size()) add_image_velocities(t, begin, count, cross, g, l);
        double* slip = track_slip_ ? &block_slip_[b] : nullptr;
        double* dashpot = track_slip_ && dashpots ? &block_dashpot_[b] : nullptr;
        const Extras extras{gamma_, roll_};
        if (pair_forces)
            kernel<true, true>(law_, extras, dt, touching, l, slip, dashpot);
        else if (sums)
            kernel<true>(law_, extras, dt, touching, l, slip, dashpot);
        else
            kernel<false>(law_, extras, dt, touching, l, slip, dashpot);
        scatter(g, l, begin, count, touching, t, sums == nullptr || dashpots);
        if (track_cell_) add_cell_loads(l, touching, b);
        if (sums) {
            // Pairs are sorted by i, and j > i: past last_foreign every sphere is mine.
            if (std::int64_t(t.i[begin]) > sums->last_foreign)
                add_to_spheres<true>(g, l, begin, touching, t, *sums);
            else
                add_to_spheres<false>(g, l, begin, touching, t, *sums);
        }
    }

    /// The touching pairs' forces on the spheres `sums.me` owns, in pair order (that of the
    /// gather: each sphere's pairs ascending; a pair that does not touch adds nothing).
    /// A pair with a sphere that an earlier thread owns (the pair lies in my range: the sphere
    /// straddles) stores its load instead, which sum_straddling() adds after the barrier.
    /// `all_mine`: every sphere of the block is owned by this thread (no owner looked up).
    template <bool all_mine>
    static void add_to_spheres(const Geometry& g, const Lanes& l, std::size_t begin,
                               std::size_t touching, ContactTable& t, const Sums& sums) {
        std::size_t q = 0;
#if defined(PENDULAR_SIMD_ROWS)
        // Four lanes at a time: the force and both torques transposed into rows, added to the
        // spheres' rows (the same additions and subtractions, component by component).
        const auto add = [](double* sum, __m256d term) {
            _mm256_store_pd(sum, _mm256_add_pd(_mm256_load_pd(sum), term));
        };
        const auto sub = [](double* sum, __m256d term) {
            _mm256_store_pd(sum, _mm256_sub_pd(_mm256_load_pd(sum), term));
        };
        for (; q + 4 <= touching; q += 4) {
            __m256d F[4], Ti[4], Tj[4], M[4];
            simd::load_rows(&l.force[0][q], &l.force[1][q], &l.force[2][q], F);
            simd::load_rows(&l.tqi[0][q], &l.tqi[1][q], &l.tqi[2][q], Ti);
            simd::load_rows(&l.tqj[0][q], &l.tqj[1][q], &l.tqj[2][q], Tj);
            if constexpr (rolling)
                simd::load_rows(&l.roll.moment[0][q], &l.roll.moment[1][q], &l.roll.moment[2][q],
                                M);
            for (int u = 0; u < 4; ++u) {
                const std::size_t c = begin + g.pair_of[q + u], i = t.i[c], j = t.j[c];
                const bool own_i = all_mine || sums.owner[i] == sums.me;
                const bool own_j = all_mine || sums.owner[j] == sums.me;
                if (!own_i || !own_j) store_load(l, q + u, t.load[c]);
                if (own_i) {
                    sub(sums.acc[i].f, F[u]);
                    sub(sums.acc[i].t, Ti[u]);
                    if constexpr (rolling) sub(sums.acc[i].t, M[u]); // the moment on j, -M on i
                }
                if (own_j) {
                    add(sums.acc[j].f, F[u]);
                    sub(sums.acc[j].t, Tj[u]);
                    if constexpr (rolling) add(sums.acc[j].t, M[u]);
                }
            }
        }
#endif
        for (; q < touching; ++q) {
            const std::size_t c = begin + g.pair_of[q], i = t.i[c], j = t.j[c];
            const bool own_i = all_mine || sums.owner[i] == sums.me;
            const bool own_j = all_mine || sums.owner[j] == sums.me;
            if (!own_i || !own_j) store_load(l, q, t.load[c]);
            for (int a = 0; a < 3; ++a) {
                if (own_i) {
                    sums.acc[i].f[a] -= l.force[a][q];
                    sums.acc[i].t[a] -= l.tqi[a][q];
                    if constexpr (rolling) sums.acc[i].t[a] -= l.roll.moment[a][q];
                }
                if (own_j) {
                    sums.acc[j].f[a] += l.force[a][q];
                    sums.acc[j].t[a] -= l.tqj[a][q];
                    if constexpr (rolling) sums.acc[j].t[a] += l.roll.moment[a][q];
                }
            }
        }
    }

    /// Lane q's load into its pair's record (as scatter() stores it).
    static void store_load(const Lanes& l, std::size_t q, PairLoad& load) {
        for (int a = 0; a < 3; ++a) {
            load.force[a] = l.force[a][q];
            load.n_cross_f[a] = l.n_cross_f[a][q];
        }
        const double overlap = l.overlap[q];
        load.half_overlap = overlap > 0.0 ? 0.5 * overlap : 0.0; // a wet lane may not touch
    }

    /// The load the kernel gave pair c (scatter's), from the pair table after the pass.
    PairLoad load_from_table(const ParticleStore& p, const ContactTable& t, std::size_t c) const {
        PairLoad load;
        if (!(t.gap[c] < 0.0)) return load;
        const double overlap = -t.gap[c];
        const V n = plain(t.normal[c]);
        const V f = law_.force(p.radius[t.i[c]], p.radius[t.j[c]], overlap, n, plain(t.shear[c]));
        const V nf = cross(n, f);
        load.force = Vec3(f.x, f.y, f.z);
        load.n_cross_f = Vec3(nf.x, nf.y, nf.z);
        load.half_overlap = 0.5 * overlap;
        return load;
    }

    /// The rest of a straddling sphere s's force and torque: its owner added the terms of its
    /// pairs below `later` (the next thread's first pair) in the pass; the terms of the pairs
    /// from `later` on come from the loads they stored, added in the same order as
    /// add_to_spheres and the gather (a pair that does not touch adds nothing, and its load
    /// is stale; with `attractions`, a pair that a later pass's force pulls adds that).
    void sum_straddling(const ParticleStore& p, const ContactTable& t, std::size_t s,
                        std::size_t later, bool attractions) {
        SphereSum& acc = acc_[s];
        Vec3 f(acc.f[0], acc.f[1], acc.f[2]), tq(acc.t[0], acc.t[1], acc.t[2]);
        for (std::uint32_t k = t.csr_offset[s]; k < t.csr_offset[s + 1]; ++k) {
            const std::uint32_t e = t.csr_contact[k], c = ContactTable::csr_pair(e);
            if (c < later || !(t.gap[c] < 0.0 || (attractions && t.f_cap[c] > 0.0))) continue;
            const PairLoad& l = t.load[c];
            if (ContactTable::csr_is_j(e))
                f += l.force;
            else
                f -= l.force;
            tq -= (p.radius[s] - l.half_overlap) * l.n_cross_f;
            if constexpr (rolling) {
                if (ContactTable::csr_is_j(e))
                    tq += t.rolling[c];
                else
                    tq -= t.rolling[c];
            }
        }
        for (int a = 0; a < 3; ++a) {
            acc.f[a] = f[a];
            acc.t[a] = tq[a];
        }
    }

    static void gather_positions(const ParticleStore& p, const ContactTable& t, std::size_t begin,
                                 std::size_t count, Geometry& g) {
        std::size_t k = 0;
#if defined(PENDULAR_SIMD_ROWS)
        for (; k + 4 <= count; k += 4) {
            const std::size_t c = begin + k;
            const auto row = [&](std::size_t u) {
                return _mm256_sub_pd(simd::load3(p.x[t.j[c + u]].data()),
                                     simd::load3(p.x[t.i[c + u]].data()));
            };
            simd::store_columns(row(0), row(1), row(2), row(3), &g.d[0][k], &g.d[1][k], &g.d[2][k]);
        }
#endif
        for (; k < count; ++k) {
            const std::size_t c = begin + k, i = t.i[c], j = t.j[c];
            for (int a = 0; a < 3; ++a) g.d[a][k] = p.x[j][a] - p.x[i][a];
        }
        for (k = 0; k < count; ++k) {
            g.ri[k] = p.radius[t.i[begin + k]];
            g.rj[k] = p.radius[t.j[begin + k]];
        }
    }

    /// Periodic cell: the block's pairs that reach across the boundary (from the table's
    /// crossing pair `cross` on) get their image's shift H n in the branch vector...
    static void add_image_shifts(const ContactTable& t, std::size_t begin, std::size_t count,
                                 std::size_t cross, Geometry& g) {
        for (std::size_t k = cross; k < t.cross_pair.size() && t.cross_pair[k] < begin + count;
             ++k) {
            const Vec3 shift = t.cross_shift(k);
            for (int a = 0; a < 3; ++a) g.d[a][t.cross_pair[k] - begin] += shift[a];
        }
    }

    /// ... and, for those that are lanes, the image's velocity dH/dt n in the relative velocity.
    static void add_image_velocities(const ContactTable& t, std::size_t begin, std::size_t count,
                                     std::size_t cross, const Geometry& g, Lanes& l) {
        for (std::size_t k = cross; k < t.cross_pair.size() && t.cross_pair[k] < begin + count;
             ++k) {
            const std::size_t at = t.cross_pair[k] - begin;
            if (!((g.touching >> at) & 1u)) continue;
            const std::size_t q = std::size_t(std::popcount(g.touching & ((1ull << at) - 1)));
            const Vec3 rate = t.cross_shift_rate(k);
            for (int a = 0; a < 3; ++a) l.v_rel[a][q] += rate[a];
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
        }
    }

    /// Packs the touching pairs' inputs into lanes; returns how many there are. Branch-free:
    /// touching and separated pairs interleave at random. With `attraction` (a later pass's
    /// forces on the block's pairs), the pairs it pulls join the lanes, touching or not.
    static std::size_t gather_touching(const ParticleStore& p, const ContactTable& t,
                                       std::size_t begin, std::size_t count, Geometry& g, Lanes& l,
                                       const double* attraction = nullptr) {
        std::uint64_t lanes_mask = lanes::negative(g.gap, count);
        if (attraction) lanes_mask |= lanes::positive(attraction, count);
        const std::uint64_t mask = g.touching = lanes_mask;
        const std::size_t m = lanes::list(mask, g.pair_of);
        std::size_t q = 0;
#if defined(PENDULAR_SIMD_ROWS)
        // Four lanes at a time: each sphere's or pair's 3-vector is one row, transposed.
        for (; q + 4 <= m; q += 4) {
            std::size_t c[4], i[4], j[4];
            for (int u = 0; u < 4; ++u) {
                c[u] = begin + g.pair_of[q + u];
                i[u] = t.i[c[u]];
                j[u] = t.j[c[u]];
            }
            const auto columns = [q](double(&out)[3][block], auto&& row) {
                simd::store_columns(row(0), row(1), row(2), row(3), &out[0][q], &out[1][q],
                                    &out[2][q]);
            };
            columns(l.v_rel, [&](int u) {
                return _mm256_sub_pd(simd::load3(p.v[j[u]].data()), simd::load3(p.v[i[u]].data()));
            });
            columns(l.wi, [&](int u) { return simd::load3(p.w[i[u]].data()); });
            columns(l.wj, [&](int u) { return simd::load3(p.w[j[u]].data()); });
            columns(l.n_old, [&](int u) { return simd::load3(t.normal[c[u]].data()); });
            columns(l.shear, [&](int u) { return simd::load3(t.shear[c[u]].data()); });
            if constexpr (rolling)
                columns(l.roll.moment, [&](int u) { return simd::load3(t.rolling[c[u]].data()); });
        }
#endif
        for (; q < m; ++q) {
            const std::size_t c = begin + g.pair_of[q], i = t.i[c], j = t.j[c];
            for (int a = 0; a < 3; ++a) {
                l.v_rel[a][q] = p.v[j][a] - p.v[i][a];
                l.wi[a][q] = p.w[i][a];
                l.wj[a][q] = p.w[j][a];
                l.n_old[a][q] = t.normal[c][a];
                l.shear[a][q] = t.shear[c][a];
                if constexpr (rolling) l.roll.moment[a][q] = t.rolling[c][a];
            }
        }
#if defined(__AVX512F__)
        // The block's own arrays compressed eight lanes at a time (the same values). q never
        // passes k, so each store stays inside the arrays; its lanes past the touching ones are
        // overwritten by the next store or never read.
        q = 0;
        for (std::size_t k = 0; k < count; k += 8) {
            const __mmask8 keep = static_cast<__mmask8>(mask >> k);
            const auto pack = [&](const double* from, double* to) {
                _mm512_storeu_pd(to + q, _mm512_maskz_compress_pd(keep, _mm512_loadu_pd(from + k)));
            };
            for (int a = 0; a < 3; ++a) pack(g.d[a], l.n[a]);
            pack(g.ri, l.ri);
            pack(g.rj, l.rj);
            pack(g.gap, l.overlap);
            q += std::size_t(std::popcount(unsigned(keep)));
        }
        for (q = 0; q < m; ++q) l.overlap[q] = -l.overlap[q];
#else
        for (q = 0; q < m; ++q) {
            const std::size_t k = g.pair_of[q];
            for (int a = 0; a < 3; ++a) l.n[a][q] = g.d[a][k];
            l.ri[q] = g.ri[k];
            l.rj[q] = g.rj[k];
            l.overlap[q] = -g.gap[k];
        }
#endif
        if constexpr (Law::uses_previous_overlap)
            for (q = 0; q < m; ++q) l.previous_overlap[q] = -t.gap[begin + g.pair_of[q]];
        if (attraction)
            for (q = 0; q < m; ++q) l.attraction[q] = attraction[g.pair_of[q]];
        if constexpr (dashpots)
            for (q = 0; q < m; ++q) {
                const std::size_t c = begin + g.pair_of[q];
                l.dash.inv_mi[q] = p.inv_mass[t.i[c]];
                l.dash.inv_mj[q] = p.inv_mass[t.j[c]];
            }
        return m;
    }

    /// A spring (shear or rolling) turned with the contact plane: by the tilt of the normal,
    /// then by the mean spin about it, projected onto the new plane, its magnitude kept (a
    /// zero spring stays zero).
    static V turned_with_plane(V s, V tilt, V twist, V n) {
        const double norm2 = dot(s, s);
        s = s - cross(s, tilt);
        s = s - cross(s, twist);
        s = s - dot(s, n) * n;
        const double new2 = dot(s, s);
        return (new2 > 0.0 ? std::sqrt(norm2 / new2) : 1.0) * s;
    }

    /// What the kernel needs besides the law: the dashpots' gamma and the rolling spring.
    struct Extras {
        double gamma;
        RollingResistance roll;
    };

    /// The law on the block's touching pairs, in three loops: the elastic step on every lane
    /// (SIMD), the Coulomb slide on the sliding lanes only (its square root and division were
    /// a tenth of the kernel, and in a packing near equilibrium few contacts slide), then the
    /// forces (SIMD). The same operations as Law::eval, so the same bits. `slip` (if not null)
    /// receives the energy the slides dissipate, `dashpot` the dashpots' (the step's power
    /// times dt, from the velocities the step read). With dashpots, the normal force is the
    /// spring's plus -c_n v_n and a sticking contact adds -c_t v_t; with rolling resistance,
    /// the moment on j is turned with the plane, loaded by the relative rotation and capped.
    /// `wet`: lanes may also be pairs that do not touch but that a later pass pulls
    /// (SummedPairForces): they get no contact force, spring, moment or dissipation (selects:
    /// the law's values there are not used, and may be NaN), and every lane's force on j is the
    /// contact force minus the attraction along n; n x f and the torques stay the contact's.
    template <bool torques, bool wet = false>
    static void kernel(const Law& law_ref, const Extras& extras, double dt, std::size_t count,
                       Lanes& l, double* slip, double* dashpot) {
        // Not `omp simd`: GCC 12 turns the loop's small structs into per-lane arrays under it
        // and then gives up. `ivdep` tells it that the lanes are independent (it cannot prove
        // that the law's parameters are not among the outputs).
        const Law law = law_ref;
        const Extras x = extras;
#pragma GCC ivdep
        for (std::size_t k = 0; k < count; ++k) {
            const V n = V::lane(l.n, k);
            const V wi = V::lane(l.wi, k), wj = V::lane(l.wj, k);
            // Rotate the spring with the contact plane: tilt of the normal, then the mean spin
            // about it; project onto the new plane and keep the magnitude (a zero spring stays
            // zero).
            const V tilt = cross(V::lane(l.n_old, k), n);
            const V twist = (0.5 * dt * dot(wi + wj, n)) * n;
            V s = turned_with_plane(V::lane(l.shear, k), tilt, twist, n);
            // Tangential displacement of the contact point; arms = radius - overlap / 2 (the
            // gather uses the same arms for the torques).
            const double overlap = l.overlap[k];
            const V vrel = V::lane(l.v_rel, k) - (l.rj[k] - 0.5 * overlap) * cross(wj, n) -
                           (l.ri[k] - 0.5 * overlap) * cross(wi, n);
            const V du = dt * (vrel - dot(vrel, n) * n);
            double previous = 0.0;
            if constexpr (Law::uses_previous_overlap) previous = l.previous_overlap[k];
            double fn = law.elastic(l.ri[k], l.rj[k], overlap, previous, du, s);
            if constexpr (dashpots) {
                const double m_star = 1.0 / (l.dash.inv_mi[k] + l.dash.inv_mj[k]);
                const double cn =
                    x.gamma * std::sqrt(m_star * law.normal_stiffness(l.ri[k], l.rj[k], overlap));
                const double ct =
                    x.gamma *
                    std::sqrt(m_star * law.tangential_stiffness(l.ri[k], l.rj[k], overlap));
                const double vn = dot(vrel, n);
                const V vt = vrel - vn * n;
                fn = fn - cn * vn;
                (-ct * vt).to_lane(l.dash.force_t, k);
                l.dash.power_n[k] = cn * vn * vn;
                l.dash.power_t[k] = ct * dot(vt, vt);
            }
            const bool apart = wet && !(overlap > 0.0);
            if constexpr (wet) {
                fn = apart ? 0.0 : fn;
                s = kept(!apart, s);
                if constexpr (dashpots) {
                    for (int a = 0; a < 3; ++a)
                        l.dash.force_t[a][k] = apart ? 0.0 : l.dash.force_t[a][k];
                    l.dash.power_n[k] = apart ? 0.0 : l.dash.power_n[k];
                    l.dash.power_t[k] = apart ? 0.0 : l.dash.power_t[k];
                }
            }
            const double cap = dashpots ? law.slip_limit(fn > 0.0 ? fn : 0.0) : law.slip_limit(fn);
            s.to_lane(l.shear, k);
            l.fn[k] = fn;
            l.cap[k] = cap;
            l.cap2[k] = cap * cap;
            l.s2[k] = dot(s, s);
            if constexpr (rolling) {
                V m = turned_with_plane(V::lane(l.roll.moment, k), tilt, twist, n);
                const V dw = wj - wi;
                const V dtheta = dt * (dw - dot(dw, n) * n);
                const double rs = RollingResistance::rolling_radius(l.ri[k], l.rj[k]);
                const double kr =
                    x.roll.stiffness(law.normal_stiffness(l.ri[k], l.rj[k], overlap), rs);
                m = RollingResistance::elastic(m, kr, dtheta);
                if constexpr (wet) m = kept(!apart, m);
                m.to_lane(l.roll.moment, k);
                const double limit = x.roll.limit(fn, rs);
                l.roll.kr[k] = kr;
                l.roll.limit[k] = limit;
                l.roll.limit2[k] = limit * limit;
                l.roll.m2[k] = dot(m, m);
            }
        }
        const std::size_t sliding = lanes::list(lanes::less(l.cap2, l.s2, count), l.slide_of);
        for (std::size_t q = 0; q < sliding; ++q) {
            const std::size_t k = l.slide_of[q];
            V s = V::lane(l.shear, k);
            Law::slide(l.cap[k], l.s2[k], s);
            s.to_lane(l.shear, k);
            if (slip) *slip += law.slip_energy(l.ri[k], l.rj[k], l.overlap[k], l.cap[k], l.s2[k]);
            if constexpr (dashpots) { // a sliding contact has no tangential dashpot
                for (int a = 0; a < 3; ++a) l.dash.force_t[a][k] = 0.0;
                l.dash.power_t[k] = 0.0;
            }
        }
        if constexpr (rolling) {
            const std::size_t rolling_slides =
                lanes::list(lanes::less(l.roll.limit2, l.roll.m2, count), l.slide_of);
            for (std::size_t q = 0; q < rolling_slides; ++q) {
                const std::size_t k = l.slide_of[q];
                const double lim = l.roll.limit[k], m2 = l.roll.m2[k];
                const double scale = lim / std::sqrt(m2);
                for (int a = 0; a < 3; ++a) l.roll.moment[a][k] *= scale;
                if (slip) *slip += RollingResistance::slip_energy(l.roll.kr[k], lim, m2);
            }
        }
        if constexpr (dashpots)
            if (dashpot)
                for (std::size_t k = 0; k < count; ++k)
                    *dashpot += dt * (l.dash.power_n[k] + l.dash.power_t[k]);
#pragma GCC ivdep
        for (std::size_t k = 0; k < count; ++k) {
            const V n = V::lane(l.n, k);
            V f = l.fn[k] * n + V::lane(l.shear, k);
            if constexpr (dashpots) f = f + V::lane(l.dash.force_t, k);
            const V nf = cross(n, f);
            if constexpr (wet) f = f - l.attraction[k] * n;
            f.to_lane(l.force, k);
            nf.to_lane(l.n_cross_f, k);
            if constexpr (torques) { // minus the torques: arm = radius - overlap / 2, as the gather
                const double half_overlap = 0.5 * l.overlap[k];
                ((l.ri[k] - half_overlap) * nf).to_lane(l.tqi, k);
                ((l.rj[k] - half_overlap) * nf).to_lane(l.tqj, k);
            }
        }
    }

    /// Writes every pair's geometry, and its spring and load: the kernel's for touching pairs,
    /// zero for the others (their shear history ends).
    static void scatter(const Geometry& g, const Lanes& l, std::size_t begin, std::size_t count,
                        std::size_t touching, ContactTable& t, bool store_loads) {
        std::copy(g.gap, g.gap + count, t.gap.data() + begin);
        std::size_t k = 0;
#if defined(__AVX512F__)
        // Eight pairs at a time: the springs expanded back to their pairs (zero where a pair
        // does not touch), then both 3-vectors stored as rows.
        for (std::size_t q = 0; k + 8 <= count; k += 8) {
            const __mmask8 keep = static_cast<__mmask8>(g.touching >> k);
            const auto column = [&](int a) { return _mm512_loadu_pd(g.d[a] + k); };
            const auto spring = [&](int a) {
                return _mm512_maskz_expand_pd(keep, _mm512_loadu_pd(l.shear[a] + q));
            };
            simd::store_vec3x8(column(0), column(1), column(2), t.normal[begin + k].data());
            simd::store_vec3x8(spring(0), spring(1), spring(2), t.shear[begin + k].data());
            if constexpr (rolling) {
                const auto moment = [&](int a) {
                    return _mm512_maskz_expand_pd(keep, _mm512_loadu_pd(l.roll.moment[a] + q));
                };
                simd::store_vec3x8(moment(0), moment(1), moment(2), t.rolling[begin + k].data());
            }
            q += std::size_t(std::popcount(unsigned(keep)));
        }
#endif
        // The rest one by one; their touching lanes are the last ones.
        const std::size_t rest = k;
        for (; k < count; ++k) {
            const std::size_t c = begin + k;
            for (int a = 0; a < 3; ++a) t.normal[c][a] = g.d[a][k];
            t.shear[c].setZero();
            if constexpr (rolling) t.rolling[c].setZero();
        }
        const std::uint64_t before_rest =
            rest < 64 ? (std::uint64_t(1) << rest) - 1 : ~std::uint64_t(0);
        for (std::size_t q = std::size_t(std::popcount(g.touching & before_rest)); q < touching;
             ++q) {
            const std::size_t c = begin + g.pair_of[q];
            for (int a = 0; a < 3; ++a) t.shear[c][a] = l.shear[a][q];
            if constexpr (rolling)
                for (int a = 0; a < 3; ++a) t.rolling[c][a] = l.roll.moment[a][q];
        }
        if (!store_loads) return;
        for (k = 0; k < count; ++k) t.load[begin + k] = PairLoad{};
        for (std::size_t q = 0; q < touching; ++q) store_load(l, q, t.load[begin + g.pair_of[q]]);
    }

    /// Zeroes the per-block slide energies before a pass that tracks them.
    void reset_slip(const ContactTable& t) {
        if (track_slip_) block_slip_.assign(blocks(t), 0.0);
        if (track_slip_ && dashpots) block_dashpot_.assign(blocks(t), 0.0);
        if (track_cell_) block_cell_.assign(cell_terms * blocks(t), 0.0);
    }

    /// Block b's lanes' terms of the periodic cell's loads (block_cell_loads()): f_a l_a and
    /// kn (n_a l_a)^2, l = (r_i + r_j - overlap) n, the stiffness of touching lanes only; the
    /// lanes' terms side by side (SIMD, the stiffness by a select: a law may give NaN apart),
    /// then added up four by four (cell_lane_sum, as the reference does).
    void add_cell_loads(const Lanes& l, std::size_t touching, std::size_t b) const {
        double term[cell_terms][block];
        const Law law = law_;
#pragma GCC ivdep
        for (std::size_t q = 0; q < touching; ++q) {
            const double overlap = l.overlap[q];
            const double dist = (l.ri[q] + l.rj[q]) - overlap;
            const double k = law.normal_stiffness(l.ri[q], l.rj[q], overlap);
            const double kn = overlap > 0.0 ? k : 0.0;
            for (int a = 0; a < 3; ++a) {
                const double arm = l.n[a][q] * dist, lever = l.n[a][q] * arm;
                term[a][q] = l.force[a][q] * arm;
                term[3 + a][q] = kn * lever * lever;
            }
        }
        for (std::size_t k = 0; k < cell_terms; ++k)
            block_cell_[cell_terms * b + k] = cell_lane_sum(term[k], touching);
    }

    ContactParams params_;
    Law law_;
    bool track_slip_ = false;
    mutable std::vector<double> block_slip_;    ///< per block: energy its slides dissipated (J)
    mutable std::vector<double> block_dashpot_; ///< per block: its dashpots' dissipation (J)
    bool track_cell_ = false;
    mutable std::vector<double> block_cell_; ///< per block: the periodic cell's load terms
    double gamma_ = 0.0;                     ///< the dashpots' c / sqrt(m* k)
    RollingResistance roll_;                 ///< mu_r (0: none)
    ThreadBalance balance_; ///< per-thread ranges of blocks (results do not depend on them)
    // compute_summed's scratch, kept between steps (no allocation per step).
    std::vector<SphereSum> acc_;                     ///< per sphere: the summed pass's sums
    std::vector<std::uint16_t> owner_;               ///< per sphere: owning thread or `straddles`
    std::vector<std::vector<std::uint32_t>> shared_; ///< per thread: its straddling spheres
    std::vector<std::size_t> block_split_;           ///< first block of each thread's range, then n
    SpinBarrier barrier_;                            ///< the region's barriers (see its doc)
    std::vector<std::int64_t> last_foreign_;         ///< per thread: see compute_summed
    std::vector<std::size_t> beyond_;                ///< per thread: hooks.check's count
    // What the owners were worked out for: table, its index_version, pairs and spheres.
    const ContactTable* owners_table_ = nullptr;
    std::uint64_t owners_index_ = 0;
    std::size_t owners_pairs_ = 0, owners_spheres_ = 0;
};

} // namespace pendular::contact
