// What a subtask's parametrization is pulled towards, per objective: the demonstrations
// themselves (consensus), or the paper's most likely pair timings and durations under the
// assigned relations, from the models re-weighted to the demonstrations of the assignment's
// task mode (pair_models).
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/pair_index.hpp"
#include "tempo/pipeline/consensus.hpp"
#include "tempo/pipeline/options.hpp"
#include "tempo/pipeline/timings.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/qp/dual_active_set.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/stats/most_likely.hpp"
#include "tempo/stats/quantile.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/subtasks.hpp"
#include "tempo/task/task_model.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/region.hpp"
#include "tempo/timing/relation_of.hpp"
#include "tempo/timing/timing_space.hpp"

namespace tempo {

/// What a subtask's timing targets are made from: the model's occurrences and pair indices
/// (the timing models' order), the learning tolerance, the subtask's actions (model indices),
/// the assignment (local indices) and what the planner learns from.
/// In subtask_timing_input::subtask_of: an action that belongs to no one subtask.
inline constexpr std::size_t no_subtask = static_cast<std::size_t>(-1);

struct subtask_timing_input {
    const occurrence_table& occurrences;
    const pair_index& pairs;
    double tolerance;
    const std::vector<std::size_t>& actions;
    const constraint_network<interval_algebra>& relations;
    const planning_timings& timings;
    /// Per action of `actions`, the paper's subtask it belongs to (task/chains.hpp), or
    /// no_subtask for one that spans several by itself; empty when not known.
    const std::vector<std::size_t>& subtask_of;
};

/// The consensus objective's targets: each demonstration learned from, over the subtask's
/// actions (absent where it does not perform one), at weight 1.
inline void add_demonstration_targets(const occurrence_table& occurrences,
                                      const std::vector<std::size_t>& actions,
                                      std::span<const std::size_t> learned_from,
                                      parametrization_targets& targets) {
    for (const std::size_t d : learned_from) {
        demonstration_target shown;
        for (const std::size_t action : actions) {
            const auto& seen = occurrences(d, action);
            shown.times.push_back(seen ? std::optional<interval>(seen->time) : std::nullopt);
        }
        targets.demonstrations.push_back(std::move(shown));
    }
}

/// Each demonstration learned from once more per subtask of the paper, over that subtask's
/// actions only, for every subtask that is not all of `actions` and that the demonstration
/// performs some of: so that a plan distance measured per subtask (each with its own shift,
/// as the paper's evaluation does) is part of what the consensus minimises. `subtask_of`
/// holds one entry per action (empty: nothing is added).
inline void add_subtask_demonstration_targets(const occurrence_table& occurrences,
                                              const std::vector<std::size_t>& actions,
                                              const std::vector<std::size_t>& subtask_of,
                                              std::span<const std::size_t> learned_from,
                                              parametrization_targets& targets) {
    if (subtask_of.empty()) {
        return;
    }
    std::vector<std::size_t> subtasks = subtask_of;
    std::sort(subtasks.begin(), subtasks.end());
    subtasks.erase(std::unique(subtasks.begin(), subtasks.end()), subtasks.end());
    if (!subtasks.empty() && subtasks.back() == no_subtask) {
        subtasks.pop_back();
    }
    if (subtasks.size() < 2) {
        return;
    }
    for (const std::size_t d : learned_from) {
        for (const std::size_t subtask : subtasks) {
            demonstration_target shown;
            bool performed = false;
            for (std::size_t a = 0; a < actions.size(); ++a) {
                const auto& seen = occurrences(d, actions[a]);
                const bool counted = seen && subtask_of[a] == subtask;
                shown.times.push_back(counted ? std::optional<interval>(seen->time) : std::nullopt);
                performed = performed || counted;
            }
            if (performed) {
                targets.demonstrations.push_back(std::move(shown));
            }
        }
    }
}

/// The consensus objective's duration bands: per action, the `low` to `high` quantiles of its
/// durations in the demonstrations of `learned_from` that perform it (none for an action none
/// of them performs).
[[nodiscard]] inline std::vector<std::optional<duration_band>> duration_bands(
    const occurrence_table& occurrences, const std::vector<std::size_t>& actions,
    std::span<const std::size_t> learned_from, double low, double high) {
    std::vector<std::optional<duration_band>> bands(actions.size());
    for (std::size_t a = 0; a < actions.size(); ++a) {
        std::vector<double> durations = durations_of(occurrences, actions[a], learned_from);
        if (!durations.empty()) {
            std::sort(durations.begin(), durations.end());
            bands[a] = duration_band{quantile_of_sorted(durations, low),
                                     quantile_of_sorted(durations, high)};
        }
    }
    return bands;
}

namespace detail {

/// The demonstrations (of `learned_from`) that agree best with the assignment `relations`
/// of subtask `part`: those whose share of the subtask's pairs holding the assigned relation
/// is within `slack` of the best share. They are the task mode the assignment describes.
[[nodiscard]] inline std::vector<std::size_t> agreeing_demonstrations(
    const occurrence_table& occurrences, const std::vector<std::size_t>& actions,
    const constraint_network<interval_algebra>& relations,
    std::span<const std::size_t> learned_from, double tolerance, double slack) {
    std::vector<double> shares;
    double best = 0.0;
    for (const std::size_t d : learned_from) {
        std::size_t together = 0;
        std::size_t agreeing = 0;
        for (std::size_t a = 0; a < actions.size(); ++a) {
            for (std::size_t b = a + 1; b < actions.size(); ++b) {
                const auto& first = occurrences(d, actions[a]);
                const auto& second = occurrences(d, actions[b]);
                if (first && second) {
                    ++together;
                    agreeing += allen::relation_of(first->time, second->time, tolerance) ==
                                        relations(a, b).front()
                                    ? 1
                                    : 0;
                }
            }
        }
        shares.push_back(
            together == 0 ? 0.0 : static_cast<double>(agreeing) / static_cast<double>(together));
        best = std::max(best, shares.back());
    }
    std::vector<std::size_t> chosen;
    for (std::size_t at = 0; at < shares.size(); ++at) {
        if (shares[at] >= best - slack) {
            chosen.push_back(learned_from[at]);
        }
    }
    return chosen;
}

} // namespace detail

/// The paper's targets (pair_models_objective). Pair and duration models mix every task mode;
/// the plan realises one. Each target comes from the mixture re-weighted to the demonstrations
/// of that mode (those whose share of pairs agreeing with the assignment is within
/// `mode_slack` of the best share), so that the targets of different pairs describe the same
/// way of doing the task and do not pull the plan between modes.
///
/// A template on the solver of the most likely timings, so that nothing of it is compiled into
/// a translation unit that does not call it.
template <class Solver = dual_active_set_solver<double>>
void add_pair_model_targets(const subtask_timing_input& input, double mode_slack,
                            const most_likely_options& most_likely,
                            const parametrization_options& shape,
                            parametrization_targets& targets) {
    const std::vector<std::size_t>& actions = input.actions;
    const std::size_t n = actions.size();
    const pair_index& global = input.pairs;
    const pair_index local(n);
    const occurrence_table& occurrences = input.occurrences;
    const constraint_network<interval_algebra>& relations = input.relations;
    const planning_timings& timings = input.timings;
    const std::vector<std::size_t> agreeing = detail::agreeing_demonstrations(
        occurrences, actions, relations, timings.demonstrations, input.tolerance, mode_slack);
    targets.pair_timings.resize(local.size());
    targets.durations.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
        if (const auto& duration = timings.durations[actions[a]]) {
            Eigen::Matrix<double, 1, Eigen::Dynamic> lengths(1, Eigen::Index(agreeing.size()));
            Eigen::Index count = 0;
            for (const std::size_t d : agreeing) {
                if (const auto& seen = occurrences(d, actions[a])) {
                    lengths(0, count++) = seen->time.length();
                }
            }
            const Eigen::Matrix<double, 1, Eigen::Dynamic> present = lengths.leftCols(count);
            targets.durations[a] = most_likely_at_least(conditioned_on<1>(*duration, present),
                                                        shape.min_length, most_likely);
        }
    }
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            const auto& mixture = timings.pairs[global(actions[a], actions[b])];
            if (!mixture) {
                continue;
            }
            const region where = region_of(relations(a, b).front(), shape.margin, shape.min_length);
            Eigen::Matrix3Xd samples(3, Eigen::Index(agreeing.size()));
            Eigen::Index count = 0;
            for (const std::size_t d : agreeing) {
                const auto& first = occurrences(d, actions[a]);
                const auto& second = occurrences(d, actions[b]);
                if (first && second) {
                    samples.col(count++) = to_timing3(first->time, second->time);
                }
            }
            const Eigen::Matrix3Xd present = samples.leftCols(count);
            const auto best = most_likely_in<3, double, region, Solver>(
                conditioned_on<3>(*mixture, present), where, most_likely);
            if (best.found()) {
                targets.pair_timings[local(a, b)] = best.point;
            }
        }
    }
}

} // namespace tempo
