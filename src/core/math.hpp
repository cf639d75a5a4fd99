#pragma once
/// Small fixed-size linear algebra used everywhere (Eigen fixed-size types).
#include <Eigen/Core>
#include <Eigen/Geometry> // cross products
#include <numbers>

namespace pendular::core {

using Vec3 = Eigen::Vector3d; ///< 3-vector (m, N, m/s ... as stated by the user)
using Mat3 = Eigen::Matrix3d; ///< 3x3 tensor

inline constexpr double pi = std::numbers::pi;

/// Degrees to radians.
constexpr double deg_to_rad(double deg) {
    return deg * pi / 180.0;
}
/// Radians to degrees.
constexpr double rad_to_deg(double rad) {
    return rad * 180.0 / pi;
}

} // namespace pendular::core
