/// The packing target: an input is a packing file ("x y z radius" lines, "# box" comment),
/// read as `pendular run` reads sample.packing_file.
#include "core/particle_store.hpp"
#include "core/wall_set.hpp"
#include "fuzz_target.hpp"
#include "io/packing_file.hpp"

#include <fstream>

namespace pendular::fuzz {

namespace {

class PackingTarget : public FuzzTarget {
public:
    std::string name() const override { return "packing"; }

    void run(const std::string& input) override {
        const auto path = scratch_dir() / "packing.txt";
        std::ofstream(path, std::ios::binary) << input;
        core::ParticleStore p;
        core::WallSet walls;
        io::read_packing(path.string(), 2650.0, p, walls);
    }
};

} // namespace

std::unique_ptr<FuzzTarget> make_packing_target() {
    return std::make_unique<PackingTarget>();
}

} // namespace pendular::fuzz
