// Whether a plan could be executed the way people did: is each planned duration within the
// range most demonstrations of that action take (by default the 10th to the 90th percentile of
// its durations in the demonstrations that perform it), and is the plan's length within the
// range of the demonstrations' lengths? The plan distance (distance.hpp) cannot see this: it
// counts only the actions each demonstration performs, so squeezing an action that few
// demonstrations perform to the minimum length costs it almost nothing, and a plan can beat
// every demonstration with slivers no robot should execute.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/stats/quantile.hpp"
#include "tempo/task/action_set.hpp"

namespace tempo {

struct realism_options {
    /// The range a planned value must fall in: these quantiles of the demonstrated values,
    /// 0 ≤ low ≤ high ≤ 1.
    double low = 0.1;
    double high = 0.9;
};

struct action_realism {
    std::size_t action = 0;
    double planned = 0.0; ///< the planned duration
    demonstrated_range shown;
    bool inside = false;
};

struct realism_report {
    realism_options options;
    /// Per planned action, by action index.
    std::vector<action_realism> actions;
    /// From the plan's first start to its last end.
    double planned_length = 0.0;
    /// Each demonstration's length: from the first start to the last end of the plan's actions
    /// it performs (demonstrations that perform none are not counted).
    demonstrated_range shown_length;
    bool length_inside = false;

    /// How many planned durations are inside their demonstrated range.
    [[nodiscard]] std::size_t inside() const noexcept {
        return static_cast<std::size_t>(std::count_if(
            actions.begin(), actions.end(), [](const action_realism& a) { return a.inside; }));
    }
    /// "k of n durations inside their demonstrated p10–p90; length L s, demonstrated p10–p90
    /// a–b s (inside|outside)".
    [[nodiscard]] std::string summary() const {
        const auto percent = [](double share) {
            return std::to_string(static_cast<int>(share * 100.0 + 0.5));
        };
        const std::string range = "p" + percent(options.low) + "–p" + percent(options.high);
        std::ostringstream text;
        text.precision(3);
        text << inside() << " of " << actions.size() << " durations inside their demonstrated "
             << range << "; length " << planned_length << " s, demonstrated " << range << ' '
             << shown_length.low << "–" << shown_length.high << " s ("
             << (length_inside ? "inside" : "outside") << ')';
        return text.str();
    }
};

namespace detail {

[[nodiscard]] inline demonstrated_range range_of(std::vector<double> values,
                                                 const realism_options& options) {
    std::sort(values.begin(), values.end());
    return {quantile_of_sorted(values, options.low), quantile_of_sorted(values, 0.5),
            quantile_of_sorted(values, options.high), values.size()};
}

inline void check_realism_options(const realism_options& options) {
    if (!(options.low >= 0.0 && options.low <= options.high && options.high <= 1.0)) {
        throw input_error("realism_options: low = " + format_number(options.low) + " and high = " +
                          format_number(options.high) + " must satisfy 0 <= low <= high <= 1");
    }
}

} // namespace detail

/// What the demonstrations of `occurrences` (the table of the model `planned` was planned
/// from: one column per planned action) show of its timing. Raises input_error when the
/// options are out of range, the table's actions are not the plan's, or an action is
/// performed by no demonstration.
[[nodiscard]] inline shown_timing shown_timing_of(const plan& planned,
                                                  const occurrence_table& occurrences,
                                                  const realism_options& options = {}) {
    detail::check_realism_options(options);
    if (occurrences.actions() != planned.actions.size()) {
        throw input_error("shown_timing_of: the plan has " +
                          std::to_string(planned.actions.size()) +
                          " actions, the demonstrations' "
                          "occurrence table " +
                          std::to_string(occurrences.actions()));
    }
    shown_timing shown;
    shown.low_quantile = options.low;
    shown.high_quantile = options.high;
    for (std::size_t a = 0; a < planned.actions.size(); ++a) {
        std::vector<double> durations = durations_of(occurrences, a);
        if (durations.empty()) {
            throw input_error("shown_timing_of: action " + std::to_string(a) + " (" +
                              planned.actions[a].label + ") is performed by no demonstration");
        }
        shown.durations.push_back(detail::range_of(std::move(durations), options));
    }
    std::vector<double> lengths;
    for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
        double first = std::numeric_limits<double>::infinity();
        double last = -std::numeric_limits<double>::infinity();
        for (std::size_t a = 0; a < occurrences.actions(); ++a) {
            if (const auto& seen = occurrences(d, a)) {
                first = std::min(first, seen->time.start);
                last = std::max(last, seen->time.end);
            }
        }
        if (first <= last) {
            lengths.push_back(last - first);
        }
    }
    if (!lengths.empty()) {
        shown.length = detail::range_of(std::move(lengths), options);
    }
    return shown;
}

/// The realism of `planned` against what `shown` records of its demonstrations; input_error
/// when `shown` does not have one duration range per planned action.
[[nodiscard]] inline realism_report assess_realism(const plan& planned, const shown_timing& shown) {
    if (shown.durations.size() != planned.actions.size()) {
        throw input_error("assess_realism: the plan has " + std::to_string(planned.actions.size()) +
                          " actions, its shown timing " + std::to_string(shown.durations.size()) +
                          " duration ranges");
    }
    realism_report report;
    report.options = {shown.low_quantile, shown.high_quantile};
    for (std::size_t a = 0; a < planned.actions.size(); ++a) {
        action_realism assessed{a, planned.actions[a].time.length(), shown.durations[a], false};
        assessed.inside = assessed.shown.contains(assessed.planned);
        report.actions.push_back(assessed);
    }
    report.planned_length = planned.end() - planned.start();
    report.shown_length = shown.length;
    report.length_inside =
        shown.length.demonstrations > 0 && shown.length.contains(report.planned_length);
    return report;
}

/// assess_realism against shown_timing_of(planned, occurrences, options).
[[nodiscard]] inline realism_report assess_realism(const plan& planned,
                                                   const occurrence_table& occurrences,
                                                   const realism_options& options = {}) {
    return assess_realism(planned, shown_timing_of(planned, occurrences, options));
}

} // namespace tempo
