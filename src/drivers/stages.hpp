#pragma once
/// The stages of the paper's protocol (spec section 4).
#include "drivers/stage.hpp"

namespace pendular::drivers {

/// True when every wall's stress is within `rel_tol` of `target` (Pa).
bool walls_at_stress(const WallSet& walls, double target, double rel_tol);

/// Radius growth with fixed walls: all radii multiplied by one common factor per step until
/// the mean wall stress reaches `target` (Pa) and the packing is in equilibrium.
class RadiusGrowth final : public Stage {
public:
    RadiusGrowth(double target, double friction_deg, double unbalanced_tol, double stress_tol)
        : target_(target), friction_(friction_deg), tol_(unbalanced_tol), stress_tol_(stress_tol) {}
    StageKind kind() const override { return StageKind::growth; }
    void begin(Simulation& sim) override;
    void advance(Simulation& sim) override;
    bool check(Simulation& sim, const StageCheck& c) override;
    std::string target() const override;
    std::string settings() const override;
    double progress(const Simulation& sim) const override;
    std::string state(const Simulation& sim) const override;
    void save(ArchiveWriter& a) const override { a.put(rate_); }
    void load(ArchiveReader& a, Simulation&, bool) override { a.get(rate_); }

private:
    double target_, friction_, tol_, stress_tol_;
    double rate_ = 0.0; ///< current relative radius growth per step
};

/// All six walls servo-controlled to `target` (Pa) with the friction set to `friction_deg`,
/// until every wall is within the stress tolerance and the unbalanced force is below its
/// tolerance (the friction switch, and isotropic compression to the confining pressure).
class StressHold final : public Stage {
public:
    /// `kind` is StageKind::friction or StageKind::isotropic.
    StressHold(StageKind kind, double target, double friction_deg, double unbalanced_tol,
               double stress_tol)
        : kind_(kind), target_(target), friction_(friction_deg), tol_(unbalanced_tol),
          stress_tol_(stress_tol) {}
    StageKind kind() const override { return kind_; }
    void begin(Simulation& sim) override;
    bool check(Simulation& sim, const StageCheck& c) override;
    std::string target() const override;
    std::string settings() const override;
    std::string state(const Simulation& sim) const override;

private:
    StageKind kind_;
    double target_, friction_, tol_, stress_tol_;
};

/// Triaxial compression along Y: the two Y walls approach at a constant engineering axial
/// strain rate; the four lateral walls hold the confining pressure. With `rate` = 0 the rate
/// adapts so that the unbalanced force stays below the tolerance (reported by the run).
class TriaxialCompression final : public Stage {
public:
    TriaxialCompression(double confining, double rate, double final_strain, double unbalanced_tol)
        : confining_(confining), fixed_rate_(rate), final_(final_strain), tol_(unbalanced_tol) {}
    StageKind kind() const override { return StageKind::triaxial; }
    void begin(Simulation& sim) override;
    void advance(Simulation& sim) override;
    bool check(Simulation& sim, const StageCheck& c) override;
    std::string target() const override;
    std::string settings() const override;
    double progress(const Simulation& sim) const override;
    std::string state(const Simulation& sim) const override;
    /// Axial strain (H0 - H) / H0 (-), compression positive.
    double axial_strain(const Simulation& sim) const override;
    /// Volumetric strain (V0 - V) / V0 (-), contraction positive.
    double volumetric_strain(const Simulation& sim) const override;
    /// Current axial strain rate (1/s).
    double rate() const { return rate_; }
    /// Smallest and largest strain rate used (1/s).
    double rate_min_used() const { return rate_min_used_; }
    double rate_max_used() const { return rate_max_used_; }
    void save(ArchiveWriter& a) const override;
    void load(ArchiveReader& a, Simulation&, bool) override;

private:
    double confining_, fixed_rate_, final_, tol_;
    double h0_ = 0.0, v0_ = 0.0, rate_ = 0.0, rate_cap_ = 0.0;
    double rate_min_used_ = 0.0, rate_max_used_ = 0.0;
};

} // namespace pendular::drivers
