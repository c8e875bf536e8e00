// Numbering of the unordered pairs {i, j} of n variables, the search's variables. Pair
// (i, j) with i < j holds the relation of i to j; the numbering is row by row, so pair
// indices grow with i and then with j. Small and constexpr-friendly; never throws on the
// unchecked path.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"

namespace tempo {

class pair_index {
public:
    pair_index() = default;
    explicit pair_index(std::size_t variables)
        : variables_(variables), ids_(variables * variables) {
        for (std::size_t i = 0; i < variables; ++i) {
            for (std::size_t j = i + 1; j < variables; ++j) {
                ids_[i * variables + j] = ids_[j * variables + i] = ends_.size();
                ends_.emplace_back(i, j);
            }
        }
    }

    [[nodiscard]] std::size_t variables() const noexcept { return variables_; }
    [[nodiscard]] std::size_t size() const noexcept { return ends_.size(); }

    /// The pair {i, j}, i ≠ j, in either order (unchecked).
    [[nodiscard]] std::size_t operator()(std::size_t i, std::size_t j) const noexcept {
        return ids_[i * variables_ + j];
    }
    /// Like operator(), but raises input_error for equal or out-of-range variables.
    [[nodiscard]] std::size_t at(std::size_t i, std::size_t j) const {
        if (i >= variables_ || j >= variables_ || i == j) {
            throw input_error("pair (" + std::to_string(i) + ", " + std::to_string(j) +
                              ") is not a pair of distinct variables among " +
                              std::to_string(variables_));
        }
        return (*this)(i, j);
    }
    /// The variables (i, j), i < j, of pair `pair`.
    [[nodiscard]] std::pair<std::size_t, std::size_t> endpoints(std::size_t pair) const noexcept {
        return ends_[pair];
    }

private:
    std::size_t variables_ = 0;
    std::vector<std::size_t> ids_;
    std::vector<std::pair<std::size_t, std::size_t>> ends_;
};

} // namespace tempo
