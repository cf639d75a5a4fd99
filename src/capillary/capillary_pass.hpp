#pragma once
/// CapillaryPass<Mode>: the liquid-bridge force pass of the DEM (paper section 3.1.1, spec
/// section 3). Runs after the contact pass, whose geometry (normal, gap) it reads.
///
/// Per step only forces are evaluated; bridge volumes are refreshed by update_diagnostics()
/// before the analyses read them.
///
/// Per pair: a bridge forms when the pair touches (gap <= creation gap; the creation gap is
/// 0 except during wetting, where it may be set larger), keeps a precomputed law state
/// (BridgeCurve), gives force and volume at the current gap (constant for overlap), and
/// breaks when the gap exceeds its rupture distance. It re-forms only on a new contact.
/// Walls carry menisci only with capillary.wall_bridges (suction control): the same rules,
/// sphere by sphere against each wall, with the exact sphere-plane bridge.
///
/// Determinism: the parallel loop only evaluates existing bridges and flags creations and
/// ruptures in the pair's own slot; a serial pass in pair order then allocates and frees law
/// states, so the result is the same for any thread count.
#include "capillary/bridge_law.hpp"
#include "capillary/wall_bridge_law.hpp"
#include "contact/contact_force_pass.hpp"
#include "core/error.hpp"
#include "core/lane_mask.hpp"
#include "core/thread_balance.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <fmt/format.h>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace pendular::capillary {
using namespace pendular::core;
using namespace pendular::contact;

/// Suction control: every bridge at the run's imposed suction (the paper).
struct SuctionMode {
    std::shared_ptr<const SuctionBridgeLaw> law; ///< replaced when a suction stage moves it
    using Pair = SuctionBridgeLaw::Pair;
    Pair create(double ri, double rj) const { return law->prepare(ri, rj); }
    static double rupture_gap(const Pair& p) { return SuctionBridgeLaw::rupture_gap(p); }
    static BridgeSample eval(const Pair& p, double gap) { return SuctionBridgeLaw::eval(p, gap); }
    static double eval_force(const Pair& p, double gap) {
        return SuctionBridgeLaw::eval_force(p, gap);
    }
    static const BridgeCurve& curve(const Pair& p) { return p; }
};

/// Volume control: a bridge keeps the volume it had when it formed (the suction law's volume
/// at contact at the reference suction); its suction then varies with the gap.
struct VolumeMode {
    std::shared_ptr<const SuctionBridgeLaw> formation;
    std::shared_ptr<const VolumeBridgeLaw> law;
    using Pair = VolumeBridgeLaw::Pair;
    Pair create(double ri, double rj) const {
        return create_with_volume(ri, rj, formation_volume(ri, rj));
    }
    /// The volume of a bridge formed at contact at the reference suction (m^3).
    double formation_volume(double ri, double rj) const {
        return SuctionBridgeLaw::eval(formation->prepare(ri, rj), 0.0).volume;
    }
    Pair create_with_volume(double ri, double rj, double volume) const {
        return law->prepare(ri, rj, volume);
    }
    static double rupture_gap(const Pair& p) { return VolumeBridgeLaw::rupture_gap(p); }
    static BridgeSample eval(const Pair& p, double gap) { return VolumeBridgeLaw::eval(p, gap); }
    static double eval_force(const Pair& p, double gap) {
        return VolumeBridgeLaw::eval_force(p, gap);
    }
    static const BridgeCurve& curve(const Pair& p) { return p.curve; }
};

/// The sphere-wall menisci of a sample (capillary.wall_bridges).
struct WallMenisci {
    std::size_t count = 0; ///< menisci
    double volume = 0.0;   ///< their liquid, m^3
};

/// Interface of the capillary pass beyond ForcePass (mode-independent).
class BridgePass : public ForcePass {
public:
    /// The sphere-wall menisci at the current positions (none without wall bridges).
    virtual WallMenisci wall_menisci(const ParticleStore& p, const WallSet& walls,
                                     const WallContacts& wc) const = 0;
    /// Gap (m) below which a pair without a bridge gets one; 0 = contacts only.
    virtual void set_creation_gap(double gap) = 0;
    /// Law states in use (equals the number of bridges: a consistency check).
    virtual std::size_t states_in_use() const = 0;
    /// Bridges created and broken so far.
    virtual long created() const = 0;
    virtual long ruptured() const = 0;
    /// The imposed suction (Pa); 0 under volume control, where each bridge has its own.
    virtual double suction() const = 0;
    /// Suction control: imposes `suction` (Pa, within the law's range): every bridge is
    /// prepared again at it (in pair order; a bridge now stretched past its rupture gap
    /// breaks), and bridges formed later take it. Call between steps.
    virtual void set_suction(const ParticleStore& p, ContactTable& t, double suction) = 0;
    /// Liquid held in the spheres' films (m^3): the broken bridges' under redistribution.
    virtual double film_volume() const = 0;
    /// Ends the water supply of the wetting step: under redistribution, bridges formed from
    /// now on take their liquid from the films.
    virtual void close_supply() = 0;
    /// The interface split (interface_split.hpp) of every bridge at its current gap, summed in
    /// pair order: the pressure, interface and contact-line tensors, tension positive (N m),
    /// each sum_b [axial e(x)e + lateral (I - e(x)e)], e the pair's normal. InputError on
    /// capillary.model for the closed forms.
    virtual std::array<Mat3, 3> stress_split(const ParticleStore& p,
                                             const ContactTable& t) const = 0;
};

/// The pass, for a mode (SuctionMode or VolumeMode).
///
/// Two ways to run it, with the same bits: compute() after the contact pass, adding to the
/// stored loads that the gather then sums (the reference), or, through SummedPairForces,
/// inside the contact pass's blocks, whose sums take the bridges' forces (a wet step at the
/// cost of a dry one). The second needs a bridge's creation to depend on its pair alone: not
/// under redistribution once the supply is closed, where new bridges draw on the films in
/// pair order.
template <class Mode> class CapillaryPass final : public BridgePass, public SummedPairForces {
public:
    /// @param range largest rupture gap of any pair of the sample (m): the neighbour cutoff
    /// @param redistribute volume control: conserve the water (CapillaryPassSpec)
    /// @param walls sphere-wall menisci (suction control only), with their range (m)
    CapillaryPass(Mode mode, double range, bool redistribute = false,
                  std::optional<WallBridgeLaw> walls = std::nullopt, double wall_range = 0.0)
        : mode_(std::move(mode)), range_(range), redistribute_(redistribute),
          wall_(std::move(walls)), wall_range_(wall_range) {}

    std::string name() const override { return "capillary"; }
    double range(const ParticleStore&) const override { return range_; }
    /// Bridges form at contact, or within the creation gap while wetting.
    double free_range(const ParticleStore&) const override { return std::max(0.0, creation_gap_); }
    double wall_range(const ParticleStore&) const override { return wall_ ? wall_range_ : 0.0; }

    /// Sphere-wall menisci, serially over the (short) candidate list: a meniscus forms where a
    /// sphere touches a wall (or comes within the creation gap), pulls with the sphere-plane
    /// bridge's force at its gap, and breaks past its rupture gap.
    void compute_walls(const ParticleStore& p, const WallSet& walls, WallContacts& wc) override {
        if (!wall_) return;
        for (std::size_t c = 0; c < wc.size(); ++c) {
            const std::uint32_t i = wc.sphere[c];
            const double gap = wall_gap(p, walls, wc, c);
            double f = 0.0;
            if (wc.bridge[c] || gap <= creation_gap_) {
                const BridgeCurve& curve = wall_curve(i, p.radius[i]);
                if (gap > curve.rupture_gap) {
                    if (wc.bridge[c]) ++wall_ruptured_;
                    wc.bridge[c] = 0;
                } else {
                    if (!wc.bridge[c]) ++wall_created_;
                    wc.bridge[c] = 1;
                    f = eval_curve_force(curve, gap);
                }
            }
            wc.f_cap[c] = f;
        }
    }
    WallMenisci wall_menisci(const ParticleStore& p, const WallSet& walls,
                             const WallContacts& wc) const override {
        WallMenisci m;
        if (!wall_) return m;
        for (std::size_t c = 0; c < wc.size(); ++c) {
            if (!wc.bridge[c]) continue;
            ++m.count;
            m.volume += eval_curve(wall_curve(wc.sphere[c], p.radius[wc.sphere[c]]),
                                   wall_gap(p, walls, wc, c))
                            .volume;
        }
        return m;
    }
    void set_creation_gap(double gap) override { creation_gap_ = gap; }
    std::size_t states_in_use() const override { return states_.size() - free_.size(); }
    long created() const override { return created_; }
    long ruptured() const override { return ruptured_; }
    double film_volume() const override {
        double sum = 0.0;
        for (double v : film_) sum += v;
        return sum;
    }
    void close_supply() override { supply_open_ = false; }
    double suction() const override {
        if constexpr (std::is_same_v<Mode, SuctionMode>)
            return mode_.law->spec().suction;
        else
            return 0.0;
    }
    void set_suction(const ParticleStore& p, ContactTable& t, double suction) override {
        if constexpr (std::is_same_v<Mode, SuctionMode>) {
            mode_.law = std::make_shared<const SuctionBridgeLaw>(mode_.law->with_suction(suction));
            if (wall_) { // the menisci past their new rupture gap break at the next step
                wall_ = wall_->with_suction(suction);
                wall_curves_.clear();
            }
            const std::size_t n = t.size();
            // Each bridge's curve from its radii: independent per pair, so any thread count
            // gives the same states; ruptures are then applied in pair order.
#pragma omp parallel for schedule(static)
            for (std::size_t c = 0; c < n; ++c) {
                if (!t.bridge[c]) continue;
                auto& state = states_[t.bridge_slot[c]];
                state = mode_.create(p.radius[t.i[c]], p.radius[t.j[c]]);
                t.rupture_gap[c] = Mode::rupture_gap(state);
                t.f_cap_contact[c] = Mode::eval_force(state, 0.0);
            }
            for (std::size_t c = 0; c < n; ++c)
                if (t.bridge[c] && t.gap[c] > t.rupture_gap[c]) {
                    t.bridge[c] = 0;
                    t.bridge_volume[c] = 0.0;
                    t.f_cap[c] = 0.0;
                    free_.push_back(t.bridge_slot[c]);
                    ++ruptured_;
                }
        } else {
            (void)p;
            (void)t;
            throw InputError("capillary.mode",
                             fmt::format("a suction of {:g} Pa cannot be imposed under volume "
                                         "control: a suction stage needs \"suction\"",
                                         suction));
        }
    }

    /// Law-state pool, free list, creation gap, counters and the table generation it was laid
    /// out for (the pool entries are PODs).
    void save(ArchiveWriter& a) const override {
        static_assert(std::is_trivially_copyable_v<typename Mode::Pair>);
        a.put(creation_gap_);
        a.put_vector(states_);
        a.put_vector(free_);
        a.put(created_);
        a.put(ruptured_);
        a.put(generation_);
        a.put(suction()); // a suction stage may have changed it
        a.put<std::uint8_t>(supply_open_);
        a.put_vector(film_);
        a.put(wall_created_);
        a.put(wall_ruptured_);
    }
    void load(ArchiveReader& a) override {
        a.get(creation_gap_);
        a.get_vector(states_);
        a.get_vector(free_);
        a.get(created_);
        a.get(ruptured_);
        a.get(generation_);
        const double saved = a.get<double>();
        if constexpr (std::is_same_v<Mode, SuctionMode>)
            if (saved != suction()) {
                mode_.law =
                    std::make_shared<const SuctionBridgeLaw>(mode_.law->with_suction(saved));
                if (wall_) wall_ = wall_->with_suction(saved);
            }
        wall_curves_.clear();
        supply_open_ = a.get<std::uint8_t>() != 0;
        a.get_vector(film_);
        a.get(wall_created_);
        a.get(wall_ruptured_);
    }

    void compute(const ParticleStore& p, ContactTable& t, double) override {
        const std::size_t n = t.size();
        if (t.generation != generation_) compact(t);
        event_.resize(n);
        const double creation = creation_gap_;
        const std::size_t n_blocks = (n + block - 1) / block;
        block_events_.assign(n_blocks, 0);
        balanced_for(balance_, n_blocks, [&](std::size_t first, std::size_t last) {
            for (std::size_t b = first; b < last; ++b) {
                const std::size_t begin = b * block, end = std::min(n, begin + block);
                // Branch-free sweep (bridged, touching, stretched and broken pairs interleave at
                // random): a bridge at contact or overlap has its constant force; the stretched
                // ones are listed for the curve evaluation; creations and ruptures are flagged.
                std::array<std::uint32_t, block> stretched;
                std::size_t count = 0;
                int events = 0;
                for (std::size_t c = begin; c < end; ++c) {
                    const double gap = t.gap[c];
                    const bool bridged = t.bridge[c] != 0;
                    const bool broken = bridged & (gap > t.rupture_gap[c]);
                    const bool holds = bridged & !broken;
                    stretched[count] = static_cast<std::uint32_t>(c);
                    count += holds & (gap > 0.0);
                    t.f_cap[c] = (holds & (gap <= 0.0)) ? t.f_cap_contact[c] : 0.0;
                    const std::uint8_t event =
                        broken ? rupture_event
                               : ((!bridged & (gap <= creation)) ? create_event : 0);
                    event_[c] = event;
                    events |= event;
                }
                for (std::size_t k = 0; k < count; ++k) {
                    const std::uint32_t c = stretched[k];
                    t.f_cap[c] = Mode::eval_force(states_[t.bridge_slot[c]], t.gap[c]);
                }
                for (std::size_t c = begin; c < end; ++c)
                    t.load[c].force -= t.f_cap[c] * t.normal[c];
                block_events_[b] = events != 0;
            }
        });
        const bool any =
            std::find(block_events_.begin(), block_events_.end(), 1) != block_events_.end();
        if (any) apply_events(p, t);
    }

    SummedPairForces* summed_forces() override {
        return redistribute_ && !supply_open_ ? nullptr : this;
    }

    void add_to_loads(ContactTable& t) const override {
        const std::size_t n = t.size();
#pragma omp parallel for schedule(static)
        for (std::size_t c = 0; c < n; ++c) t.load[c].force -= t.f_cap[c] * t.normal[c];
    }

    void begin_summed(const ParticleStore&, ContactTable& t, int threads) override {
        if (t.generation != generation_) compact(t);
        deferred_.resize(std::size_t(threads));
        for (auto& list : deferred_) list.clear();
    }

    /// compute()'s sweep on the contact pass's block, at the gaps it just computed: the same
    /// forces; a bridge that forms gets its law state here (the pair's alone) and its force
    /// at once; creations and ruptures are recorded for end_summed() (this thread's blocks
    /// come in pair order, and the threads' ranges too).
    void block_forces(const ParticleStore& p, ContactTable& t, std::size_t begin, std::size_t count,
                      const double* gap, double* f, int thread) override {
        const double creation = creation_gap_;
        std::vector<Deferred>& deferred = deferred_[std::size_t(thread)];
        for (std::size_t k0 = 0; k0 < count; k0 += sweep) {
            const std::size_t n = std::min(count - k0, sweep), c0 = begin + k0;
            const double* g = gap + k0;
            // compute()'s per-pair rules, as masks (bridged, touching and stretched pairs
            // interleave at random: no branch per pair): a bridge breaks past its rupture gap,
            // holds its force at contact for gap <= 0, and is evaluated on its curve between.
            const std::uint64_t bridged = lanes::nonzero(t.bridge.data() + c0, n);
            const std::uint64_t beyond = lanes::less(t.rupture_gap.data() + c0, g, n);
            const std::uint64_t closed = lanes::at_most(g, 0.0, n);
            const std::uint64_t holds = bridged & ~beyond;
            lanes::select(holds & closed, t.f_cap_contact.data() + c0, f + k0, n);
            std::array<std::uint8_t, sweep> stretched;
            const std::size_t n_stretched =
                lanes::list(holds & lanes::positive(g, n), stretched.data());
            // Their curves, four at a time (eval_force's operations); the list padded with a
            // curve at rest whose values are dropped.
            std::array<const BridgeCurve*, sweep + 3> curves;
            std::array<double, sweep + 3> at, force;
            std::size_t q = 0;
            for (; q < n_stretched; ++q) {
                curves[q] = &Mode::curve(states_[t.bridge_slot[c0 + stretched[q]]]);
                at[q] = g[stretched[q]];
            }
            for (; q % 4 != 0; ++q) {
                curves[q] = &padding_curve_;
                at[q] = 0.0;
            }
            eval_curve_forces(curves.data(), at.data(), force.data(), q);
            for (q = 0; q < n_stretched; ++q) f[k0 + stretched[q]] = force[q];
            // Ruptures and creations (a bridge forms at gap <= the creation gap).
            const std::uint64_t breaks = bridged & beyond;
            const std::uint64_t forms = ~bridged & lanes::at_most(g, creation, n);
            for (std::uint64_t m = breaks | forms; m != 0; m &= m - 1) {
                const std::size_t k = std::size_t(std::countr_zero(m)), c = c0 + k;
                if ((breaks >> k) & 1u) {
                    deferred.push_back({c, false, {}, 0.0});
                    continue;
                }
                Deferred d{c, true, mode_.create(p.radius[t.i[c]], p.radius[t.j[c]]), 0.0};
                if (g[k] > Mode::rupture_gap(d.state)) continue; // beyond its reach
                const BridgeSample s = Mode::eval(d.state, g[k]);
                f[k0 + k] = s.force;
                d.volume = s.volume;
                deferred.push_back(d);
            }
            std::copy(f + k0, f + k0 + n, t.f_cap.data() + c0);
        }
    }

    /// The creations and ruptures of the pass, in pair order (apply_event's bookkeeping).
    void end_summed(const ParticleStore& p, ContactTable& t) override {
        // Room for the new law states at once: the wetting step creates a bridge at every
        // contact, and a vector grown one state at a time would hold up to twice them, and
        // three times while it moves them.
        std::size_t creations = 0;
        for (const auto& list : deferred_)
            for (const Deferred& d : list) creations += d.creates ? 1 : 0;
        const std::size_t needed = states_.size() + creations - std::min(creations, free_.size());
        if (needed > states_.capacity())
            states_.reserve(std::max(needed, states_.capacity() + states_.capacity() / 2));
        for (const auto& list : deferred_)
            for (const Deferred& d : list) {
                const std::size_t c = d.pair;
                if (!d.creates) {
                    if constexpr (std::is_same_v<Mode, VolumeMode>)
                        if (redistribute_)
                            give_to_films(p, t.i[c], t.j[c], states_[t.bridge_slot[c]].volume);
                    t.bridge[c] = 0;
                    t.bridge_volume[c] = 0.0;
                    free_.push_back(t.bridge_slot[c]);
                    ++ruptured_;
                    continue;
                }
                const std::uint32_t slot = take_slot();
                states_[slot] = d.state;
                t.bridge[c] = 1;
                t.bridge_slot[c] = slot;
                t.rupture_gap[c] = Mode::rupture_gap(d.state);
                t.f_cap_contact[c] = Mode::eval_force(d.state, 0.0);
                t.bridge_volume[c] = d.volume;
                ++created_;
            }
        // A list that held the wetting step's creations (a law state each) gives its memory
        // back; the few events of an ordinary step keep their lists' room.
        for (auto& list : deferred_)
            if (list.capacity() > release_events) std::vector<Deferred>().swap(list);
    }

    std::array<Mat3, 3> stress_split(const ParticleStore& p, const ContactTable& t) const override {
        mode_.law->require_profile();
        const std::size_t n = t.size();
        std::vector<BridgeSplit> each(n);
        std::vector<std::string> errors(n); // no exception may leave the parallel loop
        // Per bridge in parallel (independent), summed below in pair order: any thread count
        // gives the same sums.
#pragma omp parallel for schedule(static)
        for (std::size_t c = 0; c < n; ++c) {
            if (!t.bridge[c]) continue;
            const double ri = p.radius[t.i[c]], rj = p.radius[t.j[c]];
            try {
                if constexpr (std::is_same_v<Mode, SuctionMode>)
                    each[c] = mode_.law->stress_split(ri, rj, t.gap[c]);
                else
                    each[c] =
                        mode_.law->stress_split(ri, rj, states_[t.bridge_slot[c]].volume, t.gap[c]);
            } catch (const std::exception& e) {
                errors[c] = e.what();
            }
        }
        for (std::size_t c = 0; c < n; ++c)
            if (!errors[c].empty())
                throw NumericalError(fmt::format("interface split of the bridge {}-{}: {}", t.i[c],
                                                 t.j[c], errors[c]));
        std::array<Mat3, 3> sum{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
        for (std::size_t c = 0; c < n; ++c) {
            if (!t.bridge[c]) continue;
            const Mat3 axial = t.normal[c] * t.normal[c].transpose();
            const Mat3 lateral = Mat3::Identity() - axial;
            const BridgeSplit& s = each[c];
            sum[0] += s.pressure.axial * axial + s.pressure.lateral * lateral;
            sum[1] += s.interface.axial * axial + s.interface.lateral * lateral;
            sum[2] += s.line.axial * axial + s.line.lateral * lateral;
        }
        return sum;
    }

    /// Bridge volumes at the current gaps (the step itself only needs forces).
    void update_diagnostics(const ParticleStore&, ContactTable& t) override {
        const std::size_t n = t.size();
#pragma omp parallel for schedule(static)
        for (std::size_t c = 0; c < n; ++c)
            if (t.bridge[c])
                t.bridge_volume[c] = Mode::eval(states_[t.bridge_slot[c]], t.gap[c]).volume;
    }

private:
    static constexpr std::uint8_t create_event = 1, rupture_event = 2;

    /// Surface gap between sphere wc.sphere[c] and its wall (m, negative when they overlap).
    static double wall_gap(const ParticleStore& p, const WallSet& walls, const WallContacts& wc,
                           std::size_t c) {
        const std::uint32_t i = wc.sphere[c];
        const int k = wc.wall[c], a = WallSet::axis_of(k);
        return WallSet::inward_sign(k) * (p.x[i][a] - walls.position[k]) - p.radius[i];
    }

    /// Sphere i's meniscus curve against a wall (built on first use; depends on the radius
    /// and the suction only, so the cache changes no result).
    const BridgeCurve& wall_curve(std::uint32_t i, double radius) const {
        auto it = wall_curves_.find(i);
        if (it == wall_curves_.end() || it->second.first != radius)
            it = wall_curves_.insert_or_assign(i, std::pair{radius, wall_->prepare(radius)}).first;
        return it->second.second;
    }
    static constexpr std::size_t block = 256;
    /// block_forces() sweeps the contact pass's blocks by this many pairs at most.
    static constexpr std::size_t sweep = 64;
    /// end_summed() frees an event list whose room exceeds this many events.
    static constexpr std::size_t release_events = 4096;
    /// A creation (with its law state and volume at the step's gap) or a rupture that
    /// block_forces() found, applied by end_summed().
    struct Deferred {
        std::size_t pair;
        bool creates;
        typename Mode::Pair state;
        double volume;
    };

    /// After a neighbour rebuild: lay the law states out in pair order, so that the per-step
    /// loop reads them sequentially (random slots cost a cache miss per bridge).
    /// The states are permuted in place (a sorted copy would hold them twice: 272 bytes a
    /// bridge, the largest per-pair record of a wet run), one cycle of the permutation at a
    /// time, each state moved once.
    void compact(ContactTable& t) {
        // from[k]: the slot whose state goes to slot k (pair order, then the free slots).
        const std::size_t n = states_.size();
        std::vector<std::uint32_t> from(n);
        std::vector<std::uint8_t> placed(n, 0);
        std::uint32_t in_use = 0;
        for (std::size_t c = 0; c < t.size(); ++c) {
            if (!t.bridge[c]) continue;
            from[in_use] = t.bridge_slot[c];
            placed[t.bridge_slot[c]] = 1;
            t.bridge_slot[c] = in_use++;
        }
        std::uint32_t k = in_use;
        for (std::uint32_t s = 0; s < n; ++s)
            if (!placed[s]) from[k++] = s;
        std::fill(placed.begin(), placed.end(), 0);
        for (std::uint32_t start = 0; start < n; ++start) {
            if (placed[start] || from[start] == start) continue;
            typename Mode::Pair first = std::move(states_[start]);
            std::uint32_t at = start;
            for (; from[at] != start; at = from[at]) {
                states_[at] = std::move(states_[from[at]]);
                placed[at] = 1;
            }
            states_[at] = std::move(first);
            placed[at] = 1;
        }
        states_.resize(in_use);
        free_.clear();
        generation_ = t.generation;
    }

    /// Creations and ruptures in pair order, visiting only the blocks that flagged some (a
    /// scan of every pair here, serial, cost a third of a wet step while shearing).
    void apply_events(const ParticleStore& p, ContactTable& t) {
        for (std::size_t b = 0; b < block_events_.size(); ++b) {
            if (!block_events_[b]) continue;
            const std::size_t end = std::min(t.size(), (b + 1) * block);
            for (std::size_t c = b * block; c < end; ++c) apply_event(p, t, c);
        }
    }

    void apply_event(const ParticleStore& p, ContactTable& t, std::size_t c) {
        const std::uint32_t i = t.i[c], j = t.j[c];
        if (event_[c] == rupture_event) {
            if constexpr (std::is_same_v<Mode, VolumeMode>)
                if (redistribute_) give_to_films(p, i, j, states_[t.bridge_slot[c]].volume);
            t.bridge[c] = 0;
            t.bridge_volume[c] = 0.0;
            free_.push_back(t.bridge_slot[c]);
            ++ruptured_;
        } else if (event_[c] == create_event) {
            typename Mode::Pair state;
            double taken = 0.0; // liquid taken from the films (redistribution)
            if constexpr (std::is_same_v<Mode, VolumeMode>) {
                if (redistribute_ && !supply_open_) {
                    taken = take_from_films(p, i, j);
                    if (taken == 0.0) return; // the films cannot make a bridge
                    state = mode_.create_with_volume(p.radius[i], p.radius[j], taken);
                } else {
                    state = mode_.create(p.radius[i], p.radius[j]);
                }
            } else {
                state = mode_.create(p.radius[i], p.radius[j]);
            }
            const double rupture = Mode::rupture_gap(state);
            if (t.gap[c] > rupture) { // wetting with a creation gap beyond this pair's reach
                if (taken > 0.0) give_to_films(p, i, j, taken);
            } else {
                const std::uint32_t slot = take_slot();
                states_[slot] = state;
                const BridgeSample s = Mode::eval(states_[slot], t.gap[c]);
                t.bridge[c] = 1;
                t.bridge_slot[c] = slot;
                t.rupture_gap[c] = rupture;
                t.f_cap_contact[c] = Mode::eval_force(states_[slot], 0.0);
                t.f_cap[c] = s.force;
                t.bridge_volume[c] = s.volume;
                t.load[c].force -= s.force * t.normal[c];
                ++created_;
            }
        }
    }

    /// A free law-state slot (the last one freed, or a new one).
    std::uint32_t take_slot() {
        if (free_.empty()) {
            states_.emplace_back();
            return static_cast<std::uint32_t>(states_.size() - 1);
        }
        const std::uint32_t slot = free_.back();
        free_.pop_back();
        return slot;
    }

    /// A broken bridge's liquid to the films of its spheres, in proportion to their radii (the
    /// simple size rule of liquid-migration DEM; docs/unsaturated.md); the second share is the
    /// rest, so the two add up to the volume.
    void give_to_films(const ParticleStore& p, std::uint32_t i, std::uint32_t j, double volume) {
        if (film_.size() != p.size()) film_.resize(p.size(), 0.0);
        const double share_i = volume * p.radius[i] / (p.radius[i] + p.radius[j]);
        film_[i] += share_i;
        film_[j] += volume - share_i;
    }

    /// The liquid a bridge forming between i and j takes from their films: up to the volume a
    /// bridge at contact has at the reference suction, each film giving in proportion to what
    /// it holds; 0 (nothing taken) when the films hold less than a tenth of that volume (the
    /// volume table reaches a decade below the formation volumes).
    double take_from_films(const ParticleStore& p, std::uint32_t i, std::uint32_t j) {
        if (film_.size() != p.size()) film_.resize(p.size(), 0.0);
        const double held = film_[i] + film_[j];
        if (held == 0.0) return 0.0; // (before the law: a dry pair is the common case)
        const double wanted = mode_.formation_volume(p.radius[i], p.radius[j]);
        if (!(held >= 0.1 * wanted)) return 0.0;
        if (held <= wanted) {
            film_[i] = film_[j] = 0.0;
            return held;
        }
        const double from_i = wanted * film_[i] / held;
        film_[i] -= from_i;
        film_[j] = std::max(0.0, film_[j] - (wanted - from_i));
        return wanted;
    }

    Mode mode_;
    double range_;
    bool redistribute_ = false;
    bool supply_open_ = true;  ///< the wetting step's water: bridges form without films
    std::vector<double> film_; ///< per sphere: liquid of its films (m^3), redistribution only
    double creation_gap_ = 0.0;
    std::vector<typename Mode::Pair> states_;
    std::vector<std::uint32_t> free_;
    std::vector<std::uint8_t> event_;        ///< per pair, rewritten by every sweep
    std::vector<std::uint8_t> block_events_; ///< 1 where a block flagged an event this step
    std::uint64_t generation_ = 0;
    long created_ = 0, ruptured_ = 0;
    std::optional<WallBridgeLaw> wall_; ///< sphere-wall menisci (capillary.wall_bridges)
    double wall_range_ = 0.0;           ///< largest sphere-wall rupture gap (m)
    mutable std::unordered_map<std::uint32_t, std::pair<double, BridgeCurve>> wall_curves_;
    long wall_created_ = 0, wall_ruptured_ = 0;
    ThreadBalance balance_; ///< per-thread ranges of blocks (results do not depend on them)
    std::vector<std::vector<Deferred>> deferred_;     ///< per thread: block_forces()'s events
    static inline const BridgeCurve padding_curve_{}; ///< pads eval_curve_forces' groups
};

/// What a run's capillary pass is built from (SI, theta in degrees).
struct CapillaryPassSpec {
    std::string mode = "suction"; ///< "suction" or "volume"
    BridgeLawSpec law;            ///< model, suction, gamma, theta, radius range
    /// Volume control: a broken bridge's liquid goes to the spheres' films, and new bridges
    /// take theirs from the films once the supply is closed (BridgePass::close_supply).
    bool redistribute = false;
    /// Sphere-wall menisci (capillary.wall_bridges; suction control, exact model).
    bool wall_bridges = false;
};

/// Filling angle (deg) above which a bridge at contact is outside the pendular regime: the
/// wetted caps of a sphere's neighbouring contacts (at least 60 deg apart for equal spheres)
/// would cover most of its surface, i.e. the funicular regime (ours; see docs/physics.md).
inline constexpr double max_pendular_filling_angle = 60.0;

/// Throws InputError on `field` (capillary.suction, or a suction stage's target), with the
/// allowed range for this sample, when bridges at contact at law.suction between the
/// sample's extreme radii exceed max_pendular_filling_angle.
void check_pendular_range(const BridgeLawSpec& law, const std::string& field = "capillary.suction");

/// The lower end (Pa) of a pendular range: the smallest suction from `suction` up at which
/// `largest_angle(du)` (deg, the largest filling angle at contact at suction du) is within
/// max_pendular_filling_angle, by bisection on log(du). For the range errors.
double pendular_range_low_end(const std::function<double(double)>& largest_angle, double suction);

/// Builds the pass (tables built or loaded here). InputError names capillary.* keys.
std::unique_ptr<BridgePass> make_capillary_pass(const CapillaryPassSpec& spec);

} // namespace pendular::capillary
