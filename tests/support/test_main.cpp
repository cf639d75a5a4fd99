// main() of every C++ test executable: GoogleTest's, plus a bridge-table cache of the process's
// own. ctest runs each test case in its own process, so each test starts from an empty cache
// in a folder no other test (and no earlier run, and nothing in $HOME) writes to: what it
// measures never depends on tables left by something else. The folder is passed as
// PENDULAR_CACHE_DIR, which the tables (BridgeTable::default_cache_dir) and the CLI children
// read, and removed at the end.
#include <filesystem>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <string>
#include <unistd.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    const std::filesystem::path cache = std::filesystem::path(::testing::TempDir()) /
                                        ("pendular-test-cache-" + std::to_string(::getpid()));
    std::filesystem::remove_all(cache); // a folder left by a killed process with the same id
    std::filesystem::create_directories(cache);
    ::setenv("PENDULAR_CACHE_DIR", cache.c_str(), 1);
    const int rc = RUN_ALL_TESTS();
    std::filesystem::remove_all(cache);
    return rc;
}
