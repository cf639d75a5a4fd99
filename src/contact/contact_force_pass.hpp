#pragma once
/// ContactForcePass: the ForcePass of a contact law (always the first pass of a step).
#include "contact/contact_params.hpp"
#include "contact/force_pass.hpp"

#include <cstddef>
#include <functional>
#include <vector>

namespace pendular::contact {

/// A later pass whose pair forces the contact pass adds up with its own (compute_summed()), so
/// that a wet step, like a dry one, stores no pair load and gathers nothing: the capillary
/// pass. Its forces are central attractions: on j, -f n (n the pair's normal from i to j).
class SummedPairForces {
public:
    virtual ~SummedPairForces() = default;
    /// Serial, before the parallel region of a pass with `threads` threads.
    virtual void begin_summed(const ParticleStore& p, ContactTable& t, int threads) = 0;
    /// On thread `thread`, for the pairs [begin, begin + count) (its blocks in pair order):
    /// their attractions f[k] (N, >= 0) at the step's gaps gap[k] (m). Writes only those
    /// pairs' own slots.
    virtual void block_forces(const ParticleStore& p, ContactTable& t, std::size_t begin,
                              std::size_t count, const double* gap, double* f, int thread) = 0;
    /// Serial, after a pass that ran every block: what block_forces() deferred (bridge
    /// creations and ruptures), in pair order.
    virtual void end_summed(const ParticleStore& p, ContactTable& t) = 0;
};

/// What a step runs in compute_summed()'s parallel region besides the pairs, so that the
/// step forks its threads once (a fork and join cost as much as the displacement check here).
struct SummedStepHooks {
    /// First of all, each thread on the spheres of its range [first, last) (the periodic
    /// cell's change of mean flow given to their velocities).
    std::function<void(std::size_t first, std::size_t last)> prepare;
    /// Before any pair is touched, each thread counts the spheres of its range [first, last)
    /// that require a rebuild of the lists; if any thread counts one, the pass stops there
    /// (nothing written but the pass's own sums, zeroed) and compute_summed() returns false.
    std::function<std::size_t(std::size_t first, std::size_t last)> check;
    /// Runs on every thread (`thread` of `threads`) once all the sums are complete: the
    /// integration of the step. The sums are still the pass's own: between them, the threads
    /// must call publish_sums() on every sphere (each on the spheres it is about to update,
    /// while its lines are hot). Without `after`, the pass publishes them itself.
    std::function<void(int thread, int threads)> after;
    /// A later pass's pair forces, added in the pass (a wet step); null: none (dry).
    SummedPairForces* pair_forces = nullptr;
};

/// The sum of a block's lane terms x[0..n), four partial sums (lanes k, k + 4, ...) added
/// as (s0 + s1) + (s2 + s3): a fixed order, four times shorter than one chain.
/// Written out by lane: the loop over q with s[q % 4] compiled as one scalar chain.
inline double cell_lane_sum(const double* x, std::size_t n) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t q = 0;
    for (; q + 4 <= n; q += 4) {
        s0 += x[q];
        s1 += x[q + 1];
        s2 += x[q + 2];
        s3 += x[q + 3];
    }
    if (q < n) s0 += x[q];
    if (q + 1 < n) s1 += x[q + 1];
    if (q + 2 < n) s2 += x[q + 2];
    return (s0 + s1) + (s2 + s3);
}

/// A contact-force pass: also computes each pair's geometry (normal, gap) for later passes.
class ContactForcePass : public ForcePass {
public:
    /// Rebuilds the law from new parameters (e.g. the friction switch between stages).
    virtual void configure(const ContactParams& params) = 0;
    /// Parameters in use.
    virtual const ContactParams& params() const = 0;
    /// compute(), then each sphere's pair forces and torques summed into p.f and p.torque in
    /// the pass itself (the same sums as gather_pair_forces, to the bit), without storing the
    /// pairs' loads: for a step where no later pass adds to them, or whose later pass gives its
    /// forces through hooks.pair_forces. Leaves t.loads_current false.
    void compute_summed(ParticleStore& p, ContactTable& t, double dt) {
        compute_summed(p, t, dt, SummedStepHooks{});
    }
    /// The same with `hooks` run in its parallel region; false if hooks.check stopped it.
    virtual bool compute_summed(ParticleStore& p, ContactTable& t, double dt,
                                const SummedStepHooks& hooks) = 0;
    /// Writes the sums of compute_summed() for spheres [first, last) into p.f and p.torque
    /// (see SummedStepHooks::after). Threads may publish disjoint ranges at once.
    virtual void publish_sums(ParticleStore& p, std::size_t first, std::size_t last) const = 0;
    /// Whether the pass adds up the energy its slides dissipate (the energy balance).
    virtual void track_slip(bool on) = 0;
    /// Energy dissipated by Coulomb slides (and rolling-spring slides) in the last pass (J; 0
    /// unless tracked), summed in pair order (the same at any thread count).
    virtual double slip_dissipation() const = 0;
    /// Periodic cell: whether compute_summed() adds up, per block of 64 pairs, six terms of
    /// its lanes (the touching pairs and those a summed pass pulls): sum f_a l_a, the Love-Weber
    /// diagonal times the volume, and sum kn (n_a l_a)^2, the stiffness against an affine
    /// stretch, l = (r_i + r_j - overlap) n, f the force on j (Simulation::periodic_loads).
    virtual void track_cell_loads(bool on) = 0;
    /// The last pass's terms, block after block (summed by the caller in block order).
    virtual const std::vector<double>& block_cell_loads() const = 0;
    /// The law against a wall (a sphere of infinite radius, of the walls' material): the
    /// normal force (N) of a sphere of radius r at overlap > 0, and its stiffness (N/m).
    virtual double wall_normal(double r, double overlap, double& stiffness) const = 0;
    /// The law's normal stiffness dFn/d(overlap) of a pair (N/m) at an overlap (m).
    virtual double normal_stiffness(double r1, double r2, double overlap) const = 0;
    /// Energy stored by that contact (J).
    virtual double wall_energy(double r, double overlap) const = 0;
    /// The law's critical time step for these spheres (s): the smallest over the spheres of
    /// the law's per-sphere step (density scaling included through their inertial masses).
    virtual double critical_time_step(const ParticleStore& p) const = 0;
    /// gamma of the viscous dashpots, c = gamma sqrt(m* k) (0: none; contact/dashpot.hpp).
    virtual double dashpot_ratio() const = 0;
    /// Energy dissipated by the dashpots in the last pass (J; 0 unless tracked), in pair order.
    virtual double dashpot_dissipation() const = 0;
    /// Elastic energy stored in the contacts of the pair table (J), as the last pass left it.
    virtual double elastic_energy(const ParticleStore& p, const ContactTable& t) const = 0;
    /// Memory the pass keeps between steps for its sums and thread plan (bytes).
    virtual std::size_t scratch_bytes() const = 0;
    /// Stores every pair's load as compute() would have, from the pair table that
    /// compute_summed() left (normal, gap, shear spring); sets t.loads_current.
    virtual void refresh_loads(const ParticleStore& p, ContactTable& t) const = 0;
};

} // namespace pendular::contact
