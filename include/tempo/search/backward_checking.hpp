// The propagator without look-ahead: backward checking. Variables join one at a time, so
// pairs are decided in the fixed order (0,1), (0,2), (1,2), (0,3), (1,3), (2,3), ...; when
// pair (i, j) is reached, every pair (k, i) and (k, j) with k < i is decided, and its domain is
// the initial domain narrowed by one composition per such k. Every triangle {a < b < c} is
// checked exactly once, when (b, c) is decided, so a complete assignment is path-consistent,
// which for atomic networks of the algebras here is global consistency. Nothing is copied or
// undone per node: the state is one relation per decided pair. It must never allocate while
// searching.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/search/search_options.hpp"
#include "tempo/search/search_state.hpp"

namespace tempo {

namespace detail {

template <qualitative_algebra Algebra>
class backward_checking_propagator {
public:
    using relation = typename Algebra::relation;
    using relation_set = typename Algebra::relation_set;

    /// Knows only the decided pairs: the engine follows the fixed order and bounds by it.
    static constexpr bool looks_ahead = false;

    explicit backward_checking_propagator(const assignment_problem<Algebra>& problem)
        : problem_(&problem), pairs_(problem.pairs().size()),
          variables_(problem.pairs().variables()) {
        const pair_index& index = problem.pairs();
        for (std::size_t j = 1; j < variables_; ++j) {
            for (std::size_t i = 0; i < j; ++i) {
                steps_.push_back({static_cast<std::uint32_t>(index(i, j)),
                                  static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
                initial_.push_back(problem.pair_domain(index(i, j)));
            }
        }
        depth_of_pair_.resize(pairs_);
        for (std::size_t depth = 0; depth < pairs_; ++depth) {
            depth_of_pair_[steps_[depth].pair] = depth;
        }
        decided_.resize(variables_ * variables_);
    }

    /// Nothing to check before the first pair: its domain is checked when it is chosen.
    template <class Visitor>
    static bool start(Visitor&) noexcept {
        return true;
    }

    /// Nothing is undone: a decision overwrites its pair's relation.
    static std::size_t mark() noexcept { return 0; }
    static void undo_to(std::size_t) noexcept {}

    /// The pair decided at `depth`.
    [[nodiscard]] std::size_t pair_at(std::size_t depth) const noexcept {
        return steps_[depth].pair;
    }

    /// The domain of the pair decided at `depth`: its initial domain narrowed through every
    /// k < i by the decided pairs (k, i) and (k, j), column i and column j of the decided
    /// matrix.
    [[nodiscard]] relation_set domain_at(std::size_t depth) const noexcept {
        return narrowed_below(depth, steps_[depth].i);
    }

    /// Records the decision; whether it fits is checked when the next pair's domain is.
    /// Nothing is forced: no other pair's domain is known before its turn.
    template <class Visitor, class Forced>
    bool decide(std::size_t depth, std::size_t, relation choice, Visitor&, Forced&&) noexcept {
        decided_[steps_[depth].i * variables_ + steps_[depth].j] = choice;
        return true;
    }

    /// The completions of the last two pairs, (n - 3, n - 1) at `depth` and (n - 2, n - 1),
    /// counted without deciding them: the last pair's domain is narrowed through every
    /// k < n - 3 once, and through k = n - 3, the only term that involves the pair before it,
    /// once per relation of that pair (one basic composition). Counting is most of its time
    /// at the last two levels, where this takes one composition instead of n - 2 per node.
    /// A relation that leaves a pair nothing is a conflict, as when deciding it; the state
    /// visitors see is the one above the last two pairs.
    template <class Visitor>
    [[nodiscard]] std::size_t count_last_two(std::size_t depth, search_report& report,
                                             Visitor& visitor) const {
        const relation_set domain = domain_at(depth);
        if (domain.empty()) {
            visitor.conflict(steps_[depth].pair, state(depth));
            ++report.conflicts;
            return 0;
        }
        const step& last = steps_[pairs_ - 1];
        const std::size_t before = last.i - 1; // the lower variable of the pair before it
        const relation_set shared = narrowed_below(pairs_ - 1, before);
        const relation from_before = Algebra::converse(decided_[before * variables_ + last.i]);
        std::size_t count = 0;
        for (const relation r : domain) {
            const std::size_t completions = (shared & Algebra::compose(from_before, r)).size();
            if (completions == 0) {
                visitor.conflict(last.pair, state(depth));
                ++report.conflicts;
            }
            count += completions;
        }
        return count;
    }

    /// What visitors see at `depth`: the pairs decided above it hold their relation (those
    /// of the decided matrix, which the search overwrites only when it decides again at
    /// their depth), every other pair its initial domain, since nothing looks ahead.
    [[nodiscard]] search_state_view<Algebra> state(std::size_t depth) const noexcept {
        return {problem_->pairs(), depth, this, &read_domain};
    }

private:
    struct step {
        std::uint32_t pair;
        std::uint32_t i; ///< the pair's lower variable
        std::uint32_t j; ///< the pair's higher variable
    };

    static relation_set read_domain(const void* propagator, std::size_t depth,
                                    std::size_t pair) noexcept {
        const auto& self = *static_cast<const backward_checking_propagator*>(propagator);
        const std::size_t at = self.depth_of_pair_[pair];
        if (at < depth) {
            const step& decided = self.steps_[at];
            return relation_set{self.decided_[decided.i * self.variables_ + decided.j]};
        }
        return self.initial_[at];
    }

    /// The initial domain of the pair at `depth` narrowed through every k < `below` (at
    /// most its lower variable i) by the decided pairs (k, i) and (k, j).
    [[nodiscard]] relation_set narrowed_below(std::size_t depth, std::size_t below) const noexcept {
        relation_set domain = initial_[depth];
        const step& at = steps_[depth];
        const relation* to_i = decided_.data() + at.i;
        const relation* to_j = decided_.data() + at.j;
        for (std::size_t k = 0; k < below; ++k, to_i += variables_, to_j += variables_) {
            domain &= Algebra::compose(Algebra::converse(*to_i), *to_j);
        }
        return domain;
    }

    const assignment_problem<Algebra>* problem_;
    std::size_t pairs_;
    std::size_t variables_;
    std::vector<step> steps_;                ///< the pair decided at each depth
    std::vector<std::size_t> depth_of_pair_; ///< per pair: the depth that decides it
    std::vector<relation_set> initial_;      ///< per depth: its pair's initial domain
    std::vector<relation> decided_;          ///< (i, j), i < j, at i * variables + j
};

} // namespace detail

namespace propagation {

/// No look-ahead: variables join one at a time and a pair's domain is computed only when it
/// is decided, from the triangles whose other two pairs are decided. Each node costs a few
/// table reads instead of a sweep over the neighbours, which makes it the fastest way to
/// count or enumerate dense problems; on tightly restricted problems look-ahead prunes more.
struct backward_checking {
    static constexpr std::string_view name = "backward checking";
    template <qualitative_algebra Algebra>
    using propagator = detail::backward_checking_propagator<Algebra>;
};

} // namespace propagation

} // namespace tempo
