// The front ends of the assignment search: every complete, contradiction-free assignment of
// one basic relation to each pair of variables, enumerated (with a visitor, or counting
// only) or the k best by branch and bound, each a mode of the one engine
// (search_engine.hpp), with the propagation a policy type:
// count_assignments<propagation::backward_checking>(problem).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/backward_checking.hpp"
#include "tempo/search/forward_checking.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/search_engine.hpp"
#include "tempo/search/search_options.hpp"

namespace tempo {

/// A propagation policy: a type naming, for each algebra, a propagator of the one engine.
template <class Propagation, class Algebra>
concept propagation_policy =
    qualitative_algebra<Algebra> &&
    requires { typename Propagation::template propagator<Algebra>; } &&
    detail::search_propagator<typename Propagation::template propagator<Algebra>, Algebra> &&
    requires {
        { Propagation::name } -> std::convertible_to<std::string_view>;
    };

namespace detail {

/// Ties between equal scores are broken by the lexicographically smaller relation sequence
/// (in pair order), so every front end reports the same order.
template <class Relation>
[[nodiscard]] bool ranks_before(double left_score, std::span<const Relation> left,
                                double right_score, std::span<const Relation> right) noexcept {
    if (left_score != right_score) {
        return left_score > right_score;
    }
    return std::lexicographical_compare(left.begin(), left.end(), right.begin(), right.end());
}

struct counting_mode {
    static constexpr bool scored = false;
    static constexpr bool count_only = true;
    static constexpr bool bounded = false;
    std::size_t count = 0;
    [[nodiscard]] double contribution(std::size_t, auto) const noexcept { return 0.0; }
    [[nodiscard]] double threshold() const noexcept {
        return -std::numeric_limits<double>::infinity();
    }
    [[nodiscard]] static constexpr std::size_t tie_limit() noexcept { return 0; }
    [[nodiscard]] double best_score() const noexcept {
        return -std::numeric_limits<double>::infinity();
    }
    void add_solutions(std::size_t solutions) noexcept { count += solutions; }
    template <class Relations>
    void solution(const Relations&, double) noexcept {
        ++count;
    }
};

template <class Scorer>
struct visiting_mode {
    static constexpr bool scored = true;
    static constexpr bool count_only = false;
    static constexpr bool bounded = false;
    const Scorer* scorer;
    double best = -std::numeric_limits<double>::infinity();
    [[nodiscard]] double contribution(std::size_t pair, auto r) const {
        return scorer->contribution(pair, r);
    }
    [[nodiscard]] double threshold() const noexcept {
        return -std::numeric_limits<double>::infinity();
    }
    [[nodiscard]] static constexpr std::size_t tie_limit() noexcept { return 0; }
    [[nodiscard]] double best_score() const noexcept { return best; }
    void add_solutions(std::size_t) noexcept {}
    template <class Relations>
    void solution(const Relations&, double score) noexcept {
        best = std::max(best, score);
    }
};

/// Runs `mode` on the engine with the propagation `Propagation`.
template <class Propagation, qualitative_algebra Algebra, search_mode<Algebra> Mode,
          search_visitor<Algebra> Visitor>
search_report run_search(const assignment_problem<Algebra>& problem, Mode& mode, Visitor& visitor,
                         const search_options& options) {
    search_engine<Algebra, typename Propagation::template propagator<Algebra>> engine(problem);
    return engine.run(mode, visitor, options);
}

} // namespace detail

/// Every complete assignment of `problem`, each passed to `visitor.solution` with its score.
template <class Propagation = propagation::forward_checking, qualitative_algebra Algebra,
          relation_scorer<Algebra> Scorer, search_visitor<Algebra> Visitor>
    requires propagation_policy<Propagation, Algebra>
search_report enumerate_assignments(const assignment_problem<Algebra>& problem,
                                    const Scorer& scorer, Visitor& visitor,
                                    const search_options& options = {}) {
    detail::visiting_mode<Scorer> mode{&scorer};
    return detail::run_search<Propagation>(problem, mode, visitor, options);
}

/// The number of complete assignments (report.solutions), without materialising any.
template <class Propagation = propagation::forward_checking, qualitative_algebra Algebra>
    requires propagation_policy<Propagation, Algebra>
search_report count_assignments(const assignment_problem<Algebra>& problem,
                                const search_options& options = {}) {
    detail::counting_mode mode;
    null_search_visitor<Algebra> visitor;
    return detail::run_search<Propagation>(problem, mode, visitor, options);
}

/// The k best assignments by branch and bound, best first, ties broken by the smaller
/// relation sequence in pair order. Exact when report.complete().
template <qualitative_algebra Algebra>
struct best_assignments_result {
    std::vector<scored_assignment<Algebra>> assignments;
    search_report report;
};

namespace detail {

template <qualitative_algebra Algebra, class Scorer>
struct best_k_mode {
    using relation = typename Algebra::relation;
    static constexpr bool scored = true;
    static constexpr bool count_only = false;
    /// A node costs a bound evaluation: pairs a decision forces are decided without one.
    static constexpr bool bounded = true;

    const Scorer* scorer;
    std::size_t k;
    struct entry {
        double score;
        std::vector<relation> relations;
    };
    /// A heap whose top is the kept assignment that ranks last: a solution enters in
    /// O(log k), so that ranked enumeration can ask for thousands (sorted by sorted()).
    std::vector<entry> kept;
    double best = -std::numeric_limits<double>::infinity();

    [[nodiscard]] double contribution(std::size_t pair, relation r) const {
        return scorer->contribution(pair, r);
    }
    /// Subtrees whose bound is below the k-th score cannot enter (k > 0); the slack keeps subtrees
    /// that tie with it up to rounding, so ties are decided by the exact order.
    [[nodiscard]] double threshold() const noexcept {
        if (kept.size() < k) {
            return -std::numeric_limits<double>::infinity();
        }
        const double kth = kept.front().score;
        return kth - 1e-9 * (1.0 + std::abs(kth));
    }
    /// Of assignments that tie, only the k first in ranking order can be kept.
    [[nodiscard]] std::size_t tie_limit() const noexcept { return k; }
    [[nodiscard]] double best_score() const noexcept { return best; }
    void add_solutions(std::size_t) noexcept {}
    void solution(std::span<const relation> relations, double score) {
        if (kept.size() == k) {
            const entry& last = kept.front();
            if (!ranks_before<relation>(score, relations, last.score, last.relations)) {
                return;
            }
            std::pop_heap(kept.begin(), kept.end(), ranks_earlier);
            kept.back() = entry{score, {relations.begin(), relations.end()}};
        } else {
            kept.push_back(entry{score, {relations.begin(), relations.end()}});
        }
        std::push_heap(kept.begin(), kept.end(), ranks_earlier);
        best = std::max(best, score);
    }
    /// The kept assignments, best first; empties the heap.
    [[nodiscard]] std::vector<entry> sorted() {
        std::sort_heap(kept.begin(), kept.end(), ranks_earlier);
        return std::move(kept);
    }

private:
    static bool ranks_earlier(const entry& left, const entry& right) {
        return ranks_before<relation>(left.score, left.relations, right.score, right.relations);
    }
};

} // namespace detail

template <class Propagation = propagation::forward_checking, qualitative_algebra Algebra,
          relation_scorer<Algebra> Scorer>
    requires propagation_policy<Propagation, Algebra>
best_assignments_result<Algebra> best_assignments(const assignment_problem<Algebra>& problem,
                                                  const Scorer& scorer, std::size_t k,
                                                  const search_options& options = {}) {
    best_assignments_result<Algebra> result;
    // None asked for: nothing to search (the mode needs a k-th assignment to bound by).
    if (k == 0) {
        return result;
    }
    detail::best_k_mode<Algebra, Scorer> mode{&scorer, k, {}};
    null_search_visitor<Algebra> visitor;
    result.report = detail::run_search<Propagation>(problem, mode, visitor, options);
    for (const auto& entry : mode.sorted()) {
        result.assignments.push_back(
            assignment_view<Algebra>(problem.pairs(), entry.relations, entry.score).to_result());
    }
    return result;
}

} // namespace tempo
