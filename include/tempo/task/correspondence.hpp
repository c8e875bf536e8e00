// Which action of one demonstration is which action of another, found by aligning the
// demonstrations instead of counting occurrences. People insert, skip and repeat steps: with
// occurrence counting one extra "approach cereals" early in a take renumbers every later one,
// so the same step gets different identities in different takes. Aligning each hand's sequence
// of (verb, object) against all the others keeps an inserted or missing action from changing
// any other action's identity. Aligning both ways round also finds the demonstrations performed
// with the hands swapped (a left-handed subject), which can then be mirrored.
//
// The alignment is progressive, against a profile per hand: a sequence of columns, each one
// (verb, object) with the number of sequences aligned into it so far (its support).
//  - Scoring: an action may only join a column of its own (verb, object) and scores the
//    column's support; every gap scores 0. The best alignment of a sequence therefore matches
//    the columns that most sequences share and never pairs two different actions. Actions left
//    unmatched become new columns of support 1, placed between the columns their neighbours
//    matched (after the gap's existing columns), so each hand's order is kept.
//  - Order: the demonstrations are added from the most typical to the least, ranked by their
//    summed indel distance to all others (|a| + |b| − 2 LCS(a, b), per hand, summed over both
//    hands, and with mirroring the smaller of the two orientations); ties go by content. The
//    ranks are integers and the content order is the actions' names, so the result does not
//    depend on the order of the demonstrations in the input.
//  - Mirroring: a demonstration is aligned with its hands exchanged when that scores strictly
//    higher against the profiles built so far. When that happens to more than half of the
//    demonstrations, every flag is inverted (the hands are named as most people used them).
//
// Keys are (hand, verb, object, ordinal): the form of the default identity's keys, but the
// ordinal ranks the hand's columns of that (verb, object) by support (most demonstrations
// first, ties in column order), so that n means "the (n + 1)-th most common step of this kind"
// rather than "the (n + 1)-th time in this take", and a rare inserted step never renumbers a
// common one. Two adjacent actions of the same kind are the one ambiguous case: the later one
// joins the column, the earlier one is taken as the insertion. An alignment keeps each hand's
// order, so a step that some demonstrations perform earlier than others (the milk poured before
// the cereals) falls into two columns; aligned_identity keys such columns, which no
// demonstration performs together, as one step, so that the learned relations show the changed
// order instead of losing the step. Modes (task/modes.hpp) still see the columns: a changed
// order is a different way of doing the task.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <map>
#include <numeric>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tempo/task/action_set.hpp"
#include "tempo/task/demonstration.hpp"

namespace tempo {

/// One column of a hand's alignment: a step that the demonstrations aligned into it perform.
struct aligned_column {
    action what;
    /// The column's rank among the hand's columns of the same action, by support (see above).
    std::size_t ordinal = 0;
    /// How many demonstrations perform it.
    std::size_t support = 0;
};

/// The alignment of all demonstrations of a task. Hands are as aligned: for a mirrored
/// demonstration, hand::left means its recorded right hand.
struct action_alignment {
    /// Per hand (index by hand), the columns in order.
    std::array<std::vector<aligned_column>, 2> columns;
    /// Per demonstration and hand as aligned, the column of each action in position order.
    std::vector<std::array<std::vector<std::size_t>, 2>> column_of;
    /// Per demonstration: whether it was aligned with its hands exchanged.
    std::vector<bool> mirrored;

    [[nodiscard]] const std::vector<aligned_column>& of(hand h) const noexcept {
        return columns[static_cast<std::size_t>(h)];
    }
    [[nodiscard]] std::size_t mirrored_count() const noexcept {
        return static_cast<std::size_t>(std::count(mirrored.begin(), mirrored.end(), true));
    }
};

namespace detail {

using symbol_sequence = std::vector<std::size_t>;

/// Each hand's actions as symbols: indices into the sorted list of distinct actions, so that
/// comparing symbols compares names.
struct symbolised_task {
    std::vector<action> symbols;
    std::vector<std::array<symbol_sequence, 2>> sequences;
};

inline symbolised_task symbolise(const task_demonstrations& task) {
    std::map<action, std::size_t> index;
    for (const demonstration& demo : task.demonstrations) {
        for (const hand h : both_hands) {
            for (const timed_action& step : demo.of(h)) {
                index.emplace(step.what, 0);
            }
        }
    }
    symbolised_task result;
    for (auto& [what, at] : index) {
        at = result.symbols.size();
        result.symbols.push_back(what);
    }
    for (const demonstration& demo : task.demonstrations) {
        std::array<symbol_sequence, 2>& sequences = result.sequences.emplace_back();
        for (const hand h : both_hands) {
            for (const timed_action& step : demo.of(h)) {
                sequences[static_cast<std::size_t>(h)].push_back(index.at(step.what));
            }
        }
    }
    return result;
}

/// The length of a longest common subsequence; `row` is scratch space.
inline std::size_t common_subsequence_length(const symbol_sequence& a, const symbol_sequence& b,
                                             std::vector<std::size_t>& row) {
    row.assign(b.size() + 1, 0);
    for (const std::size_t x : a) {
        std::size_t diagonal = 0;
        for (std::size_t j = 0; j < b.size(); ++j) {
            const std::size_t above = row[j + 1];
            row[j + 1] = x == b[j] ? diagonal + 1 : std::max(above, row[j]);
            diagonal = above;
        }
    }
    return row[b.size()];
}

/// Insertions plus deletions that turn one sequence into the other.
inline std::size_t indel_distance(const symbol_sequence& a, const symbol_sequence& b,
                                  std::vector<std::size_t>& row) {
    return a.size() + b.size() - 2 * common_subsequence_length(a, b, row);
}

/// The order in which demonstrations join the alignment: by summed indel distance to all
/// others, then by content (the symbols of the left hand, then of the right).
inline std::vector<std::size_t> alignment_order(const symbolised_task& task, bool mirror) {
    const std::size_t count = task.sequences.size();
    std::vector<std::size_t> total(count, 0);
    std::vector<std::size_t> row;
    for (std::size_t a = 0; a < count; ++a) {
        const auto& [left_a, right_a] = task.sequences[a];
        for (std::size_t b = a + 1; b < count; ++b) {
            const auto& [left_b, right_b] = task.sequences[b];
            std::size_t distance =
                indel_distance(left_a, left_b, row) + indel_distance(right_a, right_b, row);
            if (mirror) {
                distance = std::min(distance, indel_distance(left_a, right_b, row) +
                                                  indel_distance(right_a, left_b, row));
            }
            total[a] += distance;
            total[b] += distance;
        }
    }
    std::vector<std::size_t> order(count);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (total[a] != total[b]) {
            return total[a] < total[b];
        }
        return task.sequences[a] < task.sequences[b];
    });
    return order;
}

/// A hand's profile while demonstrations join it; `id` is a column's index in the final list
/// of columns created (stable while columns are inserted before it).
struct profile_column {
    std::size_t symbol = 0;
    std::size_t support = 0;
    std::size_t id = 0;
};

/// The best alignment of `sequence` to `profile`: the score (the summed support of the matched
/// columns) and, per action, the index of its matched column in `profile` or none.
struct profile_match {
    std::size_t score = 0;
    std::vector<std::ptrdiff_t> column;
};

inline profile_match align_to_profile(const symbol_sequence& sequence,
                                      const std::vector<profile_column>& profile,
                                      std::vector<std::size_t>& table) {
    const std::size_t rows = sequence.size() + 1;
    const std::size_t columns = profile.size() + 1;
    table.assign(rows * columns, 0);
    const auto cell = [&](std::size_t i, std::size_t j) -> std::size_t& {
        return table[i * columns + j];
    };
    for (std::size_t i = 1; i < rows; ++i) {
        for (std::size_t j = 1; j < columns; ++j) {
            std::size_t best = std::max(cell(i - 1, j), cell(i, j - 1));
            if (sequence[i - 1] == profile[j - 1].symbol) {
                best = std::max(best, cell(i - 1, j - 1) + profile[j - 1].support);
            }
            cell(i, j) = best;
        }
    }
    profile_match match{cell(rows - 1, columns - 1),
                        std::vector<std::ptrdiff_t>(sequence.size(), -1)};
    std::size_t i = rows - 1;
    std::size_t j = columns - 1;
    while (i > 0 && j > 0) {
        if (sequence[i - 1] == profile[j - 1].symbol &&
            cell(i, j) == cell(i - 1, j - 1) + profile[j - 1].support) {
            match.column[i - 1] = static_cast<std::ptrdiff_t>(j - 1);
            --i;
            --j;
        } else if (cell(i, j) == cell(i, j - 1)) {
            --j;
        } else {
            --i;
        }
    }
    return match;
}

/// Adds `sequence` to `profile` along `match`, creating a column (with the next id) for every
/// unmatched action; returns the id of each action's column.
inline std::vector<std::size_t> join_profile(const symbol_sequence& sequence,
                                             const profile_match& match,
                                             std::vector<profile_column>& profile,
                                             std::size_t& next_id) {
    std::vector<profile_column> joined;
    joined.reserve(profile.size() + sequence.size());
    std::vector<std::size_t> ids(sequence.size());
    std::size_t next_column = 0;
    std::vector<std::size_t> pending;
    const auto add_pending = [&] {
        for (const std::size_t action : pending) {
            ids[action] = next_id;
            joined.push_back({sequence[action], 1, next_id++});
        }
        pending.clear();
    };
    for (std::size_t action = 0; action < sequence.size(); ++action) {
        if (match.column[action] < 0) {
            pending.push_back(action);
            continue;
        }
        const std::size_t matched = static_cast<std::size_t>(match.column[action]);
        while (next_column < matched) {
            joined.push_back(profile[next_column++]);
        }
        add_pending();
        profile_column column = profile[next_column++];
        ++column.support;
        ids[action] = column.id;
        joined.push_back(column);
    }
    while (next_column < profile.size()) {
        joined.push_back(profile[next_column++]);
    }
    add_pending();
    profile = std::move(joined);
    return ids;
}

/// Numbers the columns of each action by support, most supported first, ties in column order:
/// a step that few demonstrations insert never renumbers the step most of them perform.
inline void rank_repeated_steps(std::vector<aligned_column>& columns) {
    std::map<action, std::vector<std::size_t>> of_action;
    for (std::size_t at = 0; at < columns.size(); ++at) {
        of_action[columns[at].what].push_back(at);
    }
    for (auto& [what, positions] : of_action) {
        std::stable_sort(positions.begin(), positions.end(), [&](std::size_t a, std::size_t b) {
            return columns[a].support > columns[b].support;
        });
        for (std::size_t rank = 0; rank < positions.size(); ++rank) {
            columns[positions[rank]].ordinal = rank;
        }
    }
}

} // namespace detail

/// Aligns every demonstration of `task` (see the top of this header); with `mirror`, also
/// decides which demonstrations to align with their hands exchanged.
[[nodiscard]] inline action_alignment align_actions(const task_demonstrations& task, bool mirror) {
    const detail::symbolised_task symbols = detail::symbolise(task);
    const std::size_t count = symbols.sequences.size();
    std::array<std::vector<detail::profile_column>, 2> profiles;
    std::vector<std::array<std::vector<std::size_t>, 2>> ids(count);
    std::vector<bool> mirrored(count, false);
    std::size_t next_id = 0;
    std::vector<std::size_t> table;
    for (const std::size_t d : detail::alignment_order(symbols, mirror)) {
        const auto& [left, right] = symbols.sequences[d];
        std::array<detail::profile_match, 2> as_recorded{
            detail::align_to_profile(left, profiles[0], table),
            detail::align_to_profile(right, profiles[1], table)};
        std::array<const detail::symbol_sequence*, 2> aligned{&left, &right};
        if (mirror) {
            std::array<detail::profile_match, 2> exchanged{
                detail::align_to_profile(right, profiles[0], table),
                detail::align_to_profile(left, profiles[1], table)};
            if (exchanged[0].score + exchanged[1].score >
                as_recorded[0].score + as_recorded[1].score) {
                mirrored[d] = true;
                as_recorded = std::move(exchanged);
                std::swap(aligned[0], aligned[1]);
            }
        }
        for (std::size_t h = 0; h < 2; ++h) {
            ids[d][h] = detail::join_profile(*aligned[h], as_recorded[h], profiles[h], next_id);
        }
    }
    if (2 * static_cast<std::size_t>(std::count(mirrored.begin(), mirrored.end(), true)) > count) {
        std::swap(profiles[0], profiles[1]);
        for (std::size_t d = 0; d < count; ++d) {
            mirrored[d] = !mirrored[d];
            std::swap(ids[d][0], ids[d][1]);
        }
    }

    action_alignment alignment;
    alignment.mirrored = std::move(mirrored);
    std::vector<std::size_t> position_of(next_id);
    for (std::size_t h = 0; h < 2; ++h) {
        for (const detail::profile_column& column : profiles[h]) {
            position_of[column.id] = alignment.columns[h].size();
            alignment.columns[h].push_back({symbols.symbols[column.symbol], 0, column.support});
        }
        detail::rank_repeated_steps(alignment.columns[h]);
    }
    alignment.column_of.resize(count);
    for (std::size_t d = 0; d < count; ++d) {
        for (std::size_t h = 0; h < 2; ++h) {
            for (const std::size_t id : ids[d][h]) {
                alignment.column_of[d][h].push_back(position_of[id]);
            }
        }
    }
    return alignment;
}

/// The demonstration with its hands exchanged.
[[nodiscard]] inline demonstration mirrored(demonstration demo) {
    std::swap(demo.left, demo.right);
    return demo;
}

/// The task with the demonstrations that `alignment` mirrored exchanged, so that every later
/// stage sees each hand in the role most demonstrations give it.
[[nodiscard]] inline task_demonstrations oriented(const task_demonstrations& task,
                                                  const action_alignment& alignment) {
    task_demonstrations result{task.name, {}};
    result.demonstrations.reserve(task.demonstrations.size());
    for (std::size_t d = 0; d < task.demonstrations.size(); ++d) {
        result.demonstrations.push_back(alignment.mirrored.at(d) ? mirrored(task.demonstrations[d])
                                                                 : task.demonstrations[d]);
    }
    return result;
}

namespace detail {

/// Per column of hand `h`, the step it stands for: columns of one action that no demonstration
/// performs together are one step performed at different points of the sequence (the milk
/// poured before the cereals in some takes and after them in others), which an alignment, keeping
/// each hand's order, must put in different columns. Columns join greedily, the best supported
/// first (ties in column order), the first step of their action whose demonstrations they do not
/// share; steps of one action are numbered by support, most first, ties by their first column.
inline std::vector<std::size_t> step_of_column(const action_alignment& alignment, hand h) {
    const std::vector<aligned_column>& columns = alignment.of(h);
    std::vector<std::vector<bool>> performs(columns.size(),
                                            std::vector<bool>(alignment.column_of.size(), false));
    for (std::size_t d = 0; d < alignment.column_of.size(); ++d) {
        for (const std::size_t column : alignment.column_of[d][static_cast<std::size_t>(h)]) {
            performs[column][d] = true;
        }
    }
    std::map<action, std::vector<std::size_t>> of_action;
    for (std::size_t at = 0; at < columns.size(); ++at) {
        of_action[columns[at].what].push_back(at);
    }
    std::vector<std::size_t> step(columns.size(), 0);
    for (auto& [what, positions] : of_action) {
        std::stable_sort(positions.begin(), positions.end(), [&](std::size_t a, std::size_t b) {
            return columns[a].support > columns[b].support;
        });
        struct merged_step {
            std::vector<bool> demonstrations;
            std::size_t support = 0;
            std::size_t first_column = 0;
            std::vector<std::size_t> columns;
        };
        std::vector<merged_step> steps;
        for (const std::size_t column : positions) {
            const auto disjoint = [&](const merged_step& candidate) {
                for (std::size_t d = 0; d < performs[column].size(); ++d) {
                    if (performs[column][d] && candidate.demonstrations[d]) {
                        return false;
                    }
                }
                return true;
            };
            auto joined = std::find_if(steps.begin(), steps.end(), disjoint);
            if (joined == steps.end()) {
                steps.push_back({std::vector<bool>(performs[column].size(), false), 0, column, {}});
                joined = std::prev(steps.end());
            }
            for (std::size_t d = 0; d < performs[column].size(); ++d) {
                joined->demonstrations[d] = joined->demonstrations[d] || performs[column][d];
            }
            joined->support += columns[column].support;
            joined->first_column = std::min(joined->first_column, column);
            joined->columns.push_back(column);
        }
        std::stable_sort(steps.begin(), steps.end(),
                         [](const merged_step& a, const merged_step& b) {
                             return a.support > b.support ||
                                    (a.support == b.support && a.first_column < b.first_column);
                         });
        for (std::size_t rank = 0; rank < steps.size(); ++rank) {
            for (const std::size_t column : steps[rank].columns) {
                step[column] = rank;
            }
        }
    }
    return step;
}

} // namespace detail

/// The sequence identity that aligns the demonstrations (see the top of this header) as they
/// are given, without mirroring: orient them first (oriented()) to match swapped hands. An
/// action's key is its step (detail::step_of_column): its column, joined with the columns of
/// the same action that no demonstration performs together with it.
struct aligned_identity {
    using key_type = hand_action_key;
    static constexpr std::string_view name = "aligned";

    [[nodiscard]] std::vector<demonstration_keys<key_type>> keys(
        const task_demonstrations& task) const {
        const action_alignment alignment = align_actions(task, false);
        std::vector<demonstration_keys<key_type>> keys(task.demonstrations.size());
        for (const hand h : both_hands) {
            const std::vector<std::size_t> step = detail::step_of_column(alignment, h);
            for (std::size_t d = 0; d < keys.size(); ++d) {
                for (const std::size_t column :
                     alignment.column_of[d][static_cast<std::size_t>(h)]) {
                    const action& what = alignment.of(h)[column].what;
                    keys[d].of(h).push_back(
                        {{h, what.verb, what.object, step[column]}, step[column]});
                }
            }
        }
        return keys;
    }
};

} // namespace tempo
