// The assignment search: every complete, contradiction-free assignment of one basic relation
// to each pair of variables, found by depth-first search with bitset propagation (after the
// paper's DPLL, Dreher et al. 2026, §IV). Three front ends share one engine: enumerate all
// (with a visitor, or counting only), and the k best by branch and bound (bounded by the
// triangle bound of triangle_bound.hpp). The engine keeps one set of pair domains and a
// trail (undo log) of every narrowing: a decision marks the trail, and trying the next
// relation undoes to the mark. Along one path every narrowing removes a relation, so the
// trail holds at most |B| + 1 entries per pair: the state is O(pairs). Beside it are the
// triangles of every pair, n - 2 each (generating them on the fly was 8-20 % slower at six
// variables), and for best k one table of triangle values per depth; nothing grows with the
// solutions.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/pair_index.hpp"
#include "tempo/allen/path_consistency.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/backward_checking.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/search_options.hpp"
#include "tempo/search/triangle_bound.hpp"

namespace tempo {

namespace detail {

/// The other two pairs of a triangle through pair (i, j), i < j, with its third variable k,
/// and where k lies: before i, between i and j, or after j (this fixes their orientation).
struct triangle {
    std::uint32_t first;  ///< the pair of i and k
    std::uint32_t second; ///< the pair of j and k
    enum class third : std::uint8_t { before, between, after } where;
};

/// For every pair, the triangles through it.
inline std::vector<std::vector<triangle>> triangles_of(const pair_index& index) {
    std::vector<std::vector<triangle>> triangles(index.size());
    for (std::size_t pair = 0; pair < index.size(); ++pair) {
        const auto [i, j] = index.endpoints(pair);
        for (std::size_t k = 0; k < index.variables(); ++k) {
            if (k == i || k == j) {
                continue;
            }
            const auto where = k < i   ? triangle::third::before
                               : k < j ? triangle::third::between
                                       : triangle::third::after;
            triangles[pair].push_back({static_cast<std::uint32_t>(index(i, k)),
                                       static_cast<std::uint32_t>(index(j, k)), where});
        }
    }
    return triangles;
}

/// Narrows the two other pairs of triangle t by the decision pair := choice, each by
/// composing through the decided pair (orientations fixed by where k lies).
template <qualitative_algebra Algebra>
void narrow_triangle(const triangle& t, typename Algebra::relation choice,
                     typename Algebra::relation reverse, typename Algebra::relation_set& first,
                     typename Algebra::relation_set& second) noexcept {
    switch (t.where) {
    case triangle::third::after: // first: i→k, second: j→k
        first &= Algebra::compose(choice, second);
        second &= Algebra::compose(reverse, first);
        break;
    case triangle::third::before: // first: k→i, second: k→j
        first &= Algebra::compose(second, reverse);
        second &= Algebra::compose(first, choice);
        break;
    case triangle::third::between: // first: i→k, second: k→j
        first &= Algebra::compose(choice, Algebra::converse(second));
        second &= Algebra::compose(Algebra::converse(first), choice);
        break;
    }
}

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

/// What the engine needs from a front end; see the three modes below.
template <class Mode, class Algebra>
concept search_mode = requires(Mode& mode, std::size_t pair, typename Algebra::relation r,
                               std::span<const typename Algebra::relation> relations) {
    { Mode::scored } -> std::convertible_to<bool>;
    { Mode::count_only } -> std::convertible_to<bool>;
    { mode.contribution(pair, r) } -> std::convertible_to<double>;
    { mode.threshold() } -> std::convertible_to<double>;
    { mode.tie_limit() } -> std::convertible_to<std::size_t>;
    mode.add_solutions(std::size_t{});
    mode.solution(relations, 0.0);
};

template <qualitative_algebra Algebra>
class search_engine {
public:
    using relation = typename Algebra::relation;
    using relation_set = typename Algebra::relation_set;

    explicit search_engine(const assignment_problem<Algebra>& problem)
        : problem_(&problem), pairs_(problem.pairs().size()), words_((pairs_ + 63) / 64),
          triangles_(triangles_of(problem.pairs())) {
        domains_.assign(pairs_, relation_set{});
        open_.assign(words_, 0);
        // The most a path holds: every pair decided once and narrowed strictly, one relation
        // at a time, down to nothing. Sized once, so pushing needs no capacity check.
        trail_.resize(pairs_ * (Algebra::relation_count + 1));
        frames_.resize(pairs_ + 1);
        relations_.resize(pairs_);
    }

    template <search_mode<Algebra> Mode, search_visitor<Algebra> Visitor>
    search_report run(Mode& mode, Visitor& visitor, const search_options& options) {
        search_report report;
        search_budget budget(options);
        order_relations(mode);
        if (pairs_ == 0) {
            report.solutions = 1;
            const assignment_view<Algebra> view(problem_->pairs(), relations_, 0.0);
            mode.solution(std::span<const relation>(relations_), 0.0);
            if constexpr (!Mode::count_only) {
                visitor.solution(view);
            }
            return report;
        }
        std::copy(problem_->pair_domains().begin(), problem_->pair_domains().end(),
                  domains_.begin());
        trail_top_ = 0;
        closed_at_ = 0;
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            open_[pair / 64] |= std::uint64_t{1} << (pair % 64);
            if (problem_->pair_domains()[pair].empty()) {
                visitor.conflict(pair, state_at(0));
                ++report.conflicts;
                return finish(report, budget);
            }
        }
        if (options.propagation == propagation_level::path_consistency && !close_root()) {
            ++report.conflicts;
            return finish(report, budget);
        }
        if (!prepare_bound(mode)) {
            ++report.conflicts;
            return finish(report, budget);
        }
        flat_depth_ = no_flat_subtree;
        frames_[0] = make_frame(0, select<Mode>(mode, 0), 0.0, closed_at_);
        std::size_t depth = 0;
        while (true) {
            frame& current = frames_[depth];
            undo_to(current.mark);
            const relation_set domain = domains_[current.pair];
            const bool by_index = !Mode::scored || depth >= flat_depth_;
            const std::size_t position =
                by_index ? next_member(current, domain) : next_candidate(current, domain);
            if (position == Algebra::relation_count) {
                visitor.backtrack(current.pair, state_at(depth));
                if (depth == flat_depth_) {
                    flat_depth_ = no_flat_subtree;
                }
                if (depth == 0) {
                    break;
                }
                --depth;
                continue;
            }
            current.next = position + 1;
            const relation choice =
                by_index ? static_cast<relation>(position) : current.order[position];
            const double score =
                current.score + (Mode::scored ? mode.contribution(current.pair, choice) : 0.0);

            search_stop why{};
            if (budget.exhausted(why, [&] {
                    return search_progress{0, report.solutions, mode.best_score(), depth + 1, 0.0};
                })) {
                report.stop = why;
                break;
            }
            visitor.decide(current.pair, choice, state_at(depth));
            relations_[current.pair] = choice;
            if (!descend(depth, current, choice, visitor, options)) {
                ++report.conflicts;
                continue;
            }
            const std::size_t child = depth + 1;
            if (child == pairs_) {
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
            if constexpr (Mode::scored) {
                if (!within_bound<Mode>(child, score, mode.threshold())) {
                    continue;
                }
            }
            if constexpr (Mode::count_only) {
                if (child + 2 == pairs_) {
                    const std::size_t count = count_last_two();
                    report.solutions += count;
                    mode.add_solutions(count);
                    continue;
                }
            }
            const std::size_t next_pair = select<Mode>(mode, child);
            frames_[child] = make_frame(child, next_pair, score, closed_at_);
            depth = child;
        }
        return finish(report, budget);
    }

private:
    struct frame {
        std::size_t pair = 0;
        std::size_t next = 0;
        double score = 0.0;
        /// The trail's size when the frame was made: undoing to it restores its domains.
        std::size_t mark = 0;
        /// The trail's size when path consistency last closed the domains on this path;
        /// what the trail holds beyond it must be propagated again (path consistency only).
        std::size_t closed_at = 0;
        /// The order in which the pair's relations are tried when scoring.
        std::array<relation, Algebra::relation_count> order{};
    };

    /// A narrowing the trail can undo: the pair, whether it was open, what it held.
    struct trail_entry {
        std::uint32_t pair;
        bool was_open;
        relation_set previous;
    };

    /// A new frame for `pair` at `depth`: relations in descending contribution, or, where the
    /// triangle bound has just measured each relation's loss (frames that re-diffused), least loss
    /// first: the relation with the best bound is the likeliest to lead to a good
    /// assignment, and finding good ones early raises the threshold early.
    frame make_frame(std::size_t depth, std::size_t pair, double score,
                     std::size_t closed_at) const {
        frame made{pair, 0, score, trail_top_, closed_at, {}};
        const relation* order = &order_[pair * Algebra::relation_count];
        std::copy_n(order, Algebra::relation_count, made.order.begin());
        if (bound_.has_losses(depth)) {
            std::stable_sort(made.order.begin(), made.order.end(),
                             [&](relation left, relation right) {
                                 return bound_.loss(pair, left) < bound_.loss(pair, right);
                             });
        }
        return made;
    }

    /// Sets `pair`'s domain to `narrowed`, a strict subset of it, recording what it held.
    void narrow(std::size_t pair, relation_set narrowed) {
        trail_[trail_top_++] = {static_cast<std::uint32_t>(pair), false, domains_[pair]};
        domains_[pair] = narrowed;
    }

    /// Decides `pair`: its domain becomes `choice` and it is no longer open.
    void close(std::size_t pair, relation choice) {
        trail_[trail_top_++] = {static_cast<std::uint32_t>(pair), true, domains_[pair]};
        domains_[pair] = relation_set{choice};
        open_[pair / 64] &= ~(std::uint64_t{1} << (pair % 64));
    }

    /// Restores every domain narrowed since `mark`, latest first.
    void undo_to(std::size_t mark) noexcept {
        while (trail_top_ > mark) {
            const trail_entry& last = trail_[--trail_top_];
            domains_[last.pair] = last.previous;
            if (last.was_open) {
                open_[last.pair / 64] |= std::uint64_t{1} << (last.pair % 64);
            }
        }
    }

    /// The position in order_ of the next relation to try in descending contribution;
    /// relation_count when none is left.
    [[nodiscard]] std::size_t next_candidate(const frame& current,
                                             relation_set domain) const noexcept {
        std::size_t position = current.next;
        while (position < Algebra::relation_count && !domain.contains(current.order[position])) {
            ++position;
        }
        return position;
    }

    /// The index of the next member of `domain` to try; relation_count when none is left.
    [[nodiscard]] static std::size_t next_member(const frame& current,
                                                 relation_set domain) noexcept {
        const std::uint64_t remaining =
            static_cast<std::uint64_t>(domain.bits()) >> current.next << current.next;
        return remaining == 0 ? Algebra::relation_count
                              : static_cast<std::size_t>(std::countr_zero(remaining));
    }

    search_report finish(search_report report, const search_budget& budget) const {
        report.nodes = budget.nodes();
        return report;
    }

    template <class Mode>
    void order_relations(Mode& mode) {
        order_.resize(pairs_ * Algebra::relation_count);
        best_.assign(pairs_ * Algebra::relation_count, 0.0);
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            auto first =
                order_.begin() + static_cast<std::ptrdiff_t>(pair * Algebra::relation_count);
            std::copy(Algebra::basic_relations().begin(), Algebra::basic_relations().end(), first);
            if constexpr (Mode::scored) {
                std::stable_sort(
                    first, first + Algebra::relation_count, [&](relation left, relation right) {
                        return mode.contribution(pair, left) > mode.contribution(pair, right);
                    });
                for (std::size_t at = 0; at < Algebra::relation_count; ++at) {
                    best_[pair * Algebra::relation_count + at] =
                        mode.contribution(pair, *(first + static_cast<std::ptrdiff_t>(at)));
                }
            }
        }
    }

    /// Only best k has a threshold to prune with, so only it pays for the triangle bound.
    /// False when the root frame already has a triangle without a consistent triple.
    template <class Mode>
    [[nodiscard]] bool prepare_bound(const Mode& mode) {
        bound_ = triangle_bound<Algebra>{};
        if constexpr (Mode::scored) {
            if (mode.tie_limit() != 0) {
                bound_.prepare(
                    problem_->pairs(),
                    [&](std::size_t pair, relation r) { return mode.contribution(pair, r); },
                    pairs_ + 1);
                return !bound_.active() ||
                       bound_.evaluate(0, domains_.data(), mode.threshold(), narrower()) !=
                           triangle_bound<Algebra>::infeasible;
            }
        }
        return true;
    }

    /// Branch and bound at a frame: false when even the best completion stays below the
    /// threshold, by the triangle bound or by the per-pair one. Otherwise every relation of
    /// an open pair that alone would sink the per-pair bound below it is removed (cost-based
    /// filtering), which sharpens the next selection too. The triangle bound is kept up to
    /// date at every frame, also before there is a threshold, because each frame's is
    /// derived from its parent's.
    template <class Mode>
    [[nodiscard]] bool within_bound(std::size_t depth, double score, double threshold) {
        if (bound_.active()) {
            const double bound = bound_.evaluate(depth, domains_.data(), threshold, narrower());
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
        for (std::size_t word = 0; word < words_; ++word) {
            for (std::uint64_t bits = open_[word]; bits != 0; bits &= bits - 1) {
                const std::size_t pair =
                    word * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                relation_set domain = domains_[pair];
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
                if (domain != domains_[pair]) {
                    narrow(pair, domain);
                }
            }
        }
        return true;
    }

    /// The most the open pairs can still add: each its best remaining relation.
    [[nodiscard]] double remaining_bound() const {
        double bound = 0.0;
        for (std::size_t word = 0; word < words_; ++word) {
            for (std::uint64_t bits = open_[word]; bits != 0; bits &= bits - 1) {
                const std::size_t pair =
                    word * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                const relation_set domain = domains_[pair];
                for (std::size_t at = 0; at < Algebra::relation_count; ++at) {
                    if (domain.contains(order_[pair * Algebra::relation_count + at])) {
                        bound += best_[pair * Algebra::relation_count + at];
                        break;
                    }
                }
            }
        }
        return bound;
    }

    /// The next pair to decide at frame `depth`: the open pair with the smallest domain, the
    /// lowest index among equals. When the mode breaks ties (best k), pairs whose relations
    /// all contribute the same cannot change the score and wait until no other pair is
    /// open; then the frame is the root of a flat subtree, searched in ranking order.
    template <class Mode>
    [[nodiscard]] std::size_t select(const Mode& mode, std::size_t depth) noexcept {
        if constexpr (Mode::scored) {
            if (mode.tie_limit() != 0 && depth < flat_depth_) {
                const std::size_t chosen = smallest_domain(true);
                if (chosen != pairs_) {
                    return chosen;
                }
                flat_depth_ = depth;
                flat_solutions_ = 0;
            }
            if (depth >= flat_depth_) {
                return lowest_open();
            }
        }
        return smallest_domain(false);
    }

    /// The open pair with the smallest domain (lowest index among equals), optionally only
    /// among pairs whose remaining relations differ in contribution, but a pair with one
    /// relation left always first (deciding it propagates for free); pairs_ when none.
    [[nodiscard]] std::size_t smallest_domain(bool scoring_only) const noexcept {
        const std::uint64_t* open = open_.data();
        const relation_set* domains = domains_.data();
        std::size_t best = pairs_;
        std::size_t best_size = Algebra::relation_count + 1;
        for (std::size_t word = 0; word < words_; ++word) {
            for (std::uint64_t bits = open[word]; bits != 0; bits &= bits - 1) {
                const std::size_t pair =
                    word * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                const std::size_t size = domains[pair].size();
                if (size <= 1) {
                    return pair;
                }
                if (size < best_size && (!scoring_only || !is_flat(pair, domains[pair]))) {
                    best = pair;
                    best_size = size;
                }
            }
        }
        return best;
    }

    [[nodiscard]] std::size_t lowest_open() const noexcept {
        for (std::size_t word = 0; word < words_; ++word) {
            if (open_[word] != 0) {
                return word * 64 + static_cast<std::size_t>(std::countr_zero(open_[word]));
            }
        }
        return pairs_;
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

    /// What visitors see at `depth`: the domains now, which are that frame's (the trail
    /// keeps only the current state, and an event is only ever raised at the current depth).
    [[nodiscard]] search_state_view<Algebra> state_at(std::size_t depth) const noexcept {
        return {problem_->pairs(), depth, this, &read_domain};
    }
    static relation_set read_domain(const void* engine, std::size_t, std::size_t pair) noexcept {
        return static_cast<const search_engine*>(engine)->domains_[pair];
    }

    /// What the triangle bound narrows through: the trail.
    [[nodiscard]] auto narrower() noexcept {
        return [this](std::size_t pair, relation_set narrowed) { narrow(pair, narrowed); };
    }

    /// Decides the frame's pair as `choice` and propagates, on the trail (the loop undoes to
    /// the frame's mark before its next relation). False on a conflict.
    template <class Visitor>
    bool descend(std::size_t depth, const frame& current, relation choice, Visitor& visitor,
                 const search_options& options) {
        close(current.pair, choice);
        const relation reverse = Algebra::converse(choice);
        for (const triangle& t : triangles_[current.pair]) {
            relation_set first = domains_[t.first];
            relation_set second = domains_[t.second];
            narrow_triangle<Algebra>(t, choice, reverse, first, second);
            const bool first_changed = first != domains_[t.first];
            const bool second_changed = second != domains_[t.second];
            if (first_changed) {
                narrow(t.first, first);
            }
            if (second_changed) {
                narrow(t.second, second);
            }
            if (first.empty() || second.empty()) {
                visitor.conflict(first.empty() ? t.first : t.second, state_at(depth + 1));
                return false;
            }
            if (first_changed && is_open(t.first)) {
                visitor.propagate(t.first, first, state_at(depth + 1));
            }
            if (second_changed && is_open(t.second)) {
                visitor.propagate(t.second, second, state_at(depth + 1));
            }
        }
        if (options.propagation == propagation_level::path_consistency) {
            return close_since(current.closed_at);
        }
        return true;
    }

    /// The number of completions of a frame with exactly two open pairs p and q. Every
    /// triangle through p but not q is fully decided apart from p, so forward checking has
    /// already removed from p's domain what it forbids; likewise for q. Only the triangle
    /// through both (if they share a variable) couples them.
    [[nodiscard]] std::size_t count_last_two() const noexcept {
        const relation_set* domains = domains_.data();
        std::size_t found[2] = {0, 0};
        std::size_t seen = 0;
        for (std::size_t word = 0; word < words_ && seen < 2; ++word) {
            for (std::uint64_t bits = open_[word]; bits != 0 && seen < 2; bits &= bits - 1) {
                found[seen++] = word * 64 + static_cast<std::size_t>(std::countr_zero(bits));
            }
        }
        const std::size_t p = found[0];
        const std::size_t q = found[1];
        for (const triangle& t : triangles_[p]) {
            if (t.first != q && t.second != q) {
                continue;
            }
            std::size_t count = 0;
            for (const relation choice : domains[p]) {
                relation_set first = domains[t.first];
                relation_set second = domains[t.second];
                narrow_triangle<Algebra>(t, choice, Algebra::converse(choice), first, second);
                if (!first.empty() && !second.empty()) {
                    count += (t.first == q ? first : second).size();
                }
            }
            return count;
        }
        return domains[p].size() * domains[q].size();
    }

    [[nodiscard]] bool is_open(std::size_t pair) const noexcept {
        return (open_[pair / 64] >> (pair % 64)) & 1U;
    }

    /// The engine's domains as a network that path consistency narrows in place, through
    /// the trail, instead of a network built per node.
    class domain_network {
    public:
        explicit domain_network(search_engine& engine) noexcept : engine_(&engine) {}
        [[nodiscard]] std::size_t size() const noexcept {
            return engine_->problem_->pairs().variables();
        }
        [[nodiscard]] relation_set operator()(std::size_t i, std::size_t j) const noexcept {
            const relation_set held = engine_->domains_[engine_->problem_->pairs()(i, j)];
            return i < j ? held : Algebra::converse(held);
        }
        void narrow(std::size_t i, std::size_t j, relation_set relations) {
            engine_->narrow(engine_->problem_->pairs()(i, j),
                            i < j ? relations : Algebra::converse(relations));
        }

    private:
        search_engine* engine_;
    };

    /// Path consistency over every pair at the root; false when it empties one.
    bool close_root() {
        domain_network network(*this);
        path_consistency_result result;
        queue_.reset(network.size());
        queue_.push_constrained(network);
        queue_.propagate(network, result);
        closed_at_ = trail_top_;
        return result.consistent;
    }

    /// Path consistency again after the narrowings the trail holds from `from` on, where the
    /// domains were last closed: only their triangles can narrow anything. The closure is
    /// unique, so it equals path consistency from scratch.
    bool close_since(std::size_t from) {
        domain_network network(*this);
        const pair_index& index = problem_->pairs();
        for (std::size_t at = from; at < trail_top_; ++at) {
            const std::size_t pair = trail_[at].pair;
            const auto [i, j] = index.endpoints(pair);
            queue_.push(i, j, domains_[pair]);
        }
        path_consistency_result result;
        queue_.propagate(network, result);
        closed_at_ = trail_top_;
        return result.consistent;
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
    std::size_t words_;
    std::vector<std::vector<triangle>> triangles_;
    std::vector<relation_set> domains_;     ///< per pair, on the current path
    std::vector<std::uint64_t> open_;       ///< a bit per pair not yet decided
    std::vector<trail_entry> trail_;        ///< every narrowing on the current path: the
    std::size_t trail_top_ = 0;             ///< first trail_top_ entries
    path_consistency_queue<Algebra> queue_; ///< path consistency level only
    std::size_t closed_at_ = 0;             ///< see frame::closed_at
    std::vector<frame> frames_;
    std::vector<relation> relations_;
    std::vector<relation> order_;
    std::vector<double> best_;
    /// The depth of the flat subtree being searched, or no_flat_subtree; and how many
    /// solutions it has yielded.
    static constexpr std::size_t no_flat_subtree = std::numeric_limits<std::size_t>::max();
    std::size_t flat_depth_ = no_flat_subtree;
    std::size_t flat_solutions_ = 0;
    triangle_bound<Algebra> bound_;
};

struct counting_mode {
    static constexpr bool scored = false;
    static constexpr bool count_only = true;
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

/// Runs `mode` on the engine that options.propagation asks for.
template <qualitative_algebra Algebra, search_mode<Algebra> Mode, search_visitor<Algebra> Visitor>
search_report run_search(const assignment_problem<Algebra>& problem, Mode& mode, Visitor& visitor,
                         const search_options& options) {
    if (options.propagation == propagation_level::backward_checking) {
        backward_checking_engine<Algebra> engine(problem);
        return engine.run(mode, visitor, options);
    }
    search_engine<Algebra> engine(problem);
    return engine.run(mode, visitor, options);
}

} // namespace detail

/// Every complete assignment of `problem`, each passed to `visitor.solution` with its score.
template <qualitative_algebra Algebra, relation_scorer<Algebra> Scorer,
          search_visitor<Algebra> Visitor>
search_report enumerate_assignments(const assignment_problem<Algebra>& problem,
                                    const Scorer& scorer, Visitor& visitor,
                                    const search_options& options = {}) {
    detail::visiting_mode<Scorer> mode{&scorer};
    return detail::run_search(problem, mode, visitor, options);
}

/// The number of complete assignments (report.solutions), without materialising any.
template <qualitative_algebra Algebra>
search_report count_assignments(const assignment_problem<Algebra>& problem,
                                const search_options& options = {}) {
    detail::counting_mode mode;
    null_search_visitor<Algebra> visitor;
    return detail::run_search(problem, mode, visitor, options);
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
    /// Subtrees whose bound is below the k-th score cannot enter; the slack keeps subtrees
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
        if (k == 0) {
            return;
        }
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

template <qualitative_algebra Algebra, relation_scorer<Algebra> Scorer>
best_assignments_result<Algebra> best_assignments(const assignment_problem<Algebra>& problem,
                                                  const Scorer& scorer, std::size_t k,
                                                  const search_options& options = {}) {
    detail::best_k_mode<Algebra, Scorer> mode{&scorer, k, {}};
    null_search_visitor<Algebra> visitor;
    best_assignments_result<Algebra> result;
    result.report = detail::run_search(problem, mode, visitor, options);
    for (const auto& entry : mode.sorted()) {
        result.assignments.push_back(
            assignment_view<Algebra>(problem.pairs(), entry.relations, entry.score).to_result());
    }
    return result;
}

} // namespace tempo
