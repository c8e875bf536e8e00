// How many random instances a randomized property test draws. The sanitizer build divides every
// count by TEMPO_TEST_REPETITION_DIVISOR (set by CMake), since each instance runs many times
// slower there: the same property against the same oracle, on fewer instances.
#pragma once

#include <cstddef>

#ifndef TEMPO_TEST_REPETITION_DIVISOR
#define TEMPO_TEST_REPETITION_DIVISOR 1
#endif

namespace tempo::testing {

inline constexpr std::size_t repetition_divisor = TEMPO_TEST_REPETITION_DIVISOR;
static_assert(repetition_divisor > 0, "TEMPO_TEST_REPETITION_DIVISOR must be positive");

/// `full` divided by the build's divisor, and never less than `at_least`: a trial loop whose
/// instances cycle through cases (sizes, kinds) passes the number of cases, so that every case
/// is still drawn.
[[nodiscard]] constexpr std::size_t repetitions(std::size_t full, std::size_t at_least = 1) noexcept {
    const std::size_t scaled = full / repetition_divisor;
    return scaled > at_least ? scaled : at_least;
}

} // namespace tempo::testing
