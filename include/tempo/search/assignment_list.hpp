// Every assignment of a problem, scored and sorted best first, stored compactly: one byte-
// sized relation per pair and solution in a single array, so that enumerating and ranking
// tens of thousands of assignments (the paper's benchmark) costs no allocation per
// solution. Use it when all assignments are wanted; for the best few, best_assignments or
// ranked_assignments need far less memory. It never reorders the stored relations, only
// an index over them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/core/error.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/search_options.hpp"

namespace tempo {

template <qualitative_algebra Algebra>
class assignment_list {
public:
    using relation = typename Algebra::relation;

    assignment_list() = default;
    /// Ranks `scores.size()` assignments over `pairs`, the relations of the s-th stored at
    /// relations[s * pairs.size() ...], as reported by `report`.
    assignment_list(pair_index pairs, std::vector<relation> relations, std::vector<double> scores,
                    search_report report)
        : pairs_(std::move(pairs)), relations_(std::move(relations)), scores_(std::move(scores)),
          report_(report) {
        if (relations_.size() != scores_.size() * pairs_.size()) {
            throw input_error("assignment_list: " + std::to_string(relations_.size()) +
                              " relations do not make " + std::to_string(scores_.size()) +
                              " assignments of " + std::to_string(pairs_.size()) + " pairs");
        }
        ranking_.resize(scores_.size());
        std::iota(ranking_.begin(), ranking_.end(), std::size_t{0});
        std::sort(ranking_.begin(), ranking_.end(), [&](std::size_t left, std::size_t right) {
            return detail::ranks_before<relation>(scores_[left], relations_of(left), scores_[right],
                                                  relations_of(right));
        });
    }

    [[nodiscard]] std::size_t size() const noexcept { return ranking_.size(); }
    [[nodiscard]] bool empty() const noexcept { return ranking_.empty(); }
    /// The assignment of rank `rank` (0 is the best); valid while the list lives.
    [[nodiscard]] assignment_view<Algebra> operator[](std::size_t rank) const noexcept {
        const std::size_t stored = ranking_[rank];
        return {pairs_, relations_of(stored), scores_[stored]};
    }
    /// What the enumeration did; the list is complete exactly when report().complete().
    [[nodiscard]] const search_report& report() const noexcept { return report_; }

private:
    [[nodiscard]] std::span<const relation> relations_of(std::size_t stored) const noexcept {
        return {relations_.data() + stored * pairs_.size(), pairs_.size()};
    }

    pair_index pairs_;
    std::vector<relation> relations_;
    std::vector<double> scores_;
    std::vector<std::size_t> ranking_;
    search_report report_;
};

/// Every complete assignment of `problem`, best first (ties by the smaller relation
/// sequence in pair order, as every front end orders them). Backward checking is usually
/// the fastest propagation for this.
template <class Propagation = propagation::forward_checking, qualitative_algebra Algebra,
          relation_scorer<Algebra> Scorer>
    requires propagation_policy<Propagation, Algebra>
assignment_list<Algebra> rank_all_assignments(const assignment_problem<Algebra>& problem,
                                              const Scorer& scorer,
                                              const search_options& options = {}) {
    struct collector : null_search_visitor<Algebra> {
        std::vector<typename Algebra::relation> relations;
        std::vector<double> scores;
        void solution(const assignment_view<Algebra>& view) {
            relations.insert(relations.end(), view.relations().begin(), view.relations().end());
            scores.push_back(view.score());
        }
    } found;
    const search_report report =
        enumerate_assignments<Propagation>(problem, scorer, found, options);
    return {problem.pairs(), std::move(found.relations), std::move(found.scores), report};
}

} // namespace tempo
