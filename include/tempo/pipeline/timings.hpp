// What the planner learns timing from: the demonstrations it plans for and, for the paper's
// objective, the timing models of the pairs and actions, either the model's own or refitted
// to some of the demonstrations (the learning curve's training sets).
#pragma once

#include <cstddef>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tempo/allen/pair_index.hpp"
#include "tempo/core/error.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/task/learning.hpp"
#include "tempo/task/task_model.hpp"
#include "tempo/task/timing_models.hpp"

namespace tempo {

/// What the planner learns from: the demonstrations (indices into the model's task) and, for
/// objectives that read them (pair_models_objective), the timing models learned from them,
/// per pair of the model's actions (pair_index order) and per action; empty where nothing was
/// learned (a pair never seen together). The consensus objective reads only `demonstrations`.
struct planning_timings {
    std::vector<std::optional<gaussian_mixture<3>>> pairs;
    std::vector<std::optional<gaussian_mixture<1>>> durations;
    std::vector<std::size_t> demonstrations;
};

/// The timing models of `model` as the planner reads them.
template <action_identity Identity>
[[nodiscard]] planning_timings timings_of(const task_model<Identity>& model) {
    planning_timings timings;
    const pair_index& pairs = model.statistics.pairs.pairs();
    timings.pairs.resize(pairs.size());
    for (const pair_timing_model& fitted : model.statistics.timings.pairs()) {
        timings.pairs[pairs(fitted.first, fitted.second)] = fitted.mixture;
    }
    timings.demonstrations.resize(model.statistics.actions.demonstrations());
    std::iota(timings.demonstrations.begin(), timings.demonstrations.end(), std::size_t{0});
    for (const gaussian_mixture<1>& duration : model.statistics.timings.durations()) {
        timings.durations.emplace_back(duration);
    }
    return timings;
}

/// Timing models learned from some of the demonstrations only (indices into the task the
/// model was learned from), for the pairs within subtask `subtask` (all subtasks when
/// empty): what the learning-curve evaluation plans from. Same options and seeds as the
/// model's own.
template <action_identity Identity>
[[nodiscard]] planning_timings fit_timings(const task_model<Identity>& model,
                                           std::span<const std::size_t> demonstrations,
                                           std::optional<std::size_t> subtask = std::nullopt) {
    const occurrence_table& all = model.statistics.actions.occurrences();
    const learning_options& learning = model.statistics.options;
    for (const std::size_t d : demonstrations) {
        if (d >= all.demonstrations()) {
            throw input_error("fit_timings: demonstration " + std::to_string(d) +
                              " is out of range (" + std::to_string(all.demonstrations()) +
                              " demonstrations)");
        }
    }
    std::vector<std::size_t> actions;
    if (subtask) {
        actions = model.subtasks.subtasks.at(*subtask).actions;
    } else {
        actions.resize(model.actions());
        std::iota(actions.begin(), actions.end(), std::size_t{0});
    }
    const timing_model_options options = timing_options(learning);
    planning_timings timings;
    const pair_index& pairs = model.statistics.pairs.pairs();
    timings.pairs.resize(pairs.size());
    timings.durations.resize(model.actions());
    timings.demonstrations.assign(demonstrations.begin(), demonstrations.end());
    for (std::size_t first = 0; first < actions.size(); ++first) {
        const std::size_t a = actions[first];
        timings.durations[a] = fit_duration_model(all, a, demonstrations, options);
        for (std::size_t second = first + 1; second < actions.size(); ++second) {
            const std::size_t b = actions[second];
            timings.pairs[pairs(a, b)] =
                fit_pair_timing_model(all, pairs, a, b, demonstrations, options);
        }
    }
    return timings;
}

} // namespace tempo
