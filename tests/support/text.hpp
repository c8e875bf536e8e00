// Substring checks for tests that look for a phrase in a message or in written output.
#pragma once

#include <string_view>

namespace tempo::testing {

/// Whether `part` occurs in `text`.
inline bool contains(std::string_view text, std::string_view part) {
    return text.find(part) != std::string_view::npos;
}

} // namespace tempo::testing
