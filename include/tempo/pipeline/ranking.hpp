// Ranking a subtask's assignments: the search problem of the subtask (its pre-assigned
// domains, narrowed to the relations the demonstrations show) and the best assignments under
// the chosen score, widened only when the narrowed domains admit no consistent assignment.
#pragma once

#include <cstddef>
#include <string>
#include <utility>

#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/pipeline/options.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/scorers.hpp"
#include "tempo/task/task_model.hpp"

namespace tempo {

/// The search problem of subtask `position`, with domains restricted by options.min_degree
/// (or not, when `widen`), and its degree table.
template <action_identity Identity>
[[nodiscard]] std::pair<assignment_problem<interval_algebra>, degree_table<interval_algebra>>
subtask_search_problem(const task_model<Identity>& model, std::size_t position,
                       const pipeline_options& options, bool widen) {
    const subtask& part = model.subtasks.subtasks.at(position);
    assignment_problem<interval_algebra> problem = part.problem;
    degree_table<interval_algebra> degrees = part.local_degrees(model.statistics.degrees());
    if (!widen && options.min_degree > 0.0) {
        const degree_table<interval_algebra> seen = part.local_degrees(model.statistics.crisp);
        for (std::size_t i = 0; i < part.actions.size(); ++i) {
            for (std::size_t j = i + 1; j < part.actions.size(); ++j) {
                allen::relation_set kept;
                for (const allen::relation r : allen::all_relations) {
                    if (seen(i, j, r) > 0.0 || degrees(i, j, r) >= options.min_degree) {
                        kept.insert(r);
                    }
                }
                // A pair never observed together keeps what it was allowed.
                if (!kept.empty()) {
                    problem.restrict(i, j, kept);
                }
            }
        }
    }
    return {std::move(problem), std::move(degrees)};
}

/// The best options.assignments assignments of subtask `position` under `score`.
template <action_identity Identity, assignment_score Score = degree_sum_score>
[[nodiscard]] ranked_subtask rank_subtask(const task_model<Identity>& model, std::size_t position,
                                          const pipeline_options& options = {},
                                          const Score& score = {}) {
    detail::check_pipeline_options(options);
    ranked_subtask ranked;
    for (const bool widen : {false, true}) {
        const auto [problem, degrees] = subtask_search_problem(model, position, options, widen);
        best_assignments_result<interval_algebra> best =
            best_assignments(problem, score.scorer(degrees), options.assignments, options.search);
        ranked.assignments = std::move(best.assignments);
        ranked.report = best.report;
        ranked.widened = widen;
        if (ranked.report.stop == search_stop::time_limit) {
            throw error(detail::subtask_name(model, position) +
                        ": the search reached its wall-clock safety cap after " +
                        std::to_string(ranked.report.nodes) +
                        " nodes, so its result would depend on the machine's speed and load: "
                        "raise pipeline_options.search.time_limit (tempo --time-limit) or lower "
                        "its node_limit (tempo --node-limit)");
        }
        // Widened only where the narrowed domains are proven to hold no consistent
        // assignment: a search its budget stopped has not shown that.
        if (!ranked.assignments.empty() || options.min_degree == 0.0 || !ranked.report.complete()) {
            break;
        }
    }
    if (ranked.assignments.empty()) {
        throw error(detail::subtask_name(model, position) + ": no consistent assignment found (" +
                    std::string(to_string(ranked.report.stop)) + " after " +
                    std::to_string(ranked.report.nodes) + " nodes)" +
                    (ranked.report.stop == search_stop::node_limit
                         ? "; the search stopped before finding one: raise "
                           "pipeline_options.search.node_limit (tempo --node-limit)"
                         : ""));
    }
    return ranked;
}

} // namespace tempo
