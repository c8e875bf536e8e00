// Planning with a chosen assignment: each subtask's timing targets and QP parametrization,
// then the subtasks laid out in their order. It must never return a plan that violates its
// assignment: a failed parametrization raises tempo::error naming the subtask.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/pipeline/objectives.hpp"
#include "tempo/pipeline/options.hpp"
#include "tempo/pipeline/targets.hpp"
#include "tempo/pipeline/timings.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/task/task_model.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// Plans subtask `position` with the assignment `relations` (local indices): the targets and
/// the QP of `objective`.
template <action_identity Identity, timing_objective Objective = consensus_objective>
[[nodiscard]] subtask_plan plan_subtask(const task_model<Identity>& model, std::size_t position,
                                        const constraint_network<interval_algebra>& relations,
                                        const planning_timings& timings,
                                        const pipeline_options& options = {},
                                        const Objective& objective = {}) {
    const subtask& part = model.subtasks.subtasks.at(position);
    const std::size_t n = part.actions.size();
    if (relations.size() != n) {
        throw input_error(detail::subtask_name(model, position) + ": the assignment has " +
                          std::to_string(relations.size()) + " actions, the subtask " +
                          std::to_string(n));
    }
    const occurrence_table& occurrences = model.statistics.actions.occurrences();
    for (const std::size_t d : timings.demonstrations) {
        if (d >= occurrences.demonstrations()) {
            throw input_error(detail::subtask_name(model, position) +
                              ": planning_timings names demonstration " + std::to_string(d) +
                              ", out of range (" + std::to_string(occurrences.demonstrations()) +
                              " demonstrations)");
        }
    }
    if (Objective::needs_timing_models &&
        (timings.pairs.size() != model.statistics.pairs.pairs().size() ||
         timings.durations.size() != model.actions())) {
        throw input_error(detail::subtask_name(model, position) + ": the " +
                          std::string(Objective::name) + " objective needs timing models for all " +
                          std::to_string(model.statistics.pairs.pairs().size()) + " pairs and " +
                          std::to_string(model.actions()) + " actions; planning_timings has " +
                          std::to_string(timings.pairs.size()) + " and " +
                          std::to_string(timings.durations.size()) +
                          " (see fit_timings and timings_of)");
    }
    parametrization_targets targets;
    for (std::size_t a = 0; a < n; ++a) {
        const auto& entry = model.statistics.actions[part.actions[a]];
        targets.hands.push_back(entry.performer);
        targets.labels.push_back(entry.label());
    }
    std::vector<std::size_t> chain_subtask_of;
    if (model.chains.actions() == model.actions()) {
        for (const std::size_t a : part.actions) {
            chain_subtask_of.push_back(model.chains.long_spanning[a] ? no_subtask
                                                                     : model.chains.subtask_of[a]);
        }
    }
    const subtask_timing_input input{occurrences,
                                     model.statistics.pairs.pairs(),
                                     model.statistics.pairs.tolerance(),
                                     part.actions,
                                     relations,
                                     timings,
                                     chain_subtask_of};
    subtask_plan planned;
    planned.relations = relations;
    planned.parametrization =
        objective.parametrize(input, std::move(targets), options.parametrization);
    if (!planned.parametrization.ok()) {
        throw error(detail::subtask_name(model, position) + ": the plan parametrization failed (" +
                    std::string(to_string(planned.parametrization.status)) +
                    "): " + planned.parametrization.diagnosis);
    }
    planned.times = planned.parametrization.times;
    // The QP fixes the first endpoint at 0 up to rounding; make it exact so that plans
    // start at 0.0, not at -1e-17.
    double first = std::numeric_limits<double>::infinity();
    for (const interval& span : planned.times) {
        first = std::min(first, span.start);
    }
    for (interval& span : planned.times) {
        span = {span.start - first, span.end - first};
    }
    return planned;
}

/// Lays the subtasks' plans out in their order, options.subtask_gap apart.
template <action_identity Identity>
[[nodiscard]] plan assemble_plan(const task_model<Identity>& model,
                                 const std::vector<subtask_plan>& subtasks,
                                 const std::vector<double>& scores,
                                 const pipeline_options& options = {}) {
    const subtask_decomposition& order = model.subtasks;
    plan result;
    result.actions.resize(model.actions());
    result.relations = constraint_network<interval_algebra>(model.actions());
    result.scores = scores;
    double clock = 0.0;
    for (std::size_t position = 0; position < subtasks.size(); ++position) {
        const std::vector<std::size_t>& members = order.subtasks.at(position).actions;
        double end = clock;
        for (std::size_t a = 0; a < members.size(); ++a) {
            const auto& entry = model.statistics.actions[members[a]];
            const interval local = subtasks[position].times.at(a);
            result.actions[members[a]] = {members[a], entry.label(),
                                          entry.what, entry.performer,
                                          position,   {clock + local.start, clock + local.end}};
            end = std::max(end, clock + local.end);
            for (std::size_t b = a + 1; b < members.size(); ++b) {
                result.relations.set(
                    members[a], members[b],
                    allen::relation_set{subtasks[position].relations(a, b).front()});
            }
        }
        for (std::size_t earlier = 0; earlier < position; ++earlier) {
            for (const std::size_t a : order.subtasks[earlier].actions) {
                for (const std::size_t b : members) {
                    result.relations.set(a, b, allen::relation_set{allen::relation::before});
                }
            }
        }
        clock = end + options.subtask_gap;
    }
    return result;
}

} // namespace tempo
