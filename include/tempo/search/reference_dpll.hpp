// The paper's assignment search, literally: Algorithms 1-4 of Dreher et al. (2026) —
// FindAssignments, AssignNext, IsFeasible, ScoreAssignment — as a plain recursive
// backtracking over the pairs in a fixed order, checking each candidate against the
// triangles already decided, then scoring and sorting every assignment. It is the oracle the
// fast search is tested against and the baseline it is benchmarked against; keep it simple
// and readable, never optimise it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/search_concepts.hpp"

namespace tempo::reference {

template <qualitative_algebra Algebra, relation_scorer<Algebra> Scorer>
class dpll {
public:
    using relation = typename Algebra::relation;

    dpll(const assignment_problem<Algebra>& problem, const Scorer& scorer)
        : problem_(problem), scorer_(scorer), assignment_(problem.pairs().size()) {}

    /// Algorithm 1, FindAssignments: all complete assignments, best score first (ties by the
    /// smaller relation sequence in pair order, as the fast search reports them).
    std::vector<scored_assignment<Algebra>> find_assignments() {
        solutions_.clear();
        assign_next(0);
        std::sort(solutions_.begin(), solutions_.end(), [](const found& left, const found& right) {
            if (left.score != right.score) {
                return left.score > right.score;
            }
            return left.relations < right.relations;
        });
        std::vector<scored_assignment<Algebra>> result;
        result.reserve(solutions_.size());
        for (const found& solution : solutions_) {
            result.push_back(
                assignment_view<Algebra>(problem_.pairs(), solution.relations, solution.score)
                    .to_result());
        }
        return result;
    }

private:
    struct found {
        std::vector<relation> relations;
        double score;
    };

    /// Algorithm 2, AssignNext: try every relation of the next pair that is feasible.
    void assign_next(std::size_t pair) {
        if (pair == assignment_.size()) {
            std::vector<relation> relations;
            for (const std::optional<relation>& r : assignment_) {
                relations.push_back(*r);
            }
            solutions_.push_back({relations, score_assignment(relations)});
            return;
        }
        for (const relation r : problem_.pair_domain(pair)) {
            if (is_feasible(pair, r)) {
                assignment_[pair] = r;
                assign_next(pair + 1);
                assignment_[pair].reset();
            }
        }
    }

    /// Algorithm 3, IsFeasible: a := r against every triangle (a, c, b) whose other two pairs
    /// are already assigned.
    [[nodiscard]] bool is_feasible(std::size_t pair, relation r) const {
        const pair_index& pairs = problem_.pairs();
        const auto [a, b] = pairs.endpoints(pair);
        for (std::size_t c = 0; c < pairs.variables(); ++c) {
            if (c == a || c == b) {
                continue;
            }
            const std::optional<relation> a_to_c = oriented(a, c);
            const std::optional<relation> c_to_b = oriented(c, b);
            if (a_to_c && c_to_b && !Algebra::compose(*a_to_c, *c_to_b).contains(r)) {
                return false;
            }
        }
        return true;
    }

    /// Algorithm 4, ScoreAssignment, through the scorer (the paper's is paper_scorer).
    [[nodiscard]] double score_assignment(std::span<const relation> relations) const {
        double score = 0.0;
        for (std::size_t pair = 0; pair < relations.size(); ++pair) {
            score += scorer_.contribution(pair, relations[pair]);
        }
        return score;
    }

    [[nodiscard]] std::optional<relation> oriented(std::size_t from, std::size_t to) const {
        const std::optional<relation> stored = assignment_[problem_.pairs()(from, to)];
        if (!stored || from < to) {
            return stored;
        }
        return Algebra::converse(*stored);
    }

    const assignment_problem<Algebra>& problem_;
    const Scorer& scorer_;
    std::vector<std::optional<relation>> assignment_;
    std::vector<found> solutions_;
};

/// Convenience: the paper's FindAssignments in one call.
template <qualitative_algebra Algebra, relation_scorer<Algebra> Scorer>
std::vector<scored_assignment<Algebra>> find_assignments(const assignment_problem<Algebra>& problem,
                                                         const Scorer& scorer) {
    return dpll<Algebra, Scorer>(problem, scorer).find_assignments();
}

} // namespace tempo::reference
