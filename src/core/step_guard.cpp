#include "core/step_guard.hpp"

#include "core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace pendular::core {

void check_state(const ParticleStore& p, long step, double dt) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        auto finite = [](const Vec3& a) { return std::isfinite(a.squaredNorm()); };
        const char* bad = !finite(p.x[i])   ? "position"
                          : !finite(p.v[i]) ? "velocity"
                          : !finite(p.f[i]) ? "force"
                          : !finite(p.w[i]) ? "angular velocity"
                                            : nullptr;
        if (bad)
            throw NumericalError(fmt::format(
                "step {}: sphere {} has a non-finite {} (x = [{:g}, {:g}, {:g}] m); the run "
                "blew up (reduce the time step safety factor or the loading rate)",
                step, i, bad, p.x[i][0], p.x[i][1], p.x[i][2]));
        const double travel = p.v[i].norm() * dt;
        if (travel > 0.1 * p.radius[i])
            throw NumericalError(fmt::format(
                "step {}: sphere {} moves {:.3g} m in one step, more than 0.1 of its radius "
                "{:.3g} m (velocity {:.3g} m/s): the integration is unstable; reduce the time "
                "step safety factor or the loading rate",
                step, i, travel, p.radius[i], p.v[i].norm()));
    }
}

} // namespace pendular::core
