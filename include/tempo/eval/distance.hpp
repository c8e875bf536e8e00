// The plan distance of DESIGN.md §3: the shift-minimised distance between two timelines over
// their common actions, and the mean distance of one timeline to several. Undefined (NaN)
// where two timelines share no action; every caller skips and counts such pairs.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// d(P, Q) = min over s of ‖q − (p + s·1)‖, p and q the stacked starts and ends of the actions
/// both timelines contain. With no common action the distance is undefined: distance and shift
/// are NaN and common_actions is 0; every function below skips such pairs and counts them.
struct timeline_distance {
    double distance = std::numeric_limits<double>::quiet_NaN();
    std::size_t common_actions = 0;
    /// The minimising s = mean(q − p): what P must be shifted by to lie best on Q.
    double shift = std::numeric_limits<double>::quiet_NaN();

    /// The per-endpoint root mean square, distance / √(2·common_actions): comparable across
    /// tasks with different numbers of actions. The experiments report it beside the plain
    /// distance (DESIGN.md's, which the paper's comparison uses and the baseline is chosen by).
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
        // The message is built only for a bad interval: the consensus checks every
        // demonstration in every reweighting round.
        if (times[a] && !is_valid(*times[a])) {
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
                              " names demonstration " + std::to_string(d) + ", out of range (" +
                              std::to_string(demonstrations) + " demonstrations)");
        }
        if (seen[d]) {
            throw input_error(std::string(caller) + ": entry " + std::to_string(position) +
                              " repeats demonstration " + std::to_string(d));
        }
        seen[d] = true;
    }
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
    /// The mean over the same demonstrations of the per-endpoint root mean square
    /// (timeline_distance::rms): the sum favours timelines with fewer common actions, this
    /// does not.
    double mean_rms = std::numeric_limits<double>::quiet_NaN();
    std::size_t compared = 0;
    std::size_t incomparable = 0;
};

namespace detail {

inline mean_distance_result mean_distance_unchecked(const timeline& p,
                                                    const std::vector<timeline>& demonstrations,
                                                    std::span<const std::size_t> among) {
    mean_distance_result result;
    double sum = 0.0;
    double rms_sum = 0.0;
    for (const std::size_t d : among) {
        const timeline_distance between = distance_unchecked(p, demonstrations[d]);
        if (between.common_actions == 0) {
            ++result.incomparable;
        } else {
            ++result.compared;
            sum += between.distance;
            rms_sum += between.rms();
        }
    }
    if (result.compared > 0) {
        result.mean = sum / double(result.compared);
        result.mean_rms = rms_sum / double(result.compared);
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

} // namespace tempo
