// Leave-one-group-out: plan from every group of demonstrations but one (e.g. all subjects but
// one) and compare with the held-out group, beside the most characteristic demonstration of
// the training groups.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/eval/distance.hpp"
#include "tempo/eval/medoid.hpp"
#include "tempo/eval/timeline.hpp"

namespace tempo {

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
    /// The same means of the per-endpoint RMS distance (mean_distance_result::mean_rms).
    double plan_mean_rms = std::numeric_limits<double>::quiet_NaN();
    double baseline_mean_rms = std::numeric_limits<double>::quiet_NaN();
    /// Of the `tested` demonstrations, those read with the hands exchanged, and those left out
    /// as another task mode's (both 0 unless the experiment reads held-out takes against a
    /// learned mode, as relearned_leave_one_subject_out does).
    std::size_t mirrored = 0;
    std::size_t other_mode = 0;
};

/// "Closer" is strict; the mean ratio is over the groups where both means are finite and the
/// baseline's is positive (ratio_groups of them; NaN when none).
struct group_out_summary {
    std::size_t groups = 0;
    std::size_t plan_closer = 0;
    double plan_closer_share = std::numeric_limits<double>::quiet_NaN();
    double mean_ratio = std::numeric_limits<double>::quiet_NaN();
    std::size_t ratio_groups = 0;
    /// Groups where the plan's mean per-endpoint RMS distance is below the baseline's.
    std::size_t plan_closer_rms = 0;
    /// Groups where both means are defined: a group none of whose demonstrations could be
    /// compared (all of another mode, or sharing no action) can be closer for neither.
    std::size_t compared_groups = 0;
};

struct group_out_result {
    /// In the order the groups first appear.
    std::vector<group_out_row> rows;
    group_out_summary summary;
};

namespace detail {

/// The rows of a leave-one-group-out experiment as they come, and the sum of their ratios.
struct group_tally {
    group_out_result result;
    double ratio_sum = 0.0;
};

/// Adds one held-out group's row to the rows and the summary's counts.
inline void record_group(group_tally& tally, group_out_row row) {
    group_out_summary& summary = tally.result.summary;
    ++summary.groups;
    summary.plan_closer += row.plan_mean_distance < row.baseline_mean_distance ? 1 : 0;
    summary.plan_closer_rms += row.plan_mean_rms < row.baseline_mean_rms ? 1 : 0;
    summary.compared_groups +=
        std::isfinite(row.plan_mean_distance) && std::isfinite(row.baseline_mean_distance) ? 1 : 0;
    if (std::isfinite(row.plan_mean_distance) && std::isfinite(row.baseline_mean_distance) &&
        row.baseline_mean_distance > 0.0) {
        ++summary.ratio_groups;
        tally.ratio_sum += row.plan_mean_distance / row.baseline_mean_distance;
    }
    tally.result.rows.push_back(std::move(row));
}

/// The result with its shares and mean ratio (at least one group recorded).
[[nodiscard]] inline group_out_result finish_groups(group_tally tally) {
    group_out_summary& summary = tally.result.summary;
    summary.plan_closer_share = double(summary.plan_closer) / double(summary.groups);
    if (summary.ratio_groups > 0) {
        summary.mean_ratio = tally.ratio_sum / double(summary.ratio_groups);
    }
    return std::move(tally.result);
}

} // namespace detail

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
    detail::group_tally tally;
    for (std::size_t g = 0; g < names.size(); ++g) {
        std::vector<std::size_t> training;
        std::vector<std::size_t> tested;
        for (std::size_t d = 0; d < demonstrations.size(); ++d) {
            (number_of.at(groups[d]) == g ? tested : training).push_back(d);
        }
        const timeline planned = std::invoke(call, std::span<const std::size_t>(training));
        detail::check_timeline(planned, demonstrations.front().size(),
                               "leave_one_group_out: the plan without group \"" + names[g] + "\"");
        const mean_distance_result to_plan =
            detail::mean_distance_unchecked(planned, demonstrations, tested);
        const std::size_t baseline = most_characteristic(demonstrations, training);
        const mean_distance_result to_baseline =
            detail::mean_distance_unchecked(demonstrations[baseline], demonstrations, tested);
        detail::record_group(tally, {names[g], training.size(), tested.size(), to_plan.mean,
                                     to_baseline.mean, baseline, to_plan.incomparable,
                                     to_baseline.incomparable, to_plan.mean_rms,
                                     to_baseline.mean_rms, 0, 0});
    }
    return detail::finish_groups(std::move(tally));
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
