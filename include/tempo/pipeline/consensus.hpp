// The consensus parametrization: the plan under the assigned relations that minimises the
// mean plan distance (DESIGN.md §3) to the demonstrations, found by iteratively reweighted
// QPs, each demonstration weighted 1/d(plan, D) (Weiszfeld's scheme for the geometric
// median, here over the timelines the relations allow). It is robust to demonstrations of
// other task modes: a far demonstration pulls with a weight that shrinks with its distance.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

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

namespace detail {

/// Every duration target weighs `duration_share` times the demonstrations' total weight: as if
/// that share of every demonstration, whether it performs the action or not, asked for the
/// target duration. An action few demonstrations perform would otherwise be pulled by few
/// terms and could be squeezed to the minimum length to suit the others.
inline void weigh_durations(parametrization_targets& targets, double duration_share) {
    if (targets.durations.empty()) {
        return;
    }
    double total = 0.0;
    for (const demonstration_target& shown : targets.demonstrations) {
        total += shown.weight;
    }
    targets.duration_weights.assign(targets.durations.size(), duration_share * total);
}

} // namespace detail

/// The parametrization of `relations` after up to `rounds` reweighting rounds from the
/// unweighted solve of `targets` (whose demonstrations' weights it replaces); rounds stop
/// early once no weight changes by 0.1 %. Duration targets, if any, are weighed with
/// `duration_share` (detail::weigh_durations) for the first solve and again, once, with the
/// first reweighted demonstrations; from then on their weight κ stays fixed, so that every
/// round minimises a majoriser of Σ_D d(x, D) + κ/2 · Σ_a (|a| − target_a)² and that sum
/// never increases (with no duration targets: the mean distance never increases). Returns the
/// first result that is not ok(), if any, so that a caller reports the round that failed. Each
/// solve uses a fresh `Solver`. A template, so that nothing of the solver is compiled into a
/// translation unit that does not call it.
template <class Solver = dual_active_set_solver<double>>
[[nodiscard]] parametrization_result consensus_parametrization(
    const constraint_network<interval_algebra>& relations, parametrization_targets targets,
    const parametrization_options& shape, std::size_t rounds, double duration_share = 0.0) {
    detail::weigh_durations(targets, duration_share);
    parametrization_result result = parametrize<Solver>(relations, targets, shape);
    for (std::size_t round = 0; round < rounds && result.ok(); ++round) {
        bool changed = false;
        const timeline current(result.times.begin(), result.times.end());
        for (demonstration_target& shown : targets.demonstrations) {
            const double d = distance(current, shown.times).distance;
            const double weight = std::isnan(d) ? 0.0 : 1.0 / std::max(d, consensus_distance_floor);
            changed = changed || std::abs(weight - shown.weight) > 1e-3 * shown.weight;
            shown.weight = weight;
        }
        if (!changed) {
            break;
        }
        if (round == 0) {
            detail::weigh_durations(targets, duration_share);
        }
        result = parametrize<Solver>(relations, targets, shape);
    }
    return result;
}

} // namespace tempo
