// The pipeline's settings (DESIGN.md §1): how assignments are ranked, what the plan's timing
// stays close to, the search budgets and the parametrization's shape, and what each step
// hands to the next (ranked assignments, a subtask's plan).
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/search_options.hpp"
#include "tempo/stats/most_likely.hpp"
#include "tempo/task/task_model.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// What the parametrization QP pulls the plan towards; the assignment always holds exactly.
enum class timing_objective : std::uint8_t {
    /// The demonstrations themselves: the plan minimising the mean plan distance (DESIGN.md §3)
    /// to the demonstrations learned from, found by iteratively reweighted QPs (each
    /// demonstration weighted 1/d(plan, D), Weiszfeld's scheme for the geometric median).
    /// It plans for the measure the evaluation uses, is robust to demonstrations of other task
    /// modes and copes with actions that only some demonstrations perform; on KIT task 6 it is
    /// what makes plans beat the most characteristic demonstration (see the README).
    consensus,
    /// The paper's objective: per pair, the most likely τ³ of its mixture (re-weighted to the
    /// demonstrations of the assignment's task mode) inside the assigned relation's region,
    /// and per action the most likely duration, all weighted alike.
    pair_models,
};

[[nodiscard]] constexpr std::string_view to_string(timing_objective objective) noexcept {
    return objective == timing_objective::consensus ? "consensus" : "pair_models";
}

/// How the search ranks a subtask's assignments.
enum class assignment_score : std::uint8_t {
    /// The sum of the assigned relations' degrees, < and > included: the assignment the
    /// demonstrations support best. The default, because the paper's score gives a pair
    /// seen as < in 60 % and o in 40 % of the demonstrations 0.4 for o and nothing for <, so
    /// its best assignment realises minority relations wherever they are consistent (KIT task
    /// 5, consensus objective: plans closer than the most characteristic demonstration at 74 %
    /// of the learning curve's points with it, 100 % with this one).
    degree_sum,
    /// The paper's ScoreAssignment (Dreher et al. 2026, Algorithm 4): < and > count nothing.
    paper,
};

[[nodiscard]] constexpr std::string_view to_string(assignment_score score) noexcept {
    return score == assignment_score::degree_sum ? "degree_sum" : "paper";
}

struct pipeline_options {
    task_model_options model;
    /// The search considers, per pair, the relations observed in some demonstration and those
    /// of degree at least min_degree (0 keeps every relation the hands and the pre-assignment
    /// allow). When that leaves a subtask without a consistent assignment, its domains are
    /// widened to everything allowed, and the result says so.
    double min_degree = 0.05;
    assignment_score score = assignment_score::degree_sum;
    /// How many assignments per subtask are ranked (the plan uses `choice`).
    std::size_t assignments = 5;
    /// Per subtask (in execution order), the rank of the assignment to plan with; missing
    /// entries mean 0, the best.
    std::vector<std::size_t> choice;
    /// Budgets of each subtask's search. Large subtasks cannot always be searched to the end:
    /// by default each gets half a second and the best assignments found by then are used
    /// (ranked_subtask::report says whether the ranking is proven).
    search_options search = [] {
        search_options defaults;
        defaults.time_limit = std::chrono::duration<double>(0.5);
        return defaults;
    }();
    parametrization_options parametrization;
    most_likely_options most_likely;
    /// Seconds between the end of one subtask and the start of the next (positive).
    double subtask_gap = 1.0;
    timing_objective objective = timing_objective::consensus;
    /// consensus: reweighting rounds after the first (unweighted) solve; 0 is the plain
    /// least-squares consensus. Rounds stop early once no weight changes by 0.1 %.
    std::size_t consensus_rounds = 20;
    /// pair_models: the targets come from the demonstrations whose share of pairs agreeing
    /// with the assignment is within this of the best share (see plan_subtask).
    double mode_slack = 0.05;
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
