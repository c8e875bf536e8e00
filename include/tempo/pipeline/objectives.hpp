// What the parametrization QP pulls a subtask's plan towards, as policies: the assignment
// always holds exactly (the QP's constraints); the objective decides the soft targets and how
// the QP is solved for them. Two are provided, tempo's consensus and the paper's pair models;
// the README's table compares them on the KIT data. Their members are templates on the QP
// solver, so that a translation unit that only includes this header compiles none of it.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/pipeline/consensus.hpp"
#include "tempo/pipeline/targets.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/qp/dual_active_set.hpp"
#include "tempo/stats/most_likely.hpp"

namespace tempo {

/// A timing objective: the parametrization of a subtask from its input and the targets that
/// name its actions (hands, labels). needs_timing_models says whether it reads the timing
/// models of planning_timings, so that a caller fits mixtures only for objectives that use
/// them; `name` is what messages and the command line call it.
template <class Objective>
concept timing_objective =
    std::copy_constructible<Objective> &&
    requires(const Objective& objective, const subtask_timing_input& input,
             parametrization_targets targets, const parametrization_options& shape) {
        {
            objective.parametrize(input, std::move(targets), shape)
        } -> std::same_as<parametrization_result>;
        { Objective::needs_timing_models } -> std::convertible_to<bool>;
        { Objective::name } -> std::convertible_to<std::string_view>;
    };

/// The demonstrations themselves: the plan minimising the mean plan distance (DESIGN.md §3) to
/// the demonstrations learned from (consensus_parametrization). It plans for the measure the
/// evaluation uses, is robust to demonstrations of other task modes and copes with actions
/// that only some demonstrations perform; on KIT task 6 it is what makes plans beat the most
/// characteristic demonstration (see the README). The default.
struct consensus_objective {
    /// Reweighting rounds after the first (unweighted) solve; 0 is the plain least-squares
    /// consensus. Rounds stop early once no weight changes by 0.1 %.
    std::size_t rounds = 20;
    /// Each action's duration is kept in its band, the band_low to band_high quantiles of its
    /// durations in the demonstrations that perform it, by a penalty of duration_share times
    /// all demonstrations' weight on its squared distance to the band (consensus_parametrization).
    /// 0 leaves durations to the demonstration terms alone, and actions few demonstrations
    /// perform may then be squeezed. On the largest modes of KIT tasks 1-6 the interquartile
    /// band at 20 put 110 of the 111 planned durations inside their demonstrated p10-p90
    /// (101 at 0), with the learning curves at least as close (README).
    double duration_share = 20.0;
    double band_low = 0.25;
    double band_high = 0.75;
    /// Also minimise each demonstration's distance per subtask of the paper (its own shift
    /// per subtask, as the paper's evaluation measures it; add_subtask_demonstration_targets).
    bool per_subtask = true;

    static constexpr bool needs_timing_models = false;
    static constexpr std::string_view name = "consensus";

    template <class Solver = dual_active_set_solver<double>>
    [[nodiscard]] parametrization_result parametrize(const subtask_timing_input& input,
                                                     parametrization_targets targets,
                                                     const parametrization_options& shape) const {
        if (!(duration_share >= 0.0) || !std::isfinite(duration_share)) {
            throw input_error(
                "consensus_objective.duration_share = " + format_number(duration_share) +
                " is invalid: it must be finite and at least 0");
        }
        if (!(band_low >= 0.0 && band_low <= band_high && band_high <= 1.0)) {
            throw input_error("consensus_objective: band_low = " + format_number(band_low) +
                              " and band_high = " + format_number(band_high) +
                              " must satisfy 0 <= band_low <= band_high <= 1");
        }
        add_demonstration_targets(input.occurrences, input.actions, input.timings.demonstrations,
                                  targets);
        const std::size_t whole_demonstrations = targets.demonstrations.size();
        if (per_subtask) {
            add_subtask_demonstration_targets(input.occurrences, input.actions, input.subtask_of,
                                              input.timings.demonstrations, targets);
        }
        const std::vector<std::optional<duration_band>> bands =
            duration_share > 0.0 ? duration_bands(input.occurrences, input.actions,
                                                  input.timings.demonstrations, band_low, band_high)
                                 : std::vector<std::optional<duration_band>>{};
        return consensus_parametrization<Solver>(input.relations, std::move(targets), shape, rounds,
                                                 duration_share, bands, whole_demonstrations);
    }
};

/// The paper's objective: per pair, the most likely τ³ of its mixture (re-weighted to the
/// demonstrations of the assignment's task mode) inside the assigned relation's region, and
/// per action the most likely duration, all weighted alike (add_pair_model_targets).
struct pair_models_objective {
    /// The task mode's demonstrations are those whose share of the subtask's pairs agreeing
    /// with the assignment is within this of the best share.
    double mode_slack = 0.05;
    most_likely_options most_likely;

    static constexpr bool needs_timing_models = true;
    static constexpr std::string_view name = "pair_models";

    template <class Solver = dual_active_set_solver<double>>
    [[nodiscard]] parametrization_result parametrize(const subtask_timing_input& input,
                                                     parametrization_targets targets,
                                                     const parametrization_options& shape) const {
        add_pair_model_targets<Solver>(input, mode_slack, most_likely, shape, targets);
        return tempo::parametrize<Solver>(input.relations, targets, shape);
    }
};

} // namespace tempo
