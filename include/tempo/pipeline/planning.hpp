// Planning with a chosen assignment: each subtask's timing targets and QP parametrization,
// then the subtasks laid out in their order. It must never return a plan that violates its
// assignment: a failed parametrization raises tempo::error naming the subtask.
#pragma once

#include <algorithm>
#include <cmath>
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
#include "tempo/stats/quantile.hpp"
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

/// The smallest gap between two parts: the parametrization's margin for strict orders, and
/// at least 10 ms, so that the parts' precedence reads back as `<` from the times.
inline constexpr double minimum_part_gap = 0.01;

/// The gap before part `later`: the median over the demonstrations that perform actions of
/// both of the time from the last end of part later − 1 to the first start of part `later`,
/// at least the margin and minimum_part_gap; options.subtask_gap where no demonstration
/// performs both, or when options.gaps_from_demonstrations is false.
template <action_identity Identity>
[[nodiscard]] double demonstrated_gap(const task_model<Identity>& model, std::size_t later,
                                      const pipeline_options& options = {}) {
    if (!options.gaps_from_demonstrations || later == 0) {
        return options.subtask_gap;
    }
    const occurrence_table& occurrences = model.statistics.actions.occurrences();
    const std::vector<std::size_t>& before = model.subtasks.subtasks.at(later - 1).actions;
    const std::vector<std::size_t>& after = model.subtasks.subtasks.at(later).actions;
    std::vector<double> gaps;
    for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
        double last_end = -std::numeric_limits<double>::infinity();
        double first_start = std::numeric_limits<double>::infinity();
        for (const std::size_t a : before) {
            if (const auto& at = occurrences(d, a)) {
                last_end = std::max(last_end, at->time.end);
            }
        }
        for (const std::size_t a : after) {
            if (const auto& at = occurrences(d, a)) {
                first_start = std::min(first_start, at->time.start);
            }
        }
        if (std::isfinite(last_end) && std::isfinite(first_start)) {
            gaps.push_back(first_start - last_end);
        }
    }
    if (gaps.empty()) {
        return options.subtask_gap;
    }
    std::sort(gaps.begin(), gaps.end());
    return std::max(
        {quantile_of_sorted(gaps, 0.5), options.parametrization.margin, minimum_part_gap});
}

/// Lays the subtasks' plans out in their order, each demonstrated_gap after the previous.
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
        if (position > 0) {
            clock += demonstrated_gap(model, position, options);
        }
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
        clock = end;
    }
    return result;
}

} // namespace tempo
