#pragma once
// The bridge-table cache folder of this test process (made by tests/support/test_main.cpp),
// also its scratch folder for files it writes and reads back; removed when the process ends.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace pendular::test {

/// This process's own cache folder, or a subfolder `sub` of it (created).
inline std::string cache_dir(const std::string& sub = "") {
    const char* d = std::getenv("PENDULAR_CACHE_DIR");
    std::filesystem::path p = d && *d ? d : "pendular-test-cache";
    if (!sub.empty()) p /= sub;
    std::filesystem::create_directories(p);
    return p.string();
}

} // namespace pendular::test
