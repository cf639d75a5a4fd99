#include "core/error.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <ostream>

namespace pendular::core {

namespace {
/// `text` with its control characters escaped (\n, \r, \t, \xHH): an InputError's message is
/// one line, even when it quotes what the user wrote (a TOML key or value, an argument, the
/// text a TOML syntax error points at), so that the CLI's "pendular: error: ..." stays one line.
std::string one_line(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n')
            out += "\\n";
        else if (c == '\r')
            out += "\\r";
        else if (c == '\t')
            out += "\\t";
        else if (u < 0x20 || u == 0x7f)
            out += fmt::format("\\x{:02x}", u);
        else
            out += c;
    }
    return out;
}
} // namespace

InputError::InputError(std::string field, const std::string& message)
    : std::runtime_error(one_line(fmt::format("{}: {}", field, message))),
      field_(std::move(field)) {}

OutputError::OutputError(std::string path, const std::string& reason)
    : std::runtime_error(fmt::format("cannot write {}: {}", path, reason)), path_(std::move(path)),
      reason_(reason) {}

void require_written(std::ostream& out, const std::string& path) {
    if (out) {
        errno = 0;
        out.flush();
        if (out) return;
    }
    // Streams keep no error code: errno still holds that of the write that failed (a stream
    // that went bad earlier stopped writing then, with no system call since).
    const int e = errno;
    throw OutputError(path, e != 0 ? std::strerror(e) : "write failed");
}

void require_in_range(const std::string& field, double value, double lo, double hi,
                      const std::string& unit) {
    if (!std::isfinite(value) || value < lo || value > hi) {
        throw InputError(field, fmt::format("value {} is outside the allowed range [{}, {}]{}",
                                            value, lo, hi, unit.empty() ? "" : " " + unit));
    }
}

void require_positive(const std::string& field, double value, const std::string& unit) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw InputError(
            field, fmt::format("value {} must be > 0{}", value, unit.empty() ? "" : " " + unit));
    }
}

} // namespace pendular::core
