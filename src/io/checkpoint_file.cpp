#include "io/checkpoint_file.hpp"

#include "core/archive.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <unistd.h>

namespace pendular::io {
using namespace pendular::core;

namespace {

constexpr char magic[8] = {'P', 'N', 'D', 'L', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t byte_order_mark = 0x01020304;
constexpr std::size_t header_size = 8 + 4 + 4 + 8 + 8;

void write_all(int fd, const char* p, std::size_t n, const std::string& path) {
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            throw OutputError(path, std::strerror(errno));
        }
        p += w;
        n -= std::size_t(w);
    }
}

} // namespace

void write_checkpoint_file(const std::filesystem::path& path, const std::vector<char>& payload) {
    write_checkpoint_file(path, [&](ArchiveWriter& a) { a.bytes(payload.data(), payload.size()); });
}

void write_checkpoint_file(const std::filesystem::path& path,
                           const std::function<void(ArchiveWriter&)>& fill) {
    const std::filesystem::path tmp = path.string() + ".tmp";
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw OutputError(tmp.string(), std::strerror(errno));
    try {
        // The header's place first; the payload streams after it, counted and hashed.
        const std::array<char, header_size> blank{};
        write_all(fd, blank.data(), blank.size(), tmp.string());
        static_assert(header_size == sizeof magic + 4 + 4 + 8 + 8);
        std::uint64_t size = 0, sum = fnv1a64(nullptr, 0);
        ArchiveWriter payload([&](const char* p, std::size_t n) {
            write_all(fd, p, n, tmp.string());
            size += n;
            sum = fnv1a64(p, n, sum);
        });
        fill(payload);
        payload.flush();
        std::array<char, header_size> head{};
        std::memcpy(head.data(), magic, sizeof magic);
        std::memcpy(head.data() + 8, &checkpoint_format_version, 4);
        std::memcpy(head.data() + 12, &byte_order_mark, 4);
        std::memcpy(head.data() + 16, &size, 8);
        std::memcpy(head.data() + 24, &sum, 8);
        if (::lseek(fd, 0, SEEK_SET) != 0) throw OutputError(tmp.string(), std::strerror(errno));
        write_all(fd, head.data(), head.size(), tmp.string());
        if (::fsync(fd) != 0) throw OutputError(tmp.string(), std::strerror(errno));
        const int closed = ::close(fd);
        fd = -1;
        if (closed != 0) throw OutputError(tmp.string(), std::strerror(errno));
    } catch (...) {
        if (fd >= 0) ::close(fd);
        // The incomplete file goes (it would hold the space of a full disk); the older
        // checkpoints are untouched: nothing is pruned before a new one is complete.
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw OutputError(path.string(), ec.message());
    }
    // Make the rename itself durable.
    const int dir = ::open(path.parent_path().empty() ? "." : path.parent_path().c_str(),
                           O_RDONLY | O_DIRECTORY);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

std::vector<char> read_checkpoint_file(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("--resume", "cannot read checkpoint " + name);
    std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (data.size() < header_size || std::memcmp(data.data(), magic, sizeof magic) != 0)
        throw InputError("--resume", name + " is not a pendular checkpoint (bad magic)");
    ArchiveReader head(data.data() + 8, header_size - 8, name);
    const auto version = head.get<std::uint32_t>();
    const auto bom = head.get<std::uint32_t>();
    const auto size = head.get<std::uint64_t>();
    const auto sum = head.get<std::uint64_t>();
    if (version != checkpoint_format_version)
        throw InputError("--resume",
                         fmt::format("{} has checkpoint format version {}, this pendular reads "
                                     "version {} only: resume it with the pendular that wrote it",
                                     name, version, checkpoint_format_version));
    if (bom != byte_order_mark)
        throw InputError("--resume", name + " was written on a machine of another byte order");
    if (size != data.size() - header_size)
        throw InputError("--resume",
                         fmt::format("{} is damaged: {} payload bytes expected, {} present", name,
                                     size, data.size() - header_size));
    if (fnv1a64(data.data() + header_size, size) != sum)
        throw InputError("--resume", name + " is damaged: checksum mismatch");
    data.erase(data.begin(), data.begin() + header_size); // (no second copy of the payload)
    return data;
}

std::filesystem::path checkpoint_path(const std::filesystem::path& outdir, long step) {
    return outdir / fmt::format("checkpoint_{:012d}.pndl", step);
}

std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& outdir) {
    std::vector<std::filesystem::path> out;
    if (!std::filesystem::is_directory(outdir)) return out;
    for (const auto& e : std::filesystem::directory_iterator(outdir)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".pndl")
            out.push_back(e.path());
    }
    // Zero-padded step numbers: name order is step order.
    std::sort(out.rbegin(), out.rend());
    return out;
}

void prune_checkpoints(const std::filesystem::path& outdir, long keep) {
    const auto all = list_checkpoints(outdir);
    for (std::size_t k = std::size_t(std::max(keep, 1L)); k < all.size(); ++k)
        std::filesystem::remove(all[k]);
}

} // namespace pendular::io
