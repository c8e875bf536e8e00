// The timing of a pair of actions in the 4-D space of endpoints (τ⁴) and in the 3-D space
// T³ = T⁴ / uniform shifts (τ³ = (|a|/√2, |b|/√2, ω)), in which the learned timing models
// live. The scaling makes Euclidean distance in T³ equal the shift-minimised distance in
// T⁴. Fixed-size Eigen values only; never allocates.
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "tempo/timing/interval.hpp"

namespace tempo {

/// (a⁻, a⁺, b⁻, b⁺).
using timing4 = Eigen::Vector4d;

/// (λa, λb, ω) = (|a|/√2, |b|/√2, midpoint of b − midpoint of a).
using timing3 = Eigen::Vector3d;

namespace detail {
inline constexpr double sqrt_half = std::numbers::sqrt2 / 2.0;
} // namespace detail

[[nodiscard]] inline timing4 to_timing4(const interval& a, const interval& b) noexcept {
    return {a.start, a.end, b.start, b.end};
}

[[nodiscard]] inline timing3 to_timing3(const Eigen::Ref<const timing4>& tau) noexcept {
    return {(tau[1] - tau[0]) * detail::sqrt_half, (tau[3] - tau[2]) * detail::sqrt_half,
            0.5 * (tau[2] + tau[3]) - 0.5 * (tau[0] + tau[1])};
}

[[nodiscard]] inline timing3 to_timing3(const interval& a, const interval& b) noexcept {
    return to_timing3(to_timing4(a, b));
}

/// The τ⁴ with timing τ³ whose first action's midpoint lies at `anchor` (the shift T³ forgets).
[[nodiscard]] inline timing4 to_timing4(const Eigen::Ref<const timing3>& tau,
                                        double anchor = 0.0) noexcept {
    const double half_a = tau[0] * detail::sqrt_half;
    const double half_b = tau[1] * detail::sqrt_half;
    const double b_mid = anchor + tau[2];
    return {anchor - half_a, anchor + half_a, b_mid - half_b, b_mid + half_b};
}

/// The two intervals of τ³ with the first action's midpoint at `anchor`.
struct interval_pair {
    interval a;
    interval b;
};
[[nodiscard]] inline interval_pair to_intervals(const Eigen::Ref<const timing3>& tau,
                                                double anchor = 0.0) noexcept {
    const timing4 ends = to_timing4(tau, anchor);
    return {{ends[0], ends[1]}, {ends[2], ends[3]}};
}

/// d(τ₁, τ₂) = ‖τ³₁ − τ³₂‖.
[[nodiscard]] inline double distance(const Eigen::Ref<const timing3>& first,
                                     const Eigen::Ref<const timing3>& second) noexcept {
    return (first - second).norm();
}

/// min over s of ‖τ⁴₁ − (τ⁴₂ + s·1)‖: the best shift is the mean difference.
[[nodiscard]] inline double shift_invariant_distance(
    const Eigen::Ref<const timing4>& first, const Eigen::Ref<const timing4>& second) noexcept {
    const timing4 difference = first - second;
    return (difference.array() - difference.mean()).matrix().norm();
}

} // namespace tempo
