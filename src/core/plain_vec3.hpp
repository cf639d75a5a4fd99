#pragma once
/// PlainVec3: a 3-vector as three doubles with value semantics, for the loops that the
/// compiler runs on several pairs at once (SIMD). Eigen's types and arrays passed by
/// pointer keep the vectoriser from turning a lane's components into registers; this does not.
#include <cstddef>

namespace pendular::core {

struct PlainVec3 {
    double x, y, z;

    /// Lane l of three arrays of components (structure of arrays).
    template <std::size_t N> static PlainVec3 lane(const double (&a)[3][N], std::size_t l) {
        return {a[0][l], a[1][l], a[2][l]};
    }
    /// Writes lane l of three arrays of components.
    template <std::size_t N> void to_lane(double (&a)[3][N], std::size_t l) const {
        a[0][l] = x;
        a[1][l] = y;
        a[2][l] = z;
    }
    friend PlainVec3 operator+(PlainVec3 a, PlainVec3 b) {
        return {a.x + b.x, a.y + b.y, a.z + b.z};
    }
    friend PlainVec3 operator-(PlainVec3 a, PlainVec3 b) {
        return {a.x - b.x, a.y - b.y, a.z - b.z};
    }
    friend PlainVec3 operator*(double s, PlainVec3 a) { return {s * a.x, s * a.y, s * a.z}; }
    friend double dot(PlainVec3 a, PlainVec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
    friend PlainVec3 cross(PlainVec3 a, PlainVec3 b) {
        return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    }
};

} // namespace pendular::core
