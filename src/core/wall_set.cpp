#include "core/wall_set.hpp"

namespace pendular::core {

void WallSet::fix_all() {
    for (int k = 0; k < count; ++k) {
        control[k] = WallControl::Velocity;
        velocity[k] = 0.0;
    }
}

void WallSet::servo_all(double stress) {
    for (int k = 0; k < count; ++k) {
        control[k] = WallControl::Stress;
        target_stress[k] = stress;
    }
}

} // namespace pendular::core
