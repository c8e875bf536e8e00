// The pipeline's settings (DESIGN.md §1): which task mode is learned from, how widely and how
// long each subtask is searched, the parametrization's shape and the layout of subtasks, and what
// each step hands to the next (ranked assignments, a subtask's plan). The policies (identity,
// assessor, score, timing objective) are types, passed beside these settings (pipeline.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/search_options.hpp"
#include "tempo/task/modes.hpp"
#include "tempo/task/task_model.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// Which demonstrations the pipeline learns from (task/modes.hpp). People perform a task in
/// several ways; one plan for all of them would schedule alternatives that no demonstration
/// performs together, so by default the plan is of the mode most demonstrations follow.
struct mode_selection {
    /// The mode to learn from, numbered as find_modes lists them (0: the most demonstrations);
    /// none: every demonstration as given, not oriented.
    std::optional<std::size_t> mode = 0;
    mode_options finding;
    /// A mode of fewer demonstrations is refused: the timing models need a spread, and from a
    /// single demonstration a plan can only replay it. At least 1.
    std::size_t min_demonstrations = 2;
};

/// pipeline_options::search's default node_limit.
inline constexpr std::size_t default_search_nodes = 1'000'000;

struct pipeline_options {
    mode_selection modes;
    task_model_options model;
    /// The search considers, per pair, the relations observed in some demonstration and those
    /// of degree at least min_degree (0 keeps every relation the hands and the pre-assignment
    /// allow). When that leaves a subtask without a consistent assignment, its domains are
    /// widened to everything allowed, and the result says so.
    double min_degree = 0.05;
    /// How many assignments per subtask are ranked (the plan uses `choice`).
    std::size_t assignments = 5;
    /// Per subtask (in execution order), the rank of the assignment to plan with; missing
    /// entries mean 0, the best.
    std::vector<std::size_t> choice;
    /// Budgets of each subtask's search. The budget that decides results counts decisions
    /// (node_limit), so that a plan is the same on any machine under any load; where it is
    /// reached, the best assignments found by then are used and ranked_subtask::report says
    /// the ranking is not proven. A time_limit is only a safety cap: rank_subtask refuses a
    /// search it stopped (an error naming the subtask), since its result would depend on the
    /// machine's speed. The default is 36 times the most that KIT tasks 1-9 need under the
    /// default score (27,861 nodes, ground truth of task 5; 1,238 for task 5's segments).
    search_options search = [] {
        search_options defaults;
        defaults.node_limit = default_search_nodes;
        return defaults;
    }();
    parametrization_options parametrization;
    /// Seconds between the end of one independent part of the search and the start of the
    /// next (positive): where no demonstration performs actions of both, or always when
    /// gaps_from_demonstrations is false.
    double subtask_gap = 1.0;
    /// Lay each part after the previous one by the median gap the demonstrations leave
    /// between them (demonstrated_gap), so that the plan's length is theirs. A fixed gap
    /// made the built-in plan wait 1 s where people wait 0.3 s.
    bool gaps_from_demonstrations = true;
};

/// The ranked assignments of one subtask, over its local action indices.
struct ranked_subtask {
    std::vector<scored_assignment<interval_algebra>> assignments;
    search_report report;
    /// True when the domains restricted by min_degree had no consistent assignment.
    bool widened = false;
};

/// Where a subtask's plan comes from: its assignment (local indices) and its times.
struct subtask_plan {
    constraint_network<interval_algebra> relations;
    std::vector<interval> times; ///< local action order, the first endpoint at 0
    parametrization_result parametrization;
};

namespace detail {

inline void check_pipeline_options(const pipeline_options& options) {
    if (options.modes.min_demonstrations == 0) {
        throw input_error("pipeline_options.modes.min_demonstrations = 0 is invalid: a mode "
                          "needs at least one demonstration to learn from");
    }
    if (!(options.min_degree >= 0.0 && options.min_degree <= 1.0)) {
        throw input_error("pipeline_options.min_degree = " + format_number(options.min_degree) +
                          " is not in [0, 1]");
    }
    if (options.assignments == 0) {
        throw input_error("pipeline_options.assignments = 0: at least one assignment per "
                          "subtask is needed to plan");
    }
    if (!(options.subtask_gap > 0.0) || !std::isfinite(options.subtask_gap)) {
        throw input_error("pipeline_options.subtask_gap = " + format_number(options.subtask_gap) +
                          " is invalid: it must be finite and positive (seconds; subtasks are in "
                          "strict precedence)");
    }
}

template <action_identity Identity>
std::string subtask_name(const task_model<Identity>& model, std::size_t position) {
    return "subtask " + std::to_string(position) + " " + model.subtasks.describe_subtask(position);
}

} // namespace detail

} // namespace tempo
