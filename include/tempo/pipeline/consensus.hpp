// The consensus parametrization: the plan under the assigned relations that minimises the
// mean plan distance (DESIGN.md §3) to the demonstrations, found by iteratively reweighted
// QPs, each demonstration weighted 1/d(plan, D) (Weiszfeld's scheme for the geometric
// median, here over the timelines the relations allow). It is robust to demonstrations of
// other task modes: a far demonstration pulls with a weight that shrinks with its distance.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/eval/distance.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/qp/dual_active_set.hpp"

namespace tempo {

/// Weiszfeld's floor: a demonstration the plan (nearly) passes through would get an unbounded
/// weight; 50 ms is below the spread of any human timing and keeps the QP well scaled.
inline constexpr double consensus_distance_floor = 0.05;

/// The range of one action's duration the consensus keeps it in (seconds, low ≤ high).
struct duration_band {
    double low = 0.0;
    double high = 0.0;
};

/// The parametrization of `relations` after up to `rounds` reweighting rounds from the
/// unweighted solve of `targets` (whose demonstrations' weights it replaces); rounds stop
/// early once no weight changes by 0.1 % and no duration target moves.
///
/// With `bands` (one entry per action, none for an action without one) and duration_share
/// > 0, the rounds also keep each duration in its band: they minimise, by majorise-minimise,
///   Σ_D d(x, D) + κ/2 · Σ_a dist(|a|, band_a)²,
/// κ = duration_share × the total weight of the first `whole_demonstrations` targets (all by
/// default) after the first reweighting, then fixed: a caller that adds more targets per
/// demonstration (parts of it, see add_subtask_demonstration_targets) names the whole ones,
/// so that the bands weigh as much against the demonstrations as without the parts. dist(·, band)²
/// is majorised at the current duration by the squared distance to the current duration's
/// projection onto the band, so each round adds, per action, a duration term towards that
/// projection: a duration outside its band is pulled to the nearest edge, one inside is held where
/// it is (a proximal term). The sum never increases from the first reweighted round on, and
/// durations already inside their bands cost nothing. An action that few demonstrations perform
/// would otherwise be pulled by few terms and could be squeezed to the minimum length to suit the
/// others.
///
/// Returns the first result that is not ok(), if any, so that a caller reports the round that
/// failed. Each solve uses a fresh `Solver`. A template, so that nothing of the solver is
/// compiled into a translation unit that does not call it.
template <class Solver = dual_active_set_solver<double>>
[[nodiscard]] parametrization_result consensus_parametrization(
    const constraint_network<interval_algebra>& relations, parametrization_targets targets,
    const parametrization_options& shape, std::size_t rounds, double duration_share = 0.0,
    std::span<const std::optional<duration_band>> bands = {},
    std::size_t whole_demonstrations = static_cast<std::size_t>(-1)) {
    const bool banded = !bands.empty() && duration_share > 0.0;
    if (banded) {
        targets.durations.assign(bands.size(), std::nullopt);
        targets.duration_weights.assign(bands.size(), 0.0);
    }
    parametrization_result result = parametrize<Solver>(relations, targets, shape);
    double kappa = -1.0;
    for (std::size_t round = 0; round < rounds && result.ok(); ++round) {
        bool changed = false;
        const timeline current(result.times.begin(), result.times.end());
        for (demonstration_target& shown : targets.demonstrations) {
            const double d = distance(current, shown.times).distance;
            const double weight = std::isnan(d) ? 0.0 : 1.0 / std::max(d, consensus_distance_floor);
            changed = changed || std::abs(weight - shown.weight) > 1e-3 * shown.weight;
            shown.weight = weight;
        }
        if (banded) {
            if (kappa < 0.0) {
                kappa = 0.0;
                const std::size_t counted =
                    std::min(whole_demonstrations, targets.demonstrations.size());
                for (std::size_t t = 0; t < counted; ++t) {
                    kappa += duration_share * targets.demonstrations[t].weight;
                }
            }
            for (std::size_t a = 0; a < bands.size(); ++a) {
                if (!bands[a]) {
                    continue;
                }
                const double length = result.times[a].length();
                const double nearest = std::clamp(length, bands[a]->low, bands[a]->high);
                changed = changed || !targets.durations[a] ||
                          std::abs(nearest - *targets.durations[a]) > 1e-6;
                targets.durations[a] = nearest;
                targets.duration_weights[a] = kappa;
            }
        }
        if (!changed) {
            break;
        }
        result = parametrize<Solver>(relations, targets, shape);
    }
    return result;
}

} // namespace tempo
