#pragma once
/// WallSet: the six planar rigid walls of a box sample, each position/velocity- or
/// stress-controlled (servo). Wall k = 2*axis + side (side 0: the wall at the low coordinate,
/// normal +e_axis into the sample; side 1: the high wall, normal -e_axis). With a periodic
/// cell (`cell.on`) the walls are the cell's faces: no sphere touches them, their force is the
/// sample's stress times their face, and their motion deforms the cell (core/periodic_cell.hpp).
#include "core/math.hpp"
#include "core/periodic_cell.hpp"

#include <array>

namespace pendular::core {

/// How a wall moves.
enum class WallControl {
    Velocity, ///< prescribed velocity (0 = fixed)
    Stress    ///< servo-controlled to a target normal stress
};

/// The six walls of a box. Stresses are compression positive (Pa).
struct WallSet {
    static constexpr int count = 6;
    std::array<double, 6> position{}; ///< coordinate of the plane along its axis (m)
    std::array<double, 6> velocity{}; ///< velocity along its axis (m/s)
    std::array<WallControl, 6> control{};
    std::array<double, 6> target_stress{}; ///< servo target (Pa), compression positive
    std::array<double, 6> force{};         ///< normal force the spheres push on the wall (N, >= 0)
    std::array<double, 6> stiffness{};     ///< sum of the normal stiffnesses of its contacts (N/m)
    PeriodicCell cell;                     ///< the periodic cell (cell.on), else unused

    static constexpr int axis_of(int k) { return k / 2; }
    static constexpr int side_of(int k) { return k % 2; }
    /// Inward unit normal direction sign along the axis: +1 for low walls, -1 for high walls.
    static constexpr double inward_sign(int k) { return side_of(k) == 0 ? 1.0 : -1.0; }

    /// Box edge length along an axis (m).
    double length(int axis) const { return position[2 * axis + 1] - position[2 * axis]; }
    /// Volume enclosed by the walls (m^3).
    double volume() const { return length(0) * length(1) * length(2); }
    /// Area of wall k's face (m^2): the product of the two other edge lengths.
    double area(int k) const {
        const int a = axis_of(k);
        return length((a + 1) % 3) * length((a + 2) % 3);
    }
    /// Normal stress on wall k (Pa, compression positive).
    double stress(int k) const { return force[k] / area(k); }
    /// Mean of the two opposite walls' stresses along an axis (Pa).
    double axis_stress(int axis) const { return 0.5 * (stress(2 * axis) + stress(2 * axis + 1)); }
    /// Mean of the six walls' stresses (Pa), summed in wall order.
    double mean_stress() const {
        double s = 0.0;
        for (int k = 0; k < count; ++k) s += stress(k);
        return s / count;
    }
    /// Whether the box is a periodic cell.
    bool periodic() const { return cell.on; }
    /// The periodic cell's matrix H (columns: its edges), the walls' lengths on the diagonal.
    Mat3 cell_matrix() const;
    /// dH/dt (m/s) under the walls' velocities and the prescribed shear rates: the diagonal
    /// from the walls, the tilts from (L H)_ab with L's diagonal (v_high - v_low) / H_aa.
    Mat3 cell_rate() const;
    /// The mean flow of the cell's deformation (core/periodic_cell.hpp).
    MeanFlow mean_flow() const;
    /// Perpendicular width of the cell across each axis (m): the distance between the two
    /// faces spanned by the other edges.
    Vec3 cell_widths() const;
    /// Puts every wall under velocity control at rest.
    void fix_all();
    /// Puts every wall under stress control at `stress` (Pa).
    void servo_all(double stress);
};

} // namespace pendular::core
