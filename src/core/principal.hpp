#pragma once
/// Principal values of symmetric tensors.
#include "core/math.hpp"

namespace pendular::core {

/// Eigenvalues of a symmetric 3x3 tensor, sorted descending (s1 >= s2 >= s3).
Vec3 principal_values(const Mat3& t);

/// Principal value whose eigenvector is closest to axis `axis` (0=x,1=y,2=z), and the mean of
/// the other two: for a triaxial test along Y these are the axial and lateral components.
struct AxialLateral {
    double axial;   ///< principal value along (closest to) the axis
    double lateral; ///< mean of the two other principal values
};
AxialLateral axial_lateral_principal(const Mat3& t, int axis);

} // namespace pendular::core
