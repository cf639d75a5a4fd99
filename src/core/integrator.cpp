#include "core/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pendular {

namespace {
inline double damped(double force, double v_mid, double damping) {
    // Branch-free: the sign of F v changes at random from sphere to sphere, so a branch here
    // mispredicts about half the time (measured: 18 % of a step before, see bench/README.md).
    const double s = force * v_mid;
    const double sign = double(s > 0.0) - double(s < 0.0);
    return force * (1.0 - damping * sign);
}
} // namespace

void leapfrog_step(ParticleStore& p, double dt, double damping) {
    const std::size_t n = p.size();
    if (n == 0) return;
    // Raw component pointers (a Vec3 array is 3 n packed doubles): through the vectors the
    // compiler must reload every data pointer after each store, and the loop stays scalar.
    double* __restrict x = p.x.data()->data();
    double* __restrict v = p.v.data()->data();
    double* __restrict w = p.w.data()->data();
    const double* __restrict f = p.f.data()->data();
    const double* __restrict tq = p.torque.data()->data();
    const double* __restrict inv_mass = p.inv_mass.data();
    const double* __restrict inv_inertia = p.inv_inertia.data();
    // Blocks of spheres: the per-sphere inverse masses spread to one per component, then one
    // flat loop over the block's components that the compiler runs on several at once.
    constexpr std::size_t block = 64;
    const std::size_t n_blocks = (n + block - 1) / block;
#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < n_blocks; ++b) {
        const std::size_t first = b * block, count = std::min(block, n - first);
        double im[3 * block], ii[3 * block];
        for (std::size_t s = 0; s < count; ++s)
            for (std::size_t k = 0; k < 3; ++k) {
                im[3 * s + k] = inv_mass[first + s];
                ii[3 * s + k] = inv_inertia[first + s];
            }
        const std::size_t q0 = 3 * first;
        for (std::size_t q = 0; q < 3 * count; ++q) {
            const double fd = damped(f[q0 + q], v[q0 + q] + 0.5 * dt * f[q0 + q] * im[q], damping);
            v[q0 + q] += dt * fd * im[q];
            const double td =
                damped(tq[q0 + q], w[q0 + q] + 0.5 * dt * tq[q0 + q] * ii[q], damping);
            w[q0 + q] += dt * td * ii[q];
            x[q0 + q] += dt * v[q0 + q];
        }
    }
}

double critical_time_step(const ParticleStore& p, double young_modulus) {
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double k = 2.0 * young_modulus * p.radius[i];
        dt = std::min(dt, std::sqrt(1.0 / (p.inv_mass[i] * k)));
    }
    return dt;
}

} // namespace pendular
