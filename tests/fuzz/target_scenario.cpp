/// The scenario target: an input is a scenario file, then (after a line "#%set") one --set
/// assignment per line. A first line "#%model" makes it a `pendular model` scenario, else it
/// is a `pendular run` one. Parsed as the CLI parses them, then converted and validated as far
/// as a run goes before it builds its sample: the configuration, the grading, the protocol.
#include "drivers/sample_generator.hpp"
#include "fuzz_target.hpp"
#include "io/dem_scenario.hpp"
#include "io/model_scenario.hpp"
#include "run/experiment.hpp"

#include <fstream>

namespace pendular::fuzz {

namespace {

constexpr const char model_marker[] = "#%model\n";
constexpr const char set_marker[] = "#%set\n";

class ScenarioTarget : public FuzzTarget {
public:
    std::string name() const override { return "scenario"; }

    void run(const std::string& input) override {
        std::string toml = input;
        std::vector<std::string> sets;
        if (const auto at = input.find(set_marker); at != std::string::npos) {
            toml = input.substr(0, at);
            std::string rest = input.substr(at + sizeof set_marker - 1);
            for (std::size_t start = 0; start < rest.size();) {
                auto end = rest.find('\n', start);
                if (end == std::string::npos) end = rest.size();
                sets.push_back(rest.substr(start, end - start));
                start = end + 1;
            }
        }
        // From a file, as the CLI reads it.
        const auto path = scratch_dir() / "scenario.toml";
        std::ofstream(path, std::ios::binary) << toml;
        if (input.rfind(model_marker, 0) == 0) {
            const io::Parameters p = io::load_model_parameters(path.string(), sets);
            io::model_config_from(p);
            return;
        }
        io::Parameters p(io::dem_fields());
        p.load_file(path);
        for (const auto& s : sets) p.apply_set(s);
        const drivers::DemConfig c = io::to_dem_config(p);
        io::to_output_config(p);
        drivers::draw_diameters(c.cloud.grading, 0, c.cloud.seed); // validates the grading
        run::build_protocol(c);
        run::make_run_control(c);
    }
};

} // namespace

std::unique_ptr<FuzzTarget> make_scenario_target() {
    return std::make_unique<ScenarioTarget>();
}

} // namespace pendular::fuzz
