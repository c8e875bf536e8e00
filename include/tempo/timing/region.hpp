// Allen relations as regions of the timing space T³. With the first action's midpoint at 0,
// every endpoint difference is linear in τ³ = (λa, λb, ω), so a relation is a polyhedral cone
// cut by λ > 0: a volume, a plane or (for `=`) a line. For optimisation the strict
// inequalities are closed with a margin δ and lengths bounded below by a minimum length.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/timing/timing_space.hpp"

namespace tempo {

/// The linear description of one relation's region: equalities E τ = e, inequalities
/// A τ ≤ b. Every inequality comes from a strict comparison (an endpoint order or λ > 0), so
/// with a zero margin (or minimum length) `contains` tests the open relation, not its closure.
struct region {
    using row_matrix = Eigen::Matrix<double, Eigen::Dynamic, 3>;

    allen::relation relation = allen::relation::equals;
    double margin = 0.0;
    double min_length = 0.0;
    row_matrix equality_matrix;
    Eigen::VectorXd equality_rhs;
    row_matrix inequality_matrix;
    Eigen::VectorXd inequality_rhs;

    /// 3 for volumes, 2 for planes, 1 for the line of `=`.
    [[nodiscard]] int dimension() const noexcept {
        return 3 - static_cast<int>(equality_matrix.rows());
    }

    /// Whether τ lies in the region, each row checked to within `tolerance`. A row whose bound
    /// is zero (margin 0, or minimum length 0) must hold with room to spare: A τ < b − tolerance.
    [[nodiscard]] bool contains(const Eigen::Ref<const timing3>& tau,
                                double tolerance = 1e-9) const {
        if (equality_matrix.rows() > 0 &&
            ((equality_matrix * tau - equality_rhs).array().abs() > tolerance).any()) {
            return false;
        }
        const Eigen::VectorXd slack = inequality_rhs - inequality_matrix * tau;
        for (Eigen::Index row = 0; row < slack.size(); ++row) {
            const bool is_length_row = row >= slack.size() - 2;
            const bool open = is_length_row ? min_length == 0.0 : margin == 0.0;
            if (open ? !(slack[row] > tolerance) : !(slack[row] >= -tolerance)) {
                return false;
            }
        }
        return true;
    }
};

namespace detail {

/// Coefficients of the keypoint differences (a⁻−b⁻, a⁻−b⁺, a⁺−b⁻, a⁺−b⁺) in (λa, λb, ω),
/// from a⁻ = −λa/√2, a⁺ = λa/√2, b⁻ = ω − λb/√2, b⁺ = ω + λb/√2.
inline const std::array<Eigen::RowVector3d, 4>& keypoint_rows() {
    static const std::array<Eigen::RowVector3d, 4> rows = {
        Eigen::RowVector3d(-sqrt_half, sqrt_half, -1.0),
        Eigen::RowVector3d(-sqrt_half, -sqrt_half, -1.0),
        Eigen::RowVector3d(sqrt_half, sqrt_half, -1.0),
        Eigen::RowVector3d(sqrt_half, -sqrt_half, -1.0),
    };
    return rows;
}

inline void check_region_parameter(double value, const char* name, allen::relation r) {
    if (!std::isfinite(value) || value < 0.0) {
        throw input_error(std::string("region_of(") + std::string(allen::short_name(r)) +
                          "): " + name + " = " + format_number(value) +
                          " is invalid: it must be finite and non-negative");
    }
}

} // namespace detail

/// The region of T³ where the first action relates to the second by `r`; strict orders hold
/// with margin `margin` (x < y becomes x + margin ≤ y) and both lengths are ≥ `min_length`.
/// Inequality rows 0..3 are the strict keypoint comparisons in keypoint order (only those
/// the pattern makes strict), the last two the lengths of a and b.
[[nodiscard]] inline region region_of(allen::relation r, double margin = 0.0,
                                      double min_length = 0.0) {
    detail::check_region_parameter(margin, "margin", r);
    detail::check_region_parameter(min_length, "min_length", r);
    const allen::sign_pattern pattern = allen::pattern_of(r);
    region result;
    result.relation = r;
    result.margin = margin;
    result.min_length = min_length;

    std::size_t equalities = 0;
    for (const allen::sign s : pattern) {
        equalities += s == allen::sign::equal ? 1 : 0;
    }
    result.equality_matrix.resize(static_cast<Eigen::Index>(equalities), 3);
    result.equality_rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(equalities));
    const auto inequalities = static_cast<Eigen::Index>(6 - equalities);
    result.inequality_matrix.resize(inequalities, 3);
    result.inequality_rhs.resize(inequalities);

    Eigen::Index equality_row = 0;
    Eigen::Index inequality_row = 0;
    for (std::size_t at = 0; at < pattern.size(); ++at) {
        const Eigen::RowVector3d& difference = detail::keypoint_rows()[at];
        switch (pattern[at]) {
        case allen::sign::equal: result.equality_matrix.row(equality_row++) = difference; break;
        case allen::sign::less:
            result.inequality_matrix.row(inequality_row) = difference;
            result.inequality_rhs[inequality_row++] = -margin;
            break;
        case allen::sign::greater:
            result.inequality_matrix.row(inequality_row) = -difference;
            result.inequality_rhs[inequality_row++] = -margin;
            break;
        }
    }
    // |a| = √2 λa ≥ min_length.
    result.inequality_matrix.row(inequality_row) = Eigen::RowVector3d(-1.0, 0.0, 0.0);
    result.inequality_rhs[inequality_row++] = -min_length * detail::sqrt_half;
    result.inequality_matrix.row(inequality_row) = Eigen::RowVector3d(0.0, -1.0, 0.0);
    result.inequality_rhs[inequality_row] = -min_length * detail::sqrt_half;
    return result;
}

} // namespace tempo
