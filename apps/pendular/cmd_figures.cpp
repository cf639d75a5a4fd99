/// `pendular figures OUTDIR`: the figures of a run (PNG + the CSV behind each).
#include "commands.hpp"
#include "core/error.hpp"
#include "python_figure.hpp"

#include <filesystem>

namespace pendular::cli {
using namespace pendular::core;

Runner register_figures(CLI::App& app) {
    auto outdir = std::make_shared<std::string>();
    auto* sub = app.add_subcommand("figures", "Draw the figures of a run into OUTDIR/figures");
    sub->add_option("outdir", *outdir, "output directory of a `pendular run`")->required();
    return [outdir] {
        if (!std::filesystem::exists(std::filesystem::path(*outdir) / "series.csv"))
            throw InputError("OUTDIR", "no series.csv in \"" + *outdir + "\"");
        return run_python_figure("run_figures", {*outdir}) == 0 ? 0 : 1;
    };
}

} // namespace pendular::cli
