#pragma once
// Running the CLI from a test: the exact exit status, so that a child killed by a signal
// fails the test instead of passing as exit code 0.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

namespace pendular::test {

/// The status of a child as a shell reports it in $?: its exit code when it exited, 128 + n
/// when signal n killed it (a shell that runs the command as a child reports the same 128 + n
/// as its own exit code), -1 when the status is neither (popen or system failed). Reading
/// WEXITSTATUS alone gives 0 for a child killed by a signal.
inline int exit_status(int status) {
    if (status == -1) return -1;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
    return -1;
}

/// Exit status (see exit_status) and output of a shell command.
struct CliResult {
    int status;
    std::string out;
};

/// Runs `command` through the shell (popen) and reads its standard output.
inline CliResult run_shell(const std::string& command) {
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return {-1, ""};
    std::string out;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    return {exit_status(pclose(pipe)), out};
}

/// Runs the pendular binary with `args`, standard error merged into the output.
inline CliResult run_cli(const std::string& args) {
    return run_shell(std::string(PENDULAR_BINARY) + " " + args + " 2>&1");
}

/// std::system with the exact exit status (see exit_status).
inline int run_system(const std::string& command) {
    return exit_status(std::system(command.c_str()));
}

} // namespace pendular::test
