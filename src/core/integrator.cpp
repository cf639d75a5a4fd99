#include "core/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>

namespace pendular::core {

namespace {
constexpr std::size_t block = 64;

/// Spheres of blocks [first_block, last_block): each block's inverse masses spread to one per
/// component, then one flat loop over its components that the compiler runs on several at
/// once. Raw component pointers (a Vec3 array is 3 n packed doubles), passed as parameters:
/// through the vectors or a lambda's captures the compiler must reload every pointer after
/// each store, and the loop stays scalar.
/// `flow` (periodic cell, else null): damping on the velocity less the mean flow (a template
/// flag, so that the walls' loop stays the plain one).
template <bool with_flow>
void integrate_blocks(std::size_t first_block, std::size_t last_block, std::size_t n, double dt,
                      double damping, double* __restrict x, double* __restrict v,
                      double* __restrict w, const double* __restrict f, const double* __restrict tq,
                      const double* __restrict inv_mass, const double* __restrict inv_inertia,
                      const MeanFlow* flow) {
    for (std::size_t b = first_block; b < last_block; ++b) {
        const std::size_t first = b * block, count = std::min(block, n - first);
        double im[3 * block], ii[3 * block], um[3 * block];
        for (std::size_t s = 0; s < count; ++s)
            for (std::size_t k = 0; k < 3; ++k) {
                im[3 * s + k] = inv_mass[first + s];
                ii[3 * s + k] = inv_inertia[first + s];
            }
        if constexpr (with_flow)
            for (std::size_t s = 0; s < count; ++s) {
                const double* xs = x + 3 * (first + s);
                const Vec3 u = flow->at(Vec3(xs[0], xs[1], xs[2]));
                for (std::size_t k = 0; k < 3; ++k) um[3 * s + k] = u[k];
            }
        const std::size_t q0 = 3 * first;
        for (std::size_t q = 0; q < 3 * count; ++q) {
            const double v_damped = with_flow ? v[q0 + q] - um[q] : v[q0 + q];
            const double fd =
                cundall_damped(f[q0 + q], v_damped + 0.5 * dt * f[q0 + q] * im[q], damping);
            v[q0 + q] += dt * fd * im[q];
            const double td =
                cundall_damped(tq[q0 + q], w[q0 + q] + 0.5 * dt * tq[q0 + q] * ii[q], damping);
            w[q0 + q] += dt * td * ii[q];
            x[q0 + q] += dt * v[q0 + q];
        }
    }
}
/// leapfrog_step's parallel region.
void leapfrog_region(ParticleStore& p, double dt, double damping, ThreadBalance& balance,
                     const std::function<void(std::size_t, std::size_t)>& before,
                     const MeanFlow* flow) {
    if (p.size() == 0) return;
    balance.prepare(omp_get_max_threads());
    int used = 1;
#pragma omp parallel
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
        if (t == 0) used = nt;
        leapfrog_team(p, dt, damping, balance, t, nt, before, flow);
    }
    balance.update(used);
}
} // namespace

void leapfrog_step(ParticleStore& p, double dt, double damping, ThreadBalance& balance) {
    leapfrog_step(p, dt, damping, balance, std::function<void(std::size_t, std::size_t)>{});
}

void leapfrog_step(ParticleStore& p, double dt, double damping, ThreadBalance& balance,
                   const MeanFlow& flow) {
    leapfrog_region(p, dt, damping, balance, {}, &flow);
}

void leapfrog_step(ParticleStore& p, double dt, double damping, ThreadBalance& balance,
                   const std::function<void(std::size_t, std::size_t)>& before) {
    leapfrog_region(p, dt, damping, balance, before, nullptr);
}

void leapfrog_team(ParticleStore& p, double dt, double damping, ThreadBalance& balance, int thread,
                   int threads, const std::function<void(std::size_t, std::size_t)>& before,
                   const MeanFlow* flow) {
    const std::size_t n = p.size();
    if (n == 0) return;
    const std::size_t n_blocks = (n + block - 1) / block;
    balanced_range(
        balance, n_blocks, thread, threads, [&](std::size_t first_block, std::size_t last_block) {
            if (before && first_block < last_block)
                before(first_block * block, std::min(n, last_block * block));
            const auto run = [&](auto integrate) {
                integrate(first_block, last_block, n, dt, damping, p.x.data()->data(),
                          p.v.data()->data(), p.w.data()->data(), p.f.data()->data(),
                          p.torque.data()->data(), p.inv_mass.data(), p.inv_inertia.data(), flow);
            };
            if (flow)
                run(integrate_blocks<true>);
            else
                run(integrate_blocks<false>);
        });
}

} // namespace pendular::core
