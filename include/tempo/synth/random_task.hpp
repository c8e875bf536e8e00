// Random bimanual ground-truth tasks of any size, for benchmarks and scaling tests: each hand
// performs its share of the actions in sequence, and every task mode is a random timeline of
// them (so every mode is consistent by construction), with consecutive actions of a hand
// sometimes meeting and sometimes apart. Same size and seed, same task. It builds models
// only; generating demonstrations from them is generator.hpp's job.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/random.hpp"
#include "tempo/synth/task_model.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

struct random_task_options {
    std::size_t actions = 10;
    std::size_t modes = 2;
    /// The chance that an action of a hand starts right as the hand's previous one ends.
    double meets_share = 0.4;
};

/// A random task; actions alternate between the hands (action a is the left hand's when a
/// is even), so each hand has about half of them.
[[nodiscard]] inline synthetic_task random_bimanual_task(const random_task_options& options,
                                                         std::uint64_t seed) {
    if (options.actions == 0 || options.modes == 0) {
        throw input_error("random_task_options: actions = " + std::to_string(options.actions) +
                          " and modes = " + std::to_string(options.modes) +
                          " must both be positive");
    }
    if (!(options.meets_share >= 0.0 && options.meets_share <= 1.0)) {
        throw input_error("random_task_options: meets_share = " +
                          format_number(options.meets_share) + " is not in [0, 1]");
    }
    static constexpr const char* verbs[] = {"approach", "lift",  "hold", "pour",
                                            "cut",      "place", "stir", "wipe"};
    random_engine random(seed);
    std::vector<synthetic_action> actions;
    for (std::size_t a = 0; a < options.actions; ++a) {
        const double mean = 0.5 + 2.5 * uniform_unit(random);
        actions.push_back({{verbs[a % std::size(verbs)], "object_" + std::to_string(a)},
                           a % 2 == 0 ? hand::left : hand::right,
                           {mean, 0.1 * mean, 0.3 * mean}});
    }
    std::vector<task_mode> modes;
    for (std::size_t mode = 0; mode < options.modes; ++mode) {
        std::vector<interval> timeline(options.actions);
        // Whole tenths of a second keep equal endpoints exactly equal.
        double clock[2] = {std::round(10.0 * uniform_unit(random)) / 10.0,
                           std::round(10.0 * uniform_unit(random)) / 10.0};
        for (std::size_t a = 0; a < options.actions; ++a) {
            double& now = clock[a % 2];
            if (a >= 2 && uniform_unit(random) >= options.meets_share) {
                now += std::round(1.0 + 20.0 * uniform_unit(random)) / 10.0;
            }
            const double length = std::round(10.0 * actions[a].duration.mean) / 10.0 + 0.1;
            timeline[a] = {now, now + length};
            now = timeline[a].end;
        }
        modes.push_back({"mode " + std::to_string(mode), 1.0, relations_of(timeline)});
    }
    return synthetic_task("random task of " + std::to_string(options.actions) + " actions",
                          std::move(actions), std::move(modes));
}

} // namespace tempo
