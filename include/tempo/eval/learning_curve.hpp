// The paper's learning-curve experiment: over shuffled repetitions, a plan learned from the
// first k demonstrations against the most characteristic of those k, each by its mean
// distance to all demonstrations. Repetitions run in parallel; the thread count and the
// platform's standard library must never change a result.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/parallel.hpp"
#include "tempo/core/random.hpp"
#include "tempo/eval/distance.hpp"
#include "tempo/eval/medoid.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/stats/quantile.hpp"

namespace tempo {

struct learning_curve_options {
    std::size_t repetitions = 50;
    std::uint64_t seed = 0;
    /// Worker threads; 0 = std::thread::hardware_concurrency(). Results never depend on it.
    std::size_t threads = 0;
    /// The smallest training set size k (at least 1).
    std::size_t min_demonstrations = 1;
    /// The largest k; 0 = all demonstrations.
    std::size_t max_demonstrations = 0;
    /// The distance between consecutive k (at least 1): k = min, min + step, … up to the
    /// largest. A coarser curve costs a step-th of the planning and samples the same curve:
    /// its rows are the full curve's rows at those k, repetition by repetition.
    std::size_t demonstrations_step = 1;
    /// Measure each point on the N − k demonstrations not learned from instead of on all N
    /// (the paper's, the k learned from included, which is exactly what the consensus
    /// objective minimises). Then k stops at N − 1, where one demonstration is held out.
    bool held_out = false;
};

/// One training set: the first k demonstrations of repetition `repetition`'s order.
/// Mean distances are to all N demonstrations (the training ones included; the baseline's
/// distance to itself, 0, included), or with learning_curve_options::held_out to the N − k
/// others, leaving out and counting those sharing no action.
struct learning_curve_row {
    std::size_t repetition = 0;
    std::size_t k = 0;
    double plan_mean_distance = std::numeric_limits<double>::quiet_NaN();
    double baseline_mean_distance = std::numeric_limits<double>::quiet_NaN();
    /// The most characteristic of the k training demonstrations (an index into all N).
    std::size_t baseline_index = 0;
    std::size_t plan_incomparable = 0;
    std::size_t baseline_incomparable = 0;
    /// The same means of the per-endpoint RMS distance (mean_distance_result::mean_rms).
    double plan_mean_rms = std::numeric_limits<double>::quiet_NaN();
    double baseline_mean_rms = std::numeric_limits<double>::quiet_NaN();
};

/// The distribution of one quantity over the repetitions of one k. Quartiles interpolate
/// linearly between order statistics (position (n − 1)·p, as numpy's default). NaN values
/// (nothing comparable) are left out and counted in `undefined`; all fields are NaN when
/// nothing is left.
struct distance_summary {
    std::size_t count = 0;
    std::size_t undefined = 0;
    double mean = std::numeric_limits<double>::quiet_NaN();
    double min = std::numeric_limits<double>::quiet_NaN();
    double lower_quartile = std::numeric_limits<double>::quiet_NaN();
    double median = std::numeric_limits<double>::quiet_NaN();
    double upper_quartile = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
};

struct learning_curve_point {
    std::size_t k = 0;
    distance_summary plan;
    distance_summary baseline;
    /// Of the per-endpoint RMS distances.
    distance_summary plan_rms;
    distance_summary baseline_rms;
};

/// "Better" compares the means over repetitions of one k, strictly. The mean ratio is the mean
/// over k of plan mean / baseline mean, over the k where both are finite and the baseline's is
/// positive (ratio_points of them; NaN when none).
struct learning_curve_summary {
    std::size_t points = 0;
    std::size_t plan_better = 0;
    double plan_better_share = std::numeric_limits<double>::quiet_NaN();
    std::size_t points_from_3 = 0; ///< points with k ≥ 3
    std::size_t plan_better_from_3 = 0;
    double plan_better_share_from_3 = std::numeric_limits<double>::quiet_NaN();
    double mean_ratio = std::numeric_limits<double>::quiet_NaN();
    std::size_t ratio_points = 0;
    /// Points with k ≥ 3 where the plan's mean per-endpoint RMS distance is below the
    /// baseline's (of points_from_3).
    std::size_t plan_better_rms_from_3 = 0;
};

struct learning_curve_result {
    /// By repetition, then k.
    std::vector<learning_curve_row> rows;
    /// By k.
    std::vector<learning_curve_point> points;
    learning_curve_summary summary;
    /// Each repetition's order of the demonstrations: row (r, k) trained on orders[r][0, k).
    std::vector<std::vector<std::size_t>> orders;
};

namespace detail {

/// 0, …, n − 1 in the order of repetition `repetition` of an experiment seeded with `seed`.
[[nodiscard]] inline std::vector<std::size_t> shuffled_indices(std::size_t n, std::uint64_t seed,
                                                               std::size_t repetition) {
    random_engine engine(item_seed(seed, repetition));
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    shuffle(std::span<std::size_t>(order), engine);
    return order;
}

inline distance_summary summarise(const std::vector<double>& values) {
    distance_summary summary;
    std::vector<double> defined;
    for (const double value : values) {
        if (std::isnan(value)) {
            ++summary.undefined;
        } else {
            defined.push_back(value);
        }
    }
    summary.count = defined.size();
    if (defined.empty()) {
        return summary;
    }
    summary.mean = std::accumulate(defined.begin(), defined.end(), 0.0) / double(defined.size());
    std::sort(defined.begin(), defined.end());
    summary.min = defined.front();
    summary.lower_quartile = quantile_of_sorted(defined, 0.25);
    summary.median = quantile_of_sorted(defined, 0.5);
    summary.upper_quartile = quantile_of_sorted(defined, 0.75);
    summary.max = defined.back();
    return summary;
}

/// Distances between all demonstrations (NaN where they share no action), and each one's
/// mean distance to all of them: computed once, read by every repetition.
struct demonstration_distances {
    std::size_t n = 0;
    std::vector<double> between;
    std::vector<double> between_rms;
    std::vector<mean_distance_result> to_all;

    explicit demonstration_distances(const std::vector<timeline>& demonstrations)
        : n(demonstrations.size()), between(n * n), between_rms(n * n), to_all(n) {
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = i; j < n; ++j) {
                const timeline_distance d =
                    distance_unchecked(demonstrations[i], demonstrations[j]);
                between[i * n + j] = between[j * n + i] = d.distance;
                between_rms[i * n + j] = between_rms[j * n + i] = d.rms();
            }
        }
        std::vector<std::size_t> everyone(n);
        std::iota(everyone.begin(), everyone.end(), std::size_t{0});
        for (std::size_t i = 0; i < n; ++i) {
            to_all[i] = mean_to(i, everyone);
        }
    }
    [[nodiscard]] double operator()(std::size_t i, std::size_t j) const noexcept {
        return between[i * n + j];
    }
    /// The mean distance of demonstration i to those of `among`, as mean_distance counts it.
    [[nodiscard]] mean_distance_result mean_to(std::size_t i,
                                               std::span<const std::size_t> among) const {
        mean_distance_result result;
        double sum = 0.0;
        double rms_sum = 0.0;
        for (const std::size_t j : among) {
            const double d = (*this)(i, j);
            if (std::isnan(d)) {
                ++result.incomparable;
            } else {
                ++result.compared;
                sum += d;
                rms_sum += between_rms[i * n + j];
            }
        }
        if (result.compared > 0) {
            result.mean = sum / double(result.compared);
            result.mean_rms = rms_sum / double(result.compared);
        }
        return result;
    }
};

} // namespace detail

/// The paper's learning-curve experiment. For each repetition r (its own generator, from seed
/// and r only): shuffle the demonstrations; for k = min..max: train the planner on the first
/// k, and record the plan's mean distance to all N demonstrations beside that of the most
/// characteristic of the k (the baseline). Repetitions run on options.threads workers; the
/// planner is called concurrently (see timeline_planner). Results are identical for every
/// thread count. input_error for no demonstrations, bad timelines, repetitions = 0,
/// min_demonstrations = 0, demonstrations_step = 0 or k beyond N, and for a plan timeline of
/// the wrong size or with a bad interval (naming the repetition and k); an exception the
/// planner throws is passed on (the one of the lowest repetition that failed).
template <class Planner>
    requires timeline_planner<std::remove_cvref_t<Planner>>
[[nodiscard]] learning_curve_result learning_curve(const std::vector<timeline>& demonstrations,
                                                   Planner&& planner,
                                                   const learning_curve_options& options = {}) {
    detail::check_demonstrations(demonstrations, "learning_curve");
    const std::size_t n = demonstrations.size();
    const std::size_t actions = demonstrations.front().size();
    if (options.repetitions == 0) {
        throw input_error("learning_curve: repetitions = 0: there is nothing to run");
    }
    const std::size_t everyone = options.held_out ? n - 1 : n;
    const std::size_t largest =
        options.max_demonstrations == 0 ? everyone : options.max_demonstrations;
    if (options.min_demonstrations == 0) {
        throw input_error("learning_curve: min_demonstrations = 0: a plan needs at least one "
                          "training demonstration");
    }
    if (largest > everyone) {
        throw input_error("learning_curve: max_demonstrations = " + std::to_string(largest) +
                          " is beyond the " + std::to_string(n) + " demonstrations" +
                          (options.held_out ? " less the one held out" : ""));
    }
    if (options.min_demonstrations > largest) {
        throw input_error(
            "learning_curve: min_demonstrations = " + std::to_string(options.min_demonstrations) +
            " is beyond " +
            (options.max_demonstrations == 0
                 ? "the " + std::to_string(everyone) + " demonstrations that can be learned from"
                 : "max_demonstrations = " + std::to_string(largest)));
    }
    if (options.demonstrations_step == 0) {
        throw input_error("learning_curve: demonstrations_step = 0: k would never grow");
    }
    const detail::demonstration_distances distances(demonstrations);
    std::vector<std::size_t> all(n);
    std::iota(all.begin(), all.end(), std::size_t{0});
    const std::size_t step = options.demonstrations_step;
    const std::size_t sizes = (largest - options.min_demonstrations) / step + 1;

    learning_curve_result result;
    result.rows.resize(options.repetitions * sizes);
    result.orders.resize(options.repetitions);
    const auto& call = std::as_const(planner);
    run_in_parallel(
        options.repetitions, worker_count(options.threads, options.repetitions),
        [&](std::size_t repetition) {
            std::vector<std::size_t> order = detail::shuffled_indices(n, options.seed, repetition);
            // Totals over the training set grow one demonstration at a time, in training
            // order, so they equal most_characteristic's sums exactly.
            std::vector<detail::medoid_candidate> candidates;
            candidates.reserve(largest);
            for (std::size_t k = 1; k <= largest; ++k) {
                detail::medoid_candidate added{
                    order[k - 1], detail::present_actions(demonstrations[order[k - 1]]), 0, 0.0};
                for (detail::medoid_candidate& earlier : candidates) {
                    const double d = distances(earlier.index, added.index);
                    if (std::isnan(d)) {
                        ++earlier.incomparable;
                        ++added.incomparable;
                    } else {
                        earlier.total += d;
                        added.total += d;
                    }
                }
                candidates.push_back(added);
                // The training totals above grow at every k; only the sampled k are planned.
                if (k < options.min_demonstrations ||
                    (k - options.min_demonstrations) % step != 0) {
                    continue;
                }
                const std::span<const std::size_t> training(order.data(), k);
                const timeline planned = std::invoke(call, training);
                detail::check_timeline(planned, actions,
                                       "learning_curve: the plan of repetition " +
                                           std::to_string(repetition) +
                                           ", k = " + std::to_string(k));
                const std::span<const std::size_t> measured =
                    options.held_out ? std::span<const std::size_t>(order).subspan(k)
                                     : std::span<const std::size_t>(all);
                const mean_distance_result to_plan =
                    detail::mean_distance_unchecked(planned, demonstrations, measured);
                detail::medoid_candidate best = candidates.front();
                for (const detail::medoid_candidate& candidate : candidates) {
                    if (candidate.better_than(best)) {
                        best = candidate;
                    }
                }
                const mean_distance_result to_baseline =
                    options.held_out ? distances.mean_to(best.index, measured)
                                     : distances.to_all[best.index];
                result.rows[repetition * sizes + (k - options.min_demonstrations) / step] = {
                    repetition,
                    k,
                    to_plan.mean,
                    to_baseline.mean,
                    best.index,
                    to_plan.incomparable,
                    to_baseline.incomparable,
                    to_plan.mean_rms,
                    to_baseline.mean_rms};
            }
            result.orders[repetition] = std::move(order);
        });

    learning_curve_summary& summary = result.summary;
    double ratio_sum = 0.0;
    for (std::size_t size = 0; size < sizes; ++size) {
        std::vector<double> plan_values;
        std::vector<double> baseline_values;
        std::vector<double> plan_rms;
        std::vector<double> baseline_rms;
        for (std::size_t repetition = 0; repetition < options.repetitions; ++repetition) {
            const learning_curve_row& row = result.rows[repetition * sizes + size];
            plan_values.push_back(row.plan_mean_distance);
            baseline_values.push_back(row.baseline_mean_distance);
            plan_rms.push_back(row.plan_mean_rms);
            baseline_rms.push_back(row.baseline_mean_rms);
        }
        learning_curve_point point{options.min_demonstrations + size * step,
                                   detail::summarise(plan_values),
                                   detail::summarise(baseline_values), detail::summarise(plan_rms),
                                   detail::summarise(baseline_rms)};
        const bool better = point.plan.mean < point.baseline.mean;
        ++summary.points;
        summary.plan_better += better ? 1 : 0;
        if (point.k >= 3) {
            ++summary.points_from_3;
            summary.plan_better_from_3 += better ? 1 : 0;
            summary.plan_better_rms_from_3 += point.plan_rms.mean < point.baseline_rms.mean ? 1 : 0;
        }
        if (std::isfinite(point.plan.mean) && std::isfinite(point.baseline.mean) &&
            point.baseline.mean > 0.0) {
            ++summary.ratio_points;
            ratio_sum += point.plan.mean / point.baseline.mean;
        }
        result.points.push_back(point);
    }
    summary.plan_better_share = double(summary.plan_better) / double(summary.points);
    if (summary.points_from_3 > 0) {
        summary.plan_better_share_from_3 =
            double(summary.plan_better_from_3) / double(summary.points_from_3);
    }
    if (summary.ratio_points > 0) {
        summary.mean_ratio = ratio_sum / double(summary.ratio_points);
    }
    return result;
}

} // namespace tempo
