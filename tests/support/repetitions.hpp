// How many random instances a randomized property test draws. The sanitizer build divides every
// count by TEMPO_TEST_REPETITION_DIVISOR (set by CMake), since each instance runs many times
// slower there: the same property against the same oracle, on fewer instances; learning curves
// there sample every other training-set size.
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
[[nodiscard]] constexpr std::size_t repetitions(std::size_t full,
                                                std::size_t at_least = 1) noexcept {
    const std::size_t scaled = full / repetition_divisor;
    return scaled > at_least ? scaled : at_least;
}

/// The step between the training-set sizes k of a learning curve a test runs: every k, or every
/// other k where instances are divided. The coarser curve's points are the full curve's points
/// at those k (tested in unit-evaluation), so a criterion over them samples the same curve.
inline constexpr std::size_t learning_curve_step = repetition_divisor > 1 ? 2 : 1;

} // namespace tempo::testing
