#pragma once
/// The reference contact pass: a contact law over the pair table in its plainest form, serial,
/// one call of Law::eval per pair on Eigen vectors, no blocks, lanes, SIMD or thread plan. It is
/// the oracle that tests hold every fast contact path against (ContactPass::compute with the
/// gather, compute_summed; every build), and it is written apart from them: it shares the law
/// and nothing else.
#include "contact/contact_law.hpp"
#include "contact/rolling_resistance.hpp"
#include "core/particle_store.hpp"
#include "neighbor/contact_table.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pendular::contact {
using namespace pendular::core;
using namespace pendular::neighbor;

/// The dashpots and rolling resistance of the reference (0: none): gamma of c = gamma
/// sqrt(m* k) (contact/dashpot.hpp) and mu_r (contact/rolling_resistance.hpp).
struct ReferenceExtras {
    double gamma = 0.0;
    double rolling_friction = 0.0;
};

/// The law on one touching pair, as its contract defines the step: the elastic update, the
/// normal dashpot -c_n v_n, then the Coulomb slide if the spring passes the cap (limit from
/// the normal force, at least 0), and the tangential dashpot -c_t v_t if it does not slide;
/// returns the force on j, Fn n + spring (+ tangential dashpot). `v_contact` is the relative
/// velocity of the contact points, `m_star` the reduced inertial mass; `fn_out` receives Fn.
template <ContactLaw Law>
Vec3 reference_pair_force(const Law& law, double ri, double rj, double overlap, double previous,
                          const Vec3& n, const Vec3& du, Vec3& spring, double gamma = 0.0,
                          const Vec3& v_contact = Vec3::Zero(), double m_star = 0.0,
                          double* fn_out = nullptr) {
    PlainVec3 s{spring.x(), spring.y(), spring.z()};
    double fn = law.elastic(ri, rj, overlap, previous, {du.x(), du.y(), du.z()}, s);
    const double vn = v_contact.dot(n);
    if (gamma > 0.0) fn -= gamma * std::sqrt(m_star * law.normal_stiffness(ri, rj, overlap)) * vn;
    const double cap = law.slip_limit(std::max(fn, 0.0));
    const double s2 = dot(s, s);
    const bool sliding = s2 > cap * cap;
    if (sliding) Law::slide(cap, s2, s);
    spring = Vec3(s.x, s.y, s.z);
    Vec3 f = fn * n + spring;
    if (gamma > 0.0 && !sliding)
        f -= gamma * std::sqrt(m_star * law.tangential_stiffness(ri, rj, overlap)) *
             (v_contact - vn * n);
    if (fn_out) *fn_out = fn;
    return f;
}

/// One contact step on every pair of `t`, as the contact pass defines it: the geometry (unit
/// normal i -> j, gap), the spring turned with the contact plane (tilt of the normal, then the
/// mean spin about it, projected onto the new plane, length kept), the tangential displacement
/// of the contact point (arms radius - overlap / 2) and the law; a pair that does not touch
/// loses its spring; with `extras`, the dashpots and the rolling moment. Writes t.normal,
/// t.gap, t.shear, t.rolling, and sets `force` and `torque` (per sphere) to the sums of the
/// pairs' forces and moments, in pair order.
template <ContactLaw Law>
void reference_contact_forces(const Law& law, const ParticleStore& p, ContactTable& t, double dt,
                              std::vector<Vec3>& force, std::vector<Vec3>& torque,
                              const ReferenceExtras& extras = {}) {
    force.assign(p.size(), Vec3::Zero());
    torque.assign(p.size(), Vec3::Zero());
    if (extras.rolling_friction > 0.0) t.track_rolling();
    for (std::size_t c = 0; c < t.size(); ++c) {
        const std::size_t i = t.i[c], j = t.j[c];
        const double ri = p.radius[i], rj = p.radius[j];
        Vec3 d = p.x[j] - p.x[i];
        Vec3 image_velocity = Vec3::Zero(); // a periodic image's: dH/dt n
        if (const std::size_t k = t.first_crossing(c);
            k < t.cross_pair.size() && t.cross_pair[k] == c) {
            d += t.cross_shift(k);
            image_velocity = t.cross_shift_rate(k);
        }
        const double distance = d.norm();
        const Vec3 n = d / distance;
        const Vec3 n_old = t.normal[c];
        const double previous = -t.gap[c]; // the previous step's overlap (<= 0: none)
        t.normal[c] = n;
        t.gap[c] = distance - ri - rj;
        if (!(t.gap[c] < 0.0)) {
            t.shear[c].setZero();
            if (!t.rolling.empty()) t.rolling[c].setZero();
            continue;
        }
        const double overlap = -t.gap[c];
        // The spring turned rigidly with the contact: a rotation by n_old x n (the tilt), then
        // by the mean spin about n over the step, to first order each; back in the plane.
        const auto turned = [&](Vec3 s) {
            const double length = s.norm();
            s -= s.cross(n_old.cross(n));
            s -= s.cross((0.5 * dt * (p.w[i] + p.w[j]).dot(n)) * n);
            s -= s.dot(n) * n;
            if (s.norm() > 0.0) s *= length / s.norm();
            return s;
        };
        Vec3 s = turned(t.shear[c]);
        // Contact point velocities: x_i + a_i n on i, x_j - a_j n on j.
        const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
        const Vec3 v_rel =
            (p.v[j] + image_velocity - aj * p.w[j].cross(n)) - (p.v[i] + ai * p.w[i].cross(n));
        const Vec3 du = dt * (v_rel - v_rel.dot(n) * n);
        const double m_star = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
        double fn = 0.0;
        const Vec3 f = reference_pair_force(law, ri, rj, overlap, previous, n, du, s, extras.gamma,
                                            v_rel, m_star, &fn);
        t.shear[c] = s;
        force[j] += f;
        force[i] -= f;
        torque[j] += (-aj * n).cross(f);
        torque[i] += (ai * n).cross(-f);
        if (extras.rolling_friction > 0.0) {
            // The rolling moment on j: turned with the plane, loaded by the relative rotation
            // in the plane, capped at mu_r R* Fn; its opposite on i.
            const RollingResistance roll{extras.rolling_friction};
            const double rs = RollingResistance::rolling_radius(ri, rj);
            const double kr = roll.stiffness(law.normal_stiffness(ri, rj, overlap), rs);
            const Vec3 dw = p.w[j] - p.w[i];
            Vec3 m = turned(t.rolling[c]) - kr * dt * (dw - dw.dot(n) * n);
            const double limit = roll.limit(fn, rs);
            if (m.squaredNorm() > limit * limit) m *= limit / m.norm();
            t.rolling[c] = m;
            torque[j] += m;
            torque[i] -= m;
        }
    }
}

} // namespace pendular::contact
