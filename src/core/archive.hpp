#pragma once
/// Archive: a flat binary buffer for checkpoints. Values are written in native byte order
/// (the checkpoint header records it); arrays as a 64-bit count followed by raw elements.
/// The reader throws InputError naming `what` when the buffer ends early or a count is
/// implausible, so a damaged file is refused rather than read as garbage.
#include "core/error.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace pendular::core {

/// 64-bit FNV-1a hash of `n` bytes (checksum of checkpoint payloads).
inline std::uint64_t fnv1a64(const void* data, std::size_t n,
                             std::uint64_t h = 0xcbf29ce484222325ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
        h ^= p[k];
        h *= 0x100000001b3ull;
    }
    return h;
}

/// Appends values to a byte buffer.
class ArchiveWriter {
public:
    /// Raw bytes.
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const char*>(data);
        buf_.insert(buf_.end(), p, p + n);
    }
    /// One trivially copyable value (double, integers, Eigen fixed-size vectors, PODs).
    template <class T> void put(const T& v) {
        static_assert(std::is_trivially_destructible_v<T>, "put() needs a plain value");
        bytes(&v, sizeof(T));
    }
    /// A vector of plain values: count then elements.
    template <class T> void put_vector(const std::vector<T>& v) {
        put<std::uint64_t>(v.size());
        if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
    }
    /// A string: length then characters.
    void put_string(const std::string& s) {
        put<std::uint64_t>(s.size());
        bytes(s.data(), s.size());
    }
    const std::vector<char>& buffer() const { return buf_; }

private:
    std::vector<char> buf_;
};

/// Reads values back in the order they were written.
class ArchiveReader {
public:
    /// @param what names the source in errors (e.g. the checkpoint file)
    ArchiveReader(const char* data, std::size_t size, std::string what)
        : p_(data), end_(data + size), what_(std::move(what)) {}
    /// Raw bytes.
    void bytes(void* out, std::size_t n) {
        if (std::size_t(end_ - p_) < n)
            throw InputError("--resume", what_ + ": truncated checkpoint data");
        std::memcpy(out, p_, n);
        p_ += n;
    }
    /// One plain value.
    template <class T> T get() {
        T v;
        bytes(&v, sizeof(T));
        return v;
    }
    /// Reads into `v` (plain value).
    template <class T> void get(T& v) { bytes(&v, sizeof(T)); }
    /// A vector of plain values.
    template <class T> void get_vector(std::vector<T>& v) {
        const auto n = get<std::uint64_t>();
        if (n > std::size_t(end_ - p_) / sizeof(T))
            throw InputError("--resume", what_ + ": damaged checkpoint (array size)");
        v.resize(n);
        if (n) bytes(v.data(), n * sizeof(T));
    }
    /// A string.
    std::string get_string() {
        const auto n = get<std::uint64_t>();
        if (n > std::size_t(end_ - p_))
            throw InputError("--resume", what_ + ": damaged checkpoint (string size)");
        std::string s(n, '\0');
        bytes(s.data(), n);
        return s;
    }
    /// Reads a section tag and checks it (catches a writer/reader mismatch early).
    void expect(std::uint32_t tag, const char* section) {
        if (get<std::uint32_t>() != tag)
            throw InputError("--resume",
                             what_ + ": damaged checkpoint (section " + std::string(section) + ")");
    }
    /// True when every byte was read.
    bool at_end() const { return p_ == end_; }
    const std::string& what() const { return what_; }

private:
    const char* p_;
    const char* end_;
    std::string what_;
};

} // namespace pendular::core
