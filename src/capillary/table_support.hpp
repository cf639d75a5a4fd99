#pragma once
/// Internal helpers shared by the bridge tables (bridge_table.cpp, volume_bridge_table.cpp):
/// 4-point Lagrange weights on a uniform grid, the cache-key hash, the cache files.
#include "core/archive.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace pendular::capillary::detail {

/// First node and weights of a 4-point (cubic) Lagrange stencil.
struct Stencil {
    int first;
    std::array<double, 4> w;
};

/// Stencil at x (in node units) on a uniform grid of n >= 4 nodes; clamped at the ends.
inline Stencil lagrange4(double x, int n) {
    int i = static_cast<int>(std::floor(x)) - 1;
    i = std::clamp(i, 0, n - 4);
    const double t = x - i;
    return {i,
            {-(t - 1) * (t - 2) * (t - 3) / 6, t * (t - 2) * (t - 3) / 2,
             -t * (t - 1) * (t - 3) / 2, t * (t - 1) * (t - 2) / 6}};
}

/// FNV-1a 64-bit hash (cache file names from the key string).
inline std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

/// Writes a table's nodes (`bytes` raw bytes) and its JSON description to the cache as
/// `bin` and `meta`, atomically: both go to temporary files named after `stem` and this
/// process, then are renamed. Returns false (the table stays in memory only) when the cache
/// is not writable.
inline bool write_table_cache(const std::filesystem::path& cache_dir, const std::string& stem,
                              const std::filesystem::path& bin, const std::filesystem::path& meta,
                              const void* data, std::size_t bytes, const nlohmann::json& j) {
    std::error_code ec;
    std::filesystem::create_directories(cache_dir, ec);
    const std::string tmp = fmt::format("{}.tmp{}", stem, static_cast<long>(::getpid()));
    {
        std::ofstream bo(tmp + ".bin", std::ios::binary);
        bo.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
        std::ofstream mo(tmp + ".json");
        mo << j.dump(2) << "\n";
        if (!bo || !mo) return false;
    }
    std::filesystem::rename(tmp + ".bin", bin, ec);
    if (!ec) std::filesystem::rename(tmp + ".json", meta, ec);
    return !ec;
}

/// Reads a table's cache written by write_table_cache: `meta` must hold `key`, and
/// `fill(meta_json, data_stream)` reads the rest (returning false if it does not match).
/// Returns false, so that the caller builds the table, when a file is missing, unreadable or
/// does not match.
template <class Fill>
bool read_table_cache(const std::string& bin, const std::string& meta, const std::string& key,
                      Fill&& fill) {
    std::ifstream mj(meta);
    std::ifstream bj(bin, std::ios::binary);
    if (!mj || !bj) return false;
    try {
        nlohmann::json j;
        mj >> j;
        return j.at("key").get<std::string>() == key && fill(j, bj);
    } catch (const std::exception&) {
        return false; // unreadable cache
    }
}

/// Reads exactly `nodes.size()` nodes and checks that nothing follows them.
template <class Node> bool read_nodes(std::istream& in, std::vector<Node>& nodes) {
    const auto bytes = static_cast<std::streamsize>(nodes.size() * sizeof(Node));
    in.read(reinterpret_cast<char*>(nodes.data()), bytes);
    return in.gcount() == bytes && in.peek() == std::char_traits<char>::eof();
}

/// What a table gives the cache: its description (the key, format version and checksum are
/// added) and its nodes as raw bytes.
struct CacheImage {
    nlohmann::json meta;
    const void* data;
    std::size_t bytes;
};

/// FNV-1a 64 of a table's node bytes as 16 hex digits: the checksum its description carries
/// as "nodes_fnv1a64", so that a cache damaged without changing its size is detected.
inline std::string nodes_checksum(const CacheImage& image) {
    return fmt::format("{:016x}", core::fnv1a64(image.data, image.bytes));
}

/// The cache protocol both bridge tables share. The table for `key` lives in `cache_dir` as
/// `<prefix>_<hash of key>.bin` (nodes) and `.json` (description, error bound, checksum of
/// the nodes). The cached table is used when its description carries the identical key,
/// `read(table, meta, data)` accepts the rest and the nodes read match the checksum;
/// otherwise `build()` makes it and `describe(table)` gives what is written. A checksum
/// mismatch (a damaged cache) says so on stderr, once, before the rebuild. `cache_file` (the
/// table's member) is set to the file it came from or went to.
template <class Table, class Read, class Build, class Describe>
Table load_or_build(Table cached, std::string Table::*cache_file, const std::string& key,
                    const std::string& cache_dir, const char* prefix, int format_version,
                    Read&& read, Build&& build, Describe&& describe) {
    const std::string stem =
        (std::filesystem::path(cache_dir) / fmt::format("{}_{:016x}", prefix, fnv1a(key))).string();
    const std::string bin = stem + ".bin", meta = stem + ".json";
    bool damaged = false;
    if (read_table_cache(bin, meta, key, [&](const nlohmann::json& j, std::istream& data) {
            if (!read(cached, j, data)) return false;
            damaged = j.at("nodes_fnv1a64").get<std::string>() != nodes_checksum(describe(cached));
            return !damaged;
        })) {
        cached.*cache_file = bin;
        return cached;
    }
    if (damaged)
        std::cerr << "pendular: the bridge table cache " << bin
                  << " does not match its checksum (damaged): rebuilding it\n";
    Table t = build();
    CacheImage image = describe(t);
    image.meta["key"] = key;
    image.meta["format_version"] = format_version;
    image.meta["nodes_fnv1a64"] = nodes_checksum(image);
    if (write_table_cache(cache_dir, stem, bin, meta, image.data, image.bytes, image.meta))
        t.*cache_file = bin;
    return t;
}

} // namespace pendular::capillary::detail
