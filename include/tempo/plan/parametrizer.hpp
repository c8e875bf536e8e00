// The plan parametrizer: the times of a complete assignment's endpoints that stay closest to
// the learned timings, as one strictly convex QP over the merged endpoint classes
// (DESIGN.md §4 "Plan parametrization"). Hard constraints realise the assignment (strict
// orders with a margin, minimum lengths, a fixed shift); soft terms pull every targeted pair
// towards its most likely timing in T³, every targeted action towards its most likely
// duration, and the plan towards every given demonstration (its plan distance of DESIGN.md
// §3, squared and weighted). Bad input raises input_error; a solve that fails is a status
// with a diagnosis, never an exception and never a success.
//
// Why the QP has the rows it has:
//  - Equal endpoints share one unknown, so equalities of the assignment hold exactly and cost
//    no constraint rows.
//  - The classes of an atomic network are totally ordered (symbolic_planner.hpp), so the
//    strict orders needed are the chain of consecutive classes: x_p + δ ≤ x_q for each edge
//    of the transitive reduction implies every other strict order with margin at least δ.
//  - A length row x_s + min_length ≤ x_e is added unless the chain already forces it
//    (δ times the number of chain steps from the start class to the end class ≥ min_length).
//  - Two actions of one hand must be related by <, m, mi or >; then their non-overlap is
//    one of the orders above (or an equality of classes) and needs no row of its own.
//  - Every soft term is invariant under a uniform shift, so the shift is fixed by the
//    equality x_0 = 0 on the earliest class. The Hessian also gets a term ρ x_0², which is 0
//    on every feasible point (so it changes neither the optimum nor the objective) but makes
//    the Hessian positive definite in the shift direction, as the dual active-set method
//    needs.
//  - When the targets leave some relative placement free (pairs without targets, actions
//    without any), the Hessian is still singular; only then a prior
//    prior_weight Σ_c (x_c − s·layer_c)² pulls every class towards the symbolic timings
//    scaled to the targets' typical length. It is left out whenever the targets alone make
//    the QP strictly convex, so fully targeted plans are not biased by it at all.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/pair_index.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/cholesky.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/plan/symbolic_planner.hpp"
#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/kkt.hpp"
#include "tempo/qp/problem.hpp"
#include "tempo/qp/qp_concepts.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/timing_space.hpp"

namespace tempo {

struct parametrization_options {
    double margin = 0.05;              ///< δ ≥ 0, seconds: a strict order x < y becomes x + δ ≤ y
    double min_length = 0.1;           ///< > 0, seconds: every action lasts at least this long
    double timing_weight = 1.0;        ///< ≥ 0: multiplies every pair's weight
    double duration_weight = 1.0;      ///< ≥ 0: multiplies every action's duration weight
    double demonstration_weight = 1.0; ///< ≥ 0: multiplies every demonstration's weight
    /// ≥ 0, per s²: the weight of the prior towards the scaled symbolic timings, used only when
    /// the targets leave some relative placement free. 0 turns it off; such a QP is then
    /// reported not_convex.
    double prior_weight = 1e-6;
};

/// One demonstration the plan should stay close to as a whole: per action its interval, or
/// nothing where it does not perform that action. Its term is weight · d(x, D)², the
/// shift-minimised plan distance of DESIGN.md §3 over the actions it performs.
struct demonstration_target {
    std::vector<std::optional<interval>> times;
    double weight = 1.0; ///< ≥ 0
};

/// What the plan should look like, per action and per pair (pairs numbered as pair_index(n):
/// pair (i, j), i < j, holds the timing of i to j). Empty optional vectors mean "none given".
struct parametrization_targets {
    std::vector<hand> hands;         ///< per action (required)
    std::vector<std::string> labels; ///< per action, for messages; or empty
    /// τ*_ij = (|a|/√2, |b|/√2, ω) of action i to action j, per pair; or empty.
    std::vector<std::optional<timing3>> pair_timings;
    std::vector<double> pair_weights;             ///< per pair (≥ 0); empty: all 1
    std::vector<std::optional<double>> durations; ///< per action (> 0 seconds); or empty
    std::vector<double> duration_weights;         ///< per action (≥ 0); empty: all 1
    /// Whole demonstrations (each of `actions` entries); their weights are multiplied by
    /// parametrization_options::demonstration_weight.
    std::vector<demonstration_target> demonstrations;
};

/// What one row of the parametrization QP stands for.
struct parametrization_constraint {
    enum class kind : std::uint8_t {
        shift,  ///< class `first` (the earliest) at time 0
        order,  ///< class `first` at least the margin before class `second`
        length, ///< action `first` at least the minimum length long
    };
    kind what = kind::shift;
    std::size_t first = 0;
    std::size_t second = 0;
};

/// The parametrization QP over the endpoint classes: the unknown x_c is the time of class c.
/// objective(x) is the full soft objective (plus the prior when used) at a feasible x.
struct parametrization_qp {
    qp_problem<double> problem;
    endpoint_classes classes;
    std::vector<parametrization_constraint> equality_rows;   ///< one per equality row
    std::vector<parametrization_constraint> inequality_rows; ///< one per inequality row
    double objective_offset = 0.0; ///< the soft objective minus 1/2 x'Gx + g'x on feasible x
    bool prior_used = false;
    double prior_scale = 0.0; ///< seconds per layer of the prior's target
    /// False when the targets leave a relative placement free and the prior is off: G is
    /// then singular and the problem is not handed to a solver.
    bool strictly_convex = true;

    /// The action intervals that class times x give.
    [[nodiscard]] std::vector<interval> times(const Eigen::Ref<const Eigen::VectorXd>& x) const {
        std::vector<interval> result;
        result.reserve(classes.start_class.size());
        for (std::size_t a = 0; a < classes.start_class.size(); ++a) {
            result.push_back({x(static_cast<Eigen::Index>(classes.start_class[a])),
                              x(static_cast<Eigen::Index>(classes.end_class[a]))});
        }
        return result;
    }

    [[nodiscard]] double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
        const Eigen::VectorXd curvature = problem.hessian * x;
        return 0.5 * x.dot(curvature) + problem.gradient.dot(x) + objective_offset;
    }
};

/// The outcome of parametrize. Only when ok() are `times` a plan: then they realise the
/// assignment (strict orders with the margin, lengths at least the minimum) up to the
/// solver's tolerance, with the earliest endpoint at 0.
struct parametrization_result {
    qp_status status = qp_status::infeasible;
    std::vector<interval> times; ///< per action; empty when nothing was solved (not_convex)
    double objective = 0.0;      ///< parametrization_qp::objective at the returned times
    kkt_report kkt;              ///< of the solver's result; zero when nothing was solved
    bool prior_used = false;
    std::size_t solver_iterations = 0;
    std::string diagnosis; ///< on failure: what went wrong and which constraints or actions

    [[nodiscard]] bool ok() const noexcept { return status == qp_status::optimal; }
};

namespace detail {

inline constexpr std::string_view parametrization_caller = "plan parametrization";

[[nodiscard]] inline std::string action_text(const parametrization_targets& targets,
                                             std::size_t a) {
    std::string text = "action " + std::to_string(a);
    if (!targets.labels.empty()) {
        text += " (" + targets.labels[a] + ")";
    }
    return text;
}

[[noreturn]] inline void throw_parametrization_error(const std::string& message) {
    throw input_error(std::string(parametrization_caller) + ": " + message);
}

inline void check_option(double value, const char* name, bool positive) {
    if (!std::isfinite(value) || value < 0.0 || (positive && value == 0.0)) {
        throw_parametrization_error(
            std::string("options.") + name + " = " + format_number(value) +
            (positive ? " must be positive and finite" : " must be finite and non-negative"));
    }
}

template <class Entries>
void check_size(const Entries& entries, std::string_view field, std::size_t expected,
                const std::string& expected_text, bool may_be_empty) {
    if (entries.size() == expected || (may_be_empty && entries.empty())) {
        return;
    }
    throw_parametrization_error("targets." + std::string(field) + " has " +
                                std::to_string(entries.size()) + " entries, " + expected_text +
                                (may_be_empty ? " (or leave it empty)" : ""));
}

/// `field` names the weight; it is called only to write the message.
template <class Field>
void check_weight(double weight, const Field& field) {
    if (!std::isfinite(weight) || weight < 0.0) {
        throw_parametrization_error(field() + " = " + format_number(weight) +
                                    " must be finite and non-negative");
    }
}

inline void check_inputs(std::size_t actions, const parametrization_targets& targets,
                         const parametrization_options& options) {
    check_option(options.margin, "margin", false);
    check_option(options.min_length, "min_length", true);
    check_option(options.timing_weight, "timing_weight", false);
    check_option(options.duration_weight, "duration_weight", false);
    check_option(options.demonstration_weight, "demonstration_weight", false);
    check_option(options.prior_weight, "prior_weight", false);

    const std::string action_count = "the network has " + std::to_string(actions) + " actions";
    check_size(targets.hands, "hands", actions, action_count, false);
    check_size(targets.labels, "labels", actions, action_count, true);
    const pair_index pairs(actions);
    const std::string pair_count = "the network's " + std::to_string(actions) + " actions have " +
                                   std::to_string(pairs.size()) + " pairs";
    check_size(targets.pair_timings, "pair_timings", pairs.size(), pair_count, true);
    check_size(targets.pair_weights, "pair_weights", pairs.size(), pair_count, true);
    check_size(targets.durations, "durations", actions, action_count, true);
    check_size(targets.duration_weights, "duration_weights", actions, action_count, true);

    for (std::size_t a = 0; a < actions; ++a) {
        if (targets.hands[a] != hand::left && targets.hands[a] != hand::right) {
            throw_parametrization_error("targets.hands[" + std::to_string(a) + "] (" +
                                        action_text(targets, a) + ") is not a hand (value " +
                                        std::to_string(static_cast<int>(targets.hands[a])) + ")");
        }
    }
    const auto pair_text = [&](std::size_t pair) {
        const auto [i, j] = pairs.endpoints(pair);
        return "[" + std::to_string(pair) + "] (" + action_text(targets, i) + " to " +
               action_text(targets, j) + ")";
    };
    for (std::size_t pair = 0; pair < targets.pair_weights.size(); ++pair) {
        check_weight(targets.pair_weights[pair],
                     [&] { return "targets.pair_weights" + pair_text(pair); });
    }
    for (std::size_t pair = 0; pair < targets.pair_timings.size(); ++pair) {
        const std::optional<timing3>& target = targets.pair_timings[pair];
        if (target && !(target->allFinite() && (*target)(0) > 0.0 && (*target)(1) > 0.0)) {
            throw_parametrization_error(
                "targets.pair_timings" + pair_text(pair) + " = (" + format_number((*target)(0)) +
                ", " + format_number((*target)(1)) + ", " + format_number((*target)(2)) +
                ") is invalid: every entry must be finite and the lengths |a|/√2, |b|/√2 "
                "positive");
        }
    }
    for (std::size_t a = 0; a < targets.durations.size(); ++a) {
        const std::optional<double>& duration = targets.durations[a];
        if (duration && !(std::isfinite(*duration) && *duration > 0.0)) {
            throw_parametrization_error(
                "targets.durations[" + std::to_string(a) + "] (" + action_text(targets, a) +
                ") = " + format_number(*duration) + " must be positive and finite");
        }
    }
    for (std::size_t a = 0; a < targets.duration_weights.size(); ++a) {
        check_weight(targets.duration_weights[a], [&] {
            return "targets.duration_weights[" + std::to_string(a) + "] (" +
                   action_text(targets, a) + ")";
        });
    }
    for (std::size_t d = 0; d < targets.demonstrations.size(); ++d) {
        const demonstration_target& shown = targets.demonstrations[d];
        const std::string name = "demonstrations[" + std::to_string(d) + "]";
        check_size(shown.times, name + ".times", actions, action_count, false);
        check_weight(shown.weight, [&] { return "targets." + name + ".weight"; });
        for (std::size_t a = 0; a < actions; ++a) {
            if (shown.times[a] && !is_valid(*shown.times[a])) {
                throw_parametrization_error(
                    "targets." + name + ".times[" + std::to_string(a) + "] (" +
                    action_text(targets, a) + ") = [" + format_number(shown.times[a]->start) +
                    ", " + format_number(shown.times[a]->end) +
                    "] is invalid: its ends must be finite and its end after its start");
            }
        }
    }
}

inline void check_hands(const constraint_network<interval_algebra>& relations,
                        const parametrization_targets& targets) {
    constexpr allen::relation_set apart{allen::relation::before, allen::relation::meets,
                                        allen::relation::met_by, allen::relation::after};
    for (std::size_t i = 0; i < relations.size(); ++i) {
        for (std::size_t j = i + 1; j < relations.size(); ++j) {
            const allen::relation r = relations(i, j).front();
            if (targets.hands[i] == targets.hands[j] && !apart.contains(r)) {
                throw_parametrization_error(
                    action_text(targets, i) + " and " + action_text(targets, j) + " are both " +
                    std::string(to_string(targets.hands[i])) + "-hand actions but " +
                    std::to_string(i) + " " + std::string(allen::short_name(r)) + " " +
                    std::to_string(j) +
                    " makes them overlap; one hand's actions must be related "
                    "by <, m, mi or >");
            }
        }
    }
}

/// A linear function of the class times with at most four terms (merged endpoints may repeat
/// a class; the outer product below sums such repeats correctly).
struct linear_form {
    std::array<std::pair<std::size_t, double>, 4> terms{};
    std::size_t size = 0;
    void add(std::size_t variable, double coefficient) { terms[size++] = {variable, coefficient}; }
};

/// Adds weight (f(x) − target)² to 1/2 x'Gx + g'x + offset.
inline void add_square(qp_problem<double>& problem, double& offset, const linear_form& form,
                       double target, double weight) {
    for (std::size_t k = 0; k < form.size; ++k) {
        const auto [row, coefficient] = form.terms[k];
        for (std::size_t l = 0; l < form.size; ++l) {
            const auto [column, other] = form.terms[l];
            problem.hessian(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(column)) +=
                2.0 * weight * coefficient * other;
        }
        problem.gradient(static_cast<Eigen::Index>(row)) -= 2.0 * weight * coefficient * target;
    }
    offset += weight * target * target;
}

/// Whether G is positive definite with every Cholesky pivot above 1e-10 of its diagonal entry,
/// far above the dual active-set solver's own threshold, so a G that passes here is one it
/// accepts, and a G that fails is singular for practical purposes.
[[nodiscard]] inline bool clearly_positive_definite(Eigen::MatrixXd factor) {
    return cholesky_in_place(factor, 1e-10).succeeded();
}

/// The number of chain steps on the longest path of reduced strict orders from class `from`
/// to class `to` (0 when there is none). Classes are numbered topologically and the edges
/// are sorted, so one pass in edge order relaxes each class after all its predecessors.
[[nodiscard]] inline std::size_t longest_steps(const endpoint_classes& classes, std::size_t from,
                                               std::size_t to) {
    constexpr std::size_t unreached = static_cast<std::size_t>(-1);
    std::vector<std::size_t> steps(classes.count, unreached);
    steps[from] = 0;
    for (const auto& [earlier, later] : classes.strict_order) {
        if (earlier >= from && later <= to && steps[earlier] != unreached &&
            (steps[later] == unreached || steps[later] < steps[earlier] + 1)) {
            steps[later] = steps[earlier] + 1;
        }
    }
    return steps[to] == unreached ? 0 : steps[to];
}

[[nodiscard]] inline std::string class_text(const endpoint_classes& classes,
                                            const parametrization_targets& targets, std::size_t c) {
    std::string text;
    for (std::size_t a = 0; a < classes.start_class.size(); ++a) {
        for (const bool is_end : {false, true}) {
            if ((is_end ? classes.end_class[a] : classes.start_class[a]) == c) {
                text += (text.empty() ? "" : " = ") + std::string(is_end ? "end" : "start") +
                        " of " + action_text(targets, a);
            }
        }
    }
    return text;
}

[[nodiscard]] inline std::string constraint_text(const parametrization_qp& qp,
                                                 const parametrization_targets& targets,
                                                 const parametrization_options& options,
                                                 const parametrization_constraint& row) {
    switch (row.what) {
    case parametrization_constraint::kind::shift:
        return "shift: " + class_text(qp.classes, targets, row.first) + " at time 0";
    case parametrization_constraint::kind::order:
        return "order: " + class_text(qp.classes, targets, row.first) + " at least " +
               format_number(options.margin) + " s before " +
               class_text(qp.classes, targets, row.second);
    case parametrization_constraint::kind::length:
        return "length: " + action_text(targets, row.first) + " at least " +
               format_number(options.min_length) + " s long";
    }
    return "unknown constraint";
}

/// Which actions the targets leave free: those with no target at all, and the groups that
/// no pair target links.
[[nodiscard]] inline std::string unpinned_text(const parametrization_targets& targets,
                                               const parametrization_options& options) {
    const std::size_t actions = targets.hands.size();
    const pair_index pairs(actions);
    endpoint_union_find groups(actions);
    std::vector<unsigned char> targeted(actions, 0);
    for (std::size_t pair = 0; pair < targets.pair_timings.size(); ++pair) {
        const double weight = options.timing_weight *
                              (targets.pair_weights.empty() ? 1.0 : targets.pair_weights[pair]);
        if (targets.pair_timings[pair] && weight > 0.0) {
            const auto [i, j] = pairs.endpoints(pair);
            groups.join(i, j);
            targeted[i] = targeted[j] = 1;
        }
    }
    for (std::size_t a = 0; a < targets.durations.size(); ++a) {
        const double weight =
            options.duration_weight *
            (targets.duration_weights.empty() ? 1.0 : targets.duration_weights[a]);
        if (targets.durations[a] && weight > 0.0) {
            targeted[a] = 1;
        }
    }
    for (const demonstration_target& shown : targets.demonstrations) {
        if (options.demonstration_weight * shown.weight == 0.0) {
            continue;
        }
        std::optional<std::size_t> first;
        for (std::size_t a = 0; a < actions; ++a) {
            if (shown.times[a]) {
                targeted[a] = 1;
                if (first) {
                    groups.join(*first, a);
                } else {
                    first = a;
                }
            }
        }
    }
    std::string text;
    for (std::size_t a = 0; a < actions; ++a) {
        if (targeted[a] == 0) {
            text += (text.empty() ? "" : ", ") + action_text(targets, a);
        }
    }
    if (!text.empty()) {
        text = "no target (of positive weight) involves " + text;
    }
    std::vector<std::vector<std::size_t>> members(actions);
    for (std::size_t a = 0; a < actions; ++a) {
        members[groups.root(a)].push_back(a);
    }
    std::string group_list;
    std::size_t group_count = 0;
    for (const std::vector<std::size_t>& group : members) {
        if (group.empty()) {
            continue;
        }
        ++group_count;
        group_list += group_list.empty() ? "{" : ", {";
        for (std::size_t at = 0; at < group.size(); ++at) {
            group_list += (at == 0 ? "" : ", ") + std::to_string(group[at]);
        }
        group_list += "}";
    }
    if (group_count > 1) {
        text += (text.empty() ? "" : "; ") +
                std::string("pair targets link the actions only within the groups ") + group_list;
    }
    return text.empty() ? "the targets do not fix every endpoint relative to the others" : text;
}

/// The lengths the targets state (of pairs' actions, durations and demonstrations' actions),
/// summed: their mean scales the prior when the soft terms leave the plan free.
struct target_length_tally {
    double sum = 0.0;
    std::size_t count = 0;

    [[nodiscard]] double mean() const noexcept {
        return count == 0 ? 1.0 : sum / static_cast<double>(count);
    }
};

/// The pair-timing terms: each targeted τ³ = (|a|/√2, |b|/√2, ω) as three squares.
inline void add_pair_timing_terms(parametrization_qp& qp, const parametrization_targets& targets,
                                  const parametrization_options& options, std::size_t actions,
                                  target_length_tally& lengths) {
    constexpr double sqrt_half = std::numbers::sqrt2 / 2.0;
    const endpoint_classes& classes = qp.classes;
    const pair_index pairs(actions);
    for (std::size_t pair = 0; pair < targets.pair_timings.size(); ++pair) {
        const std::optional<timing3>& target = targets.pair_timings[pair];
        if (!target) {
            continue;
        }
        lengths.sum += std::numbers::sqrt2 * ((*target)(0) + (*target)(1));
        lengths.count += 2;
        const double weight = options.timing_weight *
                              (targets.pair_weights.empty() ? 1.0 : targets.pair_weights[pair]);
        if (weight == 0.0) {
            continue;
        }
        const auto [i, j] = pairs.endpoints(pair);
        linear_form first_length;
        first_length.add(classes.end_class[i], sqrt_half);
        first_length.add(classes.start_class[i], -sqrt_half);
        linear_form second_length;
        second_length.add(classes.end_class[j], sqrt_half);
        second_length.add(classes.start_class[j], -sqrt_half);
        linear_form offset;
        offset.add(classes.start_class[j], 0.5);
        offset.add(classes.end_class[j], 0.5);
        offset.add(classes.start_class[i], -0.5);
        offset.add(classes.end_class[i], -0.5);
        add_square(qp.problem, qp.objective_offset, first_length, (*target)(0), weight);
        add_square(qp.problem, qp.objective_offset, second_length, (*target)(1), weight);
        add_square(qp.problem, qp.objective_offset, offset, (*target)(2), weight);
    }
}

/// The duration terms: each targeted length as one square.
inline void add_duration_terms(parametrization_qp& qp, const parametrization_targets& targets,
                               const parametrization_options& options,
                               target_length_tally& lengths) {
    const endpoint_classes& classes = qp.classes;
    for (std::size_t a = 0; a < targets.durations.size(); ++a) {
        const std::optional<double>& duration = targets.durations[a];
        if (!duration) {
            continue;
        }
        lengths.sum += *duration;
        ++lengths.count;
        const double weight =
            options.duration_weight *
            (targets.duration_weights.empty() ? 1.0 : targets.duration_weights[a]);
        if (weight == 0.0) {
            continue;
        }
        linear_form length;
        length.add(classes.end_class[a], 1.0);
        length.add(classes.start_class[a], -1.0);
        add_square(qp.problem, qp.objective_offset, length, *duration, weight);
    }
}

/// The demonstration terms: w · min_s ‖S x − q − s·1‖² = w · ‖C (S x − q)‖², S picking the
/// endpoints D performs and C = I − 11ᵀ/m centring them: the Hessian gains 2w SᵀCS, the
/// gradient −2w SᵀCq.
inline void add_demonstration_terms(parametrization_qp& qp, const parametrization_targets& targets,
                                    const parametrization_options& options, std::size_t actions,
                                    target_length_tally& lengths) {
    const endpoint_classes& classes = qp.classes;
    qp_problem<double>& problem = qp.problem;
    std::vector<std::pair<std::size_t, double>> endpoints;
    for (const demonstration_target& shown : targets.demonstrations) {
        const double weight = options.demonstration_weight * shown.weight;
        endpoints.clear();
        for (std::size_t a = 0; a < actions; ++a) {
            if (shown.times[a]) {
                endpoints.emplace_back(classes.start_class[a], shown.times[a]->start);
                endpoints.emplace_back(classes.end_class[a], shown.times[a]->end);
                lengths.sum += shown.times[a]->length();
                ++lengths.count;
            }
        }
        if (weight == 0.0 || endpoints.empty()) {
            continue;
        }
        const double m = static_cast<double>(endpoints.size());
        double mean = 0.0;
        for (const auto& endpoint : endpoints) {
            mean += endpoint.second;
        }
        mean /= m;
        for (const auto& [row, value] : endpoints) {
            const auto r = static_cast<Eigen::Index>(row);
            for (const auto& endpoint : endpoints) {
                problem.hessian(r, static_cast<Eigen::Index>(endpoint.first)) -= 2.0 * weight / m;
            }
            problem.hessian(r, r) += 2.0 * weight;
            problem.gradient(r) -= 2.0 * weight * (value - mean);
            qp.objective_offset += weight * (value - mean) * (value - mean);
        }
    }
}

/// The shift term ρ x₀² (ρ the mean curvature of the soft terms, so that it is neither
/// negligible nor dominant) and, when the soft terms still leave a placement free, the prior
/// that pulls every class towards its layer times a scale large enough that the prior's target
/// itself meets every hard constraint (or, with the prior off, the mark that the problem is not
/// strictly convex).
inline void add_shift_and_prior(parametrization_qp& qp, const parametrization_options& options,
                                std::size_t actions, const target_length_tally& lengths) {
    const endpoint_classes& classes = qp.classes;
    qp_problem<double>& problem = qp.problem;
    const auto count = static_cast<Eigen::Index>(classes.count);
    double shift_curvature = count == 0 ? 1.0 : problem.hessian.diagonal().mean();
    if (!(shift_curvature > 0.0)) {
        shift_curvature = 1.0;
    }
    if (count > 0) {
        problem.hessian(0, 0) += shift_curvature;
    }
    if (clearly_positive_definite(problem.hessian)) {
        return;
    }
    if (!(options.prior_weight > 0.0)) {
        qp.strictly_convex = false;
        return;
    }
    double span_sum = 0.0;
    double smallest_span = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < actions; ++a) {
        const auto span = static_cast<double>(classes.layer[classes.end_class[a]] -
                                              classes.layer[classes.start_class[a]]);
        span_sum += span;
        smallest_span = std::min(smallest_span, span);
    }
    qp.prior_scale = std::max({lengths.mean() * static_cast<double>(actions) / span_sum,
                               options.margin, options.min_length / smallest_span});
    for (Eigen::Index c = 0; c < count; ++c) {
        const double anchor =
            qp.prior_scale * static_cast<double>(classes.layer[static_cast<std::size_t>(c)]);
        problem.hessian(c, c) += 2.0 * options.prior_weight;
        problem.gradient(c) -= 2.0 * options.prior_weight * anchor;
        qp.objective_offset += options.prior_weight * anchor * anchor;
    }
    qp.prior_used = true;
}

/// The hard rows: the first class at 0, every strict order of the endpoint order by the
/// margin, and every action's minimum length where the margins along its longest chain of
/// orders do not already give it.
inline void add_hard_constraints(parametrization_qp& qp, const parametrization_options& options,
                                 std::size_t actions) {
    const endpoint_classes& classes = qp.classes;
    qp_problem<double>& problem = qp.problem;
    const auto count = static_cast<Eigen::Index>(classes.count);
    if (count > 0) {
        problem.equality_matrix = Eigen::MatrixXd::Zero(1, count);
        problem.equality_matrix(0, 0) = 1.0;
        problem.equality_rhs = Eigen::VectorXd::Zero(1);
        qp.equality_rows.push_back({parametrization_constraint::kind::shift, 0, 0});
    }
    for (const auto& [earlier, later] : classes.strict_order) {
        qp.inequality_rows.push_back({parametrization_constraint::kind::order, earlier, later});
    }
    for (std::size_t a = 0; a < actions; ++a) {
        const std::size_t steps =
            longest_steps(classes, classes.start_class[a], classes.end_class[a]);
        if (static_cast<double>(steps) * options.margin < options.min_length) {
            qp.inequality_rows.push_back({parametrization_constraint::kind::length, a, 0});
        }
    }
    const auto rows = static_cast<Eigen::Index>(qp.inequality_rows.size());
    problem.inequality_matrix = Eigen::MatrixXd::Zero(rows, count);
    problem.inequality_rhs = Eigen::VectorXd::Zero(rows);
    for (Eigen::Index row = 0; row < rows; ++row) {
        const parametrization_constraint& constraint =
            qp.inequality_rows[static_cast<std::size_t>(row)];
        const bool is_order = constraint.what == parametrization_constraint::kind::order;
        const auto earlier = static_cast<Eigen::Index>(
            is_order ? constraint.first : classes.start_class[constraint.first]);
        const auto later = static_cast<Eigen::Index>(
            is_order ? constraint.second : classes.end_class[constraint.first]);
        problem.inequality_matrix(row, earlier) = 1.0;
        problem.inequality_matrix(row, later) = -1.0;
        problem.inequality_rhs(row) = is_order ? -options.margin : -options.min_length;
    }
}

} // namespace detail

/// The parametrization QP of a complete assignment (see the top of this header for its rows
/// and terms). Raises input_error naming the field and index for malformed targets or options,
/// the pair for a non-atomic or contradictory network, and the actions for two actions of one
/// hand that overlap.
[[nodiscard]] inline parametrization_qp build_parametrization_qp(
    const constraint_network<interval_algebra>& relations, const parametrization_targets& targets,
    const parametrization_options& options = {}) {
    const std::size_t actions = relations.size();
    detail::check_inputs(actions, targets, options);
    parametrization_qp qp;
    qp.classes = order_endpoint_classes(relations, detail::parametrization_caller);
    detail::check_hands(relations, targets);
    const auto count = static_cast<Eigen::Index>(qp.classes.count);
    qp.problem.hessian = Eigen::MatrixXd::Zero(count, count);
    qp.problem.gradient = Eigen::VectorXd::Zero(count);

    detail::target_length_tally lengths;
    detail::add_pair_timing_terms(qp, targets, options, actions, lengths);
    detail::add_duration_terms(qp, targets, options, lengths);
    detail::add_demonstration_terms(qp, targets, options, actions, lengths);
    detail::add_shift_and_prior(qp, options, actions, lengths);
    detail::add_hard_constraints(qp, options, actions);
    return qp;
}

/// Parametrizes a complete assignment: builds its QP (build_parametrization_qp, which raises
/// input_error for bad input) and solves it with `solver` (an lvalue is used in place, so its
/// workspace is reused; by default a fresh dual_active_set_solver). A failed solve is a
/// status with a diagnosis naming the constraints or actions involved.
template <class Solver = dual_active_set_solver<double>>
    requires qp_solver<std::remove_cvref_t<Solver>>
[[nodiscard]] parametrization_result parametrize(
    const constraint_network<interval_algebra>& relations, const parametrization_targets& targets,
    const parametrization_options& options = {}, Solver&& solver = Solver{}) {
    const parametrization_qp qp = build_parametrization_qp(relations, targets, options);
    parametrization_result result;
    result.prior_used = qp.prior_used;
    if (!qp.strictly_convex) {
        result.status = qp_status::not_convex;
        result.diagnosis =
            "the QP is not strictly convex: " + detail::unpinned_text(targets, options) +
            "; give those targets, or a positive options.prior_weight";
        return result;
    }
    const qp_result<double> solved = solver.solve(qp.problem);
    result.status = solved.status;
    result.solver_iterations = solved.iterations;
    // First, because it checks that the result's sizes match the problem.
    result.kkt = kkt_residuals(qp.problem, solved);
    result.times = qp.times(solved.x);
    result.objective = qp.objective(solved.x);
    if (result.ok()) {
        return result;
    }

    std::ostringstream diagnosis;
    diagnosis << "the QP solver stopped with status " << solved.status << " after "
              << solved.iterations << " active-set changes";
    if (solved.status == qp_status::not_convex) {
        diagnosis << " (" << detail::unpinned_text(targets, options) << ")";
    }
    std::string active;
    for (std::size_t row = 0; row < qp.equality_rows.size(); ++row) {
        active += "\n  " + detail::constraint_text(qp, targets, options, qp.equality_rows[row]);
    }
    for (const Eigen::Index row : solved.active_set) {
        active +=
            "\n  " + detail::constraint_text(qp, targets, options,
                                             qp.inequality_rows[static_cast<std::size_t>(row)]);
    }
    diagnosis << "; constraints active at the returned point:"
              << (active.empty() ? " none" : active);
    std::string violated;
    if (qp.problem.inequality_rhs.size() > 0) {
        const Eigen::VectorXd residual =
            qp.problem.inequality_matrix * solved.x - qp.problem.inequality_rhs;
        for (Eigen::Index row = 0; row < residual.size(); ++row) {
            if (!(residual(row) <= 1e-9 * (1.0 + std::abs(qp.problem.inequality_rhs(row))))) {
                violated +=
                    "\n  " +
                    detail::constraint_text(qp, targets, options,
                                            qp.inequality_rows[static_cast<std::size_t>(row)]) +
                    " (violated by " + format_number(residual(row)) + " s)";
            }
        }
    }
    diagnosis << "; constraints violated there:" << (violated.empty() ? " none" : violated);
    result.diagnosis = diagnosis.str();
    return result;
}

} // namespace tempo
