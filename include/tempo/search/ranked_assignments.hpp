// Ranked enumeration: complete assignments one at a time, in exact descending score order
// (ties by the smaller relation sequence in pair order), computed lazily by best-first
// search over partial assignments ordered by an admissible bound. The frontier has a cap;
// when it overflows, the worst half is dropped and the sequence stays exact only down to the
// best bound that was dropped, after which it stops and says so (search_stop::memory_limit).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <span>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/search_options.hpp"

namespace tempo {

struct ranked_options {
    search_options search;
    /// Partial assignments kept at most; beyond it the worst half is dropped.
    std::size_t max_frontier = 1'000'000;
};

template <qualitative_algebra Algebra, relation_scorer<Algebra> Scorer>
class ranked_assignments {
public:
    using relation = typename Algebra::relation;
    using relation_set = typename Algebra::relation_set;

    ranked_assignments(const assignment_problem<Algebra>& problem, const Scorer& scorer,
                       ranked_options options = {})
        : problem_(&problem), scorer_(&scorer), options_(std::move(options)),
          budget_(options_.search), triangles_(detail::triangles_of(problem.pairs())),
          pairs_(problem.pairs().size()) {
        if (pairs_ == 0) {
            ready_.insert({0.0, {}});
            return;
        }
        node root;
        root.domains = problem.pair_domains();
        root.open.assign((pairs_ + 63) / 64, 0);
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            root.open[pair / 64] |= std::uint64_t{1} << (pair % 64);
            if (root.domains[pair].empty()) {
                return;
            }
        }
        root.relations.assign(pairs_, relation{});
        root.bound = bound_of(root);
        push(std::move(root));
    }

    // The budget refers to options_, so the object stays where it was made.
    ranked_assignments(const ranked_assignments&) = delete;
    ranked_assignments& operator=(const ranked_assignments&) = delete;

    /// The next assignment in rank order, or nothing when there are no more (or the search
    /// stopped: see report()).
    std::optional<scored_assignment<Algebra>> next() {
        while (!stopped_) {
            if (!ready_.empty()) {
                const auto best = ready_.begin();
                const bool frontier_below =
                    frontier_.empty() || frontier_.front().bound < best->score - slack(best->score);
                if (frontier_below) {
                    if (dropped_bound_ && best->score <= *dropped_bound_ + slack(*dropped_bound_)) {
                        stop(search_stop::memory_limit);
                        break;
                    }
                    scored_assignment<Algebra> result =
                        assignment_view<Algebra>(problem_->pairs(), best->relations, best->score)
                            .to_result();
                    ready_.erase(best);
                    ++report_.solutions;
                    return result;
                }
            }
            if (frontier_.empty()) {
                break;
            }
            expand();
        }
        report_.nodes = budget_.nodes();
        return std::nullopt;
    }

    /// What the search has done so far; stop is `completed` once next() ran dry.
    [[nodiscard]] const search_report& report() const noexcept { return report_; }
    /// When the frontier overflowed: the best bound among what was dropped.
    [[nodiscard]] std::optional<double> dropped_bound() const noexcept { return dropped_bound_; }

private:
    struct node {
        std::vector<relation_set> domains;
        std::vector<std::uint64_t> open;
        std::vector<relation> relations;
        double score = 0.0;
        double bound = 0.0;
    };
    struct complete {
        double score;
        std::vector<relation> relations;
        friend bool operator<(const complete& left, const complete& right) {
            return detail::ranks_before<relation>(left.score, left.relations, right.score,
                                                  right.relations);
        }
    };

    [[nodiscard]] static double slack(double score) noexcept {
        return 1e-9 * (1.0 + std::abs(score));
    }

    [[nodiscard]] static bool heap_less(const node& left, const node& right) noexcept {
        return left.bound < right.bound;
    }

    void push(node child) {
        frontier_.push_back(std::move(child));
        std::push_heap(frontier_.begin(), frontier_.end(), heap_less);
        if (frontier_.size() > options_.max_frontier) {
            std::sort_heap(frontier_.begin(), frontier_.end(), heap_less);
            const std::size_t keep = frontier_.size() / 2;
            const std::size_t dropped_best = frontier_.size() - keep - 1;
            dropped_bound_ =
                std::max(dropped_bound_.value_or(-std::numeric_limits<double>::infinity()),
                         frontier_[dropped_best].bound);
            frontier_.erase(frontier_.begin(),
                            frontier_.begin() + static_cast<std::ptrdiff_t>(dropped_best + 1));
            std::make_heap(frontier_.begin(), frontier_.end(), heap_less);
        }
    }

    void stop(search_stop why) {
        stopped_ = true;
        report_.stop = why;
        report_.nodes = budget_.nodes();
    }

    [[nodiscard]] double best_contribution(std::size_t pair, relation_set domain) const {
        double best = -std::numeric_limits<double>::infinity();
        for (const relation r : domain) {
            best = std::max(best, static_cast<double>(scorer_->contribution(pair, r)));
        }
        return best;
    }

    [[nodiscard]] double bound_of(const node& current) const {
        double bound = current.score;
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            if (is_open(current, pair)) {
                bound += best_contribution(pair, current.domains[pair]);
            }
        }
        return bound;
    }

    [[nodiscard]] static bool is_open(const node& current, std::size_t pair) noexcept {
        return (current.open[pair / 64] >> (pair % 64)) & 1U;
    }

    void expand() {
        search_stop why{};
        if (budget_.exhausted(why, [&] {
                return search_progress{0, report_.solutions,
                                       -std::numeric_limits<double>::infinity(), frontier_.size(),
                                       0.0};
            })) {
            stop(why);
            return;
        }
        std::pop_heap(frontier_.begin(), frontier_.end(), heap_less);
        node parent = std::move(frontier_.back());
        frontier_.pop_back();

        std::size_t chosen = pairs_;
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            if (is_open(parent, pair) &&
                (chosen == pairs_ || parent.domains[pair].size() < parent.domains[chosen].size())) {
                chosen = pair;
            }
        }
        for (const relation choice : parent.domains[chosen]) {
            node child = parent;
            child.open[chosen / 64] &= ~(std::uint64_t{1} << (chosen % 64));
            child.domains[chosen] = relation_set{choice};
            child.relations[chosen] = choice;
            child.score += scorer_->contribution(chosen, choice);
            if (!propagate(child, chosen, choice)) {
                ++report_.conflicts;
                continue;
            }
            if (std::all_of(child.open.begin(), child.open.end(),
                            [](std::uint64_t word) { return word == 0; })) {
                double score = 0.0;
                for (std::size_t pair = 0; pair < pairs_; ++pair) {
                    score += scorer_->contribution(pair, child.relations[pair]);
                }
                ready_.insert({score, std::move(child.relations)});
                continue;
            }
            child.bound = bound_of(child);
            push(std::move(child));
        }
    }

    bool propagate(node& child, std::size_t pair, relation choice) const {
        const relation reverse = Algebra::converse(choice);
        for (const detail::triangle& t : triangles_[pair]) {
            detail::narrow_triangle<Algebra>(t, choice, reverse, child.domains[t.first],
                                             child.domains[t.second]);
            if (child.domains[t.first].empty() || child.domains[t.second].empty()) {
                return false;
            }
        }
        return true;
    }

    const assignment_problem<Algebra>* problem_;
    const Scorer* scorer_;
    ranked_options options_;
    detail::search_budget budget_;
    std::vector<std::vector<detail::triangle>> triangles_;
    std::size_t pairs_;
    std::vector<node> frontier_;
    std::set<complete> ready_;
    std::optional<double> dropped_bound_;
    search_report report_;
    bool stopped_ = false;
};

} // namespace tempo
