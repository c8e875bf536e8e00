// The JSON file formats for temporally parametrized plans ("tempo.plan", version 1) and for
// ranked task assignments ("tempo.assignments", version 1), read and written with
// nlohmann-json. Reading checks every field, and that the document means what it says (a
// plan's times realise its relations, an assignment's relations agree on every triangle);
// it raises input_error "<source>: <JSON pointer>: <what is wrong>". Writing refuses anything
// it could not read back. Nothing here may guess a repair, drop a member it does not know,
// or write a partial file.
//
// Plan, version 1 (one UTF-8 JSON object):
//
//   {"format": "tempo.plan", "version": 1, "task": "prepare cereals",
//    "subtasks": [{"score": 3.2}, {"score": 0.5}],
//    "actions": [
//      {"action": 0, "label": "left: hold bowl", "verb": "hold", "object": "bowl",
//       "hand": "left", "subtask": 0, "start": 0.0, "end": 4.1},
//      {"action": 1, "label": "right: pour cereals", "verb": "pour", "object": "cereals",
//       "hand": "right", "subtask": 0, "start": 1.0, "end": 4.1},
//      {"action": 2, "label": "left: place bowl", "verb": "place", "object": "bowl",
//       "hand": "left", "subtask": 1, "start": 5.1, "end": 6.0}],
//    "relations": [[0, 1, "fi"], [0, 2, "<"], [1, 2, "<"]]}
//
// - "format" (string) and "version" (integer): optional on reading; when present they must be
//   "tempo.plan" and 1. Always written.
// - "task" (string): the task's name. "subtasks": one object {"score": number} per subtask,
//   in execution order (the score of that subtask's assignment).
// - "mode" (optional; written when the plan has one): the task mode it was learned from,
//   {"mode": m, "demonstrations": k, "of": n}, its number (tempo modes) and k of the task's n
//   demonstrations, 1 <= k <= n.
// - "shown" (optional; written when the plan has one): what its demonstrations show of its
//   timing (eval/realism.hpp), {"quantiles": [low, high], "length": range, "durations":
//   [range per action, in action order]}, each range {"low", "median", "high",
//   "demonstrations"} in seconds between those quantiles over that many demonstrations:
//   0 <= low <= median <= high, and 0 <= low quantile <= high quantile <= 1. A duration's
//   range is over at least one demonstration; the length's over none only when the plan has
//   no action.
// - "chain_subtasks" (optional; written when the plan has them): the paper's subtasks
//   (task/chains.hpp), {"count": k, "home": [h per action], "spans": [[s, ...] per action]}:
//   every h and s in 0..k-1, each action's spans ascending without repeats and holding its
//   home, and every subtask the home of some action.
// - "actions": entry a has "action": a (every index 0..n-1 once, in order); "label" (string,
//   free text); "verb" (non-empty string); "object" (string, optional, "" when absent and
//   omitted on writing when empty); "hand" ("left" or "right"); "subtask" (index into
//   "subtasks"); "start" < "end" (finite numbers, seconds). Two actions of the same hand do
//   not overlap: their relation is <, m, mi or >.
// - "relations": [i, j, name] for every pair of actions i < j exactly once, in any order; the
//   name is a short Allen relation name ("<", "m", "o", "fi", "di", "si", "=", "s", "d", "f",
//   "oi", "mi", ">"; long names such as "overlapped-by" are accepted on reading). The times
//   must realise it: relation_of(time i, time j, plan_time_tolerance) is the stated relation.
//   Actions of different subtasks are related by precedence: the one of the earlier subtask
//   is "<" or "m" the other.
// - A member not listed here is an error. Numbers are written in their shortest form that
//   reads back exactly, so write -> read returns an equal plan.
//
// Ranked assignments, version 1:
//
//   {"format": "tempo.assignments", "version": 1,
//    "actions": ["left: hold bowl", "right: pour cereals", "left: place bowl"],
//    "assignments": [
//      {"rank": 0, "score": 3.2, "relations": [[0, 1, "fi"], [0, 2, "m"], [1, 2, "m"]]},
//      {"rank": 1, "score": 2.9, "relations": [[0, 1, "di"], [0, 2, "<"], [1, 2, "<"]]}]}
//
// - "actions": the label of each action (strings); their count n is the number of variables.
// - "assignments": best first; "rank" is the position in the list; "score" (finite number)
//   never increases from one rank to the next; "relations" as in a plan (every pair i < j
//   exactly once), and they must be consistent: path consistency of the atomic network must
//   not empty any pair (for atomic interval networks this is also global consistency).
//
// Error messages read "<source>: <JSON pointer>: <what is wrong>", e.g.
//   plan.json: /relations/1: the times give actions 0 (left: hold bowl) = [0, 4.1] and
//   2 (left: place bowl) = [4.1, 6] the relation "m" (meets), not the stated "<" (before)
#pragma once

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/io/json_support.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/relation_of.hpp"

namespace tempo {

inline constexpr std::string_view plan_format_name = "tempo.plan";
inline constexpr int plan_format_version = 1;
inline constexpr std::string_view assignments_format_name = "tempo.assignments";
inline constexpr int assignments_format_version = 1;

/// Endpoints of a plan closer than this (seconds) count as equal when its times are checked
/// against its relations: the parametrizer's QP meets a constraint only to rounding.
inline constexpr double plan_time_tolerance = 1e-6;

namespace detail {

inline std::string quoted_relation(allen::relation r) {
    return "\"" + std::string(allen::short_name(r)) + "\" (" + std::string(allen::long_name(r)) +
           ")";
}

inline std::string relation_set_text(allen::relation_set relations) {
    std::string text = "{";
    for (const allen::relation r : relations) {
        text += text.size() == 1 ? "" : ", ";
        text += allen::short_name(r);
    }
    return text + "}";
}

inline std::string pair_text(std::size_t first, std::size_t second) {
    return "(" + std::to_string(first) + ", " + std::to_string(second) + ")";
}

/// The relations of a document: the atomic network and, per pair (i < j, at i * n + j), the
/// position of its entry in the array, so that later checks can point at the entry.
struct relation_entries {
    constraint_network<interval_algebra> network;
    std::vector<std::size_t> entry_of_pair;

    [[nodiscard]] std::size_t entry(std::size_t first, std::size_t second) const noexcept {
        return entry_of_pair[first * network.size() + second];
    }
};

/// Reads [i, j, name] entries, every pair i < j < variables exactly once. Entries are read
/// before the network is allocated, so a short list cannot make a huge network.
inline relation_entries read_relation_entries(const json_reader& reader,
                                              const nlohmann::json& value,
                                              const std::string& pointer, std::size_t variables) {
    const nlohmann::json& entries = reader.array(value, pointer);
    // (first, second, position, relation), sorted by pair then position below.
    std::vector<std::tuple<std::size_t, std::size_t, std::size_t, allen::relation>> listed;
    listed.reserve(entries.size());
    for (std::size_t at = 0; at < entries.size(); ++at) {
        const std::string entry_pointer = pointer + "/" + std::to_string(at);
        const nlohmann::json& entry = reader.array(entries[at], entry_pointer, 3);
        const std::size_t first = reader.index(entry[0], entry_pointer + "/0");
        const std::size_t second = reader.index(entry[1], entry_pointer + "/1");
        for (const auto& [end, end_pointer] :
             {std::pair{first, entry_pointer + "/0"}, std::pair{second, entry_pointer + "/1"}}) {
            if (end >= variables) {
                reader.fail(end_pointer, "action " + std::to_string(end) +
                                             " is out of range (there are " +
                                             std::to_string(variables) + " actions)");
            }
        }
        if (!(first < second)) {
            reader.fail(entry_pointer, "the pair " + pair_text(first, second) +
                                           " must name the lower action first (each pair "
                                           "i < j is listed once)");
        }
        const std::string name = reader.text(entry[2], entry_pointer + "/2");
        try {
            listed.emplace_back(first, second, at, allen::parse_relation(name));
        } catch (const input_error& failure) {
            reader.fail(entry_pointer + "/2", failure.what());
        }
    }
    std::sort(listed.begin(), listed.end());
    for (std::size_t k = 1; k < listed.size(); ++k) {
        const auto& [first, second, at, r] = listed[k];
        if (std::get<0>(listed[k - 1]) == first && std::get<1>(listed[k - 1]) == second) {
            reader.fail(pointer + "/" + std::to_string(at),
                        "repeats the pair " + pair_text(first, second) + " of " + pointer + "/" +
                            std::to_string(std::get<2>(listed[k - 1])));
        }
    }
    // Distinct valid pairs: the list is complete exactly when it has them all, and otherwise
    // the first pair that differs from the row-by-row sequence is the first one missing.
    if (listed.size() != variables * (variables - (variables > 0 ? 1 : 0)) / 2) {
        std::size_t k = 0;
        for (std::size_t i = 0; i < variables; ++i) {
            for (std::size_t j = i + 1; j < variables; ++j, ++k) {
                if (k == listed.size() || std::get<0>(listed[k]) != i ||
                    std::get<1>(listed[k]) != j) {
                    reader.fail(pointer, "the pair " + pair_text(i, j) +
                                             " is missing (every pair of actions i < j is "
                                             "listed once)");
                }
            }
        }
    }
    relation_entries result{constraint_network<interval_algebra>(variables),
                            std::vector<std::size_t>(variables * variables, 0)};
    for (const auto& [first, second, at, r] : listed) {
        result.network.set(first, second, allen::relation_set{r});
        result.entry_of_pair[first * variables + second] = at;
    }
    return result;
}

/// Throws input_error naming `pointer` unless the network has `variables` variables and one
/// relation per pair: what the format cannot state must not reach the document.
inline void check_atomic(const constraint_network<interval_algebra>& network, std::size_t variables,
                         const std::string& pointer, const char* holder) {
    if (network.size() != variables) {
        throw_json_error("", pointer,
                         "the relation network has " + std::to_string(network.size()) +
                             " variables, but there are " + std::to_string(variables) + " actions");
    }
    for (std::size_t i = 0; i < variables; ++i) {
        for (std::size_t j = i + 1; j < variables; ++j) {
            if (!network(i, j).is_singleton()) {
                throw_json_error("", pointer,
                                 "the pair " + pair_text(i, j) + " holds " +
                                     relation_set_text(network(i, j)) + "; " + holder +
                                     " states exactly one relation");
            }
        }
    }
}

inline nlohmann::json relations_to_json(const constraint_network<interval_algebra>& network) {
    nlohmann::json relations = nlohmann::json::array();
    for (std::size_t i = 0; i < network.size(); ++i) {
        for (std::size_t j = i + 1; j < network.size(); ++j) {
            relations.push_back(nlohmann::json::array(
                {i, j, std::string(allen::short_name(network(i, j).front()))}));
        }
    }
    return relations;
}

/// The relations as text, one line per lower action indented by `indent` plus two spaces,
/// the closing bracket by `indent`.
inline std::string relations_text(const constraint_network<interval_algebra>& network,
                                  const std::string& indent) {
    if (network.size() < 2) {
        return "[]";
    }
    std::string text = "[";
    for (std::size_t i = 0; i + 1 < network.size(); ++i) {
        text += (i == 0 ? "\n" : ",\n") + indent + "  ";
        for (std::size_t j = i + 1; j < network.size(); ++j) {
            text += j == i + 1 ? "[" : ", [";
            text += std::to_string(i) + ", " + std::to_string(j) + ", " +
                    nlohmann::json(allen::short_name(network(i, j).front())).dump() + "]";
        }
    }
    return text + "\n" + indent + "]";
}

inline std::string plan_action_name(const planned_action& entry) {
    return std::to_string(entry.action) + " (" + entry.label + ") = [" +
           format_number(entry.time.start) + ", " + format_number(entry.time.end) + "]";
}

inline planned_action read_planned_action(const json_reader& reader, const nlohmann::json& value,
                                          const std::string& pointer, std::size_t position,
                                          std::size_t subtasks) {
    reader.expect_object(value, pointer,
                         {"action", "label", "verb", "object", "hand", "subtask", "start", "end"});
    planned_action result;
    result.action = reader.index(reader.member(value, pointer, "action"), pointer + "/action");
    if (result.action != position) {
        reader.fail(pointer + "/action", "expected " + std::to_string(position) + ", got " +
                                             std::to_string(result.action) +
                                             " (actions are listed by index, each once)");
    }
    result.label = reader.text(reader.member(value, pointer, "label"), pointer + "/label");
    result.what.verb = reader.text(reader.member(value, pointer, "verb"), pointer + "/verb");
    if (result.what.verb.empty()) {
        reader.fail(pointer + "/verb", "the verb is empty");
    }
    if (const auto object = value.find("object"); object != value.end()) {
        result.what.object = reader.text(*object, pointer + "/object");
    }
    const std::string hand_pointer = pointer + "/hand";
    const std::string hand_name = reader.text(reader.member(value, pointer, "hand"), hand_pointer);
    try {
        result.performer = parse_hand(hand_name, hand_pointer);
    } catch (const input_error& failure) {
        throw input_error(source_prefix(reader.source()) + failure.what());
    }
    result.subtask = reader.index(reader.member(value, pointer, "subtask"), pointer + "/subtask");
    if (result.subtask >= subtasks) {
        reader.fail(pointer + "/subtask", "subtask " + std::to_string(result.subtask) +
                                              " is out of range (there are " +
                                              std::to_string(subtasks) + " subtasks)");
    }
    result.time.start = reader.number(reader.member(value, pointer, "start"), pointer + "/start");
    result.time.end = reader.number(reader.member(value, pointer, "end"), pointer + "/end");
    if (!(result.time.end > result.time.start)) {
        reader.fail(pointer + "/end", "the end " + format_number(result.time.end) +
                                          " is not after the start " +
                                          format_number(result.time.start));
    }
    return result;
}

/// Same-hand actions must not overlap (within the tolerance); the later one is named.
inline void check_hands_apart(const json_reader& reader,
                              const std::vector<planned_action>& actions) {
    for (std::size_t j = 0; j < actions.size(); ++j) {
        for (std::size_t i = 0; i < j; ++i) {
            if (actions[i].performer != actions[j].performer) {
                continue;
            }
            const allen::relation between =
                allen::relation_of(actions[i].time, actions[j].time, plan_time_tolerance);
            if (between != allen::relation::before && between != allen::relation::meets &&
                between != allen::relation::met_by && between != allen::relation::after) {
                reader.fail("/actions/" + std::to_string(j),
                            "action " + plan_action_name(actions[j]) + " overlaps action " +
                                plan_action_name(actions[i]) + " of the same hand (" +
                                std::string(to_string(actions[j].performer)) +
                                "): " + std::to_string(i) + " " + quoted_relation(between) + " " +
                                std::to_string(j));
            }
        }
    }
}

/// The stated relations against the times, and precedence between subtasks.
inline void check_plan_relations(const json_reader& reader, const plan& result,
                                 const relation_entries& relations) {
    const std::size_t count = result.actions.size();
    for (std::size_t i = 0; i < count; ++i) {
        for (std::size_t j = i + 1; j < count; ++j) {
            const planned_action& first = result.actions[i];
            const planned_action& second = result.actions[j];
            const allen::relation stated = relations.network(i, j).front();
            const std::string entry_pointer = "/relations/" + std::to_string(relations.entry(i, j));
            const allen::relation realised =
                allen::relation_of(first.time, second.time, plan_time_tolerance);
            if (realised != stated) {
                reader.fail(entry_pointer, "the times give actions " + plan_action_name(first) +
                                               " and " + plan_action_name(second) +
                                               " the relation " + quoted_relation(realised) +
                                               ", not the stated " + quoted_relation(stated));
            }
            const bool first_earlier = first.subtask < second.subtask;
            const allen::relation earlier_to_later =
                first_earlier ? stated : allen::converse(stated);
            if (first.subtask != second.subtask && earlier_to_later != allen::relation::before &&
                earlier_to_later != allen::relation::meets) {
                reader.fail(entry_pointer,
                            "actions " + std::to_string(i) + " (subtask " +
                                std::to_string(first.subtask) + ") and " + std::to_string(j) +
                                " (subtask " + std::to_string(second.subtask) +
                                ") belong to different subtasks, so the action of the earlier "
                                "subtask must be before or meet the other, but the relation is " +
                                quoted_relation(stated));
            }
        }
    }
}

/// Throws unless path consistency leaves every pair of the atomic network its relation;
/// names the entry of the first pair it empties and a triangle that shows why.
inline void check_assignment_consistent(const json_reader& reader,
                                        const relation_entries& relations,
                                        const std::string& pointer,
                                        const std::vector<std::string>& labels) {
    constraint_network<interval_algebra> propagated = relations.network;
    const path_consistency_result outcome = enforce_path_consistency(propagated);
    if (outcome.consistent) {
        return;
    }
    const auto [x, z] = *outcome.empty_pair;
    const std::size_t low = std::min(x, z);
    const std::size_t high = std::max(x, z);
    const auto named = [&](std::size_t action) {
        return std::to_string(action) + " (" + labels[action] + ")";
    };
    const constraint_network<interval_algebra>& network = relations.network;
    const allen::relation stated = network(low, high).front();
    std::string witness;
    for (std::size_t y = 0; y < network.size() && witness.empty(); ++y) {
        if (y == low || y == high) {
            continue;
        }
        const allen::relation_set allowed = allen::compose(network(low, y), network(y, high));
        if (!allowed.contains(stated)) {
            witness = ": with action " + named(y) + ", " + std::to_string(low) + " " +
                      quoted_relation(network(low, y).front()) + " " + std::to_string(y) + " and " +
                      std::to_string(y) + " " + quoted_relation(network(y, high).front()) + " " +
                      std::to_string(high) + " allow only " + relation_set_text(allowed);
        }
    }
    reader.fail(pointer + "/" + std::to_string(relations.entry(low, high)),
                "the relations are inconsistent: path consistency leaves no relation for actions " +
                    named(low) + " and " + named(high) + ", stated " + quoted_relation(stated) +
                    witness);
}

inline demonstrated_range read_range(const json_reader& reader, const nlohmann::json& value,
                                     const std::string& pointer, std::size_t least_demonstrations) {
    reader.expect_object(value, pointer, {"low", "median", "high", "demonstrations"});
    const demonstrated_range range{
        reader.number(reader.member(value, pointer, "low"), pointer + "/low"),
        reader.number(reader.member(value, pointer, "median"), pointer + "/median"),
        reader.number(reader.member(value, pointer, "high"), pointer + "/high"),
        reader.index(reader.member(value, pointer, "demonstrations"), pointer + "/demonstrations")};
    if (!(0.0 <= range.low && range.low <= range.median && range.median <= range.high)) {
        throw_json_error(reader.source(), pointer,
                         "low " + format_number(range.low) + ", median " +
                             format_number(range.median) + " and high " +
                             format_number(range.high) +
                             " must satisfy 0 <= low <= median <= high");
    }
    if (range.demonstrations < least_demonstrations) {
        throw_json_error(reader.source(), pointer + "/demonstrations",
                         "a range over " + std::to_string(range.demonstrations) +
                             " demonstrations (at least " + std::to_string(least_demonstrations) +
                             " needed)");
    }
    return range;
}

inline shown_timing read_shown_timing(const json_reader& reader, const nlohmann::json& value,
                                      std::size_t actions) {
    reader.expect_object(value, "/shown", {"quantiles", "length", "durations"});
    shown_timing shown;
    const nlohmann::json& quantiles =
        reader.array(reader.member(value, "/shown", "quantiles"), "/shown/quantiles");
    if (quantiles.size() != 2) {
        throw_json_error(reader.source(), "/shown/quantiles",
                         "expected [low, high], got " + std::to_string(quantiles.size()) +
                             " numbers");
    }
    shown.low_quantile = reader.number(quantiles[0], "/shown/quantiles/0");
    shown.high_quantile = reader.number(quantiles[1], "/shown/quantiles/1");
    if (!(0.0 <= shown.low_quantile && shown.low_quantile <= shown.high_quantile &&
          shown.high_quantile <= 1.0)) {
        throw_json_error(reader.source(), "/shown/quantiles",
                         "[" + format_number(shown.low_quantile) + ", " +
                             format_number(shown.high_quantile) +
                             "] must satisfy 0 <= low <= high <= 1");
    }
    shown.length = read_range(reader, reader.member(value, "/shown", "length"), "/shown/length",
                              actions == 0 ? 0 : 1);
    const nlohmann::json& durations =
        reader.array(reader.member(value, "/shown", "durations"), "/shown/durations");
    if (durations.size() != actions) {
        throw_json_error(reader.source(), "/shown/durations",
                         std::to_string(durations.size()) + " ranges for " +
                             std::to_string(actions) + " actions");
    }
    for (std::size_t a = 0; a < durations.size(); ++a) {
        shown.durations.push_back(
            read_range(reader, durations[a], "/shown/durations/" + std::to_string(a), 1));
    }
    return shown;
}

inline chain_membership read_chain_membership(const json_reader& reader,
                                              const nlohmann::json& value, std::size_t actions) {
    const std::string where = "/chain_subtasks";
    reader.expect_object(value, where, {"count", "home", "spans"});
    chain_membership chains;
    chains.count = reader.index(reader.member(value, where, "count"), where + "/count");
    const nlohmann::json& home = reader.array(reader.member(value, where, "home"), where + "/home");
    const nlohmann::json& spans =
        reader.array(reader.member(value, where, "spans"), where + "/spans");
    for (const auto& [list, name] : {std::pair{&home, "home"}, std::pair{&spans, "spans"}}) {
        if (list->size() != actions) {
            throw_json_error(reader.source(), where + "/" + name,
                             std::to_string(list->size()) + " entries for " +
                                 std::to_string(actions) + " actions (one per action)");
        }
    }
    std::vector<bool> is_home(chains.count, false);
    for (std::size_t a = 0; a < actions; ++a) {
        const std::string at = "/" + std::to_string(a);
        const std::size_t h = reader.index(home[a], where + "/home" + at);
        if (h >= chains.count) {
            throw_json_error(reader.source(), where + "/home" + at,
                             "subtask " + std::to_string(h) + " is out of range (count " +
                                 std::to_string(chains.count) + ")");
        }
        is_home[h] = true;
        chains.home.push_back(h);
        const nlohmann::json& spanned = reader.array(spans[a], where + "/spans" + at);
        std::vector<std::size_t> read;
        for (std::size_t k = 0; k < spanned.size(); ++k) {
            const std::string pointer = where + "/spans" + at + "/" + std::to_string(k);
            read.push_back(reader.index(spanned[k], pointer));
            if (read.back() >= chains.count || (k > 0 && read[k] <= read[k - 1])) {
                throw_json_error(reader.source(), pointer,
                                 "subtask " + std::to_string(read.back()) +
                                     " is out of range or out of order (ascending, each once, "
                                     "below the count " +
                                     std::to_string(chains.count) + ")");
            }
        }
        if (std::find(read.begin(), read.end(), h) == read.end()) {
            throw_json_error(reader.source(), where + "/spans" + at,
                             "the spans do not hold the action's home subtask " +
                                 std::to_string(h));
        }
        chains.spans.push_back(std::move(read));
    }
    for (std::size_t s = 0; s < chains.count; ++s) {
        if (!is_home[s]) {
            throw_json_error(reader.source(), where + "/count",
                             "subtask " + std::to_string(s) + " is the home of no action");
        }
    }
    return chains;
}

inline std::string range_text(const demonstrated_range& range) {
    return "{\"low\": " + nlohmann::json(range.low).dump() +
           ", \"median\": " + nlohmann::json(range.median).dump() +
           ", \"high\": " + nlohmann::json(range.high).dump() +
           ", \"demonstrations\": " + std::to_string(range.demonstrations) + "}";
}

} // namespace detail

/// The plan read from `document`; `task_name`, when given, receives the task's name. Every
/// error names `source` and the JSON pointer.
[[nodiscard]] inline plan plan_from_json(const nlohmann::json& document, std::string_view source,
                                         std::string* task_name = nullptr) {
    const detail::json_reader reader(source);
    // The header first: a document of another format is named as such, not by its members.
    reader.expect_object(document, "");
    reader.check_header(document, plan_format_name, plan_format_version);
    reader.expect_only_members(document, "",
                               {"format", "version", "task", "mode", "shown", "chain_subtasks",
                                "subtasks", "actions", "relations"});
    std::string name = reader.text(reader.member(document, "", "task"), "/task");
    plan result;
    if (document.contains("mode")) {
        const nlohmann::json& mode = document["mode"];
        reader.expect_object(mode, "/mode", {"mode", "demonstrations", "of"});
        result.mode = plan_mode{
            reader.index(reader.member(mode, "/mode", "mode"), "/mode/mode"),
            reader.index(reader.member(mode, "/mode", "demonstrations"), "/mode/demonstrations"),
            reader.index(reader.member(mode, "/mode", "of"), "/mode/of")};
        if (result.mode->demonstrations == 0 || result.mode->demonstrations > result.mode->of) {
            detail::throw_json_error(source, "/mode",
                                     "a mode of " + std::to_string(result.mode->demonstrations) +
                                         " of " + std::to_string(result.mode->of) +
                                         " demonstrations (it needs 1 to all of them)");
        }
    }
    const nlohmann::json& subtasks =
        reader.array(reader.member(document, "", "subtasks"), "/subtasks");
    result.scores.reserve(subtasks.size());
    for (std::size_t at = 0; at < subtasks.size(); ++at) {
        const std::string pointer = "/subtasks/" + std::to_string(at);
        reader.expect_object(subtasks[at], pointer, {"score"});
        result.scores.push_back(
            reader.number(reader.member(subtasks[at], pointer, "score"), pointer + "/score"));
    }
    const nlohmann::json& actions =
        reader.array(reader.member(document, "", "actions"), "/actions");
    result.actions.reserve(actions.size());
    for (std::size_t at = 0; at < actions.size(); ++at) {
        result.actions.push_back(detail::read_planned_action(
            reader, actions[at], "/actions/" + std::to_string(at), at, subtasks.size()));
    }
    detail::check_hands_apart(reader, result.actions);
    detail::relation_entries relations = detail::read_relation_entries(
        reader, reader.member(document, "", "relations"), "/relations", actions.size());
    detail::check_plan_relations(reader, result, relations);
    result.relations = std::move(relations.network);
    if (document.contains("shown")) {
        result.shown = detail::read_shown_timing(reader, document["shown"], result.actions.size());
    }
    if (document.contains("chain_subtasks")) {
        result.chains = detail::read_chain_membership(reader, document["chain_subtasks"],
                                                      result.actions.size());
    }
    if (task_name != nullptr) {
        *task_name = std::move(name);
    }
    return result;
}

/// The document of `shown` in the format above. Throws input_error (naming the JSON pointer)
/// for what reading would reject.
[[nodiscard]] inline nlohmann::json to_json(const plan& shown, std::string_view task_name) {
    detail::check_atomic(shown.relations, shown.actions.size(), "/relations", "a plan");
    const std::string task(task_name);
    detail::check_writable_string(task, "/task");
    nlohmann::json subtasks = nlohmann::json::array();
    for (const double score : shown.scores) {
        nlohmann::json subtask = nlohmann::json::object();
        subtask["score"] = score;
        subtasks.push_back(std::move(subtask));
    }
    nlohmann::json actions = nlohmann::json::array();
    for (std::size_t at = 0; at < shown.actions.size(); ++at) {
        const planned_action& entry = shown.actions[at];
        const std::string pointer = "/actions/" + std::to_string(at);
        detail::check_writable_string(entry.label, pointer + "/label");
        detail::check_writable_string(entry.what.verb, pointer + "/verb");
        detail::check_writable_string(entry.what.object, pointer + "/object");
        nlohmann::json action = nlohmann::json::object();
        action["action"] = entry.action;
        action["label"] = entry.label;
        action["verb"] = entry.what.verb;
        if (!entry.what.object.empty()) {
            action["object"] = entry.what.object;
        }
        action["hand"] = to_string(entry.performer);
        action["subtask"] = entry.subtask;
        action["start"] = entry.time.start;
        action["end"] = entry.time.end;
        actions.push_back(std::move(action));
    }
    nlohmann::json document = nlohmann::json::object();
    document["format"] = plan_format_name;
    document["version"] = plan_format_version;
    document["task"] = task;
    if (shown.mode) {
        document["mode"] = {{"mode", shown.mode->mode},
                            {"demonstrations", shown.mode->demonstrations},
                            {"of", shown.mode->of}};
    }
    if (shown.shown) {
        const auto range = [](const demonstrated_range& r) {
            return nlohmann::json{{"low", r.low},
                                  {"median", r.median},
                                  {"high", r.high},
                                  {"demonstrations", r.demonstrations}};
        };
        nlohmann::json durations = nlohmann::json::array();
        for (const demonstrated_range& r : shown.shown->durations) {
            durations.push_back(range(r));
        }
        document["shown"] = {{"quantiles", {shown.shown->low_quantile, shown.shown->high_quantile}},
                             {"length", range(shown.shown->length)},
                             {"durations", std::move(durations)}};
    }
    if (shown.chains) {
        document["chain_subtasks"] = {{"count", shown.chains->count},
                                      {"home", shown.chains->home},
                                      {"spans", shown.chains->spans}};
    }
    document["subtasks"] = std::move(subtasks);
    document["actions"] = std::move(actions);
    document["relations"] = detail::relations_to_json(shown.relations);
    static_cast<void>(plan_from_json(document, ""));
    return document;
}

/// plan_from_json of JSON text; a syntax error names `source` and the byte.
[[nodiscard]] inline plan parse_plan(std::string_view text, std::string_view source,
                                     std::string* task_name = nullptr) {
    return plan_from_json(detail::parse_json_text(text, source), source, task_name);
}

/// The text write_plan writes: the format above, one action per line and one line of
/// relations per lower action.
[[nodiscard]] inline std::string dump_plan(const plan& shown, std::string_view task_name) {
    static_cast<void>(to_json(shown, task_name));
    std::string text = "{\n  \"format\": " + nlohmann::json(plan_format_name).dump() +
                       ",\n  \"version\": " + std::to_string(plan_format_version) +
                       ",\n  \"task\": " + nlohmann::json(std::string(task_name)).dump();
    if (shown.mode) {
        text += ",\n  \"mode\": {\"mode\": " + std::to_string(shown.mode->mode) +
                ", \"demonstrations\": " + std::to_string(shown.mode->demonstrations) +
                ", \"of\": " + std::to_string(shown.mode->of) + "}";
    }
    text += ",\n  \"subtasks\": [";
    for (std::size_t at = 0; at < shown.scores.size(); ++at) {
        text += at == 0 ? "" : ", ";
        text += "{\"score\": " + nlohmann::json(shown.scores[at]).dump() + "}";
    }
    text += "],\n  \"actions\": [";
    for (std::size_t at = 0; at < shown.actions.size(); ++at) {
        const planned_action& entry = shown.actions[at];
        text += at == 0 ? "\n    " : ",\n    ";
        text += "{\"action\": " + std::to_string(entry.action) +
                ", \"label\": " + nlohmann::json(entry.label).dump() +
                ", \"verb\": " + nlohmann::json(entry.what.verb).dump();
        if (!entry.what.object.empty()) {
            text += ", \"object\": " + nlohmann::json(entry.what.object).dump();
        }
        text += ", \"hand\": " + nlohmann::json(to_string(entry.performer)).dump() +
                ", \"subtask\": " + std::to_string(entry.subtask) +
                ", \"start\": " + nlohmann::json(entry.time.start).dump() +
                ", \"end\": " + nlohmann::json(entry.time.end).dump() + "}";
    }
    text += shown.actions.empty() ? "]" : "\n  ]";
    text += ",\n  \"relations\": " + detail::relations_text(shown.relations, "  ");
    if (shown.shown) {
        text += ",\n  \"shown\": {\"quantiles\": [" +
                nlohmann::json(shown.shown->low_quantile).dump() + ", " +
                nlohmann::json(shown.shown->high_quantile).dump() +
                "], \"length\": " + detail::range_text(shown.shown->length) + ", \"durations\": [";
        for (std::size_t at = 0; at < shown.shown->durations.size(); ++at) {
            text += at == 0 ? "\n    " : ",\n    ";
            text += detail::range_text(shown.shown->durations[at]);
        }
        text += shown.shown->durations.empty() ? "]}" : "\n  ]}";
    }
    if (shown.chains) {
        text += ",\n  \"chain_subtasks\": {\"count\": " + std::to_string(shown.chains->count) +
                ", \"home\": " + nlohmann::json(shown.chains->home).dump() +
                ",\n    \"spans\": " + nlohmann::json(shown.chains->spans).dump() + "}";
    }
    text += "\n}\n";
    return text;
}

/// Reads a plan file; every error names the path.
[[nodiscard]] inline plan read_plan(const std::filesystem::path& file,
                                    std::string* task_name = nullptr) {
    return parse_plan(read_text_file(file), file.string(), task_name);
}

/// Writes `shown` to `file` (replacing it) through a temporary file beside it, so a failure
/// never leaves a partial file; failures name the path.
inline void write_plan(const std::filesystem::path& file, const plan& shown,
                       std::string_view task_name) {
    std::string text;
    try {
        text = dump_plan(shown, task_name);
    } catch (const input_error& failure) {
        throw input_error(file.string() + ": cannot write: " + failure.what());
    }
    write_text_file(file, text);
}

/// The ranked assignments read from `document`; `action_labels`, when given, receives the
/// labels. Every error names `source` and the JSON pointer.
[[nodiscard]] inline std::vector<scored_assignment<interval_algebra>> assignments_from_json(
    const nlohmann::json& document, std::string_view source,
    std::vector<std::string>* action_labels = nullptr) {
    const detail::json_reader reader(source);
    reader.expect_object(document, "");
    reader.check_header(document, assignments_format_name, assignments_format_version);
    reader.expect_only_members(document, "", {"format", "version", "actions", "assignments"});
    const nlohmann::json& labels_json =
        reader.array(reader.member(document, "", "actions"), "/actions");
    std::vector<std::string> labels;
    labels.reserve(labels_json.size());
    for (std::size_t at = 0; at < labels_json.size(); ++at) {
        labels.push_back(reader.text(labels_json[at], "/actions/" + std::to_string(at)));
    }
    const nlohmann::json& entries =
        reader.array(reader.member(document, "", "assignments"), "/assignments");
    std::vector<scored_assignment<interval_algebra>> result;
    result.reserve(entries.size());
    for (std::size_t at = 0; at < entries.size(); ++at) {
        const std::string pointer = "/assignments/" + std::to_string(at);
        const nlohmann::json& entry = entries[at];
        reader.expect_object(entry, pointer, {"rank", "score", "relations"});
        const std::size_t rank =
            reader.index(reader.member(entry, pointer, "rank"), pointer + "/rank");
        if (rank != at) {
            reader.fail(pointer + "/rank", "expected " + std::to_string(at) + ", got " +
                                               std::to_string(rank) +
                                               " (the rank is the position in the list)");
        }
        const double score =
            reader.number(reader.member(entry, pointer, "score"), pointer + "/score");
        if (at > 0 && score > result.back().score) {
            reader.fail(pointer + "/score",
                        "the score " + format_number(score) + " is higher than the score " +
                            format_number(result.back().score) + " of rank " +
                            std::to_string(at - 1) + " (assignments are listed best first)");
        }
        const std::string relations_pointer = pointer + "/relations";
        detail::relation_entries relations = detail::read_relation_entries(
            reader, reader.member(entry, pointer, "relations"), relations_pointer, labels.size());
        detail::check_assignment_consistent(reader, relations, relations_pointer, labels);
        result.push_back({std::move(relations.network), score});
    }
    if (action_labels != nullptr) {
        *action_labels = std::move(labels);
    }
    return result;
}

/// The document of `assignments` over actions labelled `action_labels`, in the format above.
/// Throws input_error (naming the JSON pointer) for what reading would reject: networks of
/// another size, pairs without exactly one relation, inconsistent networks, scores that are
/// not finite or not best first.
[[nodiscard]] inline nlohmann::json assignments_to_json(
    const std::vector<scored_assignment<interval_algebra>>& assignments,
    const std::vector<std::string>& action_labels) {
    nlohmann::json labels = nlohmann::json::array();
    for (std::size_t at = 0; at < action_labels.size(); ++at) {
        detail::check_writable_string(action_labels[at], "/actions/" + std::to_string(at));
        labels.push_back(action_labels[at]);
    }
    nlohmann::json entries = nlohmann::json::array();
    for (std::size_t at = 0; at < assignments.size(); ++at) {
        const scored_assignment<interval_algebra>& assignment = assignments[at];
        detail::check_atomic(assignment.network, action_labels.size(),
                             "/assignments/" + std::to_string(at) + "/relations", "an assignment");
        nlohmann::json entry = nlohmann::json::object();
        entry["rank"] = at;
        entry["score"] = assignment.score;
        entry["relations"] = detail::relations_to_json(assignment.network);
        entries.push_back(std::move(entry));
    }
    nlohmann::json document = nlohmann::json::object();
    document["format"] = assignments_format_name;
    document["version"] = assignments_format_version;
    document["actions"] = std::move(labels);
    document["assignments"] = std::move(entries);
    static_cast<void>(assignments_from_json(document, ""));
    return document;
}

/// assignments_from_json of JSON text; a syntax error names `source` and the byte.
[[nodiscard]] inline std::vector<scored_assignment<interval_algebra>> parse_assignments(
    std::string_view text, std::string_view source,
    std::vector<std::string>* action_labels = nullptr) {
    return assignments_from_json(detail::parse_json_text(text, source), source, action_labels);
}

/// The text write_assignments writes: one line per assignment header, one line of relations
/// per lower action.
[[nodiscard]] inline std::string dump_assignments(
    const std::vector<scored_assignment<interval_algebra>>& assignments,
    const std::vector<std::string>& action_labels) {
    static_cast<void>(assignments_to_json(assignments, action_labels));
    std::string text = "{\n  \"format\": " + nlohmann::json(assignments_format_name).dump() +
                       ",\n  \"version\": " + std::to_string(assignments_format_version) +
                       ",\n  \"actions\": [";
    for (std::size_t at = 0; at < action_labels.size(); ++at) {
        text += (at == 0 ? "" : ", ") + nlohmann::json(action_labels[at]).dump();
    }
    text += "],\n  \"assignments\": [";
    for (std::size_t at = 0; at < assignments.size(); ++at) {
        text += at == 0 ? "\n    " : ",\n    ";
        text += "{\"rank\": " + std::to_string(at) +
                ", \"score\": " + nlohmann::json(assignments[at].score).dump() +
                ", \"relations\": " + detail::relations_text(assignments[at].network, "    ") + "}";
    }
    text += assignments.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return text;
}

/// Reads an assignments file; every error names the path.
[[nodiscard]] inline std::vector<scored_assignment<interval_algebra>> read_assignments(
    const std::filesystem::path& file, std::vector<std::string>* action_labels = nullptr) {
    return parse_assignments(read_text_file(file), file.string(), action_labels);
}

/// Writes the assignments to `file` (replacing it) through a temporary file beside it, so a
/// failure never leaves a partial file; failures name the path.
inline void write_assignments(const std::filesystem::path& file,
                              const std::vector<scored_assignment<interval_algebra>>& assignments,
                              const std::vector<std::string>& action_labels) {
    std::string text;
    try {
        text = dump_assignments(assignments, action_labels);
    } catch (const input_error& failure) {
        throw input_error(file.string() + ": cannot write: " + failure.what());
    }
    write_text_file(file, text);
}

} // namespace tempo
