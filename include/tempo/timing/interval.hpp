// A closed time interval [start, end] in seconds, the unit every other part of tempo builds
// on. It is a plain value: validation is explicit (check_interval) so that loaders can name
// the demonstration and action that hold a bad interval.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"

namespace tempo {

struct interval {
    double start{};
    double end{};

    [[nodiscard]] constexpr double length() const noexcept { return end - start; }
    [[nodiscard]] constexpr double midpoint() const noexcept { return 0.5 * (start + end); }

    friend constexpr bool operator==(const interval&, const interval&) = default;
};

/// True when both ends are finite and end > start.
[[nodiscard]] inline bool is_valid(const interval& span) noexcept {
    return std::isfinite(span.start) && std::isfinite(span.end) && span.end > span.start;
}

/// Throws input_error naming `what` (e.g. "interval a", "demonstration 3, left hand, action 2")
/// and the offending values unless the interval is valid.
inline void check_interval(const interval& span, std::string_view what) {
    if (is_valid(span)) {
        return;
    }
    std::string reason;
    if (!std::isfinite(span.start) || !std::isfinite(span.end)) {
        reason = "its ends must be finite";
    } else {
        reason = "its end must be greater than its start";
    }
    throw input_error(std::string(what) + " = [" + format_number(span.start) + ", " +
                      format_number(span.end) + "] is not a valid interval: " + reason);
}

} // namespace tempo
