#pragma once
/// Error types. Every user-facing error names the object/field and the allowed range.
#include <iosfwd>
#include <stdexcept>
#include <string>

namespace pendular::core {

/// Invalid user input (scenario key, CLI flag, function argument).
class InputError : public std::runtime_error {
public:
    /// @param field  the key or argument name, e.g. "capillary.suction"
    /// @param message what is wrong and the allowed range
    InputError(std::string field, const std::string& message);
    /// The offending key or argument.
    const std::string& field() const { return field_; }

private:
    std::string field_;
};

/// A run that went numerically wrong (NaN, blow-up); the message names step, particle, quantity.
class NumericalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A file that could not be written (disk full, file size limit, permissions): the message is
/// one line, "cannot write PATH: REASON". Output folders are not user input, so a run that
/// meets one stops with its own exit code, its last complete checkpoint intact.
class OutputError : public std::runtime_error {
public:
    /// @param path   the file
    /// @param reason the system's reason (strerror), e.g. "No space left on device"
    OutputError(std::string path, const std::string& reason);
    /// The file that could not be written.
    const std::string& path() const { return path_; }
    /// The system's reason.
    const std::string& reason() const { return reason_; }

private:
    std::string path_, reason_;
};

/// Flushes `out` and throws OutputError for `path` unless every write to it succeeded; the
/// reason is errno's text (that of the write that failed: ENOSPC, EFBIG, EIO...).
void require_written(std::ostream& out, const std::string& path);

/// Throws InputError unless lo <= value <= hi (and value is finite).
void require_in_range(const std::string& field, double value, double lo, double hi,
                      const std::string& unit = "");
/// Throws InputError unless value > 0 (and finite).
void require_positive(const std::string& field, double value, const std::string& unit = "");

} // namespace pendular::core
