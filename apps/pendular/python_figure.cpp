#include "python_figure.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace pendular::cli {

namespace {
/// The folder that holds the pendular_figures package: PREFIX/share/pendular/python next to an
/// installed binary (PREFIX/bin/pendular), else the source tree's (a binary in its build tree).
std::filesystem::path figures_python_dir() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto installed = exe.parent_path().parent_path() / "share" / "pendular" / "python";
        if (std::filesystem::exists(installed / "pendular_figures", ec)) return installed;
    }
    return std::filesystem::path(PENDULAR_SOURCE_DIR) / "python";
}

std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}
} // namespace

int run_python_figure(const std::string& module, const std::vector<std::string>& args) {
    const char* env_python = std::getenv("PENDULAR_PYTHON");
    std::string python = env_python ? env_python : "/usr/bin/python3";
    const std::filesystem::path pydir = figures_python_dir();
    std::string cmd = "PYTHONPATH=" + shell_quote(pydir.string()) + "${PYTHONPATH:+:$PYTHONPATH} " +
                      shell_quote(python) + " -m pendular_figures." + module;
    for (const auto& a : args) cmd += " " + shell_quote(a);
    int rc = std::system(cmd.c_str());
    if (rc != 0)
        std::cerr << "pendular: warning: figure module " << module
                  << " failed (is python3-matplotlib installed?); CSV outputs are complete\n";
    return rc;
}

} // namespace pendular::cli
