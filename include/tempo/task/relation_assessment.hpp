// Relation assessment (DESIGN.md §4): the degree in [0, 1] to which each of the 13 Allen
// relations holds for each pair of kept actions, from the pair's samples. Two assessors, both
// producing a degree_table over the kept actions, in which pairs never observed together
// have every degree 0 (pair_statistics::unobserved() lists them):
//
// Fuzzy (after Dreher & Asfour 2024; this reconstruction is ours, the paper's exact formulas
// are not public). For each of the four keypoint differences x_k of a to b, a univariate
// Gaussian mixture p_k is fitted to its samples (K = 1..max_components by BIC, seeded EM).
// Every component's variance is at least variance_floor: EM adds it to each variance in
// every M-step, so a difference that is exactly 0 in every demonstration (an exact meet) is
// a narrow Gaussian instead of a spike, and a few samples never look more certain than
// frame-quantised endpoints are. With tolerance ε the difference is "<", "=", ">" to the
// degrees
//     μ_k(<) = P_k(x < −ε),  μ_k(=) = P_k(−ε ≤ x ≤ ε),  μ_k(>) = P_k(x > ε),
// which sum to 1; per component they are normal CDF values, ½ erfc(·). Relation r, with
// sign pattern (s_0, s_1, s_2, s_3) (allen::pattern_of), gets the degree
//     μ(r) = T(μ_0(s_0), μ_1(s_1), μ_2(s_2), μ_3(s_3))
// for a t-norm T (minimum by default: r is as true as its least certain endpoint order;
// product: the endpoint orders are treated as independent events). Degrees of different
// relations need not sum to 1. With ε = 0 every "=" degree is 0 (a continuous mixture puts
// no mass on a point), so the relations with an equality (m, fi, si, =, s, f, mi) need ε > 0.
//
// Crisp share. μ(r) is the share of the demonstrations containing both actions in which
// relation_of(a, b, ε) = r: the degrees of an observed pair sum to 1.
//
// Nothing here may depend on the order in which pairs are assessed: each fit's seed is
// derived from the pair's index and the keypoint.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/random.hpp"
#include "tempo/stats/em.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/task/pair_statistics.hpp"

namespace tempo {

/// A t-norm combining two degrees in [0, 1]: commutative, associative, monotone, with 1 as
/// identity (the laws are the caller's promise; the tests check them for the two models).
template <class Norm>
concept t_norm = std::default_initializable<Norm> && std::copy_constructible<Norm> &&
                 requires(const Norm& norm, double x, double y) {
                     { norm(x, y) } -> std::convertible_to<double>;
                 };

/// The Gödel t-norm, the largest t-norm: a conjunction is as true as its weakest part.
struct minimum_t_norm {
    [[nodiscard]] constexpr double operator()(double x, double y) const noexcept {
        return std::min(x, y);
    }
};

/// The product t-norm: the parts are treated as independent events. Never above minimum.
struct product_t_norm {
    [[nodiscard]] constexpr double operator()(double x, double y) const noexcept { return x * y; }
};

/// The degrees that a keypoint difference is below −ε, within [−ε, ε], above ε.
struct sign_degrees {
    double less = 0.0;
    double equal = 0.0;
    double greater = 0.0;

    [[nodiscard]] constexpr double of(allen::sign s) const noexcept {
        return s == allen::sign::less ? less : (s == allen::sign::equal ? equal : greater);
    }
};

/// The mass of `mixture` below −tolerance, inside [−tolerance, tolerance] and above
/// tolerance, in closed form (the normal CDF of each component through std::erfc, which keeps
/// the far tails accurate). `tolerance` must be ≥ 0 (unchecked).
[[nodiscard]] inline sign_degrees sign_degrees_of(const gaussian_mixture<1>& mixture,
                                                  double tolerance) noexcept {
    sign_degrees degrees;
    for (std::size_t k = 0; k < mixture.size(); ++k) {
        const gaussian<1>& component = mixture.components()[k];
        const double mean = component.mean()(0);
        const double scale = std::sqrt(2.0 * component.covariance()(0, 0));
        const double below = 0.5 * std::erfc((mean + tolerance) / scale);
        const double above = 0.5 * std::erfc((tolerance - mean) / scale);
        const double weight = mixture.weights()[k];
        degrees.less += weight * below;
        degrees.greater += weight * above;
        degrees.equal += weight * std::max(0.0, 1.0 - below - above);
    }
    degrees.less = std::min(degrees.less, 1.0);
    degrees.equal = std::min(degrees.equal, 1.0);
    degrees.greater = std::min(degrees.greater, 1.0);
    return degrees;
}

/// μ(r) = T over r's sign pattern, for all 13 relations (indexed by allen::index).
template <t_norm Norm = minimum_t_norm>
[[nodiscard]] constexpr std::array<double, allen::relation_count> relation_degrees(
    const std::array<sign_degrees, keypoint_count>& keypoints, const Norm& norm = {}) {
    std::array<double, allen::relation_count> degrees{};
    for (const allen::relation r : allen::all_relations) {
        const allen::sign_pattern pattern = allen::pattern_of(r);
        double degree = keypoints[0].of(pattern[0]);
        for (std::size_t k = 1; k < keypoint_count; ++k) {
            degree = norm(degree, keypoints[k].of(pattern[k]));
        }
        degrees[allen::index(r)] = degree;
    }
    return degrees;
}

/// The variance floor: one half frame at 30 fps, squared. It puts 95% of an exactly
/// repeated 0 difference inside the default tolerance of one frame, where a floor of a full
/// frame squared (≈ 1.1e-3 s²) would cap that "=" degree at 68% and let `<` and `>` compete
/// with exact meets.
inline constexpr double default_variance_floor = (0.5 / 30.0) * (0.5 / 30.0);

/// EM's stopping gain per sample for learning. Overlapping components make EM crawl, and at
/// the fitting default of 1e-8 a task's thousands of small fits spend most of their
/// iterations on gains no degree or timing can show; 1e-6 takes about a fifth fewer, and
/// changes degrees far less than restarts reaching other local optima do.
inline constexpr double default_em_convergence = 1e-6;

struct fuzzy_assessment_options {
    /// K of each keypoint mixture is chosen from 1..max_components by BIC.
    std::size_t max_components = 3;
    /// In s², added to every component variance (see the header comment).
    double variance_floor = default_variance_floor;
    /// k-means++ initialisations per K (em_options::restarts).
    std::size_t restarts = 2;
    /// EM stops when a step gains less log-likelihood per sample than this
    /// (em_options::tolerance); see default_em_convergence.
    double convergence = default_em_convergence;
    std::uint64_t seed = 0;

    /// The EM settings of every keypoint fit (each fit sets its own seed).
    [[nodiscard]] model_selection_options selection() const {
        model_selection_options settings;
        settings.max_components = max_components;
        settings.em.restarts = restarts;
        settings.em.regularization = variance_floor;
        settings.em.tolerance = convergence;
        return settings;
    }
};

/// The fitted mixture of one keypoint difference and its sign degrees at the tolerance.
struct keypoint_model {
    gaussian_mixture<1> mixture;
    sign_degrees signs;
};

struct fuzzy_relation_assessment {
    degree_table<interval_algebra> degrees;
    /// keypoint_count per observed pair, in pair_statistics::observed() order; see keypoint().
    std::vector<keypoint_model> keypoints;

    /// The model of keypoint difference k of the observed pair at `position`.
    [[nodiscard]] const keypoint_model& keypoint(std::size_t position, std::size_t k) const {
        if (k >= keypoint_count || position * keypoint_count + k >= keypoints.size()) {
            throw input_error(
                "fuzzy_relation_assessment: keypoint " + std::to_string(k) + " of observed pair " +
                std::to_string(position) + " is out of range (" +
                std::to_string(keypoints.size() / keypoint_count) + " observed pairs, " +
                std::to_string(keypoint_count) + " keypoints each)");
        }
        return keypoints[position * keypoint_count + k];
    }
};

namespace detail {

inline void check_convergence(double convergence, const std::string& name) {
    if (!(convergence >= 0.0) || !std::isfinite(convergence)) {
        throw input_error(name + " = " + format_number(convergence) +
                          " is invalid: it must be finite and non-negative (log-likelihood "
                          "gain per sample)");
    }
}

inline void check_fuzzy_options(const fuzzy_assessment_options& options,
                                const std::string& prefix) {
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
    check_convergence(options.convergence, prefix + "convergence");
}

/// Distinguishes the seeds of keypoint fits from those of the timing models.
inline constexpr std::uint64_t keypoint_seed_stream = 1;

} // namespace detail

/// The fuzzy assessment of every observed pair (see the header comment), at the tolerance
/// the samples were taken with. Raises input_error naming the option for max_components = 0,
/// restarts = 0, a variance floor that is not finite and positive, or a negative convergence.
template <t_norm Norm = minimum_t_norm>
[[nodiscard]] fuzzy_relation_assessment assess_relations_fuzzy(
    const pair_statistics& statistics, const fuzzy_assessment_options& options = {},
    const Norm& norm = {}) {
    detail::check_fuzzy_options(options, "assess_relations_fuzzy: fuzzy_assessment_options.");
    fuzzy_relation_assessment assessment{degree_table<interval_algebra>(statistics.actions()), {}};
    assessment.keypoints.reserve(statistics.observed().size() * keypoint_count);
    model_selection_options selection = options.selection();
    for (const observed_pair& samples : statistics.observed()) {
        const std::size_t pair = statistics.pairs()(samples.first, samples.second);
        std::array<sign_degrees, keypoint_count> signs;
        for (std::size_t k = 0; k < keypoint_count; ++k) {
            selection.em.seed =
                derived_seed(options.seed, detail::keypoint_seed_stream, pair * keypoint_count + k);
            model_selection_result<1> fitted =
                select_gaussian_mixture<1, double>(samples.differences[k], selection);
            signs[k] = sign_degrees_of(fitted.best.mixture, statistics.tolerance());
            assessment.keypoints.push_back({std::move(fitted.best.mixture), signs[k]});
        }
        const std::array<double, allen::relation_count> degrees = relation_degrees(signs, norm);
        for (const allen::relation r : allen::all_relations) {
            assessment.degrees.set(samples.first, samples.second, r, degrees[allen::index(r)]);
        }
    }
    return assessment;
}

/// The crisp share of every observed pair: the share of its demonstrations in which each
/// relation holds at the samples' tolerance.
[[nodiscard]] inline degree_table<interval_algebra> assess_relations_crisp(
    const pair_statistics& statistics) {
    degree_table<interval_algebra> degrees(statistics.actions());
    for (const observed_pair& samples : statistics.observed()) {
        std::array<std::size_t, allen::relation_count> counts{};
        for (const allen::relation r : samples.relations) {
            ++counts[allen::index(r)];
        }
        for (const allen::relation r : allen::all_relations) {
            degrees.set(samples.first, samples.second, r,
                        double(counts[allen::index(r)]) / double(samples.size()));
        }
    }
    return degrees;
}

} // namespace tempo
