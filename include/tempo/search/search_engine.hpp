// The one engine of the assignment search: depth-first search over pairs, deciding one basic
// relation per pair (after the paper's DPLL, Dreher et al. 2026, §IV), with the propagation a
// policy type (forward_checking.hpp, backward_checking.hpp) and the front end a mode (count,
// visit every assignment, keep the k best). The engine owns what every propagation shares:
// the frames of the current path, the value order, the budget, branch and bound, and the
// report of solutions. A propagator that looks ahead keeps every open pair's domain, so the
// engine chooses the most constrained pair and bounds with the triangle bound
// (triangle_bound.hpp); one that does not fixes the order and bounds by it. Memory is one
// small frame per depth, the propagator's O(pairs) state, and for best k with look-ahead
// one table of triangle values per depth; nothing grows with the solutions.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/search_options.hpp"
#include "tempo/search/search_state.hpp"
#include "tempo/search/triangle_bound.hpp"

namespace tempo {

namespace detail {

/// What the engine needs from a front end; see the modes of assignment_search.hpp.
template <class Mode, class Algebra>
concept search_mode = requires(Mode& mode, std::size_t pair, typename Algebra::relation r,
                               std::span<const typename Algebra::relation> relations) {
    { Mode::scored } -> std::convertible_to<bool>;
    { Mode::count_only } -> std::convertible_to<bool>;
    { Mode::bounded } -> std::convertible_to<bool>;
    { mode.contribution(pair, r) } -> std::convertible_to<double>;
    { mode.threshold() } -> std::convertible_to<double>;
    { mode.tie_limit() } -> std::convertible_to<std::size_t>;
    { mode.best_score() } -> std::convertible_to<double>;
    mode.add_solutions(std::size_t{});
    mode.solution(relations, 0.0);
};

/// What a propagator reports a forced decision to: forced(pair, relation).
template <class Algebra>
using forced_decision = void (*)(std::size_t, typename Algebra::relation);

/// What the engine needs from a propagator, whichever way it looks: start at the root, decide
/// a pair (reporting every pair the decision forces), undo to a mark, count the last two
/// pairs, and show its state to visitors.
template <class Propagator, class Algebra>
concept search_propagator =
    qualitative_algebra<Algebra> &&
    requires(Propagator& propagator, const Propagator& view, std::size_t n,
             typename Algebra::relation r, search_report& report,
             null_search_visitor<Algebra>& visitor, forced_decision<Algebra> forced) {
        { Propagator::looks_ahead } -> std::convertible_to<bool>;
        { propagator.start(visitor) } -> std::same_as<bool>;
        { view.mark() } -> std::same_as<std::size_t>;
        propagator.undo_to(n);
        { propagator.decide(n, n, r, visitor, forced) } -> std::same_as<bool>;
        { view.count_last_two(n, report, visitor) } -> std::same_as<std::size_t>;
        { view.state(n) } -> std::same_as<search_state_view<Algebra>>;
    };

/// A propagator that keeps every open pair's domain: the engine reads and narrows them.
template <class Propagator, class Algebra>
concept look_ahead_propagator = search_propagator<Propagator, Algebra> && Propagator::looks_ahead &&
                                requires(Propagator& propagator, const Propagator& view,
                                         std::size_t pair, typename Algebra::relation_set domain) {
                                    {
                                        view.domain(pair)
                                    } -> std::same_as<typename Algebra::relation_set>;
                                    {
                                        view.domains()
                                    } -> std::same_as<const typename Algebra::relation_set*>;
                                    { view.is_open(pair) } -> std::same_as<bool>;
                                    { view.lowest_open() } -> std::same_as<std::size_t>;
                                    propagator.narrow(pair, domain);
                                };

/// A propagator that fixes the order of the pairs and computes each domain when it is due.
template <class Propagator, class Algebra>
concept fixed_order_propagator =
    search_propagator<Propagator, Algebra> && !Propagator::looks_ahead &&
    requires(const Propagator& view, std::size_t depth) {
        { view.pair_at(depth) } -> std::same_as<std::size_t>;
        { view.domain_at(depth) } -> std::same_as<typename Algebra::relation_set>;
    };

template <qualitative_algebra Algebra, search_propagator<Algebra> Propagator>
    requires look_ahead_propagator<Propagator, Algebra> ||
             fixed_order_propagator<Propagator, Algebra>
class search_engine {
public:
    using relation = typename Algebra::relation;
    using relation_set = typename Algebra::relation_set;

    explicit search_engine(const assignment_problem<Algebra>& problem)
        : problem_(&problem), pairs_(problem.pairs().size()), propagator_(problem),
          frames_(pairs_ + 1), relations_(pairs_) {}

    template <search_mode<Algebra> Mode, search_visitor<Algebra> Visitor>
    search_report run(Mode& mode, Visitor& visitor, const search_options& options) {
        search_report report;
        search_budget budget(options);
        order_relations(mode);
        if (pairs_ == 0) {
            report.solutions = 1;
            report_solution(mode, visitor);
            return finish(report, budget);
        }
        if (!propagator_.start(visitor) || !prepare_bound(mode)) {
            ++report.conflicts;
            return finish(report, budget);
        }
        flat_depth_ = no_flat_subtree;
        if (!enter(0, 0, 0.0, mode, visitor)) {
            ++report.conflicts;
            return finish(report, budget);
        }
        std::size_t depth = 0;
        while (true) {
            frame& current = frames_[depth];
            propagator_.undo_to(current.mark);
            const bool by_index = !Mode::scored || depth >= flat_depth_;
            relation choice{};
            if (!take_next(current, by_index, choice)) {
                visitor.backtrack(current.pair, propagator_.state(depth));
                if (depth == flat_depth_) {
                    flat_depth_ = no_flat_subtree;
                }
                if (depth == 0) {
                    break;
                }
                --depth;
                continue;
            }
            double score =
                current.score + (Mode::scored ? mode.contribution(current.pair, choice) : 0.0);
            if constexpr (Mode::scored && !Propagator::looks_ahead) {
                // Candidates come in descending contribution: once one cannot reach the
                // threshold, none of its successors can.
                if (score + bound_after_[depth + 1] < mode.threshold()) {
                    current.untried = relation_set{};
                    continue;
                }
            }
            search_stop why{};
            if (budget.exhausted(why, [&] {
                    return search_progress{0, report.solutions, mode.best_score(), depth + 1, 0.0};
                })) {
                report.stop = why;
                break;
            }
            visitor.decide(current.pair, choice, propagator_.state(depth));
            relations_[current.pair] = choice;
            std::size_t decided = current.decided + 1;
            double forced_score = 0.0;
            const auto forced = [&](std::size_t pair, relation only) {
                relations_[pair] = only;
                ++decided;
                if constexpr (Mode::scored) {
                    forced_score += mode.contribution(pair, only);
                }
            };
            bool consistent = false;
            if constexpr (Mode::bounded) {
                consistent = propagator_.decide(depth, current.pair, choice, visitor, forced);
            } else {
                consistent =
                    propagator_.decide(depth, current.pair, choice, visitor, no_forced_decisions{});
            }
            if (!consistent) {
                ++report.conflicts;
                continue;
            }
            score += forced_score;
            const std::size_t child = depth + 1;
            if (decided == pairs_) {
                ++report.solutions;
                report_solution(mode, visitor);
                if (depth >= flat_depth_ && ++flat_solutions_ == mode.tie_limit()) {
                    // A flat subtree yields its assignments in ranking order, all with one
                    // score: the rest of it ranks after the ones just found.
                    if (flat_depth_ == 0) {
                        break;
                    }
                    depth = flat_depth_ - 1;
                    flat_depth_ = no_flat_subtree;
                }
                continue;
            }
            if constexpr (Mode::scored && Propagator::looks_ahead) {
                if (!within_bound(child, score, mode.threshold())) {
                    continue;
                }
            }
            if constexpr (Mode::count_only) {
                if (decided + 2 == pairs_) {
                    const std::size_t count = propagator_.count_last_two(child, report, visitor);
                    report.solutions += count;
                    mode.add_solutions(count);
                    continue;
                }
            }
            if (!enter(child, decided, score, mode, visitor)) {
                ++report.conflicts;
                continue;
            }
            depth = child;
        }
        return finish(report, budget);
    }

private:
    struct frame {
        std::size_t pair = 0;
        /// The relations of the pair not tried yet.
        relation_set untried;
        /// The position in `order` from which to look for the next relation (scored).
        std::size_t next = 0;
        double score = 0.0;
        /// The pairs decided above the frame: one per frame, and those the decisions forced.
        std::size_t decided = 0;
        /// The propagator's mark when the frame was made: undoing to it restores its state.
        std::size_t mark = 0;
        /// The order in which the pair's relations are tried when scoring.
        std::array<relation, Algebra::relation_count> order{};
    };

    /// Makes the frame at `depth`, with the `decided` pairs above it and their score. Its pair is
    /// the propagator's next in a fixed order, else chosen by select. False, after a conflict
    /// event, when the pair has no relation left (a fixed order finds that only here).
    template <class Mode, class Visitor>
    bool enter(std::size_t depth, std::size_t decided, double score, const Mode& mode,
               Visitor& visitor) {
        frame& made = frames_[depth];
        if constexpr (Propagator::looks_ahead) {
            made.pair = select(mode, depth);
            made.untried = propagator_.domain(made.pair);
        } else {
            made.pair = propagator_.pair_at(depth);
            made.untried = propagator_.domain_at(depth);
            if (made.untried.empty()) {
                visitor.conflict(made.pair, propagator_.state(depth));
                return false;
            }
        }
        made.next = 0;
        made.score = score;
        made.decided = decided;
        made.mark = propagator_.mark();
        if constexpr (Mode::scored) {
            order_frame(made, depth);
        }
        return true;
    }

    /// The frame's order: relations in descending contribution, or, where the triangle bound
    /// has just measured each relation's loss (frames that re-diffused), least loss first:
    /// the relation with the best bound is the likeliest to lead to a good assignment, and
    /// finding good ones early raises the threshold early.
    void order_frame(frame& made, std::size_t depth) const {
        const std::size_t pair = made.pair;
        std::copy_n(&order_[pair * Algebra::relation_count], Algebra::relation_count,
                    made.order.begin());
        if (bound_.has_losses(depth)) {
            std::stable_sort(made.order.begin(), made.order.end(),
                             [&](relation left, relation right) {
                                 return bound_.loss(pair, left) < bound_.loss(pair, right);
                             });
        }
    }

    /// Takes the next relation to try from the frame: the lowest index `by_index`, else the
    /// next in the frame's order. False when none is left.
    static bool take_next(frame& current, bool by_index, relation& choice) noexcept {
        if (current.untried.empty()) {
            return false;
        }
        if (by_index) {
            choice = static_cast<relation>(
                std::countr_zero(static_cast<std::uint64_t>(current.untried.bits())));
        } else {
            while (!current.untried.contains(current.order[current.next])) {
                ++current.next;
            }
            choice = current.order[current.next];
        }
        current.untried.erase(choice);
        return true;
    }

    search_report finish(search_report report, const search_budget& budget) const {
        report.nodes = budget.nodes();
        return report;
    }

    template <class Mode>
    void order_relations(Mode& mode) {
        if constexpr (Mode::scored) {
            order_.resize(pairs_ * Algebra::relation_count);
            best_.assign(pairs_ * Algebra::relation_count, 0.0);
            for (std::size_t pair = 0; pair < pairs_; ++pair) {
                relation* first = &order_[pair * Algebra::relation_count];
                std::copy(Algebra::basic_relations().begin(), Algebra::basic_relations().end(),
                          first);
                std::stable_sort(
                    first, first + Algebra::relation_count, [&](relation left, relation right) {
                        return mode.contribution(pair, left) > mode.contribution(pair, right);
                    });
                for (std::size_t at = 0; at < Algebra::relation_count; ++at) {
                    best_[pair * Algebra::relation_count + at] = mode.contribution(pair, first[at]);
                }
            }
            if constexpr (!Propagator::looks_ahead) {
                // The most the pairs from each depth on can add, each its best relation.
                bound_after_.assign(pairs_ + 1, 0.0);
                for (std::size_t depth = pairs_; depth-- > 0;) {
                    const std::size_t pair = propagator_.pair_at(depth);
                    double best = -std::numeric_limits<double>::infinity();
                    for (const relation r : problem_->pair_domain(pair)) {
                        best = std::max(best, static_cast<double>(mode.contribution(pair, r)));
                    }
                    bound_after_[depth] = bound_after_[depth + 1] + best;
                }
            }
        }
    }

    /// Only best k with look-ahead has a threshold to prune with and the domains the triangle
    /// bound needs, so only it pays for the bound. False when the root already has a
    /// triangle without a consistent triple.
    template <class Mode>
    [[nodiscard]] bool prepare_bound(const Mode& mode) {
        if constexpr (Mode::scored && Propagator::looks_ahead) {
            bound_ = triangle_bound<Algebra>{};
            if (mode.tie_limit() != 0) {
                bound_.prepare(
                    problem_->pairs(),
                    [&](std::size_t pair, relation r) { return mode.contribution(pair, r); },
                    pairs_ + 1);
                return !bound_.active() ||
                       bound_.evaluate(0, propagator_.domains(), mode.threshold(), narrower()) !=
                           triangle_bound<Algebra>::infeasible;
            }
        }
        return true;
    }

    /// What the triangle bound narrows through: the propagator, which trails it.
    [[nodiscard]] auto narrower() noexcept {
        return
            [this](std::size_t pair, relation_set narrowed) { propagator_.narrow(pair, narrowed); };
    }

    /// Branch and bound at a frame: false when even the best completion stays below the
    /// threshold, by the triangle bound or by the per-pair one. Otherwise every relation of
    /// an open pair that alone would sink the per-pair bound below it is removed (cost-based
    /// filtering), which sharpens the next selection too. The triangle bound is kept up to
    /// date at every frame, also before there is a threshold, because each frame's is
    /// derived from its parent's.
    [[nodiscard]] bool within_bound(std::size_t depth, double score, double threshold) {
        if (bound_.active()) {
            const double bound =
                bound_.evaluate(depth, propagator_.domains(), threshold, narrower());
            if (bound == triangle_bound<Algebra>::infeasible || bound < threshold) {
                return false;
            }
        }
        if (threshold == -std::numeric_limits<double>::infinity()) {
            return true;
        }
        const double slack = score + remaining_bound() - threshold;
        if (slack < 0.0) {
            return false;
        }
        propagator_.for_each_open([&](std::size_t pair) {
            relation_set domain = propagator_.domain(pair);
            const double* best = &best_[pair * Algebra::relation_count];
            const relation* order = &order_[pair * Algebra::relation_count];
            std::size_t first = 0;
            while (!domain.contains(order[first])) {
                ++first;
            }
            for (std::size_t at = Algebra::relation_count; at-- > first + 1;) {
                if (best[first] - best[at] <= slack) {
                    break;
                }
                domain.erase(order[at]);
            }
            if (domain != propagator_.domain(pair)) {
                propagator_.narrow(pair, domain);
            }
        });
        return true;
    }

    /// The most the open pairs can still add: each its best remaining relation.
    [[nodiscard]] double remaining_bound() const {
        double bound = 0.0;
        propagator_.for_each_open([&](std::size_t pair) {
            const relation_set domain = propagator_.domain(pair);
            for (std::size_t at = 0; at < Algebra::relation_count; ++at) {
                if (domain.contains(order_[pair * Algebra::relation_count + at])) {
                    bound += best_[pair * Algebra::relation_count + at];
                    break;
                }
            }
        });
        return bound;
    }

    /// The next pair to decide at frame `depth`: the open pair with the smallest domain, the
    /// lowest index among equals. When the mode breaks ties (best k), pairs whose relations
    /// all contribute the same cannot change the score and wait until no other pair is
    /// open; then the frame is the root of a flat subtree, searched in ranking order.
    template <class Mode>
    [[nodiscard]] std::size_t select(const Mode& mode, std::size_t depth) {
        if constexpr (Mode::scored) {
            if (mode.tie_limit() != 0 && depth < flat_depth_) {
                const std::size_t chosen =
                    bound_.has_losses(depth)
                        ? most_decisive()
                        : propagator_.smallest_domain([&](std::size_t pair, relation_set domain) {
                              return !is_flat(pair, domain);
                          });
                if (chosen != pairs_) {
                    return chosen;
                }
                flat_depth_ = depth;
                flat_solutions_ = 0;
            }
            if (depth >= flat_depth_) {
                return propagator_.lowest_open();
            }
        }
        return propagator_.smallest_domain([](std::size_t, relation_set) { return true; });
    }

    /// Where the triangle bound has just measured every relation's loss: the open pair with
    /// the smallest domain among those whose relations differ in contribution, ties broken
    /// by the largest regret, the gap between its two smallest losses (the pair whose best
    /// relation the bound prefers most clearly; a classic of branch and bound), then by the
    /// lower index; a pair with one relation left first. pairs_ when none. Measured on 12
    /// bimanual problems of 12-16 actions: 1.02 s in all beside 1.31 s by index, and
    /// best_ten/16/bimanual/5 % 349 nodes beside 584.
    [[nodiscard]] std::size_t most_decisive() const {
        std::size_t chosen = pairs_;
        std::size_t chosen_size = Algebra::relation_count + 1;
        double chosen_regret = 0.0;
        propagator_.for_each_open([&](std::size_t pair) {
            const relation_set domain = propagator_.domain(pair);
            const std::size_t size = domain.size();
            if (chosen_size <= 1 || size > chosen_size) {
                return;
            }
            if (size <= 1) {
                chosen = pair;
                chosen_size = size;
                return;
            }
            if (is_flat(pair, domain)) {
                return;
            }
            const double regret = regret_of(pair, domain);
            if (size < chosen_size || regret > chosen_regret) {
                chosen = pair;
                chosen_size = size;
                chosen_regret = regret;
            }
        });
        return chosen;
    }

    /// The gap between the two smallest losses of the relations in `domain` (two or more).
    [[nodiscard]] double regret_of(std::size_t pair, relation_set domain) const noexcept {
        double smallest = std::numeric_limits<double>::infinity();
        double second = smallest;
        for (const relation r : domain) {
            const double loss = bound_.loss(pair, r);
            if (loss < smallest) {
                second = smallest;
                smallest = loss;
            } else if (loss < second) {
                second = loss;
            }
        }
        return second - smallest;
    }

    /// True when every relation left in `domain` contributes the same to the score.
    [[nodiscard]] bool is_flat(std::size_t pair, relation_set domain) const noexcept {
        const relation* order = &order_[pair * Algebra::relation_count];
        const double* best = &best_[pair * Algebra::relation_count];
        std::size_t first = 0;
        while (!domain.contains(order[first])) {
            ++first;
        }
        std::size_t last = Algebra::relation_count - 1;
        while (!domain.contains(order[last])) {
            --last;
        }
        return best[first] == best[last];
    }

    template <class Mode, class Visitor>
    void report_solution(Mode& mode, Visitor& visitor) {
        // The reported score is summed in pair order, so that it does not depend on the
        // order in which the search happened to decide the pairs.
        double score = 0.0;
        if constexpr (Mode::scored) {
            for (std::size_t pair = 0; pair < pairs_; ++pair) {
                score += mode.contribution(pair, relations_[pair]);
            }
        }
        mode.solution(std::span<const relation>(relations_), score);
        if constexpr (!Mode::count_only) {
            visitor.solution(assignment_view<Algebra>(problem_->pairs(), relations_, score));
        }
    }

    const assignment_problem<Algebra>* problem_;
    std::size_t pairs_;
    Propagator propagator_;
    std::vector<frame> frames_;       ///< per depth, on the current path
    std::vector<relation> relations_; ///< per pair: the relation decided on the path
    std::vector<relation> order_;     ///< per pair: relations by descending contribution
    std::vector<double> best_;        ///< per pair: the contributions in that order
    std::vector<double> bound_after_; ///< per depth: the most the pairs from it on add
    /// The depth of the flat subtree being searched, or no_flat_subtree; and how many
    /// solutions it has yielded.
    static constexpr std::size_t no_flat_subtree = std::numeric_limits<std::size_t>::max();
    std::size_t flat_depth_ = no_flat_subtree;
    std::size_t flat_solutions_ = 0;
    triangle_bound<Algebra> bound_;
};

} // namespace detail

} // namespace tempo
