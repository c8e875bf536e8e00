// The whole pipeline (DESIGN.md §1): demonstrations → task model → ranked assignments per
// subtask → timing targets under the assigned relations → QP parametrization → a plan, with
// the subtasks laid out in their order. Each step is a function of its own (ranking.hpp,
// planning.hpp), so a caller can stop, inspect or replace any of them; run_pipeline chains
// them. A failed step raises tempo::error naming the subtask and what failed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/core/error.hpp"
#include "tempo/pipeline/options.hpp"
#include "tempo/pipeline/planning.hpp"
#include "tempo/pipeline/ranking.hpp"
#include "tempo/pipeline/timings.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/task_model.hpp"

namespace tempo {

/// Everything run_pipeline produced, for a caller to inspect: the model learned with the
/// identity policy `Identity`, each subtask's ranking and plan, and the plan itself.
template <action_identity Identity = per_hand_identity>
struct pipeline_result {
    task_model<Identity> model;
    std::vector<ranked_subtask> ranked;
    std::vector<subtask_plan> subtasks;
    tempo::plan plan;
};

/// Demonstrations to plan, every step with `options`, the actions identified by `identity`.
template <action_identity Identity = per_hand_identity>
[[nodiscard]] pipeline_result<Identity> run_pipeline(const task_demonstrations& demonstrations,
                                                     const pipeline_options& options = {},
                                                     const Identity& identity = {}) {
    detail::check_pipeline_options(options);
    pipeline_result<Identity> result;
    result.model = learn_task_model(demonstrations, options.model, identity);
    const subtask_decomposition& order = result.model.ordered_subtasks();
    const planning_timings timings = timings_of(result.model);
    std::vector<double> scores;
    for (std::size_t position = 0; position < order.subtasks.size(); ++position) {
        result.ranked.push_back(rank_subtask(result.model, position, options));
        const ranked_subtask& ranked = result.ranked.back();
        const std::size_t wanted = position < options.choice.size() ? options.choice[position] : 0;
        if (wanted >= ranked.assignments.size()) {
            throw input_error("pipeline_options.choice[" + std::to_string(position) + "] = " +
                              std::to_string(wanted) + ", but " + detail::subtask_name(result.model, position) +
                              " has " + std::to_string(ranked.assignments.size()) + " ranked assignments");
        }
        const scored_assignment<interval_algebra>& chosen = ranked.assignments[wanted];
        result.subtasks.push_back(plan_subtask(result.model, position, chosen.network, timings, options));
        scores.push_back(chosen.score);
    }
    result.plan = assemble_plan(result.model, result.subtasks, scores, options);
    return result;
}

} // namespace tempo
