// The baseline of the experiments: the most characteristic demonstration (DESIGN.md §3, the
// medoid, ranked first by how many actions a demonstration performs).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "tempo/eval/distance.hpp"
#include "tempo/eval/timeline.hpp"

namespace tempo {

namespace detail {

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
    return static_cast<std::size_t>(
        std::count_if(times.begin(), times.end(),
                      [](const std::optional<interval>& span) { return span.has_value(); }));
}

} // namespace detail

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
        detail::medoid_candidate scored{candidate,
                                        detail::present_actions(demonstrations[candidate]), 0, 0.0};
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

} // namespace tempo
