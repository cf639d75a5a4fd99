#pragma once
/// Error types. Every user-facing error names the object/field and the allowed range.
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

/// Throws InputError unless lo <= value <= hi (and value is finite).
void require_in_range(const std::string& field, double value, double lo, double hi,
                      const std::string& unit = "");
/// Throws InputError unless value > 0 (and finite).
void require_positive(const std::string& field, double value, const std::string& unit = "");

} // namespace pendular::core
