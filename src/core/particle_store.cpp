#include "core/particle_store.hpp"

namespace pendular::core {

void ParticleStore::reserve(std::size_t n) {
    for (auto* a : {&x, &v, &w, &f, &torque}) a->reserve(n);
    for (auto* a : {&radius, &mass, &inv_mass, &inv_inertia}) a->reserve(n);
}

void ParticleStore::add(const Vec3& position, double r) {
    x.push_back(position);
    v.push_back(Vec3::Zero());
    w.push_back(Vec3::Zero());
    f.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    radius.push_back(r);
    mass.push_back(0.0);
    inv_mass.push_back(0.0);
    inv_inertia.push_back(0.0);
    const std::size_t i = size() - 1;
    mass[i] = 4.0 / 3.0 * pi * r * r * r * density;
    inv_mass[i] = 1.0 / mass[i];
    inv_inertia[i] = 1.0 / (0.4 * mass[i] * r * r);
}

void ParticleStore::update_mass(const std::vector<double>& scale) {
    for (std::size_t i = 0; i < size(); ++i) {
        const double r = radius[i];
        mass[i] = 4.0 / 3.0 * pi * r * r * r * density;
        const double s = scale.empty() ? 1.0 : scale[i];
        inv_mass[i] = 1.0 / (s * mass[i]);
        inv_inertia[i] = 1.0 / (s * 0.4 * mass[i] * r * r);
    }
}

double ParticleStore::solid_volume() const {
    double vol = 0.0;
    for (double r : radius) vol += 4.0 / 3.0 * pi * r * r * r;
    return vol;
}

} // namespace pendular::core
