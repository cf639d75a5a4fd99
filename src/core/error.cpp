#include "core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace pendular::core {

InputError::InputError(std::string field, const std::string& message)
    : std::runtime_error(fmt::format("{}: {}", field, message)), field_(std::move(field)) {}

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
