// Small formatting helpers for error messages: numbers are printed in their shortest exact
// form so that a message names the value the user actually passed. Never used on hot paths.
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace tempo {

/// The shortest decimal text that reads back as exactly `value` ("nan", "inf" spelled out).
inline std::string format_number(double value) {
    if (std::isnan(value)) {
        return "nan";
    }
    if (std::isinf(value)) {
        return value > 0 ? "inf" : "-inf";
    }
    char buffer[32];
    const std::to_chars_result written = std::to_chars(buffer, buffer + sizeof buffer, value);
    return written.ec == std::errc{} ? std::string(buffer, written.ptr) : std::string("?");
}

} // namespace tempo
