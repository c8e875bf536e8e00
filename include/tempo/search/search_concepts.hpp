// The two customisation points of the assignment search: how an assignment is scored (an
// additive relation_scorer, so branch and bound can bound what open pairs may still add) and
// what a caller sees of the search (a search_visitor with named events, after the visitors
// of Boost.Graph).
#pragma once

#include <concepts>
#include <cstddef>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/search/search_state.hpp"

namespace tempo {

template <qualitative_algebra Algebra>
class assignment_view;

/// Scores an assignment as the sum over its pairs of contribution(pair, relation), with the
/// relation in the pair's own orientation (lower to higher variable).
template <class Scorer, class Algebra>
concept relation_scorer =
    qualitative_algebra<Algebra> &&
    requires(const Scorer& scorer, std::size_t pair, typename Algebra::relation r) {
        { scorer.contribution(pair, r) } -> std::convertible_to<double>;
    };

/// Receives the search's events, each with a read-only view of the search state: a decision
/// (pair := relation; the state is the one the decision is taken in), a propagation (an open
/// pair's domain narrowed), a conflict (a pair left without relations), a backtrack (a pair's
/// alternatives exhausted) and each complete assignment found.
template <class Visitor, class Algebra>
concept search_visitor =
    qualitative_algebra<Algebra> &&
    requires(Visitor& visitor, std::size_t pair, typename Algebra::relation r,
             typename Algebra::relation_set domain, const search_state_view<Algebra>& state,
             const assignment_view<Algebra>& solution) {
        visitor.decide(pair, r, state);
        visitor.propagate(pair, domain, state);
        visitor.conflict(pair, state);
        visitor.backtrack(pair, state);
        visitor.solution(solution);
    };

/// A visitor that ignores every event; derive from it and hide the events you want.
template <qualitative_algebra Algebra>
struct null_search_visitor {
    void decide(std::size_t, typename Algebra::relation,
                const search_state_view<Algebra>&) noexcept {}
    void propagate(std::size_t, typename Algebra::relation_set,
                   const search_state_view<Algebra>&) noexcept {}
    void conflict(std::size_t, const search_state_view<Algebra>&) noexcept {}
    void backtrack(std::size_t, const search_state_view<Algebra>&) noexcept {}
    void solution(const assignment_view<Algebra>&) noexcept {}
};

namespace detail {

/// Passed as a decision's `forced` callback where nodes are cheap (counting, enumerating):
/// the propagator then leaves pairs with one relation to be decided as nodes.
struct no_forced_decisions {
    template <class Relation>
    void operator()(std::size_t, Relation) const noexcept {}
};

} // namespace detail

} // namespace tempo
