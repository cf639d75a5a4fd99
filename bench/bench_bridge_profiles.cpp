// Reads bridges "ratio u_star theta_deg delta1_deg" (YADE's solveLiqBridge.py conventions:
// u_star = du R2/gamma, lengths in R2) one per line on stdin, solves each with the exact
// solver (repeating it for timing) and prints one JSON object per line in YADE's normalisation
// (dist/R2, vol/R2^3, force/(2 pi gamma R2), delta2 in deg) plus solutions_per_s.
// Used by bench/bridge_vs_yade.py. Optional arguments: rtol, max_step.
#include "capillary/laplace_young_solver.hpp"
#include "core/math.hpp"

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::capillary;

int main(int argc, char** argv) {
    SolverOptions options; // argv[1], argv[2]: optional rtol (default 1e-10) and max_step
    if (argc > 1) {
        options.rtol = std::stod(argv[1]);
        options.atol = 1e-2 * options.rtol;
    }
    if (argc > 2) options.max_step = std::stod(argv[2]);
    double ratio, u_star, theta_deg, delta1_deg;
    while (std::cin >> ratio >> u_star >> theta_deg >> delta1_deg) {
        // ours is in units of R1: s = du R1/gamma = u_star / ratio
        const LaplaceYoungSolver solver({ratio, u_star / ratio, deg_to_rad(theta_deg)}, options);
        ProfileSolution p = solver.profile(deg_to_rad(delta1_deg));
        int reps = 0;
        const auto t0 = std::chrono::steady_clock::now();
        double elapsed = 0;
        while (elapsed < 0.05) {
            p = solver.profile(deg_to_rad(delta1_deg));
            ++reps;
            elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        nlohmann::json j{{"valid", p.valid},
                         {"dist", p.gap / ratio},
                         {"vol", p.volume / (ratio * ratio * ratio)},
                         {"force", p.force / (2 * pi * ratio)},
                         {"delta2", rad_to_deg(p.d2)},
                         {"solutions_per_s", reps / elapsed}};
        std::cout << j.dump() << std::endl;
    }
    return 0;
}
