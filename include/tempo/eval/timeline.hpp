// What the evaluation compares: timelines, each action's interval or its absence, indexed by
// the task's actions. A plan and every demonstration of a task give timelines of one size,
// and a planner for the experiments is anything that turns training demonstrations into the
// timeline of a plan, so this floor never depends on how plans are learned or made.
#pragma once

#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// When each action happens, indexed by action (the task's action set); std::nullopt when the
/// action is absent. A plan and every demonstration of a task give timelines of one size.
using timeline = std::vector<std::optional<interval>>;

/// The plan's timeline: every action present. input_error when the plan is not indexed by
/// action (actions[a].action != a), naming the position.
[[nodiscard]] inline timeline timeline_of(const plan& planned) {
    timeline times;
    times.reserve(planned.actions.size());
    for (std::size_t a = 0; a < planned.actions.size(); ++a) {
        if (planned.actions[a].action != a) {
            throw input_error("timeline_of: plan action " + std::to_string(a) + " (" +
                              planned.actions[a].label + ") says it is action " +
                              std::to_string(planned.actions[a].action) +
                              ": a plan must be indexed by action");
        }
        times.emplace_back(planned.actions[a].time);
    }
    return times;
}

/// One demonstration's row of the occurrence table; input_error when it is out of range.
[[nodiscard]] inline timeline timeline_of(const occurrence_table& table,
                                          std::size_t demonstration) {
    if (demonstration >= table.demonstrations()) {
        throw input_error("timeline_of: demonstration " + std::to_string(demonstration) +
                          " is out of range (" + std::to_string(table.demonstrations()) +
                          " demonstrations)");
    }
    timeline times(table.actions());
    for (std::size_t a = 0; a < table.actions(); ++a) {
        if (const std::optional<action_occurrence>& seen = table(demonstration, a)) {
            times[a] = seen->time;
        }
    }
    return times;
}

/// Every demonstration's timeline, in the table's order.
[[nodiscard]] inline std::vector<timeline> timelines_of(const occurrence_table& table) {
    std::vector<timeline> all;
    all.reserve(table.demonstrations());
    for (std::size_t d = 0; d < table.demonstrations(); ++d) {
        all.push_back(timeline_of(table, d));
    }
    return all;
}

/// A planner for the experiments: given the indices of the training demonstrations, the
/// timeline of the plan learned from them. It is called through a const reference and, in
/// learning_curve, from several threads at once, so it must be safe to call concurrently
/// (a pure function of its argument is; the pipeline's planner is).
template <class Planner>
concept timeline_planner =
    std::invocable<const Planner&, std::span<const std::size_t>> &&
    std::convertible_to<std::invoke_result_t<const Planner&, std::span<const std::size_t>>,
                        timeline>;

} // namespace tempo
