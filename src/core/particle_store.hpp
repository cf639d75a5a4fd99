#pragma once
/// ParticleStore: spheres, one array per property, addressed by index (never by pointer), so a
/// later domain decomposition (local + ghost ranges over MPI) changes no physics code.
#include "core/math.hpp"

#include <cstddef>
#include <vector>

namespace pendular::core {

/// Sphere state in SI units. Index i addresses the same sphere in every array.
struct ParticleStore {
    std::vector<Vec3> x;             ///< centre position (m)
    std::vector<Vec3> v;             ///< velocity (m/s)
    std::vector<Vec3> w;             ///< angular velocity (rad/s)
    std::vector<Vec3> f;             ///< resultant force of the current step (N)
    std::vector<Vec3> torque;        ///< resultant torque of the current step (N m)
    std::vector<double> radius;      ///< radius (m)
    std::vector<double> mass;        ///< physical mass (kg), 4/3 pi r^3 rho
    std::vector<double> inv_mass;    ///< inverse inertial mass (1/kg), density scaling included
    std::vector<double> inv_inertia; ///< inverse moment of inertia (1/(kg m^2)), scaling included
    double density = 2600.0;         ///< grain density (kg/m^3)

    /// Number of spheres.
    std::size_t size() const { return x.size(); }
    /// Reserves room for n spheres in every array (no growth slack once they are added).
    void reserve(std::size_t n);
    /// Appends a sphere at rest; mass and inertia follow from the radius and `density`.
    void add(const Vec3& position, double r);
    /// Recomputes mass and inertia from the radii (after radius growth); `scale[i]` (optional,
    /// empty = 1) multiplies the inertial mass of sphere i (density scaling).
    void update_mass(const std::vector<double>& scale = {});
    /// Total solid volume (m^3).
    double solid_volume() const;
};

} // namespace pendular::core
