#include "drivers/stages.hpp"

#include "drivers/strain_rate_control.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace pendular::drivers {

namespace {
double mean_wall_stress(const WallSet& w) {
    double s = 0.0;
    for (int k = 0; k < WallSet::count; ++k) s += w.stress(k);
    return s / WallSet::count;
}
void set_friction(Simulation& sim, double deg) {
    ContactParams p = sim.contact->params();
    p.friction_angle = deg;
    sim.contact->configure(p);
}
std::string kpa(double pa) {
    return fmt::format("{:.4g} kPa", pa * 1e-3);
}
std::string wall_state(const Simulation& sim) {
    const WallSet& w = sim.walls;
    return fmt::format("wall stresses {:.4g} {:.4g} {:.4g} kPa", w.axis_stress(0) * 1e-3,
                       w.axis_stress(1) * 1e-3, w.axis_stress(2) * 1e-3);
}
} // namespace

bool walls_at_stress(const WallSet& walls, double target, double rel_tol) {
    for (int k = 0; k < WallSet::count; ++k)
        if (std::abs(walls.stress(k) - target) > rel_tol * target) return false;
    return true;
}

// ---- RadiusGrowth

void RadiusGrowth::begin(Simulation& sim) {
    sim.walls.fix_all();
    set_friction(sim, friction_);
    rate_ = 0.0;
}

void RadiusGrowth::advance(Simulation& sim) {
    // Grow fast while the cloud is loose; once the walls carry load, grow at the rate that the
    // walls' contact stiffness predicts closes 0.2 % of the stress error per step, so the
    // packing stays close to equilibrium as it jams (no overshoot of the target).
    constexpr double max_rate = 2e-4;
    constexpr double fraction_per_step = 2e-3;
    auto& p = sim.particles;
    double stiffness = 0.0, area = 0.0;
    for (int k = 0; k < WallSet::count; ++k) {
        stiffness += sim.walls.stiffness[k];
        area += sim.walls.area(k);
    }
    double r_mean = 0.0;
    for (double r : p.radius) r_mean += r;
    r_mean /= double(p.size());
    const double error = target_ - mean_wall_stress(sim.walls);
    rate_ = stiffness > 0.0 ? fraction_per_step * error * area / (stiffness * r_mean) : max_rate;
    rate_ = std::clamp(rate_, -max_rate, max_rate);
    const double factor = 1.0 + rate_;
    for (double& r : p.radius) r *= factor;
    p.update_mass(sim.mass_scale);
}

bool RadiusGrowth::check(Simulation& sim, const StageCheck& c) {
    // Fixed walls cannot make the stress isotropic: the mean stress is the target here; the
    // servo stage that follows brings each wall to it.
    return std::abs(mean_wall_stress(sim.walls) - target_) <= stress_tol_ * target_ &&
           c.unbalanced < tol_;
}

std::string RadiusGrowth::target() const {
    return "p -> " + kpa(target_);
}

std::string RadiusGrowth::settings() const {
    return fmt::format("stress {} Pa, friction {} deg, unbalanced tolerance {}, stress tolerance "
                       "{}",
                       target_, friction_, tol_, stress_tol_);
}

double RadiusGrowth::progress(const Simulation& sim) const {
    return std::clamp(mean_wall_stress(sim.walls) / target_, 0.0, 1.0);
}

std::string RadiusGrowth::state(const Simulation& sim) const {
    return wall_state(sim) + fmt::format(", radius growth rate {:.3g} per step", rate_);
}

// ---- StressHold

void StressHold::begin(Simulation& sim) {
    set_friction(sim, friction_);
    sim.walls.servo_all(target_);
}

bool StressHold::check(Simulation& sim, const StageCheck& c) {
    return walls_at_stress(sim.walls, target_, stress_tol_) && c.unbalanced < tol_;
}

std::string StressHold::target() const {
    return "p -> " + kpa(target_);
}

std::string StressHold::settings() const {
    return fmt::format("stress {} Pa, friction {} deg, unbalanced tolerance {}, stress tolerance "
                       "{}",
                       target_, friction_, tol_, stress_tol_);
}

std::string StressHold::state(const Simulation& sim) const {
    return wall_state(sim);
}

// ---- TriaxialCompression

void TriaxialCompression::begin(Simulation& sim) {
    h0_ = sim.walls.length(1);
    v0_ = sim.walls.volume();
    for (int k = 0; k < WallSet::count; ++k) {
        if (WallSet::axis_of(k) == 1) {
            sim.walls.control[k] = WallControl::Velocity;
        } else {
            sim.walls.control[k] = WallControl::Stress;
            sim.walls.target_stress[k] = confining_;
        }
    }
    // Ceiling for the adaptive rate: inertial number I = rate d sqrt(rho / p) of 1e-3, well in
    // the quasi-static regime (GDR MiDi 2004); the unbalanced-force control lowers it further.
    double d_mean = 0.0;
    for (double r : sim.particles.radius) d_mean += 2.0 * r;
    d_mean /= double(sim.particles.size());
    rate_cap_ = 1e-3 / (d_mean * std::sqrt(sim.particles.density / confining_));
    rate_ = fixed_rate_ > 0.0 ? fixed_rate_ : 0.05 * rate_cap_;
    rate_min_used_ = rate_max_used_ = rate_;
}

void TriaxialCompression::advance(Simulation& sim) {
    const double v = 0.5 * rate_ * h0_;
    sim.walls.velocity[2] = v;  // low Y wall moves up
    sim.walls.velocity[3] = -v; // high Y wall moves down
}

bool TriaxialCompression::check(Simulation& sim, const StageCheck& c) {
    if (fixed_rate_ <= 0.0) {
        rate_ = AdaptiveStrainRate::next(rate_, c.unbalanced, tol_, rate_cap_);
        rate_min_used_ = std::min(rate_min_used_, rate_);
        rate_max_used_ = std::max(rate_max_used_, rate_);
    }
    return axial_strain(sim) >= final_;
}

double TriaxialCompression::axial_strain(const Simulation& sim) const {
    return h0_ > 0.0 ? (h0_ - sim.walls.length(1)) / h0_ : 0.0;
}

double TriaxialCompression::volumetric_strain(const Simulation& sim) const {
    return v0_ > 0.0 ? (v0_ - sim.walls.volume()) / v0_ : 0.0;
}

std::string TriaxialCompression::target() const {
    return fmt::format("eps_axial -> {:.3g} %", 100.0 * final_);
}

std::string TriaxialCompression::settings() const {
    return fmt::format("confining {} Pa, rate {} 1/s (0 = adaptive), final axial strain {}, "
                       "unbalanced tolerance {}",
                       confining_, fixed_rate_, final_, tol_);
}

double TriaxialCompression::progress(const Simulation& sim) const {
    return std::clamp(axial_strain(sim) / final_, 0.0, 1.0);
}

std::string TriaxialCompression::state(const Simulation& sim) const {
    return wall_state(sim) +
           fmt::format(", eps_axial {:.4g} %, rate {:.3g} 1/s", 100.0 * axial_strain(sim), rate_);
}

void TriaxialCompression::save(ArchiveWriter& a) const {
    for (double v : {h0_, v0_, rate_, rate_cap_, rate_min_used_, rate_max_used_}) a.put(v);
}

void TriaxialCompression::load(ArchiveReader& a, Simulation&, bool) {
    for (double* v : {&h0_, &v0_, &rate_, &rate_cap_, &rate_min_used_, &rate_max_used_}) a.get(*v);
}

} // namespace pendular::drivers
