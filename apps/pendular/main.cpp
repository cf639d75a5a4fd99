/// pendular: DEM and microstructural simulation of wet granular materials (pendular regime).
#include "commands.hpp"
#include "core/error.hpp"

#include <csignal>
#include <fmt/format.h>
#include <iostream>
#include <utility>
#include <vector>

int main(int argc, char** argv) {
    CLI::App app{"pendular: wet granular materials in the pendular regime (DEM + "
                 "microstructural model)"};
    app.set_version_flag("--version", std::string("pendular ") + PENDULAR_VERSION);
    app.require_subcommand(1);

    // The registry of subcommands: one row each.
    std::vector<std::pair<CLI::App*, pendular::cli::Runner>> commands;
    auto add = [&](pendular::cli::Runner r) {
        commands.emplace_back(app.get_subcommands({}).back(), std::move(r));
    };
    add(pendular::cli::register_run(app));
    add(pendular::cli::register_figures(app));
    add(pendular::cli::register_reference(app));
    add(pendular::cli::register_bridge(app));
    add(pendular::cli::register_bridge_curve(app));
    add(pendular::cli::register_model(app));
    add(pendular::cli::register_model_calibrate(app));
    add(pendular::cli::register_model_compare(app));

    // A write past the file size limit (ulimit -f) fails with EFBIG and is reported like a
    // full disk, instead of SIGXFSZ killing the process in the middle of a write.
    std::signal(SIGXFSZ, SIG_IGN);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        for (auto& [sub, runner] : commands)
            if (sub->parsed()) return runner();
    } catch (const pendular::core::InputError& e) {
        std::cerr << "pendular: error: " << e.what() << "\n";
        return 2;
    } catch (const pendular::core::NumericalError& e) {
        std::cerr << "pendular: numerical failure: " << e.what() << "\n";
        return 3;
    } catch (const pendular::core::OutputError& e) {
        std::cerr << "pendular: error: " << e.what() << "\n";
        return 4;
    } catch (const std::exception& e) {
        std::cerr << "pendular: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
