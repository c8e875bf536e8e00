// The subsymbolic half of learning (DESIGN.md §4 "Timing models"): for every pair of kept
// actions observed together a full-covariance 3-D Gaussian mixture over its timings τ³, and
// for every kept action a 1-D mixture over its lengths. Also learn(), which runs the whole
// learning stage (identity, pair statistics, both relation assessments, timing models) and
// bundles its results in task_statistics. Fitting is seeded per pair and per action, so the
// result never depends on the order of the fits; a pair with one sample or identical samples
// gets a regularised single Gaussian, never an error.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/random.hpp"
#include "tempo/search/assignment_problem.hpp"
#include "tempo/search/pair_index.hpp"
#include "tempo/stats/em.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/pair_statistics.hpp"
#include "tempo/task/relation_assessment.hpp"

namespace tempo {

/// The timing model of one pair (first < second): a mixture over τ³ of (first, second).
struct pair_timing_model {
    std::size_t first = 0;
    std::size_t second = 0;
    gaussian_mixture<3> mixture;
};

/// The timing models of a task's kept actions: one per observed pair, one duration model per
/// action.
class timing_models {
public:
    timing_models() = default;

    /// Raises input_error when a pair is not first < second < actions, when a pair repeats, or
    /// when there is not exactly one duration model per action.
    timing_models(std::size_t actions, std::vector<pair_timing_model> pairs,
                  std::vector<gaussian_mixture<1>> durations)
        : index_(actions), position_(index_.size(), no_model), pairs_(std::move(pairs)),
          durations_(std::move(durations)) {
        if (durations_.size() != actions) {
            throw input_error("timing_models: " + std::to_string(durations_.size()) +
                              " duration models for " + std::to_string(actions) +
                              " actions (one per action is needed)");
        }
        for (std::size_t at = 0; at < pairs_.size(); ++at) {
            const pair_timing_model& model = pairs_[at];
            if (!(model.first < model.second && model.second < actions)) {
                throw input_error("timing_models: pair model " + std::to_string(at) +
                                  " is for actions (" + std::to_string(model.first) + ", " +
                                  std::to_string(model.second) +
                                  "), which is not a pair first < second < " +
                                  std::to_string(actions));
            }
            std::size_t& position = position_[index_(model.first, model.second)];
            if (position != no_model) {
                throw input_error("timing_models: pair model " + std::to_string(at) +
                                  " repeats the pair (" + std::to_string(model.first) + ", " +
                                  std::to_string(model.second) + ") of pair model " +
                                  std::to_string(position));
            }
            position = at;
        }
    }

    [[nodiscard]] std::size_t actions() const noexcept { return durations_.size(); }
    [[nodiscard]] const std::vector<pair_timing_model>& pairs() const noexcept { return pairs_; }
    [[nodiscard]] const std::vector<gaussian_mixture<1>>& durations() const noexcept {
        return durations_;
    }

    /// The model of {i, j}, oriented from the lower to the higher index (for i > j the τ³ of
    /// (i, j) is (λ_b, λ_a, −ω) of the stored one), or nullptr when the pair has none;
    /// input_error for i = j or an index out of range.
    [[nodiscard]] const pair_timing_model* find(std::size_t i, std::size_t j) const {
        const std::size_t position = position_[index_.at(i, j)];
        return position == no_model ? nullptr : &pairs_[position];
    }

    /// The duration model of action `action`; input_error when out of range.
    [[nodiscard]] const gaussian_mixture<1>& duration(std::size_t action) const {
        if (action >= durations_.size()) {
            throw input_error("timing_models: action " + std::to_string(action) +
                              " is out of range (" + std::to_string(durations_.size()) +
                              " actions)");
        }
        return durations_[action];
    }

private:
    static constexpr std::size_t no_model = static_cast<std::size_t>(-1);

    pair_index index_;
    std::vector<std::size_t> position_;
    std::vector<pair_timing_model> pairs_;
    std::vector<gaussian_mixture<1>> durations_;
};

struct timing_model_options {
    /// K is chosen from 1..max_components by BIC.
    std::size_t max_components = 3;
    /// In s², added to every covariance diagonal in every M-step (a standard deviation floor
    /// of 10 ms): a pair seen once, or always with the same timing, gets a proper Gaussian.
    double regularization = 1e-4;
    /// k-means++ initialisations per K (em_options::restarts).
    std::size_t restarts = 2;
    /// EM's stopping gain per sample (em_options::tolerance); see default_em_convergence.
    double convergence = default_em_convergence;
    std::uint64_t seed = 0;
};

namespace detail {

inline void check_timing_options(const timing_model_options& options,
                                 const std::string& prefix) {
    if (options.max_components == 0) {
        throw input_error(prefix + "max_components = 0 is invalid: at least one component is "
                                   "needed");
    }
    if (options.restarts == 0) {
        throw input_error(prefix + "restarts = 0 is invalid: at least one initialisation is "
                                   "needed");
    }
    if (!(options.regularization > 0.0) || !std::isfinite(options.regularization)) {
        throw input_error(prefix + "regularization = " + format_number(options.regularization) +
                          " is invalid: it must be finite and positive (s²)");
    }
    check_convergence(options.convergence, prefix + "convergence");
}

inline constexpr std::uint64_t timing_seed_stream = 2;
inline constexpr std::uint64_t duration_seed_stream = 3;

} // namespace detail

/// How a timing model (3-D, samples τ³ per column) or a duration model (1-D, lengths) is
/// estimated from its samples under the EM settings of the call. A policy, so that a caller
/// can fix K or plug in another estimator without touching the learning code.
template <class Estimator>
concept mixture_estimator = requires(const Estimator& estimate, const Eigen::Matrix3Xd& timings,
                                     const Eigen::RowVectorXd& lengths,
                                     const model_selection_options& options) {
    { estimate(timings, options) } -> std::same_as<gaussian_mixture<3>>;
    { estimate(lengths, options) } -> std::same_as<gaussian_mixture<1>>;
};

/// The paper's estimator: of the EM fits with 1..max_components components, the one with
/// the lowest BIC (select_gaussian_mixture).
struct bic_mixture_estimator {
    template <int D>
    [[nodiscard]] gaussian_mixture<D> operator()(const Eigen::Matrix<double, D, Eigen::Dynamic>& samples,
                                                 const model_selection_options& options) const {
        return select_gaussian_mixture<D, double>(samples, options).best.mixture;
    }
};

/// Fits the timing model of every observed pair and the duration model of every kept action
/// (over its lengths in the demonstrations containing it; every kept action appears in at
/// least one) with `estimate`. Raises input_error naming the option for max_components = 0,
/// restarts = 0, a regularisation that is not finite and positive or a negative convergence,
/// and when `occurrences` and `statistics` disagree on the number of actions.
template <mixture_estimator Estimator = bic_mixture_estimator>
[[nodiscard]] timing_models fit_timing_models(const occurrence_table& occurrences,
                                              const pair_statistics& statistics,
                                              const timing_model_options& options = {},
                                              const Estimator& estimate = {}) {
    detail::check_timing_options(options, "fit_timing_models: timing_model_options.");
    if (occurrences.actions() != statistics.actions()) {
        throw input_error("fit_timing_models: the occurrence table has " +
                          std::to_string(occurrences.actions()) +
                          " actions but the pair statistics have " +
                          std::to_string(statistics.actions()));
    }
    model_selection_options selection;
    selection.max_components = options.max_components;
    selection.em.restarts = options.restarts;
    selection.em.regularization = options.regularization;
    selection.em.tolerance = options.convergence;

    std::vector<pair_timing_model> pairs;
    pairs.reserve(statistics.observed().size());
    for (const observed_pair& samples : statistics.observed()) {
        selection.em.seed = derived_seed(options.seed, detail::timing_seed_stream,
                                                 statistics.pairs()(samples.first, samples.second));
        pairs.push_back({samples.first, samples.second, estimate(samples.timings, selection)});
    }

    std::vector<gaussian_mixture<1>> durations;
    durations.reserve(occurrences.actions());
    Eigen::RowVectorXd lengths(Eigen::Index(occurrences.demonstrations()));
    for (std::size_t action = 0; action < occurrences.actions(); ++action) {
        Eigen::Index count = 0;
        for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
            if (const std::optional<action_occurrence>& seen = occurrences(d, action)) {
                lengths(count++) = seen->time.length();
            }
        }
        if (count == 0) {
            throw input_error("fit_timing_models: action " + std::to_string(action) +
                              " appears in no demonstration, so it has no duration model");
        }
        selection.em.seed = derived_seed(options.seed, detail::duration_seed_stream,
                                                 action);
        const Eigen::RowVectorXd observed = lengths.head(count);
        durations.push_back(estimate(observed, selection));
    }
    return timing_models(occurrences.actions(), std::move(pairs), std::move(durations));
}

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
    const fuzzy_assessment_options fuzzy{options.max_components, options.variance_floor,
                                         options.restarts, options.convergence, options.seed};
    learned.fuzzy = options.t_norm == t_norm_choice::minimum
                        ? assess_relations_fuzzy(learned.pairs, fuzzy, minimum_t_norm{})
                        : assess_relations_fuzzy(learned.pairs, fuzzy, product_t_norm{});
    learned.crisp = assess_relations_crisp(learned.pairs);
    learned.timings = fit_timing_models(
        learned.actions.occurrences(), learned.pairs,
        {options.max_components, options.timing_regularization, options.restarts,
         options.convergence, options.seed});
    return learned;
}

} // namespace tempo
