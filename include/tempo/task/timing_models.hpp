// The subsymbolic half of learning (DESIGN.md §4 "Timing models"): for every pair of kept
// actions observed together a full-covariance 3-D Gaussian mixture over its timings τ³, and
// for every kept action a 1-D mixture over its lengths, from all demonstrations or from some
// (the learning curve's training sets). Fitting is seeded per pair and per action, so the
// result never depends on the order of the fits; a pair with one sample or identical samples
// gets a regularised single Gaussian, never an error.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/pair_index.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/random.hpp"
#include "tempo/stats/em.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/pair_statistics.hpp"
#include "tempo/task/relation_assessment.hpp"
#include "tempo/timing/timing_space.hpp"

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
                throw input_error(
                    "timing_models: pair model " + std::to_string(at) + " is for actions (" +
                    std::to_string(model.first) + ", " + std::to_string(model.second) +
                    "), which is not a pair first < second < " + std::to_string(actions));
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

    /// The EM settings of every fit (each fit sets its own seed).
    [[nodiscard]] model_selection_options selection() const {
        model_selection_options settings;
        settings.max_components = max_components;
        settings.em.restarts = restarts;
        settings.em.regularization = regularization;
        settings.em.tolerance = convergence;
        return settings;
    }
};

namespace detail {

inline void check_timing_options(const timing_model_options& options, const std::string& prefix) {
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
concept mixture_estimator =
    requires(const Estimator& estimate, const Eigen::Matrix3Xd& timings,
             const Eigen::RowVectorXd& lengths, const model_selection_options& options) {
        { estimate(timings, options) } -> std::same_as<gaussian_mixture<3>>;
        { estimate(lengths, options) } -> std::same_as<gaussian_mixture<1>>;
    };

/// The paper's estimator: of the EM fits with 1..max_components components, the one with
/// the lowest BIC (select_gaussian_mixture).
struct bic_mixture_estimator {
    template <int D>
    [[nodiscard]] gaussian_mixture<D> operator()(
        const Eigen::Matrix<double, D, Eigen::Dynamic>& samples,
        const model_selection_options& options) const {
        return select_gaussian_mixture<D, double>(samples, options).best.mixture;
    }
};

/// The duration model of `action` fitted with `estimate` to its lengths in the listed
/// demonstrations (in their order), or nothing when none of them performs it. The seed is
/// the action's own, so a model depends only on its samples.
template <mixture_estimator Estimator = bic_mixture_estimator>
[[nodiscard]] std::optional<gaussian_mixture<1>> fit_duration_model(
    const occurrence_table& occurrences, std::size_t action,
    std::span<const std::size_t> demonstrations, const timing_model_options& options,
    const Estimator& estimate = {}) {
    Eigen::RowVectorXd lengths(Eigen::Index(demonstrations.size()));
    Eigen::Index count = 0;
    for (const std::size_t d : demonstrations) {
        if (const std::optional<action_occurrence>& seen = occurrences(d, action)) {
            lengths(count++) = seen->time.length();
        }
    }
    if (count == 0) {
        return std::nullopt;
    }
    model_selection_options selection = options.selection();
    selection.em.seed = derived_seed(options.seed, detail::duration_seed_stream, action);
    const Eigen::RowVectorXd observed = lengths.head(count);
    return estimate(observed, selection);
}

/// The timing model of the pair (first, second), first < second, fitted with `estimate` to
/// its τ³ in the listed demonstrations that perform both (in their order), or nothing when
/// none does. The seed is the pair's own (its index in `pairs`).
template <mixture_estimator Estimator = bic_mixture_estimator>
[[nodiscard]] std::optional<gaussian_mixture<3>> fit_pair_timing_model(
    const occurrence_table& occurrences, const pair_index& pairs, std::size_t first,
    std::size_t second, std::span<const std::size_t> demonstrations,
    const timing_model_options& options, const Estimator& estimate = {}) {
    Eigen::Matrix3Xd samples(3, Eigen::Index(demonstrations.size()));
    Eigen::Index count = 0;
    for (const std::size_t d : demonstrations) {
        const std::optional<action_occurrence>& a = occurrences(d, first);
        const std::optional<action_occurrence>& b = occurrences(d, second);
        if (a && b) {
            samples.col(count++) = to_timing3(a->time, b->time);
        }
    }
    if (count == 0) {
        return std::nullopt;
    }
    model_selection_options selection = options.selection();
    selection.em.seed =
        derived_seed(options.seed, detail::timing_seed_stream, pairs(first, second));
    const Eigen::Matrix3Xd observed = samples.leftCols(count);
    return estimate(observed, selection);
}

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
        throw input_error(
            "fit_timing_models: the occurrence table has " + std::to_string(occurrences.actions()) +
            " actions but the pair statistics have " + std::to_string(statistics.actions()));
    }
    std::vector<std::size_t> all(occurrences.demonstrations());
    std::iota(all.begin(), all.end(), std::size_t{0});

    std::vector<pair_timing_model> pairs;
    pairs.reserve(statistics.observed().size());
    for (const observed_pair& samples : statistics.observed()) {
        pairs.push_back({samples.first, samples.second,
                         *fit_pair_timing_model(occurrences, statistics.pairs(), samples.first,
                                                samples.second, all, options, estimate)});
    }

    std::vector<gaussian_mixture<1>> durations;
    durations.reserve(occurrences.actions());
    for (std::size_t action = 0; action < occurrences.actions(); ++action) {
        std::optional<gaussian_mixture<1>> duration =
            fit_duration_model(occurrences, action, all, options, estimate);
        if (!duration) {
            throw input_error("fit_timing_models: action " + std::to_string(action) +
                              " appears in no demonstration, so it has no duration model");
        }
        durations.push_back(std::move(*duration));
    }
    return timing_models(occurrences.actions(), std::move(pairs), std::move(durations));
}

} // namespace tempo
