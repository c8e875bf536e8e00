// The learning stage (DESIGN.md §4): learn() identifies the kept actions, collects the pair
// statistics, assesses every pair's relations both ways (fuzzy degrees and crisp shares) and
// fits the timing models, and bundles the results in task_statistics. learning_options holds
// every knob with DESIGN's defaults; the settings of each part are derived from it in one
// place (fuzzy_options, timing_options). Same input and seed, same result.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string>

#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/pair_statistics.hpp"
#include "tempo/task/relation_assessment.hpp"
#include "tempo/task/timing_models.hpp"

namespace tempo {

/// Every knob of learn(), with the defaults of DESIGN.md.
struct learning_options {
    /// An action is kept when at least this share of the demonstrations contain it; in (0, 1].
    double kept_share = default_kept_share;
    /// Whether of two kept actions that no demonstration performs together only the better
    /// supported one stays (see action_set).
    tempo::alternatives alternatives = tempo::alternatives::keep_better_supported;
    /// Seconds within which two endpoints count as equal (crisp relations, fuzzy "=").
    double tolerance = default_tolerance;
    /// K_max of every mixture: keypoint differences, timings and durations.
    std::size_t max_components = 3;
    /// Added to every keypoint-difference variance (s²); see relation_assessment.hpp.
    double variance_floor = default_variance_floor;
    /// Added to the covariance diagonal of timing and duration models (s²).
    double timing_regularization = 1e-4;
    /// k-means++ initialisations of every EM fit, per K. Two, not more: a task has thousands of
    /// small fits, each restart costs time, and the BIC choice of K hardly moves beyond two
    /// (the README's learning section has the measurements).
    std::size_t restarts = 2;
    /// EM's stopping gain per sample of every fit; see default_em_convergence.
    double convergence = default_em_convergence;
    std::uint64_t seed = 0;
};

/// Raises input_error naming the field ("learning_options.kept_share = 1.5 ...") for every
/// option out of its range.
inline void validate(const learning_options& options) {
    const std::string prefix = "learning_options.";
    detail::check_kept_share(options.kept_share, prefix + "kept_share");
    detail::check_tolerance(options.tolerance, prefix + "tolerance");
    if (options.max_components == 0) {
        throw input_error(prefix + "max_components = 0 is invalid: at least one component is "
                                   "needed");
    }
    if (options.restarts == 0) {
        throw input_error(prefix + "restarts = 0 is invalid: at least one initialisation is "
                                   "needed");
    }
    if (!(options.variance_floor > 0.0) || !std::isfinite(options.variance_floor)) {
        throw input_error(prefix + "variance_floor = " + format_number(options.variance_floor) +
                          " is invalid: it must be finite and positive (s²)");
    }
    if (!(options.timing_regularization > 0.0) || !std::isfinite(options.timing_regularization)) {
        throw input_error(
            prefix + "timing_regularization = " + format_number(options.timing_regularization) +
            " is invalid: it must be finite and positive (s²)");
    }
    detail::check_convergence(options.convergence, prefix + "convergence");
}

/// The settings of the fuzzy relation assessment within `options`.
[[nodiscard]] inline fuzzy_assessment_options fuzzy_options(const learning_options& options) {
    return {.max_components = options.max_components,
            .variance_floor = options.variance_floor,
            .restarts = options.restarts,
            .convergence = options.convergence,
            .seed = options.seed};
}

/// The settings of the timing and duration models within `options`.
[[nodiscard]] inline timing_model_options timing_options(const learning_options& options) {
    return {.max_components = options.max_components,
            .regularization = options.timing_regularization,
            .restarts = options.restarts,
            .convergence = options.convergence,
            .seed = options.seed};
}

/// Which degrees the search ranks assignments by, from the two assessments learn() makes of
/// every pair (DESIGN.md §4): the fuzzy degrees of the keypoint mixtures and the crisp shares
/// of the demonstrations. A policy, so that a caller can rank by either or by a blend of both.
template <class Assessor>
concept relation_assessor =
    std::copy_constructible<Assessor> &&
    requires(const Assessor& assessor, const fuzzy_relation_assessment& fuzzy,
             const degree_table<interval_algebra>& crisp) {
        { assessor.degrees(fuzzy, crisp) } -> std::convertible_to<degree_table<interval_algebra>>;
    };

/// The paper's: the fuzzy degrees.
struct fuzzy_assessor {
    [[nodiscard]] const degree_table<interval_algebra>& degrees(
        const fuzzy_relation_assessment& fuzzy,
        const degree_table<interval_algebra>&) const noexcept {
        return fuzzy.degrees;
    }
};

/// The share of the demonstrations in which each relation holds exactly.
struct crisp_share_assessor {
    [[nodiscard]] const degree_table<interval_algebra>& degrees(
        const fuzzy_relation_assessment&,
        const degree_table<interval_algebra>& crisp) const noexcept {
        return crisp;
    }
};

/// The fuzzy degrees of the relations some demonstration shows (crisp share above 0), and 0
/// for the others. The marginal keypoint mixtures do not see how the four keypoint
/// differences co-vary: when the demonstrations split between two orders, relations that mix
/// both get a fuzzy degree although no demonstration performs them (on all 60 takes of KIT
/// task 5, "hold bowl o pour bottle" had 0.42 while its 25 takes with both actions showed <,
/// di, oi, > and si). Gating by the crisp share keeps the fuzzy grading among the relations
/// people show.
struct shown_fuzzy_assessor {
    [[nodiscard]] degree_table<interval_algebra> degrees(
        const fuzzy_relation_assessment& fuzzy, const degree_table<interval_algebra>& crisp) const {
        degree_table<interval_algebra> gated = fuzzy.degrees;
        for (std::size_t i = 0; i < gated.variables(); ++i) {
            for (std::size_t j = i + 1; j < gated.variables(); ++j) {
                for (const allen::relation r : allen::all_relations) {
                    if (crisp(i, j, r) == 0.0) {
                        gated.set(i, j, r, 0.0);
                    }
                }
            }
        }
        return gated;
    }
};

/// The policies of learn(), as types: how actions are identified across demonstrations, how
/// the search's degrees are assessed, and the t-norm that combines the keypoints' sign degrees
/// into relation degrees.
template <action_identity Identity = per_hand_identity, relation_assessor Assessor = fuzzy_assessor,
          t_norm Norm = minimum_t_norm>
struct learning_policies {
    Identity identity{};
    Assessor assessor{};
    Norm norm{};
};

/// Everything learned from a task's demonstrations. Indices of actions are those of
/// `actions`; pairs never observed together (pairs.unobserved()) have all degrees 0 and no
/// timing model.
template <action_identity Identity = per_hand_identity>
struct task_statistics {
    learning_options options;
    action_set<Identity> actions;
    pair_statistics pairs;
    fuzzy_relation_assessment fuzzy;
    degree_table<interval_algebra> crisp;
    /// What the relation assessor made of the two: the degrees the search ranks by.
    degree_table<interval_algebra> assessed;
    timing_models timings;

    [[nodiscard]] const degree_table<interval_algebra>& degrees() const noexcept {
        return assessed;
    }
};

/// Learns a task: validates the options and the demonstrations (validate), identifies
/// the actions with the identity policy, collects the pair statistics, assesses the relations
/// both ways (the fuzzy one with the policies' t-norm), lets the assessor choose the search's
/// degrees, and fits the timing models. Same input and seed, same result.
template <action_identity Identity = per_hand_identity, relation_assessor Assessor = fuzzy_assessor,
          t_norm Norm = minimum_t_norm>
[[nodiscard]] task_statistics<Identity> learn(
    const task_demonstrations& task, const learning_options& options = {},
    const learning_policies<Identity, Assessor, Norm>& policies = {}) {
    validate(options);
    task_statistics<Identity> learned;
    learned.options = options;
    learned.actions =
        action_set<Identity>(task, options.kept_share, policies.identity, options.alternatives);
    learned.pairs = pair_statistics(learned.actions.occurrences(), options.tolerance);
    learned.fuzzy = assess_relations_fuzzy(learned.pairs, fuzzy_options(options), policies.norm);
    learned.crisp = assess_relations_crisp(learned.pairs);
    learned.assessed = policies.assessor.degrees(learned.fuzzy, learned.crisp);
    learned.timings =
        fit_timing_models(learned.actions.occurrences(), learned.pairs, timing_options(options));
    return learned;
}

} // namespace tempo
