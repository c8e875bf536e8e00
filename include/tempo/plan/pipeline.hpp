// The whole pipeline (DESIGN.md §1): demonstrations → task model → ranked assignments per
// subtask → timing targets under the assigned relations → QP parametrization → a plan, with
// the subtasks laid out in their order. Every step is a function of its own, so a caller
// can stop, inspect or replace any of them; run_pipeline chains them with the defaults. It must never return a plan that violates its assignment:
// a failed step raises tempo::error naming the subtask and what failed.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation_of.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/random.hpp"
#include "tempo/plan/evaluation.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/scorers.hpp"
#include "tempo/stats/em.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/stats/most_likely.hpp"
#include "tempo/task/task_model.hpp"
#include "tempo/timing/region.hpp"
#include "tempo/timing/timing_space.hpp"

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

/// What the planner learns from: the demonstrations (indices into the model's task) and, for
/// timing_objective::pair_models, the timing models learned from them, per pair of the
/// model's actions (pair_index order) and per action; empty where nothing was learned (a pair
/// never seen together). The consensus objective reads only `demonstrations`.
struct planning_timings {
    std::vector<std::optional<gaussian_mixture<3>>> pairs;
    std::vector<std::optional<gaussian_mixture<1>>> durations;
    std::vector<std::size_t> demonstrations;
};

/// Where a subtask's plan comes from: its assignment (local indices) and its times.
struct subtask_plan {
    constraint_network<interval_algebra> relations;
    std::vector<interval> times; ///< local action order, the first endpoint at 0
    parametrization_result parametrization;
};

/// Everything run_pipeline produced, for a caller to inspect: the model learned with the
/// identity policy `Identity`, each subtask's ranking and plan, and the plan itself.
template <action_identity Identity = per_hand_identity>
struct pipeline_result {
    task_model<Identity> model;
    std::vector<ranked_subtask> ranked;
    std::vector<subtask_plan> subtasks;
    plan result;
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

/// The most likely duration at least `minimum` under a 1-D mixture: from every component's
/// mean (clipped) the minorise-maximise ascent of most_likely_in, whose QP step in one
/// dimension is the responsibility-weighted precision mean, clipped to the bound.
[[nodiscard]] inline double most_likely_duration(const gaussian_mixture<1>& mixture, double minimum,
                                                 const most_likely_options& options) {
    const auto density = [&](double x) { return mixture.log_density(Eigen::Matrix<double, 1, 1>(x)); };
    double best = std::max(minimum, mixture.component(0).mean()(0));
    double best_density = density(best);
    for (std::size_t start = 0; start < mixture.size(); ++start) {
        double x = std::max(minimum, mixture.component(start).mean()(0));
        double current = density(x);
        for (std::size_t step = 0; step < options.max_iterations; ++step) {
            double weight = 0.0;
            double weighted_mean = 0.0;
            for (std::size_t k = 0; k < mixture.size(); ++k) {
                const auto& component = mixture.component(k);
                const double r = std::exp(std::log(mixture.weights()[k]) +
                                          component.log_density(Eigen::Matrix<double, 1, 1>(x)) - current);
                const double precision = 1.0 / component.covariance()(0, 0);
                weight += r * precision;
                weighted_mean += r * precision * component.mean()(0);
            }
            const double next = std::max(minimum, weighted_mean / weight);
            const double next_density = density(next);
            if (!(next_density > current)) {
                break;
            }
            const double gain = next_density - current;
            x = next;
            current = next_density;
            if (gain < options.tolerance) {
                break;
            }
        }
        if (current > best_density) {
            best = x;
            best_density = current;
        }
    }
    return best;
}

/// The demonstrations (of `learned_from`) that agree best with the assignment `relations`
/// of subtask `part`: those whose share of the subtask's pairs holding the assigned relation
/// is within `slack` of the best share. They are the task mode the assignment describes.
[[nodiscard]] inline std::vector<std::size_t> agreeing_demonstrations(
    const occurrence_table& occurrences, const std::vector<std::size_t>& actions,
    const constraint_network<interval_algebra>& relations, std::span<const std::size_t> learned_from,
    double tolerance, double slack) {
    std::vector<double> shares;
    double best = 0.0;
    for (const std::size_t d : learned_from) {
        std::size_t together = 0;
        std::size_t agreeing = 0;
        for (std::size_t a = 0; a < actions.size(); ++a) {
            for (std::size_t b = a + 1; b < actions.size(); ++b) {
                const auto& first = occurrences(d, actions[a]);
                const auto& second = occurrences(d, actions[b]);
                if (first && second) {
                    ++together;
                    agreeing += allen::relation_of(first->time, second->time, tolerance) == relations(a, b).front() ? 1 : 0;
                }
            }
        }
        shares.push_back(together == 0 ? 0.0 : static_cast<double>(agreeing) / static_cast<double>(together));
        best = std::max(best, shares.back());
    }
    std::vector<std::size_t> chosen;
    for (std::size_t at = 0; at < shares.size(); ++at) {
        if (shares[at] >= best - slack) {
            chosen.push_back(learned_from[at]);
        }
    }
    return chosen;
}

/// `mixture` with its weights replaced by the mean responsibilities of `samples` (one per
/// column): the mixture of the components those samples came from. Unchanged without
/// samples.
template <int D>
[[nodiscard]] gaussian_mixture<D> conditioned_on(const gaussian_mixture<D>& mixture,
                                                 const Eigen::Matrix<double, D, Eigen::Dynamic>& samples) {
    if (samples.cols() == 0) {
        return mixture;
    }
    Eigen::VectorXd responsibilities(Eigen::Index(mixture.size()));
    Eigen::VectorXd total = Eigen::VectorXd::Zero(Eigen::Index(mixture.size()));
    for (Eigen::Index column = 0; column < samples.cols(); ++column) {
        const Eigen::Matrix<double, D, 1> sample = samples.col(column);
        (void)mixture.log_density(sample, responsibilities);
        total += responsibilities;
    }
    std::vector<double> weights;
    std::vector<typename gaussian_mixture<D>::component_type> components;
    for (std::size_t k = 0; k < mixture.size(); ++k) {
        // Components no agreeing sample comes from drop out; keep a trace so that weights stay
        // positive, as a mixture requires.
        weights.push_back(std::max(total(Eigen::Index(k)) / static_cast<double>(samples.cols()), 1e-12));
        components.push_back(mixture.component(k));
    }
    const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
    for (double& weight : weights) {
        weight /= sum;
    }
    return gaussian_mixture<D>(std::move(weights), std::move(components));
}

template <action_identity Identity>
std::string subtask_name(const task_model<Identity>& model, std::size_t position) {
    return "subtask " + std::to_string(position) + " " + model.subtasks.describe_subtask(position);
}

} // namespace detail

/// The timing models of `model` as the planner reads them.
template <action_identity Identity>
[[nodiscard]] planning_timings timings_of(const task_model<Identity>& model) {
    planning_timings timings;
    const pair_index& pairs = model.statistics.pairs.pairs();
    timings.pairs.resize(pairs.size());
    for (const pair_timing_model& fitted : model.statistics.timings.pairs()) {
        timings.pairs[pairs(fitted.first, fitted.second)] = fitted.mixture;
    }
    timings.demonstrations.resize(model.statistics.actions.demonstrations());
    std::iota(timings.demonstrations.begin(), timings.demonstrations.end(), std::size_t{0});
    for (const gaussian_mixture<1>& duration : model.statistics.timings.durations()) {
        timings.durations.emplace_back(duration);
    }
    return timings;
}

/// Timing models learned from some of the demonstrations only (indices into the task the
/// model was learned from), for the pairs within subtask `subtask` (all subtasks when
/// empty): what the learning-curve evaluation plans from. Same options and seeds as the
/// model's own.
template <action_identity Identity>
[[nodiscard]] planning_timings fit_timings(const task_model<Identity>& model,
                                                  std::span<const std::size_t> demonstrations,
                                                  std::optional<std::size_t> subtask = std::nullopt) {
    const occurrence_table& all = model.statistics.actions.occurrences();
    const learning_options& learning = model.statistics.options;
    for (const std::size_t d : demonstrations) {
        if (d >= all.demonstrations()) {
            throw input_error("fit_timings: demonstration " + std::to_string(d) + " is out of range (" +
                              std::to_string(all.demonstrations()) + " demonstrations)");
        }
    }
    std::vector<std::size_t> actions;
    if (subtask) {
        actions = model.subtasks.subtasks.at(*subtask).actions;
    } else {
        actions.resize(model.actions());
        std::iota(actions.begin(), actions.end(), std::size_t{0});
    }
    model_selection_options selection;
    selection.max_components = learning.max_components;
    selection.em.restarts = learning.restarts;
    selection.em.regularization = learning.timing_regularization;
    selection.em.tolerance = learning.convergence;

    planning_timings timings;
    const pair_index& pairs = model.statistics.pairs.pairs();
    timings.pairs.resize(pairs.size());
    timings.durations.resize(model.actions());
    timings.demonstrations.assign(demonstrations.begin(), demonstrations.end());
    Eigen::Matrix3Xd samples(3, Eigen::Index(demonstrations.size()));
    Eigen::RowVectorXd lengths(Eigen::Index(demonstrations.size()));
    for (std::size_t first = 0; first < actions.size(); ++first) {
        const std::size_t a = actions[first];
        Eigen::Index count = 0;
        for (const std::size_t d : demonstrations) {
            if (const auto& seen = all(d, a)) {
                lengths(count++) = seen->time.length();
            }
        }
        if (count > 0) {
            selection.em.seed = derived_seed(learning.seed, detail::duration_seed_stream, a);
            const Eigen::RowVectorXd observed = lengths.head(count);
            timings.durations[a] = bic_mixture_estimator{}(observed, selection);
        }
        for (std::size_t second = first + 1; second < actions.size(); ++second) {
            const std::size_t b = actions[second];
            count = 0;
            for (const std::size_t d : demonstrations) {
                const auto& seen_a = all(d, a);
                const auto& seen_b = all(d, b);
                if (seen_a && seen_b) {
                    samples.col(count++) = to_timing3(seen_a->time, seen_b->time);
                }
            }
            if (count > 0) {
                selection.em.seed = derived_seed(learning.seed, detail::timing_seed_stream, pairs(a, b));
                const Eigen::Matrix3Xd observed = samples.leftCols(count);
                timings.pairs[pairs(a, b)] = bic_mixture_estimator{}(observed, selection);
            }
        }
    }
    return timings;
}

/// The search problem of subtask `position`, with domains restricted by options.min_degree
/// (or not, when `widen`), and its degree table.
template <action_identity Identity>
[[nodiscard]] std::pair<assignment_problem<interval_algebra>, degree_table<interval_algebra>>
subtask_search_problem(const task_model<Identity>& model, std::size_t position, const pipeline_options& options,
                       bool widen) {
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

/// The best options.assignments assignments of subtask `position` under options.score.
template <action_identity Identity>
[[nodiscard]] ranked_subtask rank_subtask(const task_model<Identity>& model, std::size_t position,
                                                 const pipeline_options& options = {}) {
    detail::check_pipeline_options(options);
    ranked_subtask ranked;
    for (const bool widen : {false, true}) {
        const auto [problem, degrees] = subtask_search_problem(model, position, options, widen);
        best_assignments_result<interval_algebra> best =
            options.score == assignment_score::paper
                ? best_assignments(problem, paper_scorer<interval_algebra>(degrees), options.assignments, options.search)
                : best_assignments(problem, degree_sum_scorer<interval_algebra>(degrees), options.assignments,
                                   options.search);
        ranked.assignments = std::move(best.assignments);
        ranked.report = best.report;
        ranked.widened = widen;
        if (!ranked.assignments.empty() || options.min_degree == 0.0) {
            break;
        }
    }
    if (ranked.assignments.empty()) {
        const bool budget = ranked.report.stop == search_stop::time_limit || ranked.report.stop == search_stop::node_limit;
        throw error(detail::subtask_name(model, position) + ": no consistent assignment found (" +
                    std::string(to_string(ranked.report.stop)) + " after " +
                    std::to_string(ranked.report.nodes) + " nodes)" +
                    (budget ? "; the search stopped before finding one: raise pipeline_options.search's limits "
                              "(tempo --time-limit)"
                            : ""));
    }
    return ranked;
}

namespace detail {

/// The paper's targets (timing_objective::pair_models). Pair and duration models mix every
/// task mode; the plan realises one. Each target comes from the mixture re-weighted to the
/// demonstrations of that mode (those agreeing best with the assignment), so that the targets
/// of different pairs describe the same way of doing the task and do not pull the plan
/// between modes.
template <action_identity Identity>
void add_pair_model_targets(const task_model<Identity>& model, const subtask& part,
                                   const constraint_network<interval_algebra>& relations,
                                   const planning_timings& timings, const pipeline_options& options,
                                   parametrization_targets& targets) {
    const std::size_t n = part.actions.size();
    const pair_index& global = model.statistics.pairs.pairs();
    const pair_index local(n);
    const parametrization_options& shape = options.parametrization;
    const occurrence_table& occurrences = model.statistics.actions.occurrences();
    const std::vector<std::size_t> agreeing =
        agreeing_demonstrations(occurrences, part.actions, relations, timings.demonstrations,
                                model.statistics.pairs.tolerance(), options.mode_slack);
    targets.pair_timings.resize(local.size());
    targets.durations.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
        if (const auto& duration = timings.durations[part.actions[a]]) {
            Eigen::Matrix<double, 1, Eigen::Dynamic> lengths(1, Eigen::Index(agreeing.size()));
            Eigen::Index count = 0;
            for (const std::size_t d : agreeing) {
                if (const auto& seen = occurrences(d, part.actions[a])) {
                    lengths(0, count++) = seen->time.length();
                }
            }
            const Eigen::Matrix<double, 1, Eigen::Dynamic> present = lengths.leftCols(count);
            targets.durations[a] =
                most_likely_duration(conditioned_on<1>(*duration, present), shape.min_length, options.most_likely);
        }
    }
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            const auto& mixture = timings.pairs[global(part.actions[a], part.actions[b])];
            if (!mixture) {
                continue;
            }
            const region where = region_of(relations(a, b).front(), shape.margin, shape.min_length);
            Eigen::Matrix3Xd samples(3, Eigen::Index(agreeing.size()));
            Eigen::Index count = 0;
            for (const std::size_t d : agreeing) {
                const auto& first = occurrences(d, part.actions[a]);
                const auto& second = occurrences(d, part.actions[b]);
                if (first && second) {
                    samples.col(count++) = to_timing3(first->time, second->time);
                }
            }
            const Eigen::Matrix3Xd present = samples.leftCols(count);
            const auto best = most_likely_in(conditioned_on<3>(*mixture, present), where, options.most_likely);
            if (best.found()) {
                targets.pair_timings[local(a, b)] = best.point;
            }
        }
    }
}

/// Weiszfeld's floor: a demonstration the plan (nearly) passes through would get an unbounded
/// weight; 50 ms is below the spread of any human timing and keeps the QP well scaled.
inline constexpr double consensus_distance_floor = 0.05;

} // namespace detail

/// Plans subtask `position` with the assignment `relations` (local indices): the timing
/// targets of options.objective, then the QP.
template <action_identity Identity>
[[nodiscard]] subtask_plan plan_subtask(const task_model<Identity>& model, std::size_t position,
                                               const constraint_network<interval_algebra>& relations,
                                               const planning_timings& timings,
                                               const pipeline_options& options = {}) {
    const subtask& part = model.subtasks.subtasks.at(position);
    const std::size_t n = part.actions.size();
    if (relations.size() != n) {
        throw input_error(detail::subtask_name(model, position) + ": the assignment has " +
                          std::to_string(relations.size()) + " actions, the subtask " + std::to_string(n));
    }
    const parametrization_options& shape = options.parametrization;
    parametrization_targets targets;
    for (std::size_t a = 0; a < n; ++a) {
        const auto& entry = model.statistics.actions[part.actions[a]];
        targets.hands.push_back(entry.performer);
        targets.labels.push_back(entry.label());
    }
    const occurrence_table& occurrences = model.statistics.actions.occurrences();
    for (const std::size_t d : timings.demonstrations) {
        if (d >= occurrences.demonstrations()) {
            throw input_error(detail::subtask_name(model, position) + ": planning_timings names demonstration " +
                              std::to_string(d) + ", out of range (" +
                              std::to_string(occurrences.demonstrations()) + " demonstrations)");
        }
    }
    if (options.objective == timing_objective::pair_models) {
        if (timings.pairs.size() != model.statistics.pairs.pairs().size() ||
            timings.durations.size() != model.actions()) {
            throw input_error(detail::subtask_name(model, position) + ": the pair_models objective needs timing "
                              "models for all " + std::to_string(model.statistics.pairs.pairs().size()) +
                              " pairs and " + std::to_string(model.actions()) + " actions; planning_timings has " +
                              std::to_string(timings.pairs.size()) + " and " +
                              std::to_string(timings.durations.size()) + " (see fit_timings and timings_of)");
        }
        detail::add_pair_model_targets(model, part, relations, timings, options, targets);
    } else {
        for (const std::size_t d : timings.demonstrations) {
            demonstration_target shown;
            for (const std::size_t action : part.actions) {
                const auto& seen = occurrences(d, action);
                shown.times.push_back(seen ? std::optional<interval>(seen->time) : std::nullopt);
            }
            targets.demonstrations.push_back(std::move(shown));
        }
    }
    const auto failed = [&](const parametrization_result& result) {
        return error(detail::subtask_name(model, position) + ": the plan parametrization failed (" +
                     std::string(to_string(result.status)) + "): " + result.diagnosis);
    };
    subtask_plan planned;
    planned.relations = relations;
    planned.parametrization = parametrize(relations, targets, shape);
    if (!planned.parametrization.ok()) {
        throw failed(planned.parametrization);
    }
    const std::size_t rounds = options.objective == timing_objective::consensus ? options.consensus_rounds : 0;
    for (std::size_t round = 0; round < rounds; ++round) {
        bool changed = false;
        const timeline current(planned.parametrization.times.begin(), planned.parametrization.times.end());
        for (demonstration_target& shown : targets.demonstrations) {
            const double distance = detail::distance_unchecked(current, shown.times).distance;
            const double weight =
                std::isnan(distance) ? 0.0 : 1.0 / std::max(distance, detail::consensus_distance_floor);
            changed = changed || std::abs(weight - shown.weight) > 1e-3 * shown.weight;
            shown.weight = weight;
        }
        if (!changed) {
            break;
        }
        planned.parametrization = parametrize(relations, targets, shape);
        if (!planned.parametrization.ok()) {
            throw failed(planned.parametrization);
        }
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
[[nodiscard]] plan assemble_plan(const task_model<Identity>& model, const std::vector<subtask_plan>& subtasks,
                                        const std::vector<double>& scores, const pipeline_options& options = {}) {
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
            result.actions[members[a]] = {members[a], entry.label(), entry.what, entry.performer, position,
                                          {clock + local.start, clock + local.end}};
            end = std::max(end, clock + local.end);
            for (std::size_t b = a + 1; b < members.size(); ++b) {
                result.relations.set(members[a], members[b], allen::relation_set{subtasks[position].relations(a, b).front()});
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
    result.result = assemble_plan(result.model, result.subtasks, scores, options);
    return result;
}

} // namespace tempo
