#pragma once
/// Meniscus fusion: the pendular assumption (each bridge joins two grains only) fails when the
/// wetted caps of two bridges on one sphere overlap. The paper ignores it; this measures it.
#include "drivers/simulation.hpp"

namespace pendular::analysis {
using namespace pendular::drivers;

/// Fraction of bridges whose wetted cap on either sphere overlaps another bridge's cap on the
/// same sphere: filling angles d_a + d_b larger than the angle between the two branch
/// directions. Filling angles are estimated from each bridge's volume and gap with the
/// toroidal approximation at the Derjaguin radius (wetted circle radius a = R* sin d*,
/// then d_i = asin(a / R_i)); 0 when there are no bridges.
double fused_meniscus_fraction(const Simulation& sim, double contact_angle_deg);

} // namespace pendular::analysis
