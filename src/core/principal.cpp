#include "core/principal.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace pendular::core {

Vec3 principal_values(const Mat3& t) {
    Eigen::SelfAdjointEigenSolver<Mat3> solver(0.5 * (t + t.transpose()), Eigen::EigenvaluesOnly);
    Vec3 ev = solver.eigenvalues(); // ascending
    return Vec3(ev[2], ev[1], ev[0]);
}

AxialLateral axial_lateral_principal(const Mat3& t, int axis) {
    Eigen::SelfAdjointEigenSolver<Mat3> solver(0.5 * (t + t.transpose()));
    const Vec3 ev = solver.eigenvalues();
    const Mat3 vec = solver.eigenvectors();
    int best = 0;
    for (int k = 1; k < 3; ++k) {
        if (std::abs(vec(axis, k)) > std::abs(vec(axis, best))) best = k;
    }
    double other = 0.0;
    for (int k = 0; k < 3; ++k) {
        if (k != best) other += ev[k];
    }
    return {ev[best], 0.5 * other};
}

} // namespace pendular::core
