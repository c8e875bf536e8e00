// The pipeline's first step: the demonstrations it learns from. By default these are the
// demonstrations of the task's largest mode (task/modes.hpp), oriented so that each hand has
// the role most demonstrations give it; pipeline_options::modes chooses another mode or every
// demonstration as given.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/pipeline/options.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/modes.hpp"

namespace tempo {

/// What select_demonstrations chose, and from what.
struct selected_demonstrations {
    /// What is learned from: the chosen mode's oriented demonstrations, or all as given, in
    /// canonical order.
    task_demonstrations learned_from;
    /// The modes found, when a mode was chosen.
    std::optional<task_modes> modes;
    /// Which mode, with its size and the task's, when a mode was chosen.
    std::optional<plan_mode> mode;
};

/// The demonstrations of `task` that `selection` chooses, in canonical order
/// (in_canonical_order: the plan must not depend on the order of the input; the modes do not,
/// see task/modes.hpp); input_error naming the mode and its support when it does not exist or
/// holds fewer than selection.min_demonstrations.
[[nodiscard]] inline selected_demonstrations select_demonstrations(
    const task_demonstrations& task, const mode_selection& selection = {}) {
    if (!selection.mode) {
        return {in_canonical_order(task), std::nullopt, std::nullopt};
    }
    selected_demonstrations selected;
    selected.modes = find_modes(task, selection.finding);
    selected.learned_from = in_canonical_order(selected.modes->demonstrations_of(*selection.mode));
    const demonstrated_mode& chosen = selected.modes->modes[*selection.mode];
    if (chosen.size() < selection.min_demonstrations) {
        throw input_error("mode " + std::to_string(*selection.mode) + " of task \"" + task.name +
                          "\" has " + std::to_string(chosen.size()) + " of the " +
                          std::to_string(task.demonstrations.size()) + " demonstrations (" +
                          format_number(100.0 * chosen.support) + " %), too few to learn from: " +
                          "at least " + std::to_string(selection.min_demonstrations) +
                          " are needed (pipeline_options.modes.min_demonstrations)");
    }
    selected.mode = plan_mode{*selection.mode, chosen.size(), task.demonstrations.size()};
    return selected;
}

} // namespace tempo
