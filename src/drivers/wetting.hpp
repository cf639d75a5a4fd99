#pragma once
/// Wetting: the suction is applied, bridges are created at every contact (or up to a
/// creation gap), and the sample returns to equilibrium with the walls servo-controlled at
/// the compaction stress (spec section 4, step 3).
#include "capillary/capillary_pass.hpp"
#include "drivers/stage.hpp"

namespace pendular::drivers {

/// The wetting stage. The capillary pass (and its tables) is built at begin(), once the
/// radii are final, and stays in the simulation for the following stages.
class Wetting final : public Stage {
public:
    Wetting(capillary::CapillaryPassSpec spec, double creation_gap, double stress,
            double unbalanced_tol, double stress_tol)
        : spec_(std::move(spec)), creation_gap_(creation_gap), stress_(stress),
          tol_(unbalanced_tol), stress_tol_(stress_tol) {}
    StageKind kind() const override { return StageKind::wetting; }
    void begin(Simulation& sim) override;
    void advance(Simulation& sim) override;
    bool check(Simulation& sim, const StageCheck& c) override;
    std::string target() const override;
    std::string settings() const override;
    std::string state(const Simulation& sim) const override;
    /// Radius range of the law, first-step flag, and whether the pass exists.
    void save(ArchiveWriter& a) const override;
    /// Rebuilds the capillary pass (its state is restored with the simulation's passes).
    void load(ArchiveReader& a, Simulation& sim, bool begun) override;

private:
    capillary::CapillaryPassSpec spec_;
    double creation_gap_, stress_, tol_, stress_tol_;
    capillary::BridgePass* pass_ = nullptr;
    bool first_step_ = true;
};

} // namespace pendular::drivers
