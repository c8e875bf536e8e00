// The paper's evaluation on a learned task (Dreher et al. 2026, §V): per independent part of
// the search or per subtask of the paper (task/chains.hpp), the learning curve (plans learned from
// the first k of shuffled demonstrations against the most characteristic of those k) and
// leave-one-subject-out. The assignment of each subtask stays the one planned from all
// demonstrations, as in the paper, so that only the learned timings change with k. It only composes
// the pipeline and the evaluation; it must never change the model it evaluates.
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

/// What one experiment measures: the times of `members`, planned in the independent part
/// `part` of the search (which holds them all).
struct evaluated_actions {
    std::size_t part = 0;
    std::vector<std::size_t> members;
};

/// Every action of part `position`.
template <action_identity Identity>
[[nodiscard]] evaluated_actions part_actions(const task_model<Identity>& model,
                                             std::size_t position) {
    return {position, model.subtasks.subtasks.at(position).actions};
}

/// The members of the paper's subtask `position` (task/chains.hpp; an action spanning several
/// counts in its home only), with the part that holds them. input_error when the position is
/// out of range or its members lie in more than one part: the parts are planned apart, so the
/// distance between their times would be the layout's gap, not a learned timing.
template <action_identity Identity>
[[nodiscard]] evaluated_actions chain_subtask_actions(const task_model<Identity>& model,
                                                      std::size_t position) {
    if (position >= model.chains.subtasks.size()) {
        throw input_error("chain_subtask_actions: subtask " + std::to_string(position) +
                          " is out of range (the task has " +
                          std::to_string(model.chains.subtasks.size()) + " subtasks)");
    }
    const std::vector<std::size_t>& members = model.chains.subtasks[position].actions;
    evaluated_actions chosen{model.subtasks.subtask_of.at(members.front()), members};
    for (const std::size_t a : members) {
        if (model.subtasks.subtask_of[a] != chosen.part) {
            throw input_error("chain_subtask_actions: subtask " + std::to_string(position) +
                              " has actions in parts " + std::to_string(chosen.part) + " and " +
                              std::to_string(model.subtasks.subtask_of[a]) +
                              " of the search, which are planned apart");
        }
    }
    return chosen;
}

/// Every demonstration's timeline over the model's actions, with only `members` present.
template <action_identity Identity>
[[nodiscard]] std::vector<timeline> timelines_of_members(const task_model<Identity>& model,
                                                         const std::vector<std::size_t>& members) {
    std::vector<timeline> timelines = timelines_of(model.statistics.actions.occurrences());
    std::vector<bool> member(model.actions(), false);
    for (const std::size_t a : members) {
        member.at(a) = true;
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

/// Every demonstration's timeline over the model's actions, with only part `position`'s
/// actions present.
template <action_identity Identity>
[[nodiscard]] std::vector<timeline> subtask_timelines(const task_model<Identity>& model,
                                                      std::size_t position) {
    return timelines_of_members(model, part_actions(model, position).members);
}

/// The planner of an experiment as the evaluation calls it: timings learned from the given
/// demonstrations only, the pipeline's assignment of the part, a timeline over all actions
/// with only the evaluated ones present.
template <action_identity Identity, timing_objective Objective = consensus_objective>
struct subtask_planner {
    const pipeline_result<Identity>* planned;
    evaluated_actions evaluated;
    pipeline_options options;
    Objective objective{};

    [[nodiscard]] timeline operator()(std::span<const std::size_t> training) const {
        const task_model<Identity>& model = planned->model;
        const std::size_t position = evaluated.part;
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
        timeline all(model.actions());
        const std::vector<std::size_t>& in_part = model.subtasks.subtasks[position].actions;
        for (std::size_t a = 0; a < in_part.size(); ++a) {
            all[in_part[a]] = part.times[a];
        }
        timeline times(model.actions());
        for (const std::size_t a : evaluated.members) {
            times[a] = all[a];
        }
        return times;
    }
};

/// The learning curve of `evaluated` in a pipeline's result, planned with `objective` (that
/// of the run, for the curve to evaluate the pipeline's own plans).
template <action_identity Identity, timing_objective Objective = consensus_objective>
[[nodiscard]] learning_curve_result learning_curve_of(const pipeline_result<Identity>& planned,
                                                      const evaluated_actions& evaluated,
                                                      const learning_curve_options& curve = {},
                                                      const pipeline_options& options = {},
                                                      const Objective& objective = {}) {
    return learning_curve(
        timelines_of_members(planned.model, evaluated.members),
        subtask_planner<Identity, Objective>{&planned, evaluated, options, objective}, curve);
}

/// The learning curve of part `position` of a pipeline's result.
template <action_identity Identity, timing_objective Objective = consensus_objective>
[[nodiscard]] learning_curve_result subtask_learning_curve(const pipeline_result<Identity>& planned,
                                                           std::size_t position,
                                                           const learning_curve_options& curve = {},
                                                           const pipeline_options& options = {},
                                                           const Objective& objective = {}) {
    return learning_curve_of(planned, part_actions(planned.model, position), curve, options,
                             objective);
}

/// Leave-one-subject-out of `evaluated`, for demonstrations named "subject_S/..." (the KIT
/// loaders' names).
template <action_identity Identity, timing_objective Objective = consensus_objective>
[[nodiscard]] group_out_result leave_one_subject_out_of(
    const pipeline_result<Identity>& planned, const evaluated_actions& evaluated,
    const std::vector<std::string>& demonstration_names, const pipeline_options& options = {},
    const Objective& objective = {}) {
    std::vector<std::string> subjects;
    for (const std::string& name : demonstration_names) {
        subjects.push_back(subject_of(name));
    }
    return leave_one_group_out(
        timelines_of_members(planned.model, evaluated.members), subjects,
        subtask_planner<Identity, Objective>{&planned, evaluated, options, objective});
}

/// Leave-one-subject-out of part `position`.
template <action_identity Identity, timing_objective Objective = consensus_objective>
[[nodiscard]] group_out_result subtask_leave_one_subject_out(
    const pipeline_result<Identity>& planned, std::size_t position,
    const std::vector<std::string>& demonstration_names, const pipeline_options& options = {},
    const Objective& objective = {}) {
    return leave_one_subject_out_of(planned, part_actions(planned.model, position),
                                    demonstration_names, options, objective);
}

} // namespace tempo
