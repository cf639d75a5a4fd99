#include "io/packing_file.hpp"

#include "core/error.hpp"
#include "drivers/sample_generator.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace pendular::io {
using namespace pendular::core;
using namespace pendular::drivers;

void read_packing(const std::string& path, double density, ParticleStore& p, WallSet& walls) {
    std::ifstream in(path);
    if (!in) throw InputError("sample.packing_file", "cannot open \"" + path + "\"");
    p = ParticleStore{};
    p.density = density;
    bool have_box = false;
    std::array<double, 6> box{};
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos) continue;
        if (line[first] == '#') {
            std::istringstream ss(line.substr(first + 1));
            std::string word;
            if (ss >> word && word == "box") {
                for (auto& b : box) ss >> b;
                have_box = !ss.fail();
            }
            continue;
        }
        std::istringstream ss(line);
        double x, y, z, r;
        if (!(ss >> x >> y >> z >> r) || !std::isfinite(x + y + z + r))
            throw InputError(
                "sample.packing_file",
                fmt::format("{}:{}: expected \"x y z radius\" (four numbers, m)", path, line_no));
        if (r <= 0.0)
            throw InputError("sample.packing_file",
                             fmt::format("{}:{}: radius {:g} m must be > 0", path, line_no, r));
        p.add(Vec3(x, y, z), r);
    }
    if (p.size() < 2)
        throw InputError("sample.packing_file", path + ": at least 2 spheres are needed");
    if (!have_box) {
        for (int a = 0; a < 3; ++a) {
            box[a] = 1e300;
            box[a + 3] = -1e300;
        }
        for (std::size_t i = 0; i < p.size(); ++i)
            for (int a = 0; a < 3; ++a) {
                box[a] = std::min(box[a], p.x[i][a] - p.radius[i]);
                box[a + 3] = std::max(box[a + 3], p.x[i][a] + p.radius[i]);
            }
    }
    for (int a = 0; a < 3; ++a) {
        walls.position[2 * a] = box[a];
        walls.position[2 * a + 1] = box[a + 3];
        if (!(box[a + 3] > box[a]))
            throw InputError("sample.packing_file", path + ": the box has no volume");
    }
    walls.fix_all();
    double r_max = *std::max_element(p.radius.begin(), p.radius.end());
    sort_spatially(p, 2.0 * r_max);
}

void write_packing(const std::string& path, const ParticleStore& p, const WallSet& walls) {
    std::ofstream out(path);
    if (!out) throw OutputError(path, std::strerror(errno));
    out << "# pendular packing: x y z radius (m), one sphere per line\n";
    out << fmt::format("# box {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", walls.position[0],
                       walls.position[2], walls.position[4], walls.position[1], walls.position[3],
                       walls.position[5]);
    for (std::size_t i = 0; i < p.size(); ++i)
        out << fmt::format("{:.17g} {:.17g} {:.17g} {:.17g}\n", p.x[i][0], p.x[i][1], p.x[i][2],
                           p.radius[i]);
    require_written(out, path);
}

} // namespace pendular::io
