// Evaluation of plans against demonstrations (DESIGN.md §3 "Plan distance"): the
// shift-minimised distance between two timelines over their common actions, the most
// characteristic demonstration (medoid), the paper's learning-curve experiment and a
// leave-one-group-out experiment, with CSV output. Plans enter only as timelines made by a
// caller-supplied planner, so this header must never depend on how plans are learned or made,
// and must never let the thread count or the platform's standard library change a result.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/parallel.hpp"
#include "tempo/core/random.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// When each action happens, indexed by action (the task's action set); std::nullopt when the
/// action is absent. A plan and every demonstration of a task give timelines of one size.
using timeline = std::vector<std::optional<interval>>;

/// The plan's timeline: every action present. input_error when the plan is not indexed by
/// action (actions[a].action != a), naming the position.
[[nodiscard]] inline timeline timeline_of(const plan& planned) {
    timeline times;
    times.reserve(planned.actions.size());
    for (std::size_t a = 0; a < planned.actions.size(); ++a) {
        if (planned.actions[a].action != a) {
            throw input_error("timeline_of: plan action " + std::to_string(a) + " (" +
                              planned.actions[a].label + ") says it is action " +
                              std::to_string(planned.actions[a].action) +
                              ": a plan must be indexed by action");
        }
        times.emplace_back(planned.actions[a].time);
    }
    return times;
}

/// One demonstration's row of the occurrence table; input_error when it is out of range.
[[nodiscard]] inline timeline timeline_of(const occurrence_table& table,
                                          std::size_t demonstration) {
    if (demonstration >= table.demonstrations()) {
        throw input_error("timeline_of: demonstration " + std::to_string(demonstration) +
                          " is out of range (" + std::to_string(table.demonstrations()) +
                          " demonstrations)");
    }
    timeline times(table.actions());
    for (std::size_t a = 0; a < table.actions(); ++a) {
        if (const std::optional<action_occurrence>& seen = table(demonstration, a)) {
            times[a] = seen->time;
        }
    }
    return times;
}

/// Every demonstration's timeline, in the table's order.
[[nodiscard]] inline std::vector<timeline> timelines_of(const occurrence_table& table) {
    std::vector<timeline> all;
    all.reserve(table.demonstrations());
    for (std::size_t d = 0; d < table.demonstrations(); ++d) {
        all.push_back(timeline_of(table, d));
    }
    return all;
}

/// d(P, Q) = min over s of ‖q − (p + s·1)‖, p and q the stacked starts and ends of the actions
/// both timelines contain. With no common action the distance is undefined: distance and shift
/// are NaN and common_actions is 0; every function below skips such pairs and counts them.
struct timeline_distance {
    double distance = std::numeric_limits<double>::quiet_NaN();
    std::size_t common_actions = 0;
    /// The minimising s = mean(q − p): what P must be shifted by to lie best on Q.
    double shift = std::numeric_limits<double>::quiet_NaN();

    /// The per-endpoint root mean square, distance / √(2·common_actions): comparable across
    /// tasks with different numbers of actions. The experiments below report the plain
    /// distance (DESIGN.md's, which the paper's comparison uses); this is for the reader.
    [[nodiscard]] double rms() const noexcept {
        return common_actions == 0 ? std::numeric_limits<double>::quiet_NaN()
                                   : distance / std::sqrt(2.0 * double(common_actions));
    }
};

namespace detail {

/// input_error naming `what` and the action unless every present interval is valid and the
/// timeline has `actions` entries.
inline void check_timeline(const timeline& times, std::size_t actions, std::string_view what) {
    if (times.size() != actions) {
        throw input_error(std::string(what) + " has " + std::to_string(times.size()) +
                          " actions, expected " + std::to_string(actions));
    }
    for (std::size_t a = 0; a < times.size(); ++a) {
        if (times[a]) {
            check_interval(*times[a], std::string(what) + ", action " + std::to_string(a));
        }
    }
}

/// The demonstrations must be non-empty, of one size, and hold valid intervals.
inline void check_demonstrations(const std::vector<timeline>& demonstrations,
                                 std::string_view caller) {
    if (demonstrations.empty()) {
        throw input_error(std::string(caller) + ": no demonstrations were given");
    }
    for (std::size_t d = 0; d < demonstrations.size(); ++d) {
        check_timeline(demonstrations[d], demonstrations.front().size(),
                       std::string(caller) + ": demonstration " + std::to_string(d));
    }
}

/// The distance of two checked timelines of one size. Two passes (mean, then squared
/// deviations) keep the result accurate when the timelines lie far from the origin.
inline timeline_distance distance_unchecked(const timeline& p, const timeline& q) noexcept {
    timeline_distance result;
    double sum = 0.0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p[a] && q[a]) {
            ++result.common_actions;
            sum += (q[a]->start - p[a]->start) + (q[a]->end - p[a]->end);
        }
    }
    if (result.common_actions == 0) {
        return result;
    }
    result.shift = sum / (2.0 * double(result.common_actions));
    double squares = 0.0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p[a] && q[a]) {
            const double at_start = q[a]->start - p[a]->start - result.shift;
            const double at_end = q[a]->end - p[a]->end - result.shift;
            squares += at_start * at_start + at_end * at_end;
        }
    }
    result.distance = std::sqrt(squares);
    return result;
}

/// The medoid ranking: most actions performed, then fewest others it shares no action with,
/// then least total distance to the others, then lowest demonstration index. Coverage comes
/// first because the baseline stands for executing that demonstration as the plan: one that
/// left out half of the task's actions would otherwise win by having fewer endpoints to be
/// far on (on KIT task 6, a 6-of-22-action take was the plain medoid of all 60).
struct medoid_candidate {
    std::size_t index = 0;
    std::size_t present = 0;
    std::size_t incomparable = 0;
    double total = 0.0;

    [[nodiscard]] bool better_than(const medoid_candidate& other) const noexcept {
        if (present != other.present) {
            return present > other.present;
        }
        if (incomparable != other.incomparable) {
            return incomparable < other.incomparable;
        }
        if (total != other.total) {
            return total < other.total;
        }
        return index < other.index;
    }
};

inline std::size_t present_actions(const timeline& times) noexcept {
    return static_cast<std::size_t>(std::count_if(times.begin(), times.end(),
                                                  [](const std::optional<interval>& span) { return span.has_value(); }));
}

inline void check_among(std::span<const std::size_t> among, std::size_t demonstrations,
                        std::string_view caller) {
    if (among.empty()) {
        throw input_error(std::string(caller) + ": `among` is empty (no demonstrations to use)");
    }
    std::vector<bool> seen(demonstrations, false);
    for (std::size_t position = 0; position < among.size(); ++position) {
        const std::size_t d = among[position];
        if (d >= demonstrations) {
            throw input_error(std::string(caller) + ": entry " + std::to_string(position) +
                              " names demonstration " + std::to_string(d) +
                              ", out of range (" + std::to_string(demonstrations) +
                              " demonstrations)");
        }
        if (seen[d]) {
            throw input_error(std::string(caller) + ": entry " + std::to_string(position) +
                              " repeats demonstration " + std::to_string(d));
        }
        seen[d] = true;
    }
}

/// 0, …, n − 1 in the order of repetition `repetition` of an experiment seeded with `seed`.
[[nodiscard]] inline std::vector<std::size_t> shuffled_indices(std::size_t n, std::uint64_t seed,
                                                               std::size_t repetition) {
    random_engine engine(item_seed(seed, repetition));
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    shuffle(std::span<std::size_t>(order), engine);
    return order;
}

} // namespace detail

/// The distance of DESIGN.md §3 between two timelines of one size. input_error when their
/// sizes differ or a present interval is invalid (naming which timeline and action).
[[nodiscard]] inline timeline_distance distance(const timeline& p, const timeline& q) {
    detail::check_timeline(p, p.size(), "distance: first timeline");
    detail::check_timeline(q, p.size(), "distance: second timeline");
    return detail::distance_unchecked(p, q);
}

/// The mean distance of one timeline to several; demonstrations sharing no action with it are
/// counted in `incomparable` and left out of the mean (NaN when all are).
struct mean_distance_result {
    double mean = std::numeric_limits<double>::quiet_NaN();
    std::size_t compared = 0;
    std::size_t incomparable = 0;
};

namespace detail {

inline mean_distance_result mean_distance_unchecked(const timeline& p,
                                                    const std::vector<timeline>& demonstrations,
                                                    std::span<const std::size_t> among) {
    mean_distance_result result;
    double sum = 0.0;
    for (const std::size_t d : among) {
        const timeline_distance between = distance_unchecked(p, demonstrations[d]);
        if (between.common_actions == 0) {
            ++result.incomparable;
        } else {
            ++result.compared;
            sum += between.distance;
        }
    }
    if (result.compared > 0) {
        result.mean = sum / double(result.compared);
    }
    return result;
}

} // namespace detail

/// The mean distance of `p` to the demonstrations listed in `among` (each at most once).
/// input_error for an empty or bad `among`, or timelines of differing sizes or bad intervals.
[[nodiscard]] inline mean_distance_result mean_distance(const timeline& p,
                                                        const std::vector<timeline>& demonstrations,
                                                        std::span<const std::size_t> among) {
    detail::check_among(among, demonstrations.size(), "mean_distance");
    detail::check_timeline(p, p.size(), "mean_distance: timeline");
    for (const std::size_t d : among) {
        detail::check_timeline(demonstrations[d], p.size(),
                               "mean_distance: demonstration " + std::to_string(d));
    }
    return detail::mean_distance_unchecked(p, demonstrations, among);
}

/// The mean distance of `p` to every demonstration.
[[nodiscard]] inline mean_distance_result mean_distance(
    const timeline& p, const std::vector<timeline>& demonstrations) {
    std::vector<std::size_t> all(demonstrations.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    return mean_distance(p, demonstrations, all);
}

/// The most characteristic demonstration of those listed in `among` (DESIGN.md §3): the one
/// with the least total distance to the others in `among`, among those performing the most
/// actions (when every demonstration performs all of them, as in the paper's data, this is
/// DESIGN.md's medoid; see medoid_candidate for why coverage comes first). Pairs sharing no
/// action have no distance, so a candidate is next ranked by how many of the others it shares
/// no action with (fewer is better; otherwise a demonstration sharing nothing would win with
/// total 0); ties go to the lowest demonstration index. input_error when `among` is empty, names a
/// demonstration out of range or twice, or a listed timeline is bad.
[[nodiscard]] inline std::size_t most_characteristic(const std::vector<timeline>& demonstrations,
                                                     std::span<const std::size_t> among) {
    detail::check_among(among, demonstrations.size(), "most_characteristic");
    const std::size_t actions = demonstrations[among.front()].size();
    for (const std::size_t d : among) {
        detail::check_timeline(demonstrations[d], actions,
                               "most_characteristic: demonstration " + std::to_string(d));
    }
    std::optional<detail::medoid_candidate> best;
    for (const std::size_t candidate : among) {
        detail::medoid_candidate scored{candidate, detail::present_actions(demonstrations[candidate]), 0, 0.0};
        for (const std::size_t other : among) {
            if (other == candidate) {
                continue;
            }
            const timeline_distance between =
                detail::distance_unchecked(demonstrations[candidate], demonstrations[other]);
            if (between.common_actions == 0) {
                ++scored.incomparable;
            } else {
                scored.total += between.distance;
            }
        }
        if (!best || scored.better_than(*best)) {
            best = scored;
        }
    }
    return best->index;
}

/// A planner for the experiments: given the indices of the training demonstrations, the
/// timeline of the plan learned from them. It is called through a const reference and, in
/// learning_curve, from several threads at once, so it must be safe to call concurrently
/// (a pure function of its argument is; the pipeline's planner is).
template <class Planner>
concept timeline_planner =
    std::invocable<const Planner&, std::span<const std::size_t>> &&
    std::convertible_to<std::invoke_result_t<const Planner&, std::span<const std::size_t>>,
                        timeline>;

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
};

/// One training set: the first k demonstrations of repetition `repetition`'s order.
/// Mean distances are to all N demonstrations (the training ones included; the baseline's
/// distance to itself, 0, included), leaving out and counting those sharing no action.
struct learning_curve_row {
    std::size_t repetition = 0;
    std::size_t k = 0;
    double plan_mean_distance = std::numeric_limits<double>::quiet_NaN();
    double baseline_mean_distance = std::numeric_limits<double>::quiet_NaN();
    /// The most characteristic of the k training demonstrations (an index into all N).
    std::size_t baseline_index = 0;
    std::size_t plan_incomparable = 0;
    std::size_t baseline_incomparable = 0;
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

inline double quantile_of_sorted(const std::vector<double>& sorted, double probability) {
    const double position = probability * double(sorted.size() - 1);
    const std::size_t below = static_cast<std::size_t>(std::floor(position));
    if (below + 1 >= sorted.size()) {
        return sorted.back();
    }
    const double fraction = position - double(below);
    return sorted[below] + fraction * (sorted[below + 1] - sorted[below]);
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
    std::vector<mean_distance_result> to_all;

    explicit demonstration_distances(const std::vector<timeline>& demonstrations)
        : n(demonstrations.size()), between(n * n), to_all(n) {
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = i; j < n; ++j) {
                const timeline_distance d =
                    distance_unchecked(demonstrations[i], demonstrations[j]);
                between[i * n + j] = between[j * n + i] = d.distance;
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            double sum = 0.0;
            for (std::size_t j = 0; j < n; ++j) {
                const double d = between[i * n + j];
                if (std::isnan(d)) {
                    ++to_all[i].incomparable;
                } else {
                    ++to_all[i].compared;
                    sum += d;
                }
            }
            if (to_all[i].compared > 0) {
                to_all[i].mean = sum / double(to_all[i].compared);
            }
        }
    }
    [[nodiscard]] double operator()(std::size_t i, std::size_t j) const noexcept {
        return between[i * n + j];
    }
};

inline std::string csv_field(std::string_view text) {
    if (text.find_first_of(",\"\n\r") == std::string_view::npos) {
        return std::string(text);
    }
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"') {
            quoted += '"';
        }
        quoted += c;
    }
    return quoted + "\"";
}

inline void append_summary_fields(std::string& line, const distance_summary& summary) {
    for (const double value : {summary.mean, summary.min, summary.lower_quartile, summary.median,
                               summary.upper_quartile, summary.max}) {
        line += ',' + format_number(value);
    }
    line += ',' + std::to_string(summary.count) + ',' + std::to_string(summary.undefined);
}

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
    const std::size_t largest = options.max_demonstrations == 0 ? n : options.max_demonstrations;
    if (options.min_demonstrations == 0) {
        throw input_error("learning_curve: min_demonstrations = 0: a plan needs at least one "
                          "training demonstration");
    }
    if (largest > n) {
        throw input_error("learning_curve: max_demonstrations = " + std::to_string(largest) +
                          " is beyond the " + std::to_string(n) + " demonstrations");
    }
    if (options.min_demonstrations > largest) {
        throw input_error("learning_curve: min_demonstrations = " +
                          std::to_string(options.min_demonstrations) + " is beyond " +
                          (options.max_demonstrations == 0
                               ? "the " + std::to_string(n) + " demonstrations"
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
                detail::medoid_candidate added{order[k - 1], detail::present_actions(demonstrations[order[k - 1]]), 0, 0.0};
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
                if (k < options.min_demonstrations || (k - options.min_demonstrations) % step != 0) {
                    continue;
                }
                const std::span<const std::size_t> training(order.data(), k);
                const timeline planned = std::invoke(call, training);
                detail::check_timeline(planned, actions,
                                       "learning_curve: the plan of repetition " +
                                           std::to_string(repetition) + ", k = " +
                                           std::to_string(k));
                const mean_distance_result to_plan =
                    detail::mean_distance_unchecked(planned, demonstrations, all);
                detail::medoid_candidate best = candidates.front();
                for (const detail::medoid_candidate& candidate : candidates) {
                    if (candidate.better_than(best)) {
                        best = candidate;
                    }
                }
                const mean_distance_result& to_baseline = distances.to_all[best.index];
                result.rows[repetition * sizes + (k - options.min_demonstrations) / step] = {
                    repetition,           k,
                    to_plan.mean,         to_baseline.mean,
                    best.index,           to_plan.incomparable,
                    to_baseline.incomparable};
            }
            result.orders[repetition] = std::move(order);
        });

    learning_curve_summary& summary = result.summary;
    double ratio_sum = 0.0;
    for (std::size_t size = 0; size < sizes; ++size) {
        std::vector<double> plan_values;
        std::vector<double> baseline_values;
        for (std::size_t repetition = 0; repetition < options.repetitions; ++repetition) {
            const learning_curve_row& row = result.rows[repetition * sizes + size];
            plan_values.push_back(row.plan_mean_distance);
            baseline_values.push_back(row.baseline_mean_distance);
        }
        learning_curve_point point{options.min_demonstrations + size * step,
                                   detail::summarise(plan_values),
                                   detail::summarise(baseline_values)};
        const bool better = point.plan.mean < point.baseline.mean;
        ++summary.points;
        summary.plan_better += better ? 1 : 0;
        if (point.k >= 3) {
            ++summary.points_from_3;
            summary.plan_better_from_3 += better ? 1 : 0;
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

/// One row per (repetition, k), after the header
/// repetition,k,plan_mean_distance,baseline_mean_distance,baseline_index,plan_incomparable,
/// baseline_incomparable; numbers in shortest round-trip form ("nan" when undefined).
[[nodiscard]] inline std::string to_csv(const learning_curve_result& result) {
    std::string text = "repetition,k,plan_mean_distance,baseline_mean_distance,baseline_index,"
                       "plan_incomparable,baseline_incomparable\n";
    for (const learning_curve_row& row : result.rows) {
        text += std::to_string(row.repetition) + ',' + std::to_string(row.k) + ',' +
                format_number(row.plan_mean_distance) + ',' +
                format_number(row.baseline_mean_distance) + ',' +
                std::to_string(row.baseline_index) + ',' + std::to_string(row.plan_incomparable) +
                ',' + std::to_string(row.baseline_incomparable) + '\n';
    }
    return text;
}

/// One row per k: k, then for plan_ and baseline_ each of mean, min, q1, median, q3, max,
/// count, undefined.
[[nodiscard]] inline std::string to_aggregate_csv(const learning_curve_result& result) {
    std::string text = "k";
    for (const std::string_view who : {"plan", "baseline"}) {
        for (const std::string_view field :
             {"mean", "min", "q1", "median", "q3", "max", "count", "undefined"}) {
            text += ',' + std::string(who) + '_' + std::string(field);
        }
    }
    text += '\n';
    for (const learning_curve_point& point : result.points) {
        std::string line = std::to_string(point.k);
        detail::append_summary_fields(line, point.plan);
        detail::append_summary_fields(line, point.baseline);
        text += line + '\n';
    }
    return text;
}

/// One held-out group: the plan trained on all other demonstrations, and the most
/// characteristic of those (the baseline), each by its mean distance to the group's
/// demonstrations (those sharing no action left out and counted).
struct group_out_row {
    std::string group;
    std::size_t training = 0;
    std::size_t tested = 0;
    double plan_mean_distance = std::numeric_limits<double>::quiet_NaN();
    double baseline_mean_distance = std::numeric_limits<double>::quiet_NaN();
    std::size_t baseline_index = 0;
    std::size_t plan_incomparable = 0;
    std::size_t baseline_incomparable = 0;
};

/// "Closer" is strict; the mean ratio is over the groups where both means are finite and the
/// baseline's is positive (ratio_groups of them; NaN when none).
struct group_out_summary {
    std::size_t groups = 0;
    std::size_t plan_closer = 0;
    double plan_closer_share = std::numeric_limits<double>::quiet_NaN();
    double mean_ratio = std::numeric_limits<double>::quiet_NaN();
    std::size_t ratio_groups = 0;
};

struct group_out_result {
    /// In the order the groups first appear.
    std::vector<group_out_row> rows;
    group_out_summary summary;
};

/// Leave-one-group-out: for each group (e.g. the subject of each demonstration), plan from the
/// demonstrations of all other groups (in index order) and compare with the held-out ones.
/// The planner is called once per group, in order, on this thread. input_error for no
/// demonstrations, bad timelines, `groups` not one per demonstration, fewer than two groups,
/// and a plan timeline of the wrong size or with a bad interval (naming the group).
template <class Planner>
    requires timeline_planner<std::remove_cvref_t<Planner>>
[[nodiscard]] group_out_result leave_one_group_out(const std::vector<timeline>& demonstrations,
                                                   const std::vector<std::string>& groups,
                                                   Planner&& planner) {
    detail::check_demonstrations(demonstrations, "leave_one_group_out");
    if (groups.size() != demonstrations.size()) {
        throw input_error("leave_one_group_out: " + std::to_string(groups.size()) +
                          " groups were given for " + std::to_string(demonstrations.size()) +
                          " demonstrations (one per demonstration is needed)");
    }
    std::vector<std::string> names;
    std::map<std::string, std::size_t> number_of;
    for (const std::string& group : groups) {
        if (number_of.try_emplace(group, names.size()).second) {
            names.push_back(group);
        }
    }
    if (names.size() < 2) {
        throw input_error("leave_one_group_out: every demonstration is in group \"" +
                          names.front() + "\": holding it out leaves nothing to train on");
    }
    const auto& call = std::as_const(planner);
    group_out_result result;
    group_out_summary& summary = result.summary;
    double ratio_sum = 0.0;
    for (std::size_t g = 0; g < names.size(); ++g) {
        std::vector<std::size_t> training;
        std::vector<std::size_t> tested;
        for (std::size_t d = 0; d < demonstrations.size(); ++d) {
            (number_of.at(groups[d]) == g ? tested : training).push_back(d);
        }
        const timeline planned = std::invoke(call, std::span<const std::size_t>(training));
        detail::check_timeline(planned, demonstrations.front().size(),
                               "leave_one_group_out: the plan without group \"" + names[g] +
                                   "\"");
        const mean_distance_result to_plan =
            detail::mean_distance_unchecked(planned, demonstrations, tested);
        const std::size_t baseline = most_characteristic(demonstrations, training);
        const mean_distance_result to_baseline =
            detail::mean_distance_unchecked(demonstrations[baseline], demonstrations, tested);
        result.rows.push_back({names[g], training.size(), tested.size(), to_plan.mean,
                               to_baseline.mean, baseline, to_plan.incomparable,
                               to_baseline.incomparable});
        ++summary.groups;
        summary.plan_closer += to_plan.mean < to_baseline.mean ? 1 : 0;
        if (std::isfinite(to_plan.mean) && std::isfinite(to_baseline.mean) &&
            to_baseline.mean > 0.0) {
            ++summary.ratio_groups;
            ratio_sum += to_plan.mean / to_baseline.mean;
        }
    }
    summary.plan_closer_share = double(summary.plan_closer) / double(summary.groups);
    if (summary.ratio_groups > 0) {
        summary.mean_ratio = ratio_sum / double(summary.ratio_groups);
    }
    return result;
}

/// One row per group after the header group,training,tested,plan_mean_distance,
/// baseline_mean_distance,baseline_index,plan_incomparable,baseline_incomparable (group names
/// quoted as RFC 4180 asks when they hold commas, quotes or line breaks).
[[nodiscard]] inline std::string to_csv(const group_out_result& result) {
    std::string text = "group,training,tested,plan_mean_distance,baseline_mean_distance,"
                       "baseline_index,plan_incomparable,baseline_incomparable\n";
    for (const group_out_row& row : result.rows) {
        text += detail::csv_field(row.group) + ',' + std::to_string(row.training) + ',' +
                std::to_string(row.tested) + ',' + format_number(row.plan_mean_distance) + ',' +
                format_number(row.baseline_mean_distance) + ',' +
                std::to_string(row.baseline_index) + ',' + std::to_string(row.plan_incomparable) +
                ',' + std::to_string(row.baseline_incomparable) + '\n';
    }
    return text;
}

/// The "subject_<digits>" component of a demonstration name such as
/// "subject_3/task_5/take_0" (the KIT loaders' naming); input_error naming the name when no
/// '/'-separated component has that form.
[[nodiscard]] inline std::string subject_of(std::string_view demonstration_name) {
    constexpr std::string_view prefix = "subject_";
    std::size_t begin = 0;
    while (begin <= demonstration_name.size()) {
        std::size_t end = demonstration_name.find('/', begin);
        if (end == std::string_view::npos) {
            end = demonstration_name.size();
        }
        const std::string_view component = demonstration_name.substr(begin, end - begin);
        if (component.size() > prefix.size() && component.starts_with(prefix) &&
            std::all_of(component.begin() + std::ptrdiff_t(prefix.size()), component.end(),
                        [](char c) { return c >= '0' && c <= '9'; })) {
            return std::string(component);
        }
        begin = end + 1;
    }
    throw input_error("subject_of: demonstration name \"" + std::string(demonstration_name) +
                      "\" has no component subject_<number> (as in \"subject_3/task_5/take_0\")");
}

} // namespace tempo
