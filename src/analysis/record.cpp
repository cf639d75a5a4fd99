#include "analysis/record.hpp"

#include "core/principal.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::analysis {
using namespace pendular::core;

Record make_record(const Simulation& sim, const std::string& stage, double eps_axial,
                   double eps_vol, double unbalanced, int axis) {
    Record r;
    r.step = sim.step;
    r.time = sim.time;
    r.stage = stage;
    r.eps_axial = eps_axial;
    r.eps_vol = eps_vol;
    r.state = sample_state(sim);
    r.unbalanced = unbalanced;
    r.wall = wall_stress(sim.walls);
    r.love = love_weber_stress(sim);
    r.cont_principal = principal_values(r.love.contact);
    const AxialLateral cap = axial_lateral_principal(r.love.capillary, axis);
    r.cap_axial = cap.axial;
    r.cap_lateral = cap.lateral;
    const double sum = cap.axial + cap.lateral;
    r.alpha = sum != 0.0 ? 2.0 * (cap.axial - cap.lateral) / sum : 0.0;
    // (wall[0] + wall[2] for Y: the addition commutes, bit for bit)
    r.q = r.wall[axis] - 0.5 * (r.wall[(axis + 1) % 3] + r.wall[(axis + 2) % 3]);
    r.p = (r.wall[0] + r.wall[1] + r.wall[2]) / 3.0;
    for (int a = 0; a < 3; ++a) {
        const double w = r.wall[a];
        const double rest = std::abs(w - r.love.contact(a, a) - r.love.capillary(a, a));
        r.additivity[a] = std::abs(w) > 0.0 ? rest / std::abs(w) : 0.0;
    }
    r.additivity_error = r.additivity.maxCoeff();
    if (sim.track_energy) r.energy = energy_balance(sim); // no one reads it otherwise
    return r;
}

} // namespace pendular::analysis
