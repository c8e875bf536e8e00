// The look-ahead propagators of the assignment search: forward checking, and forward checking
// followed by path consistency. Both keep every pair's domain on the current path, narrowed
// in place, and a trail (undo log) of every narrowing: the engine marks the trail before a
// decision and undoes to the mark before the next. Along one path every narrowing removes a
// relation, so the trail holds at most |B| + 1 entries per pair (a decision and |B|
// narrowings): the state is O(pairs). Beside it are the triangles of every pair, n - 2 each
// (generating them on the fly was 8-20 % slower at six variables).
#pragma once

#include <bit>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/pair_index.hpp"
#include "tempo/allen/path_consistency.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/search_options.hpp"
#include "tempo/search/search_state.hpp"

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

/// Forward checking: a decision narrows every pair that shares a variable with it by one
/// composition through it. With `ClosePaths`, path consistency then closes every pair,
/// revising only the triangles of what narrowed since the domains were last closed (the
/// closure is unique, so this equals path consistency from scratch).
template <qualitative_algebra Algebra, bool ClosePaths>
class forward_checking_propagator {
public:
    using relation = typename Algebra::relation;
    using relation_set = typename Algebra::relation_set;

    /// Keeps every open pair's domain, so the engine chooses pairs by it and bounds with it.
    static constexpr bool looks_ahead = true;

    explicit forward_checking_propagator(const assignment_problem<Algebra>& problem)
        : problem_(&problem), pairs_(problem.pairs().size()), words_((pairs_ + 63) / 64),
          triangles_(triangles_of(problem.pairs())), domains_(pairs_), open_(words_),
          // The most a path holds: every pair decided once and narrowed strictly, one
          // relation at a time, down to nothing. Sized once: pushing needs no check.
          trail_(pairs_ * (Algebra::relation_count + 1)), closed_at_(pairs_ + 1) {}

    /// The root: every pair open with its initial domain. False, after a conflict event,
    /// when a pair has none; with ClosePaths, false when path consistency empties one.
    template <class Visitor>
    bool start(Visitor& visitor) {
        std::copy(problem_->pair_domains().begin(), problem_->pair_domains().end(),
                  domains_.begin());
        std::fill(open_.begin(), open_.end(), 0);
        trail_top_ = 0;
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            open_[pair / 64] |= std::uint64_t{1} << (pair % 64);
            if (domains_[pair].empty()) {
                visitor.conflict(pair, state(0));
                return false;
            }
        }
        if constexpr (ClosePaths) {
            domain_network network(*this);
            path_consistency_result result;
            queue_.reset(network.size());
            queue_.push_constrained(network);
            queue_.propagate(network, result);
            closed_at_[0] = trail_top_;
            return result.consistent;
        }
        return true;
    }

    [[nodiscard]] std::size_t mark() const noexcept { return trail_top_; }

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

    /// Decides `pair` as `choice` at `depth` and propagates; false on a conflict (a conflict
    /// event names the pair forward checking emptied; path consistency's are not reported).
    /// An open pair that propagation leaves with one relation is decided with it at once
    /// (unit propagation, as in DPLL), and passed to forced(pair, relation): it has no
    /// alternative to branch on, so the engine need not make a node, nor bound, for it.
    /// With no_forced_decisions, such pairs stay open.
    template <class Visitor, class Forced>
    bool decide(std::size_t depth, std::size_t pair, relation choice, Visitor& visitor,
                Forced&& forced) {
        if (!close_and_check(depth, pair, choice, visitor)) {
            return false;
        }
        if constexpr (ClosePaths) {
            if (!close_since(closed_at_[depth], depth + 1)) {
                return false;
            }
        }
        if constexpr (!std::same_as<std::remove_cvref_t<Forced>, no_forced_decisions>) {
            for (std::size_t unit = singleton_open(); unit != pairs_; unit = singleton_open()) {
                const relation only = domains_[unit].front();
                forced(unit, only);
                // Path consistency has already closed every triangle through the pair.
                if constexpr (ClosePaths) {
                    close(unit, only);
                } else if (!close_and_check(depth, unit, only, visitor)) {
                    return false;
                }
            }
        }
        return true;
    }

    /// Sets `pair`'s domain to `narrowed`, a strict subset of it, on the trail.
    void narrow(std::size_t pair, relation_set narrowed) noexcept {
        trail_[trail_top_++] = {static_cast<std::uint32_t>(pair), false, domains_[pair]};
        domains_[pair] = narrowed;
    }

    [[nodiscard]] relation_set domain(std::size_t pair) const noexcept { return domains_[pair]; }
    [[nodiscard]] const relation_set* domains() const noexcept { return domains_.data(); }
    [[nodiscard]] bool is_open(std::size_t pair) const noexcept {
        return (open_[pair / 64] >> (pair % 64)) & 1U;
    }

    /// The lowest open pair with one relation left; pairs_ when none.
    [[nodiscard]] std::size_t singleton_open() const noexcept {
        for (std::size_t word = 0; word < words_; ++word) {
            for (std::uint64_t bits = open_[word]; bits != 0; bits &= bits - 1) {
                const std::size_t pair =
                    word * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                if (domains_[pair].size() == 1) {
                    return pair;
                }
            }
        }
        return pairs_;
    }

    /// Calls visit(pair) for every open pair, in pair order.
    template <class Visit>
    void for_each_open(Visit&& visit) const {
        for (std::size_t word = 0; word < words_; ++word) {
            for (std::uint64_t bits = open_[word]; bits != 0; bits &= bits - 1) {
                visit(word * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
            }
        }
    }

    /// The open pair with the smallest domain (lowest index among equals) among those that
    /// `eligible(pair, domain)` accepts, but a pair with one relation left always first
    /// (deciding it propagates for free); pairs_ when none.
    template <class Eligible>
    [[nodiscard]] std::size_t smallest_domain(Eligible&& eligible) const {
        std::size_t best = pairs_;
        std::size_t best_size = Algebra::relation_count + 1;
        for (std::size_t word = 0; word < words_; ++word) {
            for (std::uint64_t bits = open_[word]; bits != 0; bits &= bits - 1) {
                const std::size_t pair =
                    word * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                const std::size_t size = domains_[pair].size();
                if (size <= 1) {
                    return pair;
                }
                if (size < best_size && eligible(pair, domains_[pair])) {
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

    /// The completions of the state at `depth`, in which exactly two pairs p and q are open
    /// (conflicts, if any, are counted in `report`; forward checking has none left to find
    /// here). Every triangle
    /// through p but not q is fully decided apart from p, so forward checking has already
    /// removed from p's domain what it forbids; likewise for q. Only the triangle through
    /// both (if they share a variable) couples them.
    template <class Visitor>
    [[nodiscard]] std::size_t count_last_two(std::size_t, search_report&, Visitor&) const {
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
            for (const relation choice : domains_[p]) {
                relation_set first = domains_[t.first];
                relation_set second = domains_[t.second];
                narrow_triangle<Algebra>(t, choice, Algebra::converse(choice), first, second);
                if (!first.empty() && !second.empty()) {
                    count += (t.first == q ? first : second).size();
                }
            }
            return count;
        }
        return domains_[p].size() * domains_[q].size();
    }

    /// What visitors see at `depth`: the domains now, which are that depth's (the trail keeps
    /// only the current state, and an event is only ever raised at the current depth).
    [[nodiscard]] search_state_view<Algebra> state(std::size_t depth) const noexcept {
        return {problem_->pairs(), depth, this, &read_domain};
    }

private:
    /// A narrowing the trail can undo: the pair, whether it was open, what it held.
    struct trail_entry {
        std::uint32_t pair;
        bool was_open;
        relation_set previous;
    };

    /// Decides `pair` as `choice` on the trail: its domain becomes the choice, and it is no
    /// longer open.
    void close(std::size_t pair, relation choice) noexcept {
        trail_[trail_top_++] = {static_cast<std::uint32_t>(pair), true, domains_[pair]};
        domains_[pair] = relation_set{choice};
        open_[pair / 64] &= ~(std::uint64_t{1} << (pair % 64));
    }

    /// Decides `pair` as `choice` and narrows the other two pairs of each of its triangles
    /// by composition through it (forward checking); false when one is left empty.
    template <class Visitor>
    bool close_and_check(std::size_t depth, std::size_t pair, relation choice, Visitor& visitor) {
        close(pair, choice);
        const relation reverse = Algebra::converse(choice);
        for (const triangle& t : triangles_[pair]) {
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
                visitor.conflict(first.empty() ? t.first : t.second, state(depth + 1));
                return false;
            }
            if (first_changed && is_open(t.first)) {
                visitor.propagate(t.first, first, state(depth + 1));
            }
            if (second_changed && is_open(t.second)) {
                visitor.propagate(t.second, second, state(depth + 1));
            }
        }
        return true;
    }

    static relation_set read_domain(const void* self, std::size_t, std::size_t pair) noexcept {
        return static_cast<const forward_checking_propagator*>(self)->domains_[pair];
    }

    /// The domains as a network that path consistency narrows in place, through the trail,
    /// instead of a network built per node.
    class domain_network {
    public:
        explicit domain_network(forward_checking_propagator& owner) noexcept : owner_(&owner) {}
        [[nodiscard]] std::size_t size() const noexcept {
            return owner_->problem_->pairs().variables();
        }
        [[nodiscard]] relation_set operator()(std::size_t i, std::size_t j) const noexcept {
            const relation_set held = owner_->domains_[owner_->problem_->pairs()(i, j)];
            return i < j ? held : Algebra::converse(held);
        }
        void narrow(std::size_t i, std::size_t j, relation_set relations) noexcept {
            owner_->narrow(owner_->problem_->pairs()(i, j),
                           i < j ? relations : Algebra::converse(relations));
        }

    private:
        forward_checking_propagator* owner_;
    };

    /// Path consistency after the narrowings the trail holds from `from` on: only their
    /// triangles can narrow anything. Records where the domains at `depth` were closed.
    bool close_since(std::size_t from, std::size_t depth) {
        domain_network network(*this);
        const pair_index& index = problem_->pairs();
        for (std::size_t at = from; at < trail_top_; ++at) {
            const std::size_t pair = trail_[at].pair;
            const auto [i, j] = index.endpoints(pair);
            queue_.push(i, j, domains_[pair]);
        }
        path_consistency_result result;
        queue_.propagate(network, result);
        closed_at_[depth] = trail_top_;
        return result.consistent;
    }

    const assignment_problem<Algebra>* problem_;
    std::size_t pairs_;
    std::size_t words_;
    std::vector<std::vector<triangle>> triangles_;
    std::vector<relation_set> domains_; ///< per pair, on the current path
    std::vector<std::uint64_t> open_;   ///< a bit per pair not yet decided
    std::vector<trail_entry> trail_;    ///< every narrowing on the current path: the
    std::size_t trail_top_ = 0;         ///< first trail_top_ entries
    /// Per depth: the trail's size when path consistency last closed the domains on the
    /// path to it; what the trail holds beyond it must be revised again (ClosePaths only).
    std::vector<std::size_t> closed_at_;
    path_consistency_queue<Algebra> queue_;
};

} // namespace detail

/// The propagation policies of the assignment search, passed as a type:
/// count_assignments<propagation::backward_checking>(problem).
namespace propagation {

/// Narrow every pair that shares a variable with the decided pair by composition with it.
struct forward_checking {
    static constexpr std::string_view name = "forward checking";
    template <qualitative_algebra Algebra>
    using propagator = detail::forward_checking_propagator<Algebra, false>;
};

/// Forward checking, then path consistency over every pair.
struct path_consistency {
    static constexpr std::string_view name = "path consistency";
    template <qualitative_algebra Algebra>
    using propagator = detail::forward_checking_propagator<Algebra, true>;
};

} // namespace propagation

} // namespace tempo
