// Macro benchmark: particle-steps per second of a full DEM step (neighbours, contact pass,
// gather, walls, integration) on a dense dry packing, fixed walls, friction 30 deg, damping 0.2.
//
// The packing comes from a file written by `pendular run --set output.packing_file=...`
// (env PENDULAR_BENCH_PACKING); PENDULAR_BENCH_TILE=a,b,c replicates it a x b x c times
// to make larger dense samples; PENDULAR_BENCH_WET=1 adds the capillary pass (10 kPa suction,
// bridges at every contact); PENDULAR_BENCH_LAW picks the contact law (default
// linear-coulomb; hertz-mindlin with E = 8.2 GPa, nu = 0.25, the contact-law study's grains),
// PENDULAR_BENCH_ROLLING its rolling friction (default 0: none); PENDULAR_BENCH_SKIN sets the
// Verlet skin (fraction of the mean radius, default: that of `pendular run`);
// PENDULAR_BENCH_ENERGY=1 tracks the energy balance as `pendular run` does. Threads:
// OMP_NUM_THREADS. See bench/README.md.
#include "capillary/capillary_pass.hpp"
#include "contact/registry.hpp"
#include "drivers/protocol.hpp"
#include "drivers/sample_generator.hpp"
#include "drivers/simulation.hpp"
#include "io/dem_scenario.hpp"
#include "io/packing_file.hpp"
#include "run/experiment.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdlib>
#include <sstream>

using namespace pendular;
using namespace pendular::contact;
using namespace pendular::drivers;
using namespace pendular::io;
using namespace pendular::run;

namespace {

Simulation load_sample() {
    const char* path = std::getenv("PENDULAR_BENCH_PACKING");
    if (!path) throw std::runtime_error("set PENDULAR_BENCH_PACKING to a packing file");
    Simulation base;
    io::read_packing(path, 2600.0, base.particles, base.walls);
    int tile[3] = {1, 1, 1};
    if (const char* t = std::getenv("PENDULAR_BENCH_TILE")) {
        std::stringstream ss(t);
        char comma;
        ss >> tile[0] >> comma >> tile[1] >> comma >> tile[2];
    }
    Simulation sim;
    const Vec3 len(base.walls.length(0), base.walls.length(1), base.walls.length(2));
    for (int a = 0; a < tile[0]; ++a)
        for (int b = 0; b < tile[1]; ++b)
            for (int c = 0; c < tile[2]; ++c)
                for (std::size_t i = 0; i < base.particles.size(); ++i)
                    sim.particles.add(base.particles.x[i] +
                                          Vec3(a * len[0], b * len[1], c * len[2]),
                                      base.particles.radius[i]);
    for (int ax = 0; ax < 3; ++ax) {
        sim.walls.position[2 * ax] = base.walls.position[2 * ax];
        sim.walls.position[2 * ax + 1] = base.walls.position[2 * ax] + tile[ax] * len[ax];
    }
    sim.walls.fix_all();
    sort_spatially(sim.particles, 1e-4);
    const DemConfig defaults = io::default_dem_config();
    ContactParams params = defaults.contact; // E = 150 MPa, Kt/Kn = 0.5, 30 deg
    const char* law_env = std::getenv("PENDULAR_BENCH_LAW");
    const std::string law = law_env ? law_env : "linear-coulomb";
    if (law == "hertz-mindlin") { // the contact-law study's grains (docs/contact-laws.md)
        params.young_modulus = 8.2e9;
        params.poisson_ratio = 0.25;
    }
    if (const char* mu_r = std::getenv("PENDULAR_BENCH_ROLLING"))
        params.rolling_friction = std::atof(mu_r);
    sim.contact = make_contact_pass(law, params);
    sim.damping = 0.2;
    double r_mean = 0.0;
    for (double r : sim.particles.radius) r_mean += r;
    r_mean /= double(sim.particles.size());
    const char* skin = std::getenv("PENDULAR_BENCH_SKIN");
    sim.neighbors.set_skin((skin ? std::atof(skin) : defaults.verlet_skin) * r_mean);
    if (const char* wet = std::getenv("PENDULAR_BENCH_WET"); wet && std::string(wet) == "1") {
        // The paper's capillary law (10 kPa suction) with a bridge at every contact.
        capillary::CapillaryPassSpec spec;
        spec.law.r_min =
            *std::min_element(sim.particles.radius.begin(), sim.particles.radius.end());
        spec.law.r_max =
            *std::max_element(sim.particles.radius.begin(), sim.particles.radius.end());
        sim.extra_passes.push_back(capillary::make_capillary_pass(spec));
    }
    if (const char* energy = std::getenv("PENDULAR_BENCH_ENERGY"))
        sim.track_energy = std::string(energy) == "1";
    choose_time_step(sim, make_run_control(io::default_dem_config()));
    sim.refresh_neighbors();
    return sim;
}

template <class T> double bytes(const std::vector<T>& v) {
    return double(v.capacity() * sizeof(T));
}

// Memory held by the per-sphere and the per-pair arrays (capacities, so reserve slack
// counts), per sphere and per pair; the contact pass's sums and thread plan count per sphere.
void memory_counters(const Simulation& sim, benchmark::State& state) {
    const auto& p = sim.particles;
    const double sphere = bytes(p.x) + bytes(p.v) + bytes(p.w) + bytes(p.f) + bytes(p.torque) +
                          bytes(p.radius) + bytes(p.mass) + bytes(p.inv_mass) +
                          bytes(p.inv_inertia) + bytes(sim.pairs.csr_offset) +
                          double(sim.contact->scratch_bytes());
    const auto& t = sim.pairs;
    const double pair = bytes(t.i) + bytes(t.j) + bytes(t.normal) + bytes(t.gap) + bytes(t.shear) +
                        bytes(t.bridge) + bytes(t.bridge_volume) + bytes(t.rupture_gap) +
                        bytes(t.f_cap_contact) + bytes(t.bridge_slot) + bytes(t.f_cap) +
                        bytes(t.load) + bytes(t.csr_contact);
    state.counters["bytes_per_sphere"] = sphere / double(p.size());
    state.counters["bytes_per_pair"] = pair / double(t.size());
}

void BM_DemStep(benchmark::State& state) {
    Simulation sim = load_sample();
    for (int s = 0; s < 200; ++s) sim.advance(); // warm up, settle the tiling seams
    const long rebuilds0 = sim.neighbors.rebuilds();
    for (auto _ : state) sim.advance();
    long touching = 0;
    for (double g : sim.pairs.gap) touching += g < 0;
    state.SetItemsProcessed(state.iterations() * long(sim.particles.size()));
    state.counters["spheres"] = double(sim.particles.size());
    state.counters["dt"] = sim.dt;
    state.counters["pairs"] = double(sim.pairs.size());
    state.counters["contacts"] = double(touching);
    long wall_touching = 0;
    for (double o : sim.wall_contacts.overlap) wall_touching += o > 0;
    state.counters["wall_contacts"] = double(wall_touching);
    long bridges = 0;
    for (auto b : sim.pairs.bridge) bridges += b;
    state.counters["bridges"] = double(bridges);
    state.counters["rebuilds"] = double(sim.neighbors.rebuilds() - rebuilds0);
    memory_counters(sim, state);
}
// Wall-clock time (not the main thread's CPU time), the clock the YADE comparison uses.
BENCHMARK(BM_DemStep)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// A step that rebuilds the neighbour lists (cell grid, pair merge, CSR, wall candidates):
// minus BM_DemStep, the cost of one rebuild, to weigh against the skin's pairs per step.
void BM_DemStepWithRebuild(benchmark::State& state) {
    Simulation sim = load_sample();
    for (int s = 0; s < 200; ++s) sim.advance();
    for (auto _ : state) {
        sim.neighbors.invalidate();
        sim.advance();
    }
    state.SetItemsProcessed(state.iterations() * long(sim.particles.size()));
    state.counters["pairs"] = double(sim.pairs.size());
}
BENCHMARK(BM_DemStepWithRebuild)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
