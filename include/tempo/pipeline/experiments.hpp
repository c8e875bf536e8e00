// The paper's evaluation on a learned task (Dreher et al. 2026, §V): per independent part of
// the search or per subtask of the paper (task/chains.hpp), the learning curve (plans learned from
// the first k of shuffled demonstrations against the most characteristic of those k) and
// leave-one-subject-out. The assignment of each subtask stays the one planned from all
// demonstrations, as in the paper, so that only the learned timings change with k. It only composes
// the pipeline and the evaluation; it must never change the model it evaluates.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tempo/eval/distance.hpp"
#include "tempo/eval/group_out.hpp"
#include "tempo/eval/learning_curve.hpp"
#include "tempo/eval/medoid.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/pipeline/pipeline.hpp"
#include "tempo/task/correspondence.hpp"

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

/// `times` with only the actions of `members` present.
[[nodiscard]] inline timeline only_members(timeline times,
                                           const std::vector<std::size_t>& members) {
    std::vector<bool> member(times.size(), false);
    for (const std::size_t a : members) {
        member.at(a) = true;
    }
    for (std::size_t a = 0; a < times.size(); ++a) {
        if (!member[a]) {
            times[a].reset();
        }
    }
    return times;
}

/// Every demonstration's timeline over the model's actions, with only `members` present.
template <action_identity Identity>
[[nodiscard]] std::vector<timeline> timelines_of_members(const task_model<Identity>& model,
                                                         const std::vector<std::size_t>& members) {
    std::vector<timeline> timelines;
    for (timeline& times : timelines_of(model.statistics.actions.occurrences())) {
        timelines.push_back(only_members(std::move(times), members));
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

    [[nodiscard]] timeline operator()(std::span<const std::size_t> given) const {
        const task_model<Identity>& model = planned->model;
        const std::size_t position = evaluated.part;
        // Learned in index order: a plan depends on which demonstrations it learns from, never
        // on the order a shuffle gave them (mixture fits and sums would).
        std::vector<std::size_t> training(given.begin(), given.end());
        std::sort(training.begin(), training.end());
        // An objective that reads the demonstrations only gets no mixtures: fitting them would
        // be most of the experiment's time.
        planning_timings timings;
        if constexpr (Objective::needs_timing_models) {
            timings = fit_timings(model, training, position);
        } else {
            timings.demonstrations = std::move(training);
        }
        const subtask_plan part = plan_subtask(
            model, position, planned->subtasks.at(position).relations, timings, options, objective);
        timeline all(model.actions());
        const std::vector<std::size_t>& in_part = model.subtasks.subtasks[position].actions;
        for (std::size_t a = 0; a < in_part.size(); ++a) {
            all[in_part[a]] = part.times[a];
        }
        return only_members(std::move(all), evaluated.members);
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

/// A demonstration's timeline over a learned action set, its actions matched by label: the
/// k-th time (from 0) a hand performs an action in time order matches the learned action
/// labelled "hand: verb object #k" (no suffix for k = 0). Actions it performs that the set
/// does not hold are left out. How a take nobody learned from is read against a model learned
/// without it; an identity that aligns sequences may number a step differently, so such a
/// step then counts as not performed.
template <action_identity Identity>
[[nodiscard]] timeline timeline_by_labels(const task_model<Identity>& model,
                                          const demonstration& demo) {
    std::map<std::string, std::size_t> index_of;
    for (std::size_t a = 0; a < model.actions(); ++a) {
        index_of.emplace(model.statistics.actions[a].label(), a);
    }
    timeline times(model.actions());
    for (const hand h : both_hands) {
        std::map<std::string, std::size_t> seen;
        for (const timed_action& step : demo.of(h)) {
            // identified_action::label() is the one home of the labels' format.
            identified_action<std::size_t> as_learned;
            as_learned.performer = h;
            as_learned.what = step.what;
            as_learned.occurrence = seen[step.what.label()]++;
            const auto found = index_of.find(as_learned.label());
            if (found != index_of.end()) {
                times[found->second] = step.time;
            }
        }
    }
    return times;
}

/// A demonstration nobody learned from, as read against a learned model (read_held_out).
struct held_out_reading {
    timeline times;
    /// Read with the hands exchanged, because it matches more of the model's actions that
    /// way: a subject who performed the task the other way round, as find_modes orients the
    /// demonstrations a model learns from.
    bool mirrored = false;
    /// matched / (its actions + the model's actions − matched), the Jaccard similarity of what
    /// it performs and what the model holds, matched by label: at least one half is "more in
    /// common than not", the rule of one task mode (task/modes.hpp).
    double similarity = 0.0;
};

/// `demo` read against `model` by label (timeline_by_labels), as recorded or, with `mirror`,
/// with its hands exchanged when that matches strictly more of the model's actions.
template <action_identity Identity>
[[nodiscard]] held_out_reading read_held_out(const task_model<Identity>& model,
                                             const demonstration& demo, bool mirror) {
    const auto read = [&](const demonstration& oriented, bool exchanged) {
        held_out_reading reading{timeline_by_labels(model, oriented), exchanged, 0.0};
        const auto matched = static_cast<std::size_t>(
            std::count_if(reading.times.begin(), reading.times.end(),
                          [](const std::optional<interval>& time) { return time.has_value(); }));
        const std::size_t either = oriented.size() + model.actions() - matched;
        reading.similarity = either == 0 ? 0.0 : double(matched) / double(either);
        return reading;
    };
    held_out_reading as_recorded = read(demo, false);
    if (!mirror) {
        return as_recorded;
    }
    held_out_reading exchanged = read(mirrored(demo), true);
    return exchanged.similarity > as_recorded.similarity ? exchanged : as_recorded;
}

/// Leave-one-subject-out with everything re-learned: for each subject (demonstrations named
/// "subject_S/..."), run the whole pipeline on the other subjects' demonstrations (task mode,
/// action set, subtasks, assignments, timing), and compare its plan and the most
/// characteristic of the demonstrations it learned from with the held-out subject's
/// demonstrations, read against the re-learned action set (read_held_out), part by part of the
/// search. When a mode is learned (pipeline_options::modes), a held-out take is read with its
/// hands exchanged where that matches the model better (as the learned ones were oriented), and
/// one whose similarity to the model is below mode_options::merge_similarity is of another mode:
/// counted in the row's other_mode and left out, as the takes of other modes are left out of the
/// learning; a subject left with none has undefined means. A row's distances are the sums over the
/// parts of the mean distances (its RMS the mean of the parts' mean RMS, its baseline index the
/// first part's), each part with its own most characteristic demonstration. Subjects in the order
/// they first appear. input_error when fewer than two subjects are named; a pipeline that fails
/// without a subject passes its error on, naming the subject.
template <action_identity Identity = per_hand_identity, relation_assessor Assessor = fuzzy_assessor,
          t_norm Norm = minimum_t_norm, assignment_score Score = degree_sum_score,
          timing_objective Objective = consensus_objective>
[[nodiscard]] group_out_result relearned_leave_one_subject_out(
    const task_demonstrations& task, const pipeline_options& options = {},
    const pipeline_policies<learning_policies<Identity, Assessor, Norm>, Score, Objective>&
        policies = {}) {
    std::vector<std::string> subjects;
    std::vector<std::string> subject_of_demonstration;
    for (const demonstration& demo : task.demonstrations) {
        subject_of_demonstration.push_back(subject_of(demo.name));
        if (std::find(subjects.begin(), subjects.end(), subject_of_demonstration.back()) ==
            subjects.end()) {
            subjects.push_back(subject_of_demonstration.back());
        }
    }
    if (subjects.size() < 2) {
        throw input_error("relearned_leave_one_subject_out: the demonstrations of task \"" +
                          task.name + "\" name fewer than two subjects");
    }
    const bool learns_mode = options.modes.mode.has_value();
    const bool mirror = learns_mode && options.modes.finding.mirror;
    const double same_mode = learns_mode ? options.modes.finding.merge_similarity : 0.0;
    detail::group_tally tally;
    for (const std::string& subject : subjects) {
        task_demonstrations training{task.name, {}};
        std::vector<const demonstration*> tested;
        for (std::size_t d = 0; d < task.demonstrations.size(); ++d) {
            if (subject_of_demonstration[d] == subject) {
                tested.push_back(&task.demonstrations[d]);
            } else {
                training.demonstrations.push_back(task.demonstrations[d]);
            }
        }
        pipeline_result<Identity> learned;
        try {
            learned = run_pipeline(training, options, policies);
        } catch (const input_error& failure) {
            throw input_error("relearned_leave_one_subject_out: without " + subject + ": " +
                              failure.what());
        }
        group_out_row row{
            subject, training.demonstrations.size(), tested.size(), 0.0, 0.0, 0, 0, 0, 0.0, 0.0, 0,
            0};
        std::vector<timeline> compared;
        for (const demonstration* demo : tested) {
            held_out_reading reading = read_held_out(learned.model, *demo, mirror);
            if (reading.similarity < same_mode) {
                ++row.other_mode;
                continue;
            }
            row.mirrored += reading.mirrored ? 1 : 0;
            compared.push_back(std::move(reading.times));
        }
        if (compared.empty()) {
            row.plan_mean_distance = row.baseline_mean_distance = row.plan_mean_rms =
                row.baseline_mean_rms = std::numeric_limits<double>::quiet_NaN();
            detail::record_group(tally, std::move(row));
            continue;
        }
        // Part by part, each aligned on its own: how the parts lie to each other is one
        // median gap (demonstrated_gap), not the held-out subject's.
        const std::size_t parts = learned.model.subtasks.subtasks.size();
        for (std::size_t part = 0; part < parts; ++part) {
            const std::vector<std::size_t>& members = learned.model.subtasks.subtasks[part].actions;
            const std::vector<timeline> shown = timelines_of_members(learned.model, members);
            std::vector<timeline> held_out;
            for (const timeline& times : compared) {
                held_out.push_back(only_members(times, members));
            }
            std::vector<std::size_t> everyone(shown.size());
            std::iota(everyone.begin(), everyone.end(), std::size_t{0});
            const std::size_t baseline = most_characteristic(shown, everyone);
            const mean_distance_result to_plan =
                mean_distance(only_members(timeline_of(learned.plan), members), held_out);
            const mean_distance_result to_baseline = mean_distance(shown[baseline], held_out);
            row.baseline_index = part == 0 ? baseline : row.baseline_index;
            row.plan_mean_distance += to_plan.mean;
            row.baseline_mean_distance += to_baseline.mean;
            row.plan_mean_rms += to_plan.mean_rms / double(parts);
            row.baseline_mean_rms += to_baseline.mean_rms / double(parts);
            row.plan_incomparable = std::max(row.plan_incomparable, to_plan.incomparable);
            row.baseline_incomparable =
                std::max(row.baseline_incomparable, to_baseline.incomparable);
        }
        detail::record_group(tally, std::move(row));
    }
    return detail::finish_groups(std::move(tally));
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
