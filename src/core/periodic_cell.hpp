#pragma once
/// PeriodicCell: the parallelepiped of a wall-free periodic sample, x = o + H s with s in
/// [0, 1)^3 and H upper triangular: its diagonal is the box of the WallSet that holds it (the
/// walls' low positions are the origin o, their lengths H_aa, so that every stage drives and
/// reads the cell through the walls: a wall's force is sigma_aa times its face), its upper
/// off-diagonal terms the tilts that the prescribed shear rates build up. Sphere velocities
/// are absolute; the mean flow u(x) = do/dt + L (x - o), L = dH/dt H^-1, is what Cundall
/// damping leaves alone and what a pair that crosses the boundary adds to its relative
/// velocity (dH/dt n for the image n).
#include "core/math.hpp"

#include <array>

namespace pendular::core {

/// The cell's state beyond the walls' box (trivially copyable: checkpoints store it as bytes).
struct PeriodicCell {
    bool on = false; ///< false: the box is six rigid walls
    /// H_xy, H_xz, H_yz (m): the tilts of the cell's y and z edges.
    std::array<double, 3> tilt{};
    /// Prescribed velocity gradients du_x/dy, du_x/dz, du_y/dz (1/s).
    std::array<double, 3> shear_rate{};
    /// The mean flow the sphere velocities carry, as the cell's rate dH/dt and its origin's
    /// velocity of the last step: the velocity of the point of reduced coordinates s is
    /// do/dt + dH/dt s (a sphere moving freely keeps its s). A new rate adds the difference
    /// to every sphere.
    Mat3 flow_rate = Mat3::Zero();
    Vec3 flow_origin_velocity = Vec3::Zero();
};

/// The mean flow u(x) = origin_velocity + gradient (x - origin) of a periodic cell.
struct MeanFlow {
    Mat3 gradient = Mat3::Zero();
    Vec3 origin = Vec3::Zero();
    Vec3 origin_velocity = Vec3::Zero();
    Vec3 at(const Vec3& x) const { return origin_velocity + gradient * (x - origin); }
};

} // namespace pendular::core
