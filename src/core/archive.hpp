#pragma once
/// Archive: a flat binary buffer for checkpoints. Values are written in native byte order
/// (the checkpoint header records it); arrays as a 64-bit count followed by raw elements.
/// The reader throws InputError naming `what` when the buffer ends early or a count is
/// implausible, so a damaged file is refused rather than read as garbage.
#include "core/error.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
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

/// Appends values to a byte buffer, or streams them to a sink: given one, the writer hands
/// it the bytes in pieces of about `chunk` bytes (a large array directly), so that a payload
/// the size of the whole simulation is never held twice in memory.
class ArchiveWriter {
public:
    using Sink = std::function<void(const char*, std::size_t)>;
    ArchiveWriter() = default;
    explicit ArchiveWriter(Sink sink, std::size_t chunk = std::size_t(1) << 20)
        : sink_(std::move(sink)), chunk_(chunk) {}
    /// Raw bytes.
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const char*>(data);
        if (sink_) {
            stream(p, n);
            return;
        }
        buf_.insert(buf_.end(), p, p + n);
    }
    /// Hands the buffered bytes to the sink (nothing without one).
    void flush() {
        if (!sink_ || buf_.empty()) return;
        sink_(buf_.data(), buf_.size());
        buf_.clear();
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
    /// The bytes written (without a sink; with one, those not yet flushed).
    const std::vector<char>& buffer() const { return buf_; }

private:
    // Out of line: GCC 12 inlined into bytes() reports a false buffer overflow in the insert.
    [[gnu::noinline]] void stream(const char* p, std::size_t n) {
        if (n >= chunk_) {
            flush();
            sink_(p, n);
            return;
        }
        buf_.insert(buf_.end(), p, p + n);
        if (buf_.size() >= chunk_) flush();
    }
    std::vector<char> buf_;
    Sink sink_;
    std::size_t chunk_ = 0;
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
