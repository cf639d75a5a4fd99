#include "core/wall_set.hpp"

#include <cmath>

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

Mat3 WallSet::cell_matrix() const {
    Mat3 h = Mat3::Zero();
    for (int a = 0; a < 3; ++a) h(a, a) = length(a);
    h(0, 1) = cell.tilt[0];
    h(0, 2) = cell.tilt[1];
    h(1, 2) = cell.tilt[2];
    return h;
}

Mat3 WallSet::cell_rate() const {
    const Mat3 h = cell_matrix();
    Mat3 l = Mat3::Zero();
    for (int a = 0; a < 3; ++a) l(a, a) = (velocity[2 * a + 1] - velocity[2 * a]) / h(a, a);
    l(0, 1) = cell.shear_rate[0];
    l(0, 2) = cell.shear_rate[1];
    l(1, 2) = cell.shear_rate[2];
    Mat3 rate = l * h; // upper triangular, as both factors
    for (int a = 0; a < 3; ++a) rate(a, a) = velocity[2 * a + 1] - velocity[2 * a];
    return rate;
}

MeanFlow WallSet::mean_flow() const {
    MeanFlow flow;
    flow.gradient = cell_rate() * cell_matrix().inverse();
    for (int a = 0; a < 3; ++a) {
        flow.origin[a] = position[2 * a];
        flow.origin_velocity[a] = velocity[2 * a];
    }
    return flow;
}

Vec3 WallSet::cell_widths() const {
    const Mat3 h = cell_matrix();
    const double volume = std::abs(h.determinant());
    Vec3 w;
    for (int a = 0; a < 3; ++a) w[a] = volume / h.col((a + 1) % 3).cross(h.col((a + 2) % 3)).norm();
    return w;
}

} // namespace pendular::core
