// What the assignment search works on: n variables (actions), a domain of relations for each
// unordered pair, and the degree of every (pair, relation). Domains are kept in the pair's
// orientation (relation of the lower to the higher variable); accessors take either
// orientation and convert. Validation raises input_error naming the pair and the value.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/pair_index.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"

namespace tempo {

template <qualitative_algebra Algebra>
class assignment_problem {
public:
    using algebra = Algebra;
    using relation = typename Algebra::relation;
    using relation_set = typename Algebra::relation_set;

    assignment_problem() = default;

    /// `variables` variables, every pair free to take any relation.
    explicit assignment_problem(std::size_t variables)
        : pairs_(variables), domains_(pairs_.size(), Algebra::universe()) {}

    [[nodiscard]] std::size_t variables() const noexcept { return pairs_.variables(); }
    [[nodiscard]] const pair_index& pairs() const noexcept { return pairs_; }

    /// The relations variable i may have to variable j.
    [[nodiscard]] relation_set domain(std::size_t i, std::size_t j) const {
        const relation_set stored = domains_[pairs_.at(i, j)];
        return i < j ? stored : Algebra::converse(stored);
    }
    /// The domain of pair `pair`, oriented from its lower to its higher variable.
    [[nodiscard]] relation_set pair_domain(std::size_t pair) const noexcept {
        return domains_[pair];
    }
    [[nodiscard]] const std::vector<relation_set>& pair_domains() const noexcept {
        return domains_;
    }

    /// Narrows the relations of i to j to those also in `allowed`.
    void restrict(std::size_t i, std::size_t j, relation_set allowed) {
        domains_[pairs_.at(i, j)] &= i < j ? allowed : Algebra::converse(allowed);
    }
    /// Fixes the relation of i to j (a pre-assignment).
    void assign(std::size_t i, std::size_t j, relation r) { restrict(i, j, relation_set{r}); }

private:
    pair_index pairs_;
    std::vector<relation_set> domains_;
};

/// The degree in [0, 1] to which each relation holds for each pair, e.g. from the relation
/// assessment of demonstrations. Unset degrees are 0.
template <qualitative_algebra Algebra>
class degree_table {
public:
    using relation = typename Algebra::relation;

    degree_table() = default;
    explicit degree_table(std::size_t variables)
        : pairs_(variables), degrees_(pairs_.size() * Algebra::relation_count, 0.0) {}

    [[nodiscard]] std::size_t variables() const noexcept { return pairs_.variables(); }
    [[nodiscard]] const pair_index& pairs() const noexcept { return pairs_; }

    /// Sets the degree of "i r j" (equivalently of "j converse(r) i").
    void set(std::size_t i, std::size_t j, relation r, double degree) {
        const std::size_t pair = pairs_.at(i, j);
        if (!std::isfinite(degree) || degree < 0.0 || degree > 1.0) {
            throw input_error("degree of (" + std::to_string(i) + ", " + std::to_string(j) +
                              ") = " + format_number(degree) + " is not in [0, 1]");
        }
        degrees_[slot(pair, i < j ? r : Algebra::converse(r))] = degree;
    }
    [[nodiscard]] double operator()(std::size_t i, std::size_t j, relation r) const {
        const std::size_t pair = pairs_.at(i, j);
        return degrees_[slot(pair, i < j ? r : Algebra::converse(r))];
    }
    /// The degree of `r` for pair `pair` in its own orientation (unchecked).
    [[nodiscard]] double of_pair(std::size_t pair, relation r) const noexcept {
        return degrees_[slot(pair, r)];
    }

private:
    [[nodiscard]] static std::size_t slot(std::size_t pair, relation r) noexcept {
        return pair * Algebra::relation_count + static_cast<std::size_t>(r);
    }

    pair_index pairs_;
    std::vector<double> degrees_;
};

} // namespace tempo
