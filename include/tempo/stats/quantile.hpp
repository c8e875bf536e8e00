// Sample quantiles by linear interpolation between order statistics (Hyndman & Fan 1996,
// definition 7, the default of R and NumPy): the p-quantile of n sorted values x₀ ≤ … ≤ xₙ₋₁
// is x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋) with h = p (n − 1), so p = 0 and 1 give the extremes
// and a single value is every quantile of itself.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <string>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"

namespace tempo {

/// The `probability`-quantile of `sorted` (ascending); input_error when it is empty or
/// `probability` is not in [0, 1].
[[nodiscard]] inline double quantile_of_sorted(std::span<const double> sorted, double probability) {
    if (sorted.empty()) {
        throw input_error("quantile_of_sorted: no values");
    }
    if (!(probability >= 0.0 && probability <= 1.0)) {
        throw input_error("quantile_of_sorted: probability " + format_number(probability) +
                          " is not in [0, 1]");
    }
    const double position = probability * double(sorted.size() - 1);
    const std::size_t below = static_cast<std::size_t>(std::floor(position));
    if (below + 1 >= sorted.size()) {
        return sorted.back();
    }
    const double fraction = position - double(below);
    return sorted[below] + fraction * (sorted[below + 1] - sorted[below]);
}

} // namespace tempo
