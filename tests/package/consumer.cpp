/// Uses the installed headers and libraries: a scenario validation, a tiny DEM sample and a
/// bridge solve. Prints "ok" when everything behaves.
#include "capillary/bridge_model_registry.hpp"
#include "core/error.hpp"
#include "io/dem_scenario.hpp"
#include "run/experiment.hpp"

#include <iostream>

int main() {
    pendular::io::Parameters p(pendular::io::dem_fields());
    try {
        p.apply_set("contact.damping=1.5");
        return 1;
    } catch (const pendular::core::InputError& e) {
        if (e.field() != "contact.damping") return 2;
    }
    p.apply_set("sample.spheres=20");
    pendular::drivers::Simulation sim =
        pendular::run::build_simulation(pendular::io::to_dem_config(p));
    if (sim.particles.size() != 20) return 3;
    pendular::capillary::BridgeQuery q;
    q.r1 = q.r2 = 1e-4;
    q.gap = 1e-6;
    q.suction = 1e4;
    const auto s = pendular::capillary::solve_bridge("rabinovich", q);
    if (!s.exists || !(s.force > 0)) return 4;
    std::cout << "ok\n";
    return 0;
}
