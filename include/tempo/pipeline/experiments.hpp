// The paper's evaluation on a learned task (Dreher et al. 2026, §V): per subtask, the
// learning curve (plans learned from the first k of shuffled demonstrations against the most
// characteristic of those k) and leave-one-subject-out. The assignment of each subtask stays
// the one planned from all demonstrations, as in the paper, so that only the learned timings
// change with k. It only composes the pipeline and the evaluation; it must never change the
// model it evaluates.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tempo/eval/group_out.hpp"
#include "tempo/eval/learning_curve.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/pipeline/pipeline.hpp"

namespace tempo {

/// Every demonstration's timeline over the model's actions, with only subtask `position`'s
/// actions present.
template <action_identity Identity>
[[nodiscard]] std::vector<timeline> subtask_timelines(const task_model<Identity>& model,
                                                      std::size_t position) {
    std::vector<timeline> timelines = timelines_of(model.statistics.actions.occurrences());
    std::vector<bool> member(model.actions(), false);
    for (const std::size_t a : model.subtasks.subtasks.at(position).actions) {
        member[a] = true;
    }
    for (timeline& times : timelines) {
        for (std::size_t a = 0; a < times.size(); ++a) {
            if (!member[a]) {
                times[a].reset();
            }
        }
    }
    return timelines;
}

/// The planner of subtask `position` as the evaluation calls it: timings learned from the
/// given demonstrations only, the pipeline's assignment, a timeline over all actions.
template <action_identity Identity, timing_objective Objective = consensus_objective>
struct subtask_planner {
    const pipeline_result<Identity>* planned;
    std::size_t position;
    pipeline_options options;
    Objective objective{};

    [[nodiscard]] timeline operator()(std::span<const std::size_t> training) const {
        const task_model<Identity>& model = planned->model;
        // An objective that reads the demonstrations only gets no mixtures: fitting them would
        // be most of the experiment's time.
        planning_timings timings;
        if constexpr (Objective::needs_timing_models) {
            timings = fit_timings(model, training, position);
        } else {
            timings.demonstrations.assign(training.begin(), training.end());
        }
        const subtask_plan part = plan_subtask(
            model, position, planned->subtasks.at(position).relations, timings, options, objective);
        timeline times(model.actions());
        const std::vector<std::size_t>& members = model.subtasks.subtasks[position].actions;
        for (std::size_t a = 0; a < members.size(); ++a) {
            times[members[a]] = part.times[a];
        }
        return times;
    }
};

/// The learning curve of subtask `position` of a pipeline's result, planned with `objective`
/// (that of the run, for the curve to evaluate the pipeline's own plans).
template <action_identity Identity, timing_objective Objective = consensus_objective>
[[nodiscard]] learning_curve_result subtask_learning_curve(const pipeline_result<Identity>& planned,
                                                           std::size_t position,
                                                           const learning_curve_options& curve = {},
                                                           const pipeline_options& options = {},
                                                           const Objective& objective = {}) {
    return learning_curve(
        subtask_timelines(planned.model, position),
        subtask_planner<Identity, Objective>{&planned, position, options, objective}, curve);
}

/// Leave-one-subject-out for demonstrations named "subject_S/..." (the KIT loaders' names).
template <action_identity Identity, timing_objective Objective = consensus_objective>
[[nodiscard]] group_out_result subtask_leave_one_subject_out(
    const pipeline_result<Identity>& planned, std::size_t position,
    const std::vector<std::string>& demonstration_names, const pipeline_options& options = {},
    const Objective& objective = {}) {
    std::vector<std::string> subjects;
    for (const std::string& name : demonstration_names) {
        subjects.push_back(subject_of(name));
    }
    return leave_one_group_out(
        subtask_timelines(planned.model, position), subjects,
        subtask_planner<Identity, Objective>{&planned, position, options, objective});
}

} // namespace tempo
