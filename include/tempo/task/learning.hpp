// The learning stage (DESIGN.md §4): learn() identifies the kept actions, collects the pair
// statistics, assesses every pair's relations both ways (fuzzy degrees and crisp shares) and
// fits the timing models, and bundles the results in task_statistics. learning_options holds
// every knob with DESIGN's defaults; the settings of each part are derived from it in one
// place (fuzzy_options, timing_options). Same input and seed, same result.
#pragma once

#include <cmath>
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

/// Which degree table task_statistics::degrees() returns.
enum class relation_assessor : std::uint8_t { fuzzy, crisp_share };

enum class t_norm_choice : std::uint8_t { minimum, product };

/// Every knob of learn(), with the defaults of DESIGN.md.
struct learning_options {
    /// An action is kept when at least this share of the demonstrations contain it; in (0, 1].
    double kept_share = default_kept_share;
    /// Seconds within which two endpoints count as equal (crisp relations, fuzzy "=").
    double tolerance = default_tolerance;
    /// K_max of every mixture: keypoint differences, timings and durations.
    std::size_t max_components = 3;
    /// Added to every keypoint-difference variance (s²); see relation_assessment.hpp.
    double variance_floor = default_variance_floor;
    /// Added to the covariance diagonal of timing and duration models (s²).
    double timing_regularization = 1e-4;
    /// k-means++ initialisations of every EM fit, per K. Two, not more: a task has thousands of
    /// small fits, restarts cost time (KIT-sized synthetic task, -O3: 115, 139, 175 ms for 1,
    /// 2, 4 restarts), and on such data the BIC choice of K moved in under 1% of the keypoint
    /// fits between one restart and two.
    std::size_t restarts = 2;
    /// EM's stopping gain per sample of every fit; see default_em_convergence.
    double convergence = default_em_convergence;
    std::uint64_t seed = 0;
    t_norm_choice t_norm = t_norm_choice::minimum;
    relation_assessor assessor = relation_assessor::fuzzy;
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
        throw input_error(prefix + "timing_regularization = " +
                          format_number(options.timing_regularization) +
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
    timing_models timings;

    /// The degree table options.assessor selects.
    [[nodiscard]] const degree_table<interval_algebra>& degrees() const noexcept {
        return options.assessor == relation_assessor::fuzzy ? fuzzy.degrees : crisp;
    }
};

/// Learns a task: validates the options and the demonstrations (validate), identifies
/// the actions with `identity`, collects the pair statistics, assesses the relations both
/// ways and fits the timing models. Same input and seed, same result.
template <action_identity Identity = per_hand_identity>
[[nodiscard]] task_statistics<Identity> learn(const task_demonstrations& task,
                                              const learning_options& options = {},
                                              const Identity& identity = {}) {
    validate(options);
    task_statistics<Identity> learned;
    learned.options = options;
    learned.actions = action_set<Identity>(task, options.kept_share, identity);
    learned.pairs = pair_statistics(learned.actions.occurrences(), options.tolerance);
    const fuzzy_assessment_options fuzzy = fuzzy_options(options);
    learned.fuzzy = options.t_norm == t_norm_choice::minimum
                        ? assess_relations_fuzzy(learned.pairs, fuzzy, minimum_t_norm{})
                        : assess_relations_fuzzy(learned.pairs, fuzzy, product_t_norm{});
    learned.crisp = assess_relations_crisp(learned.pairs);
    learned.timings =
        fit_timing_models(learned.actions.occurrences(), learned.pairs, timing_options(options));
    return learned;
}

} // namespace tempo
