// Pre-assignment and subtasks (DESIGN.md §4). From the crisp relations observed for each
// action pair, fixes the near-certain `<`, `m`, `mi`, `>`, restricts same-hand pairs to the
// relations of non-overlapping intervals, checks the result with path consistency, and splits
// the task into subtasks between which only strict precedence holds, in a deterministic order,
// each with its own assignment problem. It knows nothing about how pair statistics are
// computed: its input is the list of relations observed per pair. It must never repair or
// drop bad data (same-hand overlaps, contradictory pre-assignments, precedence cycles): it
// reports them, and its require_* conveniences raise input_error naming the actions.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/range/iterator_range.hpp>

#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/pair_index.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/graph_cycle.hpp"
#include "tempo/task/demonstration.hpp"

namespace tempo {

/// The relations of two intervals that do not overlap: the only ones two actions of one hand
/// can have, and the only ones pre-assignment fixes (they say the actions do not interact
/// beyond their order).
inline constexpr allen::relation_set non_overlapping_relations{
    allen::relation::before, allen::relation::meets, allen::relation::met_by,
    allen::relation::after};

/// An action pair (first < second) and a relation of first to second.
struct action_pair_relation {
    std::size_t first = 0;
    std::size_t second = 0;
    allen::relation relation = allen::relation::before;

    friend bool operator==(const action_pair_relation&, const action_pair_relation&) = default;
};

namespace detail {

inline std::string numbered_action(const std::vector<std::string>& names, std::size_t action) {
    return action < names.size() ? names[action] : "action " + std::to_string(action);
}

inline std::string pair_relation_text(const std::vector<std::string>& names, std::size_t first,
                                      allen::relation r, std::size_t second) {
    return numbered_action(names, first) + " " + std::string(allen::short_name(r)) + " " +
           numbered_action(names, second);
}

inline void check_action_names(const std::vector<std::string>& names, std::size_t actions,
                               const char* where) {
    if (!names.empty() && names.size() != actions) {
        throw input_error(std::string(where) + ": " + std::to_string(names.size()) +
                          " action names for " + std::to_string(actions) +
                          " actions (give one per action, or none)");
    }
}

} // namespace detail

/// What the demonstrations say about each action pair: for every unordered pair, the crisp
/// relation it had in each demonstration that contains both actions (none when never
/// observed together). Relations are stored from the lower to the higher action index.
class pair_observations {
public:
    pair_observations() = default;

    /// One hand per action; `labels` (e.g. "cut banana") is empty or holds one per action.
    explicit pair_observations(std::vector<hand> hands, std::vector<std::string> labels = {})
        : hands_(std::move(hands)), labels_(std::move(labels)), pairs_(hands_.size()),
          observed_(pairs_.size()) {
        if (!labels_.empty() && labels_.size() != hands_.size()) {
            throw input_error("pair_observations: " + std::to_string(labels_.size()) +
                              " labels for " + std::to_string(hands_.size()) +
                              " actions (give one per action, or none)");
        }
    }

    [[nodiscard]] std::size_t actions() const noexcept { return hands_.size(); }
    [[nodiscard]] const pair_index& pairs() const noexcept { return pairs_; }

    [[nodiscard]] hand hand_of(std::size_t action) const {
        check_action(action);
        return hands_[action];
    }

    /// How messages name an action: `action 3 "cut banana" (left hand)`.
    [[nodiscard]] std::string describe(std::size_t action) const {
        check_action(action);
        std::string text = "action " + std::to_string(action);
        if (!labels_.empty()) {
            text += " \"" + labels_[action] + "\"";
        }
        return text + " (" + std::string(to_string(hands_[action])) + " hand)";
    }

    /// Records that, in one demonstration, action i had relation r to action j.
    void observe(std::size_t i, std::size_t j, allen::relation r) {
        const std::size_t pair = pairs_.at(i, j);
        observed_[pair].push_back(i < j ? r : allen::converse(r));
    }

    /// The relations observed for pair `pair`, from its lower to its higher action.
    [[nodiscard]] const std::vector<allen::relation>& observed(std::size_t pair) const {
        if (pair >= observed_.size()) {
            throw input_error("pair_observations: pair " + std::to_string(pair) +
                              " is out of range for " + std::to_string(actions()) + " actions");
        }
        return observed_[pair];
    }

    /// The relations observed of action i to action j.
    [[nodiscard]] std::vector<allen::relation> observed(std::size_t i, std::size_t j) const {
        std::vector<allen::relation> relations = observed_[pairs_.at(i, j)];
        if (i > j) {
            std::transform(relations.begin(), relations.end(), relations.begin(),
                           [](allen::relation r) { return allen::converse(r); });
        }
        return relations;
    }

private:
    void check_action(std::size_t action) const {
        if (action >= hands_.size()) {
            throw input_error("pair_observations: action " + std::to_string(action) +
                              " is out of range for " + std::to_string(hands_.size()) + " actions");
        }
    }

    std::vector<hand> hands_;
    std::vector<std::string> labels_;
    pair_index pairs_;
    std::vector<std::vector<allen::relation>> observed_;
};

struct pre_assignment_options {
    /// θ: a relation of `<`, `m`, `mi`, `>` is pre-assigned when it holds in at least this
    /// share of the demonstrations containing both actions. Must be in (0.5, 1], so that at
    /// most one relation can qualify.
    double share = 0.95;
    /// Narrow every domain by path consistency when the pre-assignments are consistent. This
    /// is a departure from the literal DESIGN: it turns precedences implied by others (a < b,
    /// b < c give a < c even when a < c was seen in fewer than θ of the demonstrations) into
    /// strict precedence, so subtasks split where the data says they must, and it guarantees
    /// that the subtask order has no cycle (see find_subtasks). `false` keeps the literal
    /// domains.
    bool propagate = true;
};

/// A pre-assigned pair: `relation` held in `holding` of the `observed` demonstrations
/// containing both actions.
struct pre_assigned_pair {
    std::size_t first = 0;
    std::size_t second = 0;
    allen::relation relation = allen::relation::before;
    std::size_t holding = 0;
    std::size_t observed = 0;

    [[nodiscard]] double share() const noexcept {
        return static_cast<double>(holding) / static_cast<double>(observed);
    }
    friend bool operator==(const pre_assigned_pair&, const pre_assigned_pair&) = default;
};

/// Bad data: two actions of one hand observed `count` times (of `observed`) with a relation
/// of overlapping intervals. Their domain stays restricted to the non-overlapping relations.
struct same_hand_violation {
    std::size_t first = 0;
    std::size_t second = 0;
    allen::relation relation = allen::relation::overlaps;
    std::size_t count = 0;
    std::size_t observed = 0;
};

/// Pre-assignments that path consistency rejects together (with the same-hand restrictions):
/// a minimal set, each one needed for the contradiction. `emptied` is the pair left with no
/// possible relation when only these are applied.
struct pre_assignment_contradiction {
    std::vector<pre_assigned_pair> pre_assignments;
    std::pair<std::size_t, std::size_t> emptied{0, 0};
};

struct pre_assignment_result {
    /// The actions with their domains: same-hand pairs restricted, pre-assigned pairs fixed,
    /// and, when `propagated`, every domain narrowed by path consistency.
    assignment_problem<interval_algebra> problem;
    /// How messages name each action.
    std::vector<std::string> action_names;
    /// In pair order.
    std::vector<pre_assigned_pair> pre_assigned;
    /// Pairs not pre-assigned that path consistency narrowed to one relation (only when
    /// propagated).
    std::vector<action_pair_relation> implied;
    /// Pairs never observed together: their domain is left open (the hand restriction
    /// applies), so they join the same subtask.
    std::vector<std::pair<std::size_t, std::size_t>> unobserved;
    std::vector<same_hand_violation> same_hand_violations;
    /// Disjoint minimal sets of contradicting pre-assignments; dropping one pre-assignment of
    /// each leaves a path-consistent problem. When not empty, `problem` is not propagated.
    std::vector<pre_assignment_contradiction> contradictions;
    bool propagated = false;

    /// True when the data showed no same-hand overlap and the pre-assignments agree.
    [[nodiscard]] bool ok() const noexcept {
        return same_hand_violations.empty() && contradictions.empty();
    }

    /// What is wrong (empty when ok()), one line per problem, naming actions and relations.
    [[nodiscard]] std::string problems() const {
        std::string text;
        for (const same_hand_violation& violation : same_hand_violations) {
            text += detail::pair_relation_text(action_names, violation.first, violation.relation,
                                               violation.second) +
                    " (" + std::string(allen::long_name(violation.relation)) + ") in " +
                    std::to_string(violation.count) + " of " + std::to_string(violation.observed) +
                    " demonstrations, impossible for two actions of one hand\n";
        }
        for (const pre_assignment_contradiction& contradiction : contradictions) {
            text += "contradictory pre-assignments:";
            const char* separator = " ";
            for (const pre_assigned_pair& pair : contradiction.pre_assignments) {
                text += separator + describe(pair);
                separator = "; ";
            }
            text += " (together they leave no relation for " + name(contradiction.emptied.first) +
                    " and " + name(contradiction.emptied.second) + ")\n";
        }
        return text;
    }

    /// Everything pre-assignment did, one line per item.
    [[nodiscard]] std::string summary() const {
        std::string text = "pre-assigned " + std::to_string(pre_assigned.size()) + " of " +
                           std::to_string(problem.pairs().size()) + " pairs\n";
        for (const pre_assigned_pair& pair : pre_assigned) {
            text += "  " + describe(pair) + "\n";
        }
        for (const action_pair_relation& pair : implied) {
            text +=
                "  implied by path consistency: " +
                detail::pair_relation_text(action_names, pair.first, pair.relation, pair.second) +
                "\n";
        }
        for (const auto& [first, second] : unobserved) {
            text += "  never observed together (domain left open): " + name(first) + " and " +
                    name(second) + "\n";
        }
        return text + problems();
    }

    /// Raises input_error listing problems() unless ok().
    void require_ok() const {
        if (!ok()) {
            throw input_error("pre-assignment: " + problems());
        }
    }

    [[nodiscard]] std::string describe(const pre_assigned_pair& pair) const {
        return detail::pair_relation_text(action_names, pair.first, pair.relation, pair.second) +
               " in " + std::to_string(pair.holding) + " of " + std::to_string(pair.observed) +
               " demonstrations (share " + format_number(pair.share()) + ")";
    }

private:
    [[nodiscard]] std::string name(std::size_t action) const {
        return detail::numbered_action(action_names, action);
    }
};

namespace detail {

inline constraint_network<interval_algebra> network_with(
    const assignment_problem<interval_algebra>& background,
    const std::vector<pre_assigned_pair>& candidates, const std::vector<std::size_t>& chosen) {
    const std::size_t n = background.variables();
    constraint_network<interval_algebra> network(n);
    for (std::size_t pair = 0; pair < background.pairs().size(); ++pair) {
        const auto [i, j] = background.pairs().endpoints(pair);
        network.set(i, j, background.pair_domain(pair));
    }
    for (const std::size_t index : chosen) {
        const pre_assigned_pair& pair = candidates[index];
        network.constrain(pair.first, pair.second, allen::relation_set{pair.relation});
    }
    return network;
}

/// Deletion-based minimal sets: shrink the still-contradicting pre-assignments to a minimal
/// core, record it, remove it, repeat until the rest is path-consistent. Path consistency is
/// sound but not complete for these domains, so a contradiction found is real; one it misses
/// is left to the assignment search (which then finds no assignment).
inline std::vector<pre_assignment_contradiction> find_contradictions(
    const assignment_problem<interval_algebra>& background,
    const std::vector<pre_assigned_pair>& pre_assigned) {
    const auto consistent = [&](const std::vector<std::size_t>& chosen) {
        constraint_network<interval_algebra> network =
            network_with(background, pre_assigned, chosen);
        return enforce_path_consistency(network);
    };
    std::vector<pre_assignment_contradiction> found;
    std::vector<std::size_t> remaining(pre_assigned.size());
    for (std::size_t index = 0; index < remaining.size(); ++index) {
        remaining[index] = index;
    }
    while (!consistent(remaining).consistent) {
        std::vector<std::size_t> core = remaining;
        // From the back, so the core keeps the earliest pairs that still contradict.
        for (auto candidate_at = remaining.rbegin(); candidate_at != remaining.rend();
             ++candidate_at) {
            const std::size_t candidate = *candidate_at;
            std::vector<std::size_t> without;
            for (const std::size_t kept : core) {
                if (kept != candidate) {
                    without.push_back(kept);
                }
            }
            if (!consistent(without).consistent) {
                core = std::move(without);
            }
        }
        pre_assignment_contradiction contradiction;
        contradiction.emptied = *consistent(core).empty_pair;
        for (const std::size_t index : core) {
            contradiction.pre_assignments.push_back(pre_assigned[index]);
        }
        found.push_back(std::move(contradiction));
        if (core.empty()) {
            break; // the restrictions alone contradict each other; nothing more to peel off
        }
        std::erase_if(remaining, [&](std::size_t index) {
            return std::find(core.begin(), core.end(), index) != core.end();
        });
    }
    return found;
}

} // namespace detail

/// Builds the assignment problem of all actions from what was observed: same-hand pairs
/// restricted to `<`, `m`, `mi`, `>`; a pair pre-assigned one of those when it held in at
/// least options.share of the demonstrations containing both; then path consistency, which
/// reports contradictions among the pre-assignments or (options.propagate) narrows all
/// domains. Raises input_error only for bad options.
[[nodiscard]] inline pre_assignment_result pre_assign(const pair_observations& observations,
                                                      const pre_assignment_options& options = {}) {
    if (!(options.share > 0.5 && options.share <= 1.0)) {
        throw input_error("pre_assignment_options::share = " + format_number(options.share) +
                          " is not in (0.5, 1]");
    }
    const std::size_t n = observations.actions();
    pre_assignment_result result;
    result.problem = assignment_problem<interval_algebra>(n);
    for (std::size_t action = 0; action < n; ++action) {
        result.action_names.push_back(observations.describe(action));
    }
    for (std::size_t pair = 0; pair < result.problem.pairs().size(); ++pair) {
        const auto [i, j] = result.problem.pairs().endpoints(pair);
        const bool same_hand = observations.hand_of(i) == observations.hand_of(j);
        if (same_hand) {
            result.problem.restrict(i, j, non_overlapping_relations);
        }
        const std::vector<allen::relation>& seen = observations.observed(pair);
        if (seen.empty()) {
            result.unobserved.emplace_back(i, j);
            continue;
        }
        std::array<std::size_t, allen::relation_count> counts{};
        for (const allen::relation r : seen) {
            ++counts[allen::index(r)];
        }
        for (const allen::relation r : allen::all_relations) {
            const std::size_t count = counts[allen::index(r)];
            if (count == 0) {
                continue;
            }
            if (same_hand && !non_overlapping_relations.contains(r)) {
                result.same_hand_violations.push_back({i, j, r, count, seen.size()});
            }
            const pre_assigned_pair candidate{i, j, r, count, seen.size()};
            if (non_overlapping_relations.contains(r) && candidate.share() >= options.share) {
                result.pre_assigned.push_back(candidate);
            }
        }
    }
    const assignment_problem<interval_algebra> background = result.problem;
    std::vector<std::size_t> all(result.pre_assigned.size());
    for (std::size_t index = 0; index < all.size(); ++index) {
        all[index] = index;
        const pre_assigned_pair& pair = result.pre_assigned[index];
        result.problem.assign(pair.first, pair.second, pair.relation);
    }
    constraint_network<interval_algebra> network =
        detail::network_with(background, result.pre_assigned, all);
    if (!enforce_path_consistency(network).consistent) {
        result.contradictions = detail::find_contradictions(background, result.pre_assigned);
        return result;
    }
    if (!options.propagate) {
        return result;
    }
    for (std::size_t pair = 0; pair < result.problem.pairs().size(); ++pair) {
        const auto [i, j] = result.problem.pairs().endpoints(pair);
        const bool was_single = result.problem.pair_domain(pair).is_singleton();
        result.problem.restrict(i, j, network(i, j));
        const allen::relation_set narrowed = result.problem.pair_domain(pair);
        if (!was_single && narrowed.is_singleton()) {
            result.implied.push_back({i, j, narrowed.front()});
        }
    }
    result.propagated = true;
    return result;
}

/// A part of the task that can be planned on its own. Local variable k of `problem` is
/// global action actions[k].
struct subtask {
    /// Global action indices, ascending.
    std::vector<std::size_t> actions;
    /// The domains of the global problem among these actions.
    assignment_problem<interval_algebra> problem;

    [[nodiscard]] std::size_t global_action(std::size_t local) const {
        if (local >= actions.size()) {
            throw input_error("subtask: local action " + std::to_string(local) +
                              " is out of range for a subtask of " +
                              std::to_string(actions.size()) + " actions");
        }
        return actions[local];
    }
    /// The local index of global action `global`, or empty when it is not in this subtask.
    [[nodiscard]] std::optional<std::size_t> local_action(std::size_t global) const {
        const auto found = std::lower_bound(actions.begin(), actions.end(), global);
        if (found == actions.end() || *found != global) {
            return std::nullopt;
        }
        return static_cast<std::size_t>(found - actions.begin());
    }
    /// The degrees of a table over all actions, renumbered to this subtask's local indices.
    [[nodiscard]] degree_table<interval_algebra> local_degrees(
        const degree_table<interval_algebra>& global) const {
        degree_table<interval_algebra> local(actions.size());
        for (std::size_t a = 0; a < actions.size(); ++a) {
            for (std::size_t b = a + 1; b < actions.size(); ++b) {
                for (const allen::relation r : allen::all_relations) {
                    local.set(a, b, r, global(actions[a], actions[b], r));
                }
            }
        }
        return local;
    }
};

/// Subtask `earlier` strictly precedes subtask `later`: every listed action pair (an action of
/// `earlier`, an action of `later`) has the domain {<}.
struct subtask_precedence {
    std::size_t earlier = 0;
    std::size_t later = 0;
    std::vector<std::pair<std::size_t, std::size_t>> action_pairs;
};

/// Subtasks that precede each other in a circle: subtasks[k] precedes subtasks[k + 1] (and
/// the last the first) because of the action pair witnesses[k] = (earlier, later action).
struct precedence_cycle {
    std::vector<std::size_t> subtasks;
    std::vector<std::pair<std::size_t, std::size_t>> witnesses;
};

struct subtask_decomposition {
    /// In execution order when ordered(); otherwise the ones that could be ordered first, then
    /// the rest by their smallest action.
    std::vector<subtask> subtasks;
    /// For each global action, the position of its subtask.
    std::vector<std::size_t> subtask_of;
    /// The precedences between subtasks, by (earlier, later).
    std::vector<subtask_precedence> precedences;
    std::optional<precedence_cycle> cycle;
    std::vector<std::string> action_names;

    [[nodiscard]] bool ordered() const noexcept { return !cycle.has_value(); }

    /// "{action 0, action 2}".
    [[nodiscard]] std::string describe_subtask(std::size_t position) const {
        std::string text = "{";
        const char* separator = "";
        for (const std::size_t action : subtasks.at(position).actions) {
            text += separator + detail::numbered_action(action_names, action);
            separator = ", ";
        }
        return text + "}";
    }

    /// The cycle, naming the subtasks' actions and the pairs that order them (empty when
    /// ordered()).
    [[nodiscard]] std::string describe_cycle() const {
        if (!cycle) {
            return {};
        }
        std::string text = "the precedences between subtasks form a cycle:";
        const std::size_t length = cycle->subtasks.size();
        for (std::size_t step = 0; step < length; ++step) {
            const auto [earlier, later] = cycle->witnesses[step];
            text +=
                (step == 0 ? " " : "; ") + describe_subtask(cycle->subtasks[step]) + " precedes " +
                describe_subtask(cycle->subtasks[(step + 1) % length]) + " because " +
                detail::pair_relation_text(action_names, earlier, allen::relation::before, later);
        }
        return text;
    }

    [[nodiscard]] std::string summary() const {
        std::string text = std::to_string(subtasks.size()) + " subtasks\n";
        for (std::size_t position = 0; position < subtasks.size(); ++position) {
            text += "  " + std::to_string(position) + ": " + describe_subtask(position) + "\n";
        }
        for (const subtask_precedence& precedence : precedences) {
            text += "  subtask " + std::to_string(precedence.earlier) + " before subtask " +
                    std::to_string(precedence.later) + " (" +
                    std::to_string(precedence.action_pairs.size()) + " action pairs)\n";
        }
        return cycle ? text + describe_cycle() + "\n" : text;
    }

    /// Raises input_error naming the cycle unless ordered().
    void require_ordered() const {
        if (!ordered()) {
            throw input_error("find_subtasks: " + describe_cycle());
        }
    }
};

namespace detail {

/// Raises input_error at the first pair (in pair order) with no possible relation.
inline void check_no_empty_domain(const assignment_problem<interval_algebra>& problem,
                                  const std::vector<std::string>& action_names) {
    for (std::size_t pair = 0; pair < problem.pairs().size(); ++pair) {
        if (problem.pair_domain(pair).empty()) {
            const auto [i, j] = problem.pairs().endpoints(pair);
            throw input_error("find_subtasks: the pair " + numbered_action(action_names, i) +
                              " and " + numbered_action(action_names, j) +
                              " has no possible relation");
        }
    }
}

/// The connected components of the graph whose edges are the pairs whose domain is not
/// exactly {<} or {>}: per action its component's label, labels numbered by their smallest
/// action, so that the listing of unordered subtasks and the cycle reported do not depend on
/// Boost's numbering.
struct action_components {
    std::vector<std::size_t> label_of_action;
    std::size_t count = 0;
};

[[nodiscard]] inline action_components label_components(
    const assignment_problem<interval_algebra>& problem) {
    const std::size_t n = problem.variables();
    const allen::relation_set before{allen::relation::before};
    const allen::relation_set after{allen::relation::after};
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> joined(n);
    for (std::size_t pair = 0; pair < problem.pairs().size(); ++pair) {
        const allen::relation_set domain = problem.pair_domain(pair);
        if (domain != before && domain != after) {
            const auto [i, j] = problem.pairs().endpoints(pair);
            boost::add_edge(i, j, joined);
        }
    }
    action_components components;
    std::vector<std::size_t>& label = components.label_of_action;
    label.resize(n);
    const std::size_t boost_count =
        n == 0 ? 0 : static_cast<std::size_t>(boost::connected_components(joined, label.data()));
    constexpr std::size_t unnumbered = static_cast<std::size_t>(-1);
    std::vector<std::size_t> relabelled(boost_count, unnumbered);
    for (std::size_t action = 0; action < n; ++action) {
        if (relabelled[label[action]] == unnumbered) {
            relabelled[label[action]] = components.count++;
        }
        label[action] = relabelled[label[action]];
    }
    return components;
}

/// (earlier component, later component) -> the action pairs (earlier action, later action)
/// whose strict precedence orders them, in pair order.
using component_precedences =
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, std::size_t>>>;

[[nodiscard]] inline component_precedences collect_precedences(
    const assignment_problem<interval_algebra>& problem,
    const std::vector<std::size_t>& label_of_action) {
    const allen::relation_set before{allen::relation::before};
    component_precedences precedences;
    for (std::size_t pair = 0; pair < problem.pairs().size(); ++pair) {
        const auto [i, j] = problem.pairs().endpoints(pair);
        if (label_of_action[i] == label_of_action[j]) {
            continue;
        }
        const bool i_first = problem.pair_domain(pair) == before;
        const std::size_t earlier = i_first ? i : j;
        const std::size_t later = i_first ? j : i;
        precedences[{label_of_action[earlier], label_of_action[later]}].emplace_back(earlier,
                                                                                     later);
    }
    return precedences;
}

/// Components in subtask order, and the labels of a cycle among them when there is one.
struct component_order {
    std::vector<std::size_t> labels;      ///< by position
    std::vector<std::size_t> position_of; ///< by label
    /// Each component precedes the next and the last the first, starting from the smallest
    /// label.
    std::optional<std::vector<std::size_t>> cycle;
};

/// One depth-first search over the edges from each component to the components before it,
/// out-edges in increasing label. A component finishes only after every component before it,
/// so with no cycle the finishing order is the subtask order. Any two components are ordered
/// (a pair between them that is not strict precedence would have joined them), so the
/// components that can be ordered first precede every other component: the search finishes
/// them first, and they are the longest prefix of the finishing order whose every component
/// has all its predecessors before it; the rest follow by label. Each of the rest has a
/// predecessor among the rest, so from the smallest the search walks back through the
/// smallest such predecessor (the ordered ones it meets on the way finish without a back
/// edge) until it meets its own path: that loop, reversed, is the cycle reported.
[[nodiscard]] inline component_order order_components(const component_precedences& precedences,
                                                      std::size_t components) {
    using predecessor_graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
    predecessor_graph preceded_by(components);
    // The map is sorted by (earlier, later), so each component's out-edges come in
    // increasing label.
    for (const auto& [ends, pairs] : precedences) {
        boost::add_edge(ends.second, ends.first, preceded_by);
    }
    const depth_first_record<predecessor_graph> search = record_depth_first_search(preceded_by);

    component_order order;
    std::vector<bool> placed(components, false);
    for (const std::size_t label : search.finishing_order) {
        const auto before = boost::make_iterator_range(boost::out_edges(label, preceded_by));
        if (!std::all_of(before.begin(), before.end(), [&](const auto& edge) {
                return placed[boost::target(edge, preceded_by)];
            })) {
            break;
        }
        placed[label] = true;
        order.labels.push_back(label);
    }
    for (std::size_t label = 0; label < components; ++label) {
        if (!placed[label]) {
            order.labels.push_back(label);
        }
    }
    order.position_of.resize(components);
    for (std::size_t position = 0; position < components; ++position) {
        order.position_of[order.labels[position]] = position;
    }

    if (!search.acyclic()) {
        std::vector<std::size_t> loop;
        for (const auto& edge : search.cycle) {
            loop.push_back(boost::source(edge, preceded_by));
        }
        std::reverse(loop.begin(), loop.end());
        std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
        order.cycle = std::move(loop);
    }
    return order;
}

/// The subtasks in order, each with its actions and the domains among them, and per action
/// the position of its subtask.
[[nodiscard]] inline subtask_decomposition split_into_subtasks(
    const assignment_problem<interval_algebra>& problem,
    const std::vector<std::size_t>& label_of_action, const component_order& order) {
    const std::size_t n = problem.variables();
    subtask_decomposition result;
    result.subtasks.resize(order.labels.size());
    result.subtask_of.resize(n);
    for (std::size_t action = 0; action < n; ++action) {
        result.subtask_of[action] = order.position_of[label_of_action[action]];
        result.subtasks[result.subtask_of[action]].actions.push_back(action);
    }
    for (subtask& part : result.subtasks) {
        part.problem = assignment_problem<interval_algebra>(part.actions.size());
        for (std::size_t a = 0; a < part.actions.size(); ++a) {
            for (std::size_t b = a + 1; b < part.actions.size(); ++b) {
                part.problem.restrict(a, b, problem.domain(part.actions[a], part.actions[b]));
            }
        }
    }
    return result;
}

/// The precedences between subtasks, by (earlier, later) position.
[[nodiscard]] inline std::vector<subtask_precedence> subtask_precedences(
    const component_precedences& precedences, const component_order& order) {
    std::vector<subtask_precedence> listed;
    for (const auto& [ends, pairs] : precedences) {
        listed.push_back({order.position_of[ends.first], order.position_of[ends.second], pairs});
    }
    std::sort(listed.begin(), listed.end(),
              [](const subtask_precedence& left, const subtask_precedence& right) {
                  return std::pair{left.earlier, left.later} <
                         std::pair{right.earlier, right.later};
              });
    return listed;
}

/// The cycle of component labels as subtask positions, each step witnessed by its first
/// action pair.
[[nodiscard]] inline precedence_cycle subtask_cycle(const std::vector<std::size_t>& cycle_labels,
                                                    const component_precedences& precedences,
                                                    const component_order& order) {
    precedence_cycle cycle;
    for (std::size_t step = 0; step < cycle_labels.size(); ++step) {
        const std::size_t from = cycle_labels[step];
        const std::size_t to = cycle_labels[(step + 1) % cycle_labels.size()];
        cycle.subtasks.push_back(order.position_of[from]);
        cycle.witnesses.push_back(precedences.at({from, to}).front());
    }
    return cycle;
}

} // namespace detail

/// Splits `problem` into subtasks: the connected components of the graph whose edges are the
/// pairs whose domain is not exactly {<} or {>} (so pairs that may meet join), ordered by a
/// topological sort of the precedences between components. Every two components have a
/// precedence pair between them (any other pair would have joined them), so the order, when
/// there is one, is unique and needs no tie-breaking. A cycle is reported, not broken. When the
/// domains are path-consistent (pre_assign's default) there is none: an action adjacent to x
/// cannot come before y when x < y without path consistency forcing it after x, so all of a
/// component precedes all of another, and a cycle of such would compose to a contradiction.
/// `action_names` (one per action, or none) are used in messages. Raises input_error for an
/// empty domain or a wrong number of names.
[[nodiscard]] inline subtask_decomposition find_subtasks(
    const assignment_problem<interval_algebra>& problem,
    std::vector<std::string> action_names = {}) {
    detail::check_action_names(action_names, problem.variables(), "find_subtasks");
    detail::check_no_empty_domain(problem, action_names);
    const detail::action_components components = detail::label_components(problem);
    const detail::component_precedences precedences =
        detail::collect_precedences(problem, components.label_of_action);
    const detail::component_order order = detail::order_components(precedences, components.count);
    subtask_decomposition result =
        detail::split_into_subtasks(problem, components.label_of_action, order);
    result.precedences = detail::subtask_precedences(precedences, order);
    if (order.cycle) {
        result.cycle = detail::subtask_cycle(*order.cycle, precedences, order);
    }
    result.action_names = std::move(action_names);
    return result;
}

/// find_subtasks on the problem pre-assignment built, naming actions as it does.
[[nodiscard]] inline subtask_decomposition find_subtasks(const pre_assignment_result& pre) {
    return find_subtasks(pre.problem, pre.action_names);
}

/// find_subtasks, raising input_error when the subtasks have no order.
[[nodiscard]] inline subtask_decomposition find_ordered_subtasks(
    const assignment_problem<interval_algebra>& problem,
    std::vector<std::string> action_names = {}) {
    subtask_decomposition result = find_subtasks(problem, std::move(action_names));
    result.require_ordered();
    return result;
}

/// Subtasks ready for planning: raises input_error when the data showed a same-hand overlap,
/// the pre-assignments contradict each other, or the subtasks have no order.
[[nodiscard]] inline subtask_decomposition find_ordered_subtasks(const pre_assignment_result& pre) {
    pre.require_ok();
    return find_ordered_subtasks(pre.problem, pre.action_names);
}

} // namespace tempo
