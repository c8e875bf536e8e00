// What the demonstrations say about each pair of kept actions (DESIGN.md §1, §4): for every
// demonstration containing both, the four keypoint differences, the timing τ³ and the crisp
// Allen relation at tolerance ε. Both relation assessments and the timing models are
// computed from this alone. Pairs never observed together are listed, never given made-up
// samples; nothing here fits a model or draws a random number.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tempo/allen/pair_index.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/random.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/relation_of.hpp"
#include "tempo/timing/timing_space.hpp"

namespace tempo {

/// One frame at 30 fps, the frame rate of the KIT Bimanual Actions recordings: endpoints this
/// close are one endpoint measured twice.
inline constexpr double default_tolerance = 1.0 / 30.0;

/// The four keypoint differences of a to b, in the order of allen::sign_pattern:
/// (a⁻ − b⁻, a⁻ − b⁺, a⁺ − b⁻, a⁺ − b⁺).
inline constexpr std::size_t keypoint_count = 4;
[[nodiscard]] constexpr std::array<double, keypoint_count> keypoint_differences(
    const interval& a, const interval& b) noexcept {
    return {a.start - b.start, a.start - b.end, a.end - b.start, a.end - b.end};
}

/// The samples of one pair of kept actions (first < second, "a" and "b"), one per
/// demonstration that contains both, in demonstration order: column n of every matrix and
/// entry n of every vector belong to demonstrations[n].
struct observed_pair {
    std::size_t first = 0;
    std::size_t second = 0;
    std::vector<std::size_t> demonstrations;
    /// differences[k](n): keypoint difference k (see keypoint_differences) in demonstration n.
    std::array<Eigen::RowVectorXd, keypoint_count> differences;
    /// τ³ of (a, b), one column per demonstration.
    Eigen::Matrix3Xd timings;
    /// relation_of(a, b, tolerance) in each demonstration.
    std::vector<allen::relation> relations;
    /// In how many of them both actions are performed by the same hand.
    std::size_t same_hand = 0;

    [[nodiscard]] std::size_t size() const noexcept { return demonstrations.size(); }
};

namespace detail {

inline void check_tolerance(double tolerance, const std::string& name) {
    if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
        throw input_error(name + " = " + format_number(tolerance) +
                          " is invalid: it must be finite and non-negative (seconds within "
                          "which two endpoints count as equal)");
    }
}

} // namespace detail

/// The samples of every pair of kept actions observed together in at least one
/// demonstration, in pair_index order, and the list of pairs that never were.
class pair_statistics {
public:
    pair_statistics() = default;

    /// Raises input_error for a tolerance that is negative or not finite.
    explicit pair_statistics(const occurrence_table& occurrences,
                             double tolerance = default_tolerance)
        : pairs_(occurrences.actions()), position_(pairs_.size(), unobserved_position),
          tolerance_(tolerance) {
        detail::check_tolerance(tolerance, "pair_statistics: tolerance");
        collect(occurrences);
    }

    [[nodiscard]] std::size_t actions() const noexcept { return pairs_.variables(); }
    /// All pairs of kept actions, observed or not.
    [[nodiscard]] const pair_index& pairs() const noexcept { return pairs_; }
    [[nodiscard]] double tolerance() const noexcept { return tolerance_; }

    /// The observed pairs, in increasing pair_index order.
    [[nodiscard]] const std::vector<observed_pair>& observed() const noexcept { return observed_; }
    /// The pairs (first < second) no demonstration contains both actions of.
    [[nodiscard]] const std::vector<std::pair<std::size_t, std::size_t>>& unobserved()
        const noexcept {
        return unobserved_;
    }

    /// The samples of {i, j} (stored from the lower to the higher index), or nullptr when the
    /// pair was never observed; input_error for i = j or an index out of range.
    [[nodiscard]] const observed_pair* find(std::size_t i, std::size_t j) const {
        const std::size_t position = position_[pairs_.at(i, j)];
        return position == unobserved_position ? nullptr : &observed_[position];
    }
    /// The position in observed() of pair `pair` (a pair_index id), or unobserved_position.
    [[nodiscard]] std::size_t observed_position(std::size_t pair) const noexcept {
        return position_[pair];
    }

    static constexpr std::size_t unobserved_position = static_cast<std::size_t>(-1);

private:
    void collect(const occurrence_table& occurrences) {
        const std::size_t demos = occurrences.demonstrations();
        // Counted first, so that every pair's samples are allocated once at their final size.
        std::vector<std::size_t> together(pairs_.size(), 0);
        for (std::size_t d = 0; d < demos; ++d) {
            for (std::size_t pair = 0; pair < pairs_.size(); ++pair) {
                const auto [i, j] = pairs_.endpoints(pair);
                together[pair] += occurrences(d, i) && occurrences(d, j) ? 1 : 0;
            }
        }
        for (std::size_t pair = 0; pair < pairs_.size(); ++pair) {
            const auto [i, j] = pairs_.endpoints(pair);
            if (together[pair] == 0) {
                unobserved_.emplace_back(i, j);
                continue;
            }
            position_[pair] = observed_.size();
            observed_.push_back(sample(occurrences, i, j, together[pair]));
        }
    }

    [[nodiscard]] observed_pair sample(const occurrence_table& occurrences, std::size_t i,
                                       std::size_t j, std::size_t count) const {
        observed_pair samples;
        samples.first = i;
        samples.second = j;
        samples.demonstrations.reserve(count);
        samples.relations.reserve(count);
        for (Eigen::RowVectorXd& row : samples.differences) {
            row.resize(Eigen::Index(count));
        }
        samples.timings.resize(3, Eigen::Index(count));
        Eigen::Index column = 0;
        for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
            const std::optional<action_occurrence>& a = occurrences(d, i);
            const std::optional<action_occurrence>& b = occurrences(d, j);
            if (!a || !b) {
                continue;
            }
            const std::array<double, keypoint_count> differences =
                keypoint_differences(a->time, b->time);
            for (std::size_t k = 0; k < keypoint_count; ++k) {
                samples.differences[k](column) = differences[k];
            }
            samples.timings.col(column) = to_timing3(a->time, b->time);
            samples.relations.push_back(allen::relation_of(a->time, b->time, tolerance_));
            samples.demonstrations.push_back(d);
            samples.same_hand += a->performer == b->performer ? 1 : 0;
            ++column;
        }
        return samples;
    }

    pair_index pairs_;
    std::vector<std::size_t> position_;
    std::vector<observed_pair> observed_;
    std::vector<std::pair<std::size_t, std::size_t>> unobserved_;
    double tolerance_ = default_tolerance;
};

} // namespace tempo
