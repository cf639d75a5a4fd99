#include "drivers/equilibrium.hpp"

namespace pendular::drivers {

double unbalanced_force(const Simulation& sim) {
    const auto& p = sim.particles;
    double resultant = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) resultant += p.f[i].norm();
    double contact = 0.0;
    std::size_t n = 0;
    const auto& t = sim.pairs;
    for (std::size_t c = 0; c < t.size(); ++c) {
        if (t.gap[c] < 0.0) {
            contact += t.contact_force(c).norm();
            ++n;
        }
    }
    for (std::size_t c = 0; c < sim.wall_contacts.size(); ++c) {
        if (sim.wall_contacts.force[c] > 0.0) {
            contact += sim.wall_contacts.force[c];
            ++n;
        }
    }
    if (n == 0 || contact <= 0.0 || p.size() == 0) return 0.0;
    return (resultant / double(p.size())) / (contact / double(n));
}

} // namespace pendular::drivers
