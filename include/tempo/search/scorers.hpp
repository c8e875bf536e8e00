// The two relation_scorer models: the paper's score (the sum of the assigned relations'
// degrees, counting only relations other than before and after, which say only that two
// actions do not interact) and the plain sum of degrees.
#pragma once

#include <cstddef>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"

namespace tempo {

/// Sum of the degrees of all assigned relations.
template <qualitative_algebra Algebra>
class degree_sum_scorer {
public:
    explicit degree_sum_scorer(const degree_table<Algebra>& degrees) noexcept : degrees_(&degrees) {}

    [[nodiscard]] double contribution(std::size_t pair, typename Algebra::relation r) const noexcept {
        return degrees_->of_pair(pair, r);
    }

private:
    const degree_table<Algebra>* degrees_;
};

/// The paper's ScoreAssignment: the sum of degrees of assigned relations other than before
/// and after (Dreher et al. 2026, Algorithm 4).
template <qualitative_algebra Algebra>
    requires requires { Algebra::relation::before; Algebra::relation::after; }
class paper_scorer {
public:
    explicit paper_scorer(const degree_table<Algebra>& degrees) noexcept : degrees_(&degrees) {}

    [[nodiscard]] double contribution(std::size_t pair, typename Algebra::relation r) const noexcept {
        if (r == Algebra::relation::before || r == Algebra::relation::after) {
            return 0.0;
        }
        return degrees_->of_pair(pair, r);
    }

private:
    const degree_table<Algebra>* degrees_;
};

} // namespace tempo
