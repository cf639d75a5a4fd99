#pragma once
/// Static-hypothesis homogenisation (spec section 3; Liao et al. 1997 as used in the paper):
/// fabric A = (N/V) sum_a w_a l^a (x) l^a, mean force f^a = sigma A^-1 l^a (eq. 37 with A per
/// unit volume), sigma = (N/V) sum_a w_a f^a (x) l^a (eq. 38), strain
/// eps = sym(B^-1 sum_a w_a l^a (x) delta^a) with B = sum_a w_a l^a (x) l^a (eq. 36).
/// Branch vectors are l^a = l_a n^a with fixed directions n^a of the quadrature.
#include "core/math.hpp"
#include "model/quadrature.hpp"

#include <vector>

namespace pendular::model {
using namespace pendular::core;

/// Fabric tensor per unit volume A = rho sum_a w_a l_a^2 n^a (x) n^a (1/m), rho = N/V (1/m^3).
Mat3 fabric_tensor(const SphereRule& rule, const std::vector<double>& lengths, double rho);

/// Static-hypothesis mean force on a plane f = sigma A^-1 l (N) for the stress sigma (Pa).
Vec3 static_force(const Mat3& sigma, const Mat3& fabric_inverse, const Vec3& branch);

/// Stress of plane forces sigma = rho sum_a w_a sym(f^a (x) l^a) (Pa).
Mat3 stress_from_forces(const SphereRule& rule, const std::vector<Vec3>& forces,
                        const std::vector<double>& lengths, double rho);

/// Strain of plane relative displacements (approach positive, compression-positive strain)
/// eps = sym(B^-1 sum_a w_a l^a (x) delta^a) (-).
Mat3 strain_from_displacements(const SphereRule& rule, const std::vector<Vec3>& displacements,
                               const std::vector<double>& lengths);

/// Capillary stress sigma_cap = -rho sum_a w_a F_cap^a l_a n^a (x) n^a (Pa; tensile, so
/// negative in the compression-positive convention; eq. 39).
Mat3 capillary_stress(const SphereRule& rule, const std::vector<double>& capillary_forces,
                      const std::vector<double>& lengths, double rho);

} // namespace pendular::model
