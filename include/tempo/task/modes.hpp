// Task modes: the ways people perform one task. Demonstrations of one mode perform the same
// steps with the same hands in a compatible order; a plan is learned per mode, because one plan
// for all would superpose alternatives no demonstration performs together (the cereals lifted
// by the left hand in some takes and by the right in others).
//
// How the modes are found (find_modes):
//  1. Orient: align the demonstrations with mirroring (task/correspondence.hpp), and exchange
//     the hands of those recorded the other way round.
//  2. Describe each demonstration by its steps: the (hand, column) pairs of the alignment it
//     performs, leaving out the noise, steps that fewer than max(2, noise_share · N) of the N
//     demonstrations perform (a step nobody else repeats cannot characterise a way of working;
//     it would only make each demonstration a mode of its own). Steps of one kind performed in a
//     different order fall into different columns, so a changed order is a changed set.
//  3. Cluster with average linkage on the Jaccard distance of those sets (stats/clustering.hpp)
//     and stop before a merge whose mean similarity falls below merge_similarity. The default,
//     one half, is the point where two groups' demonstrations have, on average, as many steps in
//     common as steps that only one of them performs (J ≥ 1/2 ⇔ |A ∩ B| ≥ |A △ B|): more in
//     common than not is one way of doing the task; less is another.
//  4. Settle: each demonstration moves to the mode it is most similar to on average, until none
//     moves (average linkage alone is greedy; see detail::settled).
// Demonstrations are clustered in a canonical order (by their step sets, then names), so the
// modes do not depend on the order of the input; modes are listed largest first.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/stats/clustering.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/correspondence.hpp"
#include "tempo/task/demonstration.hpp"

namespace tempo {

struct mode_options {
    /// Whether demonstrations recorded with the hands swapped are mirrored before anything else.
    bool mirror = true;
    /// Steps fewer than max(2, noise_share · N) demonstrations perform do not define modes.
    double noise_share = 0.1;
    /// Two groups are one mode while their demonstrations' mean Jaccard similarity is at least
    /// this; in [0, 1] (0: one mode, 1: only identical step sets share a mode).
    double merge_similarity = 0.5;
};

/// One found mode.
struct demonstrated_mode {
    /// Indices into the task's demonstrations, ascending.
    std::vector<std::size_t> demonstrations;
    /// The share of all demonstrations.
    double support = 0.0;
    /// Per hand (as oriented), the steps at least half of the mode's demonstrations perform, in
    /// the alignment's order: the mode's characteristic sequence.
    std::array<std::vector<action>, 2> sequence;
    /// The mean Jaccard similarity of its demonstrations' step sets (1 for a single one).
    double similarity = 1.0;

    [[nodiscard]] std::size_t size() const noexcept { return demonstrations.size(); }
    [[nodiscard]] const std::vector<action>& sequence_of(hand h) const noexcept {
        return sequence[static_cast<std::size_t>(h)];
    }
};

/// The modes of a task and what they were found from.
struct task_modes {
    /// The task with the mirrored demonstrations' hands exchanged (same order, same names).
    task_demonstrations oriented;
    action_alignment alignment;
    /// Largest first; ties in the canonical order (by step sets, then names).
    std::vector<demonstrated_mode> modes;
    /// The mean Jaccard similarity of the step sets of all pairs of demonstrations.
    double similarity = 1.0;

    /// The indices of the mirrored demonstrations, ascending.
    [[nodiscard]] std::vector<std::size_t> mirrored() const {
        std::vector<std::size_t> indices;
        for (std::size_t d = 0; d < alignment.mirrored.size(); ++d) {
            if (alignment.mirrored[d]) {
                indices.push_back(d);
            }
        }
        return indices;
    }

    /// The oriented demonstrations of mode `mode`; input_error naming the count when out of
    /// range.
    [[nodiscard]] task_demonstrations demonstrations_of(std::size_t mode) const {
        if (mode >= modes.size()) {
            throw input_error("mode " + std::to_string(mode) + " does not exist: task \"" +
                              oriented.name + "\" has " + std::to_string(modes.size()) +
                              " mode(s), numbered from 0");
        }
        task_demonstrations members{oriented.name, {}};
        for (const std::size_t d : modes[mode].demonstrations) {
            members.demonstrations.push_back(oriented.demonstrations[d]);
        }
        return members;
    }
};

namespace detail {

inline void check_mode_options(const mode_options& options) {
    if (!(options.noise_share >= 0.0 && options.noise_share < 1.0)) {
        throw input_error("mode_options.noise_share = " + format_number(options.noise_share) +
                          " is not in [0, 1)");
    }
    if (!(options.merge_similarity >= 0.0 && options.merge_similarity <= 1.0)) {
        throw input_error("mode_options.merge_similarity = " +
                          format_number(options.merge_similarity) + " is not in [0, 1]");
    }
}

using step_set = std::vector<std::size_t>;

/// |a ∩ b| / |a ∪ b| of two ascending sets; two empty sets are alike.
inline double jaccard_similarity(const step_set& a, const step_set& b) {
    std::size_t common = 0;
    std::size_t i = 0;
    std::size_t j = 0;
    while (i < a.size() && j < b.size()) {
        if (a[i] == b[j]) {
            ++common;
            ++i;
            ++j;
        } else if (a[i] < b[j]) {
            ++i;
        } else {
            ++j;
        }
    }
    const std::size_t joined = a.size() + b.size() - common;
    return joined == 0 ? 1.0 : double(common) / double(joined);
}

/// Each demonstration's steps that are not noise, as ascending indices (left columns first).
inline std::vector<step_set> step_sets(const action_alignment& alignment, std::size_t required) {
    const std::size_t left_columns = alignment.of(hand::left).size();
    std::vector<step_set> sets(alignment.column_of.size());
    for (std::size_t d = 0; d < sets.size(); ++d) {
        for (const hand h : both_hands) {
            const std::size_t offset = h == hand::left ? 0 : left_columns;
            for (const std::size_t column : alignment.column_of[d][static_cast<std::size_t>(h)]) {
                if (alignment.of(h)[column].support >= required) {
                    sets[d].push_back(offset + column);
                }
            }
        }
        std::sort(sets[d].begin(), sets[d].end());
    }
    return sets;
}

inline double mean_similarity(const std::vector<step_set>& sets,
                              const std::vector<std::size_t>& members) {
    if (members.size() < 2) {
        return 1.0;
    }
    double total = 0.0;
    for (std::size_t a = 0; a < members.size(); ++a) {
        for (std::size_t b = a + 1; b < members.size(); ++b) {
            total += jaccard_similarity(sets[members[a]], sets[members[b]]);
        }
    }
    return total / (double(members.size()) * double(members.size() - 1) / 2.0);
}

/// The steps at least half of `members` perform, per hand in column order.
inline std::array<std::vector<action>, 2> characteristic_sequence(
    const action_alignment& alignment, const std::vector<std::size_t>& members) {
    std::array<std::vector<action>, 2> sequence;
    for (const hand h : both_hands) {
        const std::size_t at = static_cast<std::size_t>(h);
        std::vector<std::size_t> performed(alignment.of(h).size(), 0);
        for (const std::size_t d : members) {
            for (const std::size_t column : alignment.column_of[d][at]) {
                ++performed[column];
            }
        }
        for (std::size_t column = 0; column < performed.size(); ++column) {
            if (2 * performed[column] >= members.size()) {
                sequence[at].push_back(alignment.of(h)[column].what);
            }
        }
    }
    return sequence;
}

/// Average linkage merges greedily: two sparse demonstrations of different modes that happen to
/// be close merge early, and their pair then joins one mode as a whole. So each demonstration
/// then moves to the cluster it is closest to on average (itself left out; an item alone counts
/// as max_distance from its own cluster), all at once per
/// round, until no demonstration moves; at most one round per item, since a move can undo an
/// earlier one. Clusters left empty disappear; the rest keep their items ascending and are
/// ordered by first item.
inline std::vector<std::vector<std::size_t>> settled(std::vector<std::vector<std::size_t>> clusters,
                                                     const distance_matrix& distances,
                                                     double max_distance) {
    const std::size_t count = distances.size();
    std::vector<std::size_t> cluster_of(count);
    for (std::size_t c = 0; c < clusters.size(); ++c) {
        for (const std::size_t item : clusters[c]) {
            cluster_of[item] = c;
        }
    }
    for (std::size_t round = 0; round < count; ++round) {
        std::vector<std::size_t> moved = cluster_of;
        for (std::size_t item = 0; item < count; ++item) {
            double best = 0.0;
            bool found = false;
            for (std::size_t c = 0; c < clusters.size(); ++c) {
                double total = 0.0;
                std::size_t others = 0;
                for (const std::size_t member : clusters[c]) {
                    if (member != item) {
                        total += distances(item, member);
                        ++others;
                    }
                }
                if (others == 0 && c != cluster_of[item]) {
                    continue;
                }
                // Alone, an item is as far from itself as the threshold: it joins a cluster
                // only where it could have merged.
                const double mean = others == 0 ? max_distance : total / double(others);
                if (!found || mean < best || (mean == best && c == cluster_of[item])) {
                    best = mean;
                    moved[item] = c;
                    found = true;
                }
            }
        }
        if (moved == cluster_of) {
            break;
        }
        cluster_of = std::move(moved);
        for (std::vector<std::size_t>& cluster : clusters) {
            cluster.clear();
        }
        for (std::size_t item = 0; item < count; ++item) {
            clusters[cluster_of[item]].push_back(item);
        }
    }
    std::vector<std::vector<std::size_t>> result;
    for (std::vector<std::size_t>& cluster : clusters) {
        if (!cluster.empty()) {
            result.push_back(std::move(cluster));
        }
    }
    std::sort(result.begin(), result.end());
    return result;
}

} // namespace detail

/// The modes of `task` (see the top of this header). Validates the task and the options.
[[nodiscard]] inline task_modes find_modes(const task_demonstrations& task,
                                           const mode_options& options = {}) {
    detail::check_mode_options(options);
    validate(task);
    task_modes found;
    found.alignment = align_actions(task, options.mirror);
    found.oriented = oriented(task, found.alignment);

    const std::size_t count = task.demonstrations.size();
    const std::size_t required =
        std::max<std::size_t>(2, detail::share_of(options.noise_share, count));
    const std::vector<detail::step_set> sets = detail::step_sets(found.alignment, required);

    std::vector<std::size_t> canonical(count);
    std::iota(canonical.begin(), canonical.end(), std::size_t{0});
    std::stable_sort(canonical.begin(), canonical.end(), [&](std::size_t a, std::size_t b) {
        if (sets[a] != sets[b]) {
            return sets[a] < sets[b];
        }
        return task.demonstrations[a].name < task.demonstrations[b].name;
    });
    distance_matrix distances(count);
    for (std::size_t a = 0; a < count; ++a) {
        for (std::size_t b = a + 1; b < count; ++b) {
            distances.set(a, b,
                          1.0 - detail::jaccard_similarity(sets[canonical[a]], sets[canonical[b]]));
        }
    }
    // In canonical positions from here on, so that ties and sums do not see the input order.
    std::vector<detail::step_set> canonical_sets;
    for (const std::size_t d : canonical) {
        canonical_sets.push_back(sets[d]);
    }
    std::vector<std::vector<std::size_t>> clusters =
        detail::settled(average_linkage_clusters(distances, 1.0 - options.merge_similarity),
                        distances, 1.0 - options.merge_similarity);
    std::stable_sort(clusters.begin(), clusters.end(),
                     [](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
                         return a.size() > b.size();
                     });
    for (const std::vector<std::size_t>& cluster : clusters) {
        demonstrated_mode mode;
        for (const std::size_t at : cluster) {
            mode.demonstrations.push_back(canonical[at]);
        }
        std::sort(mode.demonstrations.begin(), mode.demonstrations.end());
        mode.support = double(mode.size()) / double(count);
        mode.sequence = detail::characteristic_sequence(found.alignment, mode.demonstrations);
        mode.similarity = detail::mean_similarity(canonical_sets, cluster);
        found.modes.push_back(std::move(mode));
    }
    std::vector<std::size_t> everyone(count);
    std::iota(everyone.begin(), everyone.end(), std::size_t{0});
    found.similarity = detail::mean_similarity(canonical_sets, everyone);
    return found;
}

} // namespace tempo
