// The two relation_scorer models: the paper's score (the sum of the assigned relations'
// degrees, counting only relations other than before and after, which say only that two
// actions do not interact) and the plain sum of degrees; and the assignment_score policies
// that make a scorer from a degree table, so that a caller chooses the score as a type.
#pragma once

#include <concepts>
#include <cstddef>
#include <string_view>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/search/search_concepts.hpp"

namespace tempo {

/// Sum of the degrees of all assigned relations.
template <qualitative_algebra Algebra>
class degree_sum_scorer {
public:
    explicit degree_sum_scorer(const degree_table<Algebra>& degrees) noexcept
        : degrees_(&degrees) {}

    [[nodiscard]] double contribution(std::size_t pair,
                                      typename Algebra::relation r) const noexcept {
        return degrees_->of_pair(pair, r);
    }

private:
    const degree_table<Algebra>* degrees_;
};

/// The paper's ScoreAssignment: the sum of degrees of assigned relations other than before
/// and after (Dreher et al. 2026, Algorithm 4).
template <qualitative_algebra Algebra>
    requires requires {
        Algebra::relation::before;
        Algebra::relation::after;
    }
class paper_scorer {
public:
    explicit paper_scorer(const degree_table<Algebra>& degrees) noexcept : degrees_(&degrees) {}

    [[nodiscard]] double contribution(std::size_t pair,
                                      typename Algebra::relation r) const noexcept {
        if (r == Algebra::relation::before || r == Algebra::relation::after) {
            return 0.0;
        }
        return degrees_->of_pair(pair, r);
    }

private:
    const degree_table<Algebra>* degrees_;
};

/// A way of scoring assignments: given the degrees of a problem's relations, the scorer the
/// search ranks by; `name` is what messages and the command line call it.
template <class Score>
concept assignment_score =
    std::copy_constructible<Score> &&
    requires(const Score& score, const degree_table<interval_algebra>& degrees) {
        { score.scorer(degrees) } -> relation_scorer<interval_algebra>;
        { Score::name } -> std::convertible_to<std::string_view>;
    };

/// The sum of the degrees of all assigned relations (degree_sum_scorer), < and > included: the
/// assignment the demonstrations support best. tempo's default, because the paper's score
/// gives a pair seen as < in 60 % and o in 40 % of the demonstrations 0.4 for o and nothing for
/// <, so its best assignment realises minority relations wherever they are consistent (the
/// README's table shows what that costs on KIT task 5).
struct degree_sum_score {
    static constexpr std::string_view name = "degree_sum";

    template <qualitative_algebra Algebra>
    [[nodiscard]] degree_sum_scorer<Algebra> scorer(
        const degree_table<Algebra>& degrees) const noexcept {
        return degree_sum_scorer<Algebra>(degrees);
    }
};

/// The paper's ScoreAssignment (paper_scorer; Dreher et al. 2026, Algorithm 4): < and > count
/// nothing.
struct paper_score {
    static constexpr std::string_view name = "paper";

    template <qualitative_algebra Algebra>
    [[nodiscard]] paper_scorer<Algebra> scorer(
        const degree_table<Algebra>& degrees) const noexcept {
        return paper_scorer<Algebra>(degrees);
    }
};

} // namespace tempo
