#pragma once
// Errors for bad input. Every refusal names the offending field and value so a
// user can find the wrong line in their set-up without a debugger.

#include <Eigen/Core>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace aobest {

/// Thrown when a parameter, pose, gain or geometry is unusable. `field()` is
/// the dotted path of the offending member (e.g. "noise.translation_sigma_m").
class InvalidInput : public std::invalid_argument {
public:
    InvalidInput(std::string field, std::string message)
        : std::invalid_argument("aobest: " + field + ": " + message), field_(std::move(field)),
          message_(std::move(message)) {}

    [[nodiscard]] const std::string& field() const noexcept { return field_; }
    /// What is wrong with the field, without the field's name.
    [[nodiscard]] const std::string& message() const noexcept { return message_; }

private:
    std::string field_;
    std::string message_;
};

namespace detail {

/// The shortest text that reads back as the same value (e.g. "0.005", "nan").
template <class T>
[[nodiscard]] std::string describe(const T& value) {
    if constexpr (std::is_floating_point_v<T>) {
        char buffer[64];
        const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
        return ec == std::errc{} ? std::string(buffer, end) : std::string("?");
    } else {
        std::ostringstream out;
        out << value;
        return out.str();
    }
}

[[noreturn]] inline void refuse(std::string_view field, const std::string& value, std::string_view requirement) {
    throw InvalidInput(std::string(field), "value " + value + " " + std::string(requirement));
}

}  // namespace detail

/// Refuses NaN and infinity.
inline void require_finite(std::string_view field, double value) {
    if (!std::isfinite(value)) detail::refuse(field, detail::describe(value), "is not a finite number");
}

/// Refuses values that are not finite or not strictly positive.
inline void require_positive(std::string_view field, double value) {
    require_finite(field, value);
    if (!(value > 0.0)) detail::refuse(field, detail::describe(value), "must be > 0");
}

/// Refuses values that are not finite or negative.
inline void require_non_negative(std::string_view field, double value) {
    require_finite(field, value);
    if (value < 0.0) detail::refuse(field, detail::describe(value), "must be >= 0");
}

/// Refuses values outside the half-open interval (lo, hi].
inline void require_in_left_open(std::string_view field, double value, double lo, double hi) {
    require_finite(field, value);
    if (!(value > lo && value <= hi))
        detail::refuse(field, detail::describe(value),
                       "must lie in (" + detail::describe(lo) + ", " + detail::describe(hi) + "]");
}

/// Refuses a count of zero.
inline void require_nonzero_count(std::string_view field, std::size_t value) {
    if (value == 0) detail::refuse(field, "0", "must be at least 1");
}

/// Refuses an Eigen object holding NaN or infinity; names the first bad entry.
template <class Derived>
void require_finite_entries(std::string_view field, const Derived& matrix) {
    for (Eigen::Index i = 0; i < matrix.size(); ++i) {
        const double v = matrix.data()[i];
        if (!std::isfinite(v))
            detail::refuse(std::string(field) + "[" + std::to_string(i) + "]", detail::describe(v),
                           "is not a finite number");
    }
}

}  // namespace aobest
