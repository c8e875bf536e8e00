// The whole pipeline (DESIGN.md §1): demonstrations → those of the chosen task mode → task
// model → ranked assignments per subtask → timing targets under the assigned relations → QP
// parametrization → a plan, with the subtasks laid out in their order. Each step is a function
// of its own (selection.hpp, ranking.hpp, planning.hpp), so a caller can stop, inspect or
// replace any of them; run_pipeline chains them. A failed step raises tempo::error naming the
// subtask and what failed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/eval/realism.hpp"
#include "tempo/pipeline/objectives.hpp"
#include "tempo/pipeline/options.hpp"
#include "tempo/pipeline/planning.hpp"
#include "tempo/pipeline/ranking.hpp"
#include "tempo/pipeline/selection.hpp"
#include "tempo/pipeline/timings.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/scorers.hpp"
#include "tempo/task/chains.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/learning.hpp"
#include "tempo/task/relation_assessment.hpp"
#include "tempo/task/task_model.hpp"

namespace tempo {

/// Everything run_pipeline produced, for a caller to inspect: the demonstrations learned from
/// (and the modes they were chosen among), the model learned with the identity policy
/// `Identity`, each subtask's ranking and plan, and the plan itself.
template <action_identity Identity = per_hand_identity>
struct pipeline_result {
    selected_demonstrations selection;
    task_model<Identity> model;
    std::vector<ranked_subtask> ranked;
    std::vector<subtask_plan> subtasks;
    tempo::plan plan;
};

/// The policies of a pipeline run, as types: those of learning (identity, assessor, t-norm),
/// how the search scores assignments, and what the plan's timing stays close to. Strings
/// and enums naming them exist only at the command line, which maps them to these.
template <class Learning = learning_policies<>, assignment_score Score = degree_sum_score,
          timing_objective Objective = consensus_objective>
struct pipeline_policies {
    Learning learning{};
    Score score{};
    Objective objective{};
};

namespace detail {

/// input_error unless the demonstrations' actions last as long as a plan's may: a plan's
/// actions last at least parametrization_options::min_length and keep its margin, both in
/// seconds, so demonstrations whose typical action is ten times shorter (times in another
/// unit) would give a plan of actions many times longer than any demonstrated one.
inline void check_time_scale(const task_demonstrations& learned_from,
                             const parametrization_options& shape) {
    std::vector<double> durations;
    for (const demonstration& demo : learned_from.demonstrations) {
        for (const hand h : both_hands) {
            for (const timed_action& step : demo.of(h)) {
                durations.push_back(step.time.length());
            }
        }
    }
    if (durations.empty()) {
        return;
    }
    const auto middle = durations.begin() + std::ptrdiff_t(durations.size() / 2);
    std::nth_element(durations.begin(), middle, durations.end());
    if (*middle < shape.min_length / 10.0) {
        throw input_error("task \"" + learned_from.name + "\": the median action of the " +
                          std::to_string(learned_from.demonstrations.size()) +
                          " demonstrations learned from lasts " + format_number(*middle) +
                          " s, below a tenth of the plan's minimum action length " +
                          format_number(shape.min_length) +
                          " s (parametrization_options::min_length): times must be seconds, "
                          "or min_length and margin set to the data's scale");
    }
}

/// input_error when learning kept no action: nothing could be planned.
template <action_identity Identity>
void check_something_to_plan(const task_model<Identity>& model,
                             const task_demonstrations& learned_from, double kept_share) {
    if (model.actions() == 0) {
        throw input_error("task \"" + learned_from.name +
                          "\": no action is performed in at least " +
                          format_number(100.0 * kept_share) + " % of the " +
                          std::to_string(learned_from.demonstrations.size()) +
                          " demonstrations learned from (learning_options.kept_share), so there "
                          "is nothing to plan: do they show one task, with its actions named "
                          "alike?");
    }
}

/// tempo::error unless every action of `planned` lasts at least the minimum length (less a
/// rounding allowance) between finite ends: run_pipeline never returns a plan a robot could
/// not execute, whatever the QP solver reported.
inline void check_plan_executable(const plan& planned, const parametrization_options& shape) {
    const double allowance = 1e-6 * std::max(1.0, shape.min_length);
    for (const planned_action& step : planned.actions) {
        if (!std::isfinite(step.time.start) || !std::isfinite(step.time.end) ||
            step.time.length() < shape.min_length - allowance) {
            throw error("the plan's action " + std::to_string(step.action) + " \"" + step.label +
                        "\" is planned at [" + format_number(step.time.start) + ", " +
                        format_number(step.time.end) + "] s, which is not at least " +
                        format_number(shape.min_length) +
                        " s long between finite ends: the parametrization failed to hold its "
                        "constraints");
        }
    }
}

} // namespace detail

/// Demonstrations to plan, every step with `options` and `policies`.
template <action_identity Identity = per_hand_identity, relation_assessor Assessor = fuzzy_assessor,
          t_norm Norm = minimum_t_norm, assignment_score Score = degree_sum_score,
          timing_objective Objective = consensus_objective>
[[nodiscard]] pipeline_result<Identity> run_pipeline(
    const task_demonstrations& demonstrations, const pipeline_options& options = {},
    const pipeline_policies<learning_policies<Identity, Assessor, Norm>, Score, Objective>&
        policies = {}) {
    detail::check_pipeline_options(options);
    pipeline_result<Identity> result;
    result.selection = select_demonstrations(demonstrations, options.modes);
    detail::check_time_scale(result.selection.learned_from, options.parametrization);
    result.model =
        learn_task_model(result.selection.learned_from, options.model, policies.learning);
    detail::check_something_to_plan(result.model, result.selection.learned_from,
                                    options.model.learning.kept_share);
    const subtask_decomposition& order = result.model.ordered_subtasks();
    const planning_timings timings = timings_of(result.model);
    std::vector<double> scores;
    for (std::size_t position = 0; position < order.subtasks.size(); ++position) {
        result.ranked.push_back(rank_subtask(result.model, position, options, policies.score));
        const ranked_subtask& ranked = result.ranked.back();
        const std::size_t wanted = position < options.choice.size() ? options.choice[position] : 0;
        if (wanted >= ranked.assignments.size()) {
            throw input_error("pipeline_options.choice[" + std::to_string(position) +
                              "] = " + std::to_string(wanted) + ", but " +
                              detail::subtask_name(result.model, position) + " has " +
                              std::to_string(ranked.assignments.size()) + " ranked assignments");
        }
        const scored_assignment<interval_algebra>& chosen = ranked.assignments[wanted];
        result.subtasks.push_back(plan_subtask(result.model, position, chosen.network, timings,
                                               options, policies.objective));
        scores.push_back(chosen.score);
    }
    result.plan = assemble_plan(result.model, result.subtasks, scores, options);
    detail::check_plan_executable(result.plan, options.parametrization);
    result.plan.mode = result.selection.mode;
    result.plan.shown = shown_timing_of(result.plan, result.model.statistics.actions.occurrences());
    chain_decomposition spanned = with_plan_spans(result.model.chains, result.plan.relations);
    result.plan.chains = chain_membership{spanned.subtasks.size(), std::move(spanned.subtask_of),
                                          std::move(spanned.spans)};
    return result;
}

} // namespace tempo
