// The paper's subtasks (Dreher & Asfour 2022, as used by Dreher et al. 2026): units of one
// hand's chain of actions that meet (approach–lift–pour–place–retreat) and the other hand's
// actions that go with it, with precedence between them, and actions that span several of
// them (a hand holding the bowl through two pours of the other hand) as a case of its own.
//
// The rule, from the demonstrations' times only (each quantity is the median over the
// demonstrations that contain what it is measured on, so one odd take does not move it):
// 1. Hand order: each hand's actions by their median start.
// 2. Chains: two consecutive actions of a hand are linked when they meet (the second starts
//    within the tolerance of the first's end) in at least `link_share` of the demonstrations
//    containing both, and the episode boundary policy does not separate them. A chain is a
//    maximal run of linked actions. Why a boundary policy: people rarely pause between
//    episodes (in KIT tasks 1-6, 80 % of the retreats are met by the next approach), so the
//    meets alone make one chain of a whole hand.
// 3. Spanning actions: an action that overlaps at least `overlap` of the span of two or more
//    chains of the other hand (its span in a demonstration: first start to last end of its
//    actions there).
// 4. Pieces: the chains with their spanning actions taken out (a chain splits where one was).
// 5. Subtasks: the connected components of the pieces, two pieces of different hands joined
//    when their spans overlap by at least `overlap` of the shorter one; in order of their
//    members' earliest median start.
// 6. What each action spans: a member of a piece spans its subtask; a spanning action spans
//    every subtask holding a piece of the other hand it overlaps by `overlap` of that piece's
//    span, and its home is the first of them.
// Relations between subtasks are not forced: a plan's relations may show a member of one
// subtask overlapping one of the next (a retreat still running as the other hand's next
// approach starts), and with_plan_spans() adds those subtasks to what the action spans.
// Nothing here changes the search problem or the plan's timing: the decomposition is the
// task's structure, reported, drawn and evaluated per subtask.
#pragma once

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/stats/quantile.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/pair_statistics.hpp"
#include "tempo/task/subtasks.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// Where a hand's chain of meeting actions ends although the actions meet: `separates(earlier,
/// later)` for two consecutive actions of one hand.
template <class Boundary>
concept episode_boundary =
    std::copy_constructible<Boundary> &&
    requires(const Boundary& boundary, const action& earlier, const action& later) {
        { boundary.separates(earlier, later) } -> std::convertible_to<bool>;
    };

/// Chains end only where a hand pauses: the literal chains of meets.
struct pause_boundary {
    [[nodiscard]] bool separates(const action&, const action&) const noexcept { return false; }
};

/// The episodes of the KIT Bimanual Actions vocabulary (and the built-in tasks): a chain ends
/// with a verb of `ending` and a new one begins with a verb of `starting`.
struct episode_verbs {
    std::vector<std::string> ending{"retreat"};
    std::vector<std::string> starting{"approach"};

    [[nodiscard]] bool separates(const action& earlier, const action& later) const {
        return std::find(ending.begin(), ending.end(), earlier.verb) != ending.end() ||
               std::find(starting.begin(), starting.end(), later.verb) != starting.end();
    }
};

struct chain_options {
    /// Two consecutive actions of a hand are linked when they meet in at least this share of
    /// the demonstrations containing both; in (0, 1].
    double link_share = 0.5;
    /// The share of a span that counts as overlapping it; in (0, 1].
    double overlap = 0.5;
    /// Two pieces of different hands are partners (rule step 5) when the shorter one's core
    /// lies at least `overlap` within the longer one's and covers at least this share of it;
    /// in (0, 1].
    double partner_share = 0.25;
};

namespace detail {

inline void check_chain_share(double value, const char* field) {
    if (!(value > 0.0 && value <= 1.0)) {
        throw input_error(std::string("chain_options.") + field + " = " + format_number(value) +
                          " is invalid: it must be in (0, 1]");
    }
}

} // namespace detail

/// Raises input_error naming the field for an option out of its range.
inline void validate(const chain_options& options) {
    detail::check_chain_share(options.link_share, "link_share");
    detail::check_chain_share(options.overlap, "overlap");
    detail::check_chain_share(options.partner_share, "partner_share");
}

/// One hand's run of linked actions, in hand order.
struct action_chain {
    hand performer = hand::left;
    std::vector<std::size_t> actions;
};

struct chain_subtask {
    /// Its members (the actions whose home it is), by median start.
    std::vector<std::size_t> actions;
};

struct chain_decomposition {
    /// Left hand's chains first, each hand's in hand order.
    std::vector<action_chain> chains;
    /// In order.
    std::vector<chain_subtask> subtasks;
    /// Per action: the position of its home subtask.
    std::vector<std::size_t> subtask_of;
    /// Per action: the subtasks it spans, ascending, its home first; more than one for an
    /// action that spans subtasks.
    std::vector<std::vector<std::size_t>> spans;
    /// Per action: whether it overlaps two or more chains of the other hand (rule step 3).
    std::vector<bool> long_spanning;
    std::vector<std::string> action_names;

    [[nodiscard]] std::size_t actions() const noexcept { return subtask_of.size(); }
    [[nodiscard]] bool spanning(std::size_t action) const { return spans.at(action).size() > 1; }
    /// The most members of one subtask (0 for no actions).
    [[nodiscard]] std::size_t largest() const noexcept {
        std::size_t most = 0;
        for (const chain_subtask& part : subtasks) {
            most = std::max(most, part.actions.size());
        }
        return most;
    }

    /// One line per subtask with its members, and one per spanning action.
    [[nodiscard]] std::string summary() const {
        std::string text = std::to_string(subtasks.size()) + " subtasks from chains of meets\n";
        for (std::size_t position = 0; position < subtasks.size(); ++position) {
            text += "  " + std::to_string(position) + ": {";
            const char* separator = "";
            for (const std::size_t action : subtasks[position].actions) {
                text += separator + detail::numbered_action(action_names, action);
                separator = ", ";
            }
            text += "}\n";
        }
        for (std::size_t action = 0; action < actions(); ++action) {
            if (spanning(action)) {
                text += "  " + detail::numbered_action(action_names, action) + " spans subtasks";
                for (const std::size_t position : spans[action]) {
                    text += " " + std::to_string(position);
                }
                text += "\n";
            }
        }
        return text;
    }
};

namespace detail {

/// The median of `values` (not empty).
[[nodiscard]] inline double median_of(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return quantile_of_sorted(values, 0.5);
}

/// The share of `of` that `other` covers; a point covered counts whole.
[[nodiscard]] inline double covered_share(const interval& other, const interval& of) {
    const double common = std::min(other.end, of.end) - std::max(other.start, of.start);
    if (of.end <= of.start) {
        return common >= 0.0 ? 1.0 : 0.0;
    }
    return std::max(0.0, common) / (of.end - of.start);
}

/// The span of `members` in demonstration `d`: first start to last end of those it contains.
[[nodiscard]] inline std::optional<interval> span_in(const occurrence_table& occurrences,
                                                     std::size_t d,
                                                     const std::vector<std::size_t>& members) {
    std::optional<interval> span;
    for (const std::size_t action : members) {
        if (const auto& at = occurrences(d, action)) {
            span = span ? interval{std::min(span->start, at->time.start),
                                   std::max(span->end, at->time.end)}
                        : at->time;
        }
    }
    return span;
}

/// The median over the demonstrations containing both groups of `measure(span of first, span
/// of second)`; none when no demonstration contains both.
template <class Measure>
[[nodiscard]] std::optional<double> median_over_demonstrations(
    const occurrence_table& occurrences, const std::vector<std::size_t>& first,
    const std::vector<std::size_t>& second, Measure measure) {
    std::vector<double> values;
    for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
        const std::optional<interval> a = span_in(occurrences, d, first);
        const std::optional<interval> b = span_in(occurrences, d, second);
        if (a && b) {
            values.push_back(measure(*a, *b));
        }
    }
    if (values.empty()) {
        return std::nullopt;
    }
    return median_of(std::move(values));
}

/// Whether `share` of the median over demonstrations is at least `threshold`.
template <class Measure>
[[nodiscard]] bool overlaps_by(const occurrence_table& occurrences,
                               const std::vector<std::size_t>& first,
                               const std::vector<std::size_t>& second, double threshold,
                               Measure measure) {
    const std::optional<double> share =
        median_over_demonstrations(occurrences, first, second, measure);
    return share && *share >= threshold;
}

/// Whether `later` starts before `earlier` in most of the demonstrations containing both.
[[nodiscard]] inline bool usually_first(const occurrence_table& occurrences, std::size_t later,
                                        std::size_t earlier) {
    std::size_t both = 0;
    std::size_t first = 0;
    for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
        const auto& a = occurrences(d, earlier);
        const auto& b = occurrences(d, later);
        if (a && b) {
            ++both;
            first += b->time.start < a->time.start ? 1 : 0;
        }
    }
    return 2 * first > both;
}

/// Swaps neighbours of a hand's order (by typical start) that the demonstrations containing
/// both perform the other way round, until none is left: typical starts of actions that few
/// demonstrations perform can misplace them next to their neighbours. At most as many
/// passes as actions, so it ends even when the pairwise orders form a cycle.
inline void repair_hand_order(const occurrence_table& occurrences,
                              std::vector<std::size_t>& order) {
    for (std::size_t pass = 0; pass < order.size(); ++pass) {
        bool swapped = false;
        for (std::size_t index = 1; index < order.size(); ++index) {
            if (usually_first(occurrences, order[index], order[index - 1])) {
                std::swap(order[index], order[index - 1]);
                swapped = true;
            }
        }
        if (!swapped) {
            return;
        }
    }
}

/// What of a piece of a chain does the work: without its first and last action (the approach
/// and the retreat, which overlap the neighbouring subtasks as hands hand over) when it has
/// three or more.
[[nodiscard]] inline std::vector<std::size_t> core_of(const std::vector<std::size_t>& piece) {
    if (piece.size() < 3) {
        return piece;
    }
    return {piece.begin() + 1, piece.end() - 1};
}

/// Whether `later` meets `earlier` in at least `share` of the demonstrations with both.
[[nodiscard]] inline bool meets_often(const occurrence_table& occurrences, std::size_t earlier,
                                      std::size_t later, double tolerance, double share) {
    std::size_t both = 0;
    std::size_t meeting = 0;
    for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
        const auto& a = occurrences(d, earlier);
        const auto& b = occurrences(d, later);
        if (a && b) {
            ++both;
            meeting += std::abs(b->time.start - a->time.end) <= tolerance ? 1 : 0;
        }
    }
    return both > 0 && double(meeting) >= share * double(both);
}

/// Per action, the median over the demonstrations containing it of its start as a share of
/// the demonstration's length (first start to last end of its kept actions): where in the task
/// it typically begins. Shares, not seconds, so that a slow start of some takes does not
/// reorder what follows.
[[nodiscard]] inline std::vector<double> typical_starts(const occurrence_table& occurrences) {
    std::vector<std::vector<double>> shares(occurrences.actions());
    std::vector<std::size_t> everything(occurrences.actions());
    std::iota(everything.begin(), everything.end(), std::size_t{0});
    for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
        const std::optional<interval> whole = span_in(occurrences, d, everything);
        if (!whole) {
            continue;
        }
        const double length = whole->end - whole->start;
        for (std::size_t action = 0; action < occurrences.actions(); ++action) {
            if (const auto& at = occurrences(d, action)) {
                shares[action].push_back(length > 0.0 ? (at->time.start - whole->start) / length
                                                      : 0.0);
            }
        }
    }
    std::vector<double> starts(occurrences.actions(), 0.0);
    for (std::size_t action = 0; action < occurrences.actions(); ++action) {
        if (shares[action].empty()) {
            throw input_error("find_chain_subtasks: action " + std::to_string(action) +
                              " occurs in no demonstration");
        }
        starts[action] = median_of(std::move(shares[action]));
    }
    return starts;
}

} // namespace detail

/// The paper's subtasks of a task (the rule is at the top of this header). `performers` and
/// `what` hold one entry per action of `occurrences`; `names` one or none (for messages);
/// `tolerance` (seconds) is the learning's, within which an end and a start meet. Raises
/// input_error for invalid options, mismatched sizes or an action that occurs nowhere.
template <episode_boundary Boundary = episode_verbs>
[[nodiscard]] chain_decomposition find_chain_subtasks(
    const occurrence_table& occurrences, const std::vector<hand>& performers,
    const std::vector<action>& what, double tolerance, const chain_options& options = {},
    const Boundary& boundary = {}, std::vector<std::string> names = {}) {
    validate(options);
    detail::check_tolerance(tolerance, "find_chain_subtasks: the tolerance");
    const std::size_t n = occurrences.actions();
    if (performers.size() != n || what.size() != n) {
        throw input_error("find_chain_subtasks: " + std::to_string(performers.size()) +
                          " hands and " + std::to_string(what.size()) + " actions for " +
                          std::to_string(n) + " actions of the occurrence table");
    }
    detail::check_action_names(names, n, "find_chain_subtasks");
    const std::vector<double> start = detail::typical_starts(occurrences);
    const auto by_start = [&](std::size_t a, std::size_t b) {
        return std::pair{start[a], a} < std::pair{start[b], b};
    };

    chain_decomposition result;
    result.action_names = std::move(names);
    std::vector<std::size_t> chain_of(n);
    for (const hand h : both_hands) {
        std::vector<std::size_t> order;
        for (std::size_t action = 0; action < n; ++action) {
            if (performers[action] == h) {
                order.push_back(action);
            }
        }
        std::sort(order.begin(), order.end(), by_start);
        detail::repair_hand_order(occurrences, order);
        for (std::size_t index = 0; index < order.size(); ++index) {
            const bool linked = index > 0 &&
                                detail::meets_often(occurrences, order[index - 1], order[index],
                                                    tolerance, options.link_share) &&
                                !boundary.separates(what[order[index - 1]], what[order[index]]);
            if (!linked) {
                result.chains.push_back({h, {}});
            }
            result.chains.back().actions.push_back(order[index]);
            chain_of[order[index]] = result.chains.size() - 1;
        }
    }

    const auto share_of_second = [](const interval& first, const interval& second) {
        return detail::covered_share(first, second);
    };
    // Partners: the shorter core lies mostly within the longer one and fills a fair part of
    // it. Without the second condition a short piece done meanwhile (the left hand turning
    // the drive over while the right puts the screwdriver down, KIT task 6) would join the
    // long one, and chains of every subtask would join in a row.
    const auto partners = [&](const interval& first, const interval& second) {
        const double of_first = detail::covered_share(second, first);
        const double of_second = detail::covered_share(first, second);
        return std::max(of_first, of_second) >= options.overlap &&
                       std::min(of_first, of_second) >= options.partner_share
                   ? 1.0
                   : 0.0;
    };
    result.long_spanning.assign(n, false);
    for (std::size_t action = 0; action < n; ++action) {
        std::size_t covered = 0;
        for (const action_chain& chain : result.chains) {
            covered += chain.performer != performers[action] &&
                               detail::overlaps_by(occurrences, {action}, chain.actions,
                                                   options.overlap, share_of_second)
                           ? 1
                           : 0;
        }
        result.long_spanning[action] = covered >= 2;
    }

    std::vector<action_chain> pieces;
    // Per piece, the spanning action of its chain just before it and just after it.
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    std::vector<std::pair<std::size_t, std::size_t>> spanning_beside;
    for (const action_chain& chain : result.chains) {
        bool open = false;
        std::size_t previous_spanning = none;
        for (const std::size_t action : chain.actions) {
            if (result.long_spanning[action]) {
                if (open) {
                    spanning_beside.back().second = action;
                }
                open = false;
                previous_spanning = action;
            } else {
                if (!open) {
                    pieces.push_back({chain.performer, {}});
                    spanning_beside.emplace_back(previous_spanning, none);
                    open = true;
                }
                pieces.back().actions.push_back(action);
            }
        }
    }
    std::vector<std::vector<std::size_t>> cores;
    for (const action_chain& piece : pieces) {
        cores.push_back(detail::core_of(piece.actions));
    }
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> joined(pieces.size());
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        for (std::size_t q = p + 1; q < pieces.size(); ++q) {
            if (pieces[p].performer != pieces[q].performer &&
                detail::overlaps_by(occurrences, cores[p], cores[q], 0.5, partners)) {
                boost::add_edge(p, q, joined);
            }
        }
    }
    // A piece with no partner that a spanning action split off its chain (the approach
    // before a long hold) goes with the first subtask the hold spans, or the last when it
    // follows the hold.
    const auto covered_by = [&](std::size_t action) {
        std::vector<std::size_t> covered;
        for (std::size_t q = 0; q < pieces.size(); ++q) {
            if (pieces[q].performer != performers[action] &&
                detail::overlaps_by(occurrences, {action}, pieces[q].actions, options.overlap,
                                    share_of_second)) {
                covered.push_back(q);
            }
        }
        return covered;
    };
    const auto piece_start = [&](std::size_t q) {
        return std::pair{start[pieces[q].actions.front()], q};
    };
    std::vector<std::pair<std::size_t, std::size_t>> fragment_edges;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        if (boost::out_degree(p, joined) > 0) {
            continue;
        }
        const auto [before, after] = spanning_beside[p];
        if (before == none && after == none) {
            continue;
        }
        const bool precedes = after != none;
        const std::vector<std::size_t> covered = covered_by(precedes ? after : before);
        if (!covered.empty()) {
            const auto by_start = [&](std::size_t a, std::size_t b) {
                return piece_start(a) < piece_start(b);
            };
            fragment_edges.emplace_back(
                p, precedes ? *std::min_element(covered.begin(), covered.end(), by_start)
                            : *std::max_element(covered.begin(), covered.end(), by_start));
        }
    }
    for (const auto& [p, q] : fragment_edges) {
        boost::add_edge(p, q, joined);
    }
    std::vector<std::size_t> component(pieces.size());
    const std::size_t components =
        pieces.empty()
            ? 0
            : static_cast<std::size_t>(boost::connected_components(joined, component.data()));

    // Components in order of their earliest member.
    std::vector<double> earliest(components, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> first_member(components, n);
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        for (const std::size_t action : pieces[p].actions) {
            const std::size_t c = component[p];
            if (std::pair{start[action], action} < std::pair{earliest[c], first_member[c]}) {
                earliest[c] = start[action];
                first_member[c] = action;
            }
        }
    }
    std::vector<std::size_t> order(components);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::pair{earliest[a], first_member[a]} < std::pair{earliest[b], first_member[b]};
    });
    std::vector<std::size_t> position_of(components);
    for (std::size_t position = 0; position < components; ++position) {
        position_of[order[position]] = position;
    }

    // With no piece at all (every action spans), the actions form one subtask.
    result.subtasks.resize(std::max<std::size_t>(components, n == 0 ? 0 : 1));
    result.subtask_of.assign(n, 0);
    result.spans.assign(n, {});
    std::vector<std::size_t> piece_subtask(pieces.size());
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        piece_subtask[p] = position_of[component[p]];
        for (const std::size_t action : pieces[p].actions) {
            result.subtask_of[action] = piece_subtask[p];
            result.spans[action] = {piece_subtask[p]};
        }
    }
    for (std::size_t action = 0; action < n; ++action) {
        if (!result.long_spanning[action]) {
            continue;
        }
        std::vector<std::size_t>& spanned = result.spans[action];
        for (const std::size_t p : covered_by(action)) {
            spanned.push_back(piece_subtask[p]);
        }
        if (spanned.empty()) {
            // Every piece it covers belongs to chains that are spanning themselves: it goes
            // with the subtask that starts nearest to it.
            std::size_t nearest = 0;
            for (std::size_t position = 1; position < components; ++position) {
                if (std::abs(earliest[order[position]] - start[action]) <
                    std::abs(earliest[order[nearest]] - start[action])) {
                    nearest = position;
                }
            }
            spanned.push_back(nearest);
        }
        std::sort(spanned.begin(), spanned.end());
        spanned.erase(std::unique(spanned.begin(), spanned.end()), spanned.end());
        result.subtask_of[action] = spanned.front();
    }
    for (std::size_t action = 0; action < n; ++action) {
        result.subtasks[result.subtask_of[action]].actions.push_back(action);
    }
    for (chain_subtask& part : result.subtasks) {
        std::sort(part.actions.begin(), part.actions.end(), by_start);
    }
    return result;
}

/// find_chain_subtasks on what learning identified: the kept actions, their hands and their
/// occurrences, with the actions' labels in messages.
template <episode_boundary Boundary = episode_verbs, class Actions>
[[nodiscard]] chain_decomposition find_chain_subtasks(const Actions& actions, double tolerance,
                                                      const chain_options& options = {},
                                                      const Boundary& boundary = {}) {
    std::vector<hand> performers;
    std::vector<action> what;
    std::vector<std::string> names;
    for (const auto& entry : actions.actions()) {
        performers.push_back(entry.performer);
        what.push_back(entry.what);
        names.push_back(entry.label());
    }
    return find_chain_subtasks(actions.occurrences(), performers, what, tolerance, options,
                               boundary, std::move(names));
}

/// `structure` with, for each pair of actions of different subtasks whose relation in
/// `relations` (atomic, over the same actions) is not one of precedence, each action's span
/// widened to the other's home: what a plan shows that its subtasks overlap.
[[nodiscard]] inline chain_decomposition with_plan_spans(
    chain_decomposition structure, const constraint_network<interval_algebra>& relations) {
    const std::size_t n = structure.actions();
    if (relations.size() != n) {
        throw input_error("with_plan_spans: the relations are over " +
                          std::to_string(relations.size()) + " actions, the subtasks over " +
                          std::to_string(n));
    }
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            const std::size_t home_a = structure.subtask_of[a];
            const std::size_t home_b = structure.subtask_of[b];
            if (home_a == home_b || relations(a, b).is_subset_of(non_overlapping_relations)) {
                continue;
            }
            // A long spanning action overlaps the members of what it spans; that does not
            // make them span its home.
            if (!structure.long_spanning[b]) {
                structure.spans[a].push_back(home_b);
            }
            if (!structure.long_spanning[a]) {
                structure.spans[b].push_back(home_a);
            }
        }
    }
    for (std::vector<std::size_t>& spanned : structure.spans) {
        std::sort(spanned.begin(), spanned.end());
        spanned.erase(std::unique(spanned.begin(), spanned.end()), spanned.end());
    }
    return structure;
}

} // namespace tempo
