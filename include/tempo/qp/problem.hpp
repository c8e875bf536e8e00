// The dense convex quadratic program every tempo QP solver takes, its validation, and the
// result every solver returns:
//     minimise 1/2 x'Gx + g'x  subject to  A_e x = b_e,  A_i x <= b_i.
// Plain data: validation is explicit (validate) so that a caller can check a problem before
// handing it to a solver, and solvers call it themselves. Nothing here solves anything, and
// numerical outcomes (infeasible, not convex, ...) are statuses, never exceptions.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"

namespace tempo {

template <std::floating_point Scalar = double>
struct qp_problem {
    using scalar = Scalar;
    using matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    using vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

    matrix hessian;           ///< G, n x n, symmetric; solvers read its lower triangle
    vector gradient;          ///< g, n
    matrix equality_matrix;   ///< A_e, m_e x n (0 x 0 also means "no equalities")
    vector equality_rhs;      ///< b_e, m_e
    matrix inequality_matrix; ///< A_i, m_i x n, rows of A_i x <= b_i (0 x 0: none)
    vector inequality_rhs;    ///< b_i, m_i

    [[nodiscard]] Eigen::Index variables() const noexcept { return hessian.rows(); }
};

namespace detail {

/// "1 row", "3 rows"; `plural` defaults to the noun with an "s".
[[nodiscard]] inline std::string count_text(Eigen::Index count, std::string_view noun,
                                            std::string_view plural = {}) {
    const std::string many = plural.empty() ? std::string(noun) + "s" : std::string(plural);
    return std::to_string(count) + " " + (count == 1 ? std::string(noun) : many);
}

template <class Derived>
void check_finite(const Eigen::MatrixBase<Derived>& values, std::string_view field) {
    // x * 0 is 0 exactly for finite x and NaN otherwise, and Eigen vectorises the sum.
    if (!std::isnan((values.array() * typename Derived::Scalar(0)).sum())) {
        return;
    }
    for (Eigen::Index column = 0; column < values.cols(); ++column) {
        for (Eigen::Index row = 0; row < values.rows(); ++row) {
            const typename Derived::Scalar value = values(row, column);
            if (std::isfinite(value)) {
                continue;
            }
            std::string where = "row " + std::to_string(row);
            if (values.cols() != 1) {
                where += ", column " + std::to_string(column);
            }
            throw input_error("qp_problem: " + std::string(field) + " has a non-finite entry " +
                              format_number(static_cast<double>(value)) + " at " + where);
        }
    }
}

/// A constraint block: its matrix must have the problem's n columns (a 0 x 0 matrix stands
/// for "no constraints", which is what a default-constructed member holds) and its
/// right-hand side one row per matrix row.
template <class Scalar>
void check_constraint_shape(const typename qp_problem<Scalar>::matrix& constraints,
                            const typename qp_problem<Scalar>::vector& rhs,
                            std::string_view matrix_field, std::string_view rhs_field,
                            Eigen::Index variables) {
    const bool empty_placeholder = constraints.rows() == 0 && constraints.cols() == 0;
    if (!empty_placeholder && constraints.cols() != variables) {
        throw input_error("qp_problem: " + std::string(matrix_field) + " has " +
                          count_text(constraints.cols(), "column") + ", the problem has " +
                          count_text(variables, "variable") + " (hessian is " +
                          std::to_string(variables) + " x " + std::to_string(variables) + ")");
    }
    if (rhs.rows() != constraints.rows()) {
        throw input_error("qp_problem: " + std::string(rhs_field) + " has " +
                          count_text(rhs.rows(), "row") + ", " + std::string(matrix_field) +
                          " has " + std::to_string(constraints.rows()));
    }
}

} // namespace detail

/// Relative asymmetry |G_ij - G_ji| <= sqrt(eps) * max|G| is accepted: a Hessian assembled by
/// floating-point sums is rarely bit-symmetric, and solvers read only one triangle, so such
/// differences change the problem by far less than its own rounding.
template <std::floating_point Scalar>
[[nodiscard]] Scalar symmetry_tolerance(const qp_problem<Scalar>& problem) {
    const Scalar scale =
        problem.hessian.size() == 0 ? Scalar(0) : problem.hessian.cwiseAbs().maxCoeff();
    return std::sqrt(std::numeric_limits<Scalar>::epsilon()) * scale;
}

/// Throws input_error naming the field and the numbers at fault unless the problem is well
/// formed: consistent dimensions, finite entries, a symmetric Hessian. Convexity is not
/// checked here; it is a numerical outcome each solver reports.
template <std::floating_point Scalar>
void validate(const qp_problem<Scalar>& problem) {
    const Eigen::Index n = problem.hessian.rows();
    if (problem.hessian.cols() != n) {
        throw input_error("qp_problem: hessian is " + std::to_string(n) + " x " +
                          std::to_string(problem.hessian.cols()) + ", it must be square");
    }
    if (problem.gradient.rows() != n) {
        throw input_error("qp_problem: gradient has " +
                          detail::count_text(problem.gradient.rows(), "row") + ", hessian has " +
                          std::to_string(n));
    }
    detail::check_constraint_shape<Scalar>(problem.equality_matrix, problem.equality_rhs,
                                           "equality_matrix", "equality_rhs", n);
    detail::check_constraint_shape<Scalar>(problem.inequality_matrix, problem.inequality_rhs,
                                           "inequality_matrix", "inequality_rhs", n);
    detail::check_finite(problem.hessian, "hessian");
    detail::check_finite(problem.gradient, "gradient");
    detail::check_finite(problem.equality_matrix, "equality_matrix");
    detail::check_finite(problem.equality_rhs, "equality_rhs");
    detail::check_finite(problem.inequality_matrix, "inequality_matrix");
    detail::check_finite(problem.inequality_rhs, "inequality_rhs");

    const Scalar tolerance = symmetry_tolerance(problem);
    for (Eigen::Index column = 0; column < n; ++column) {
        for (Eigen::Index row = column + 1; row < n; ++row) {
            const Scalar lower = problem.hessian(row, column);
            const Scalar upper = problem.hessian(column, row);
            if (std::abs(lower - upper) > tolerance) {
                throw input_error(
                    "qp_problem: hessian is not symmetric: entry (" + std::to_string(row) + ", " +
                    std::to_string(column) + ") = " + format_number(static_cast<double>(lower)) +
                    " but entry (" + std::to_string(column) + ", " + std::to_string(row) +
                    ") = " + format_number(static_cast<double>(upper)));
            }
        }
    }
}

enum class qp_status {
    optimal,    ///< x satisfies every constraint within the solver's tolerance and is the minimiser
    infeasible, ///< the constraints admit no point (inconsistent equalities, contradictory
                ///< inequalities)
    iteration_limit, ///< stopped after the solver's iteration budget; x is the last iterate
    not_convex,      ///< G is not (numerically) positive definite; nothing was solved
    /// Rounding or overflow left the solver unable to tell: no point it could certify as
    /// optimal, no certificate of infeasibility it could check (a problem scaled beyond what
    /// the floating-point type resolves). Said instead of a status it cannot stand behind.
    numerical_failure,
};

[[nodiscard]] constexpr std::string_view to_string(qp_status status) noexcept {
    switch (status) {
    case qp_status::optimal: return "optimal";
    case qp_status::infeasible: return "infeasible";
    case qp_status::iteration_limit: return "iteration_limit";
    case qp_status::not_convex: return "not_convex";
    case qp_status::numerical_failure: return "numerical_failure";
    }
    return "unknown";
}

inline std::ostream& operator<<(std::ostream& out, qp_status status) {
    return out << to_string(status);
}

/// What a solver returns. Sizes always match the problem (n, m_e, m_i), whatever the status,
/// so kkt_residuals can check any result; only an optimal result is a solution.
template <std::floating_point Scalar = double>
struct qp_result {
    using vector = typename qp_problem<Scalar>::vector;

    qp_status status = qp_status::infeasible;
    vector x;
    Scalar objective = 0; ///< 1/2 x'Gx + g'x evaluated at the returned x
    /// Lagrangian L = 1/2 x'Gx + g'x + lambda_e'(A_e x - b_e) + lambda_i'(A_i x - b_i), so at
    /// the optimum G x + g + A_e' lambda_e + A_i' lambda_i = 0 and lambda_i >= 0.
    vector equality_multipliers;
    vector inequality_multipliers;        ///< zero off the active set
    std::vector<Eigen::Index> active_set; ///< indices of the active inequalities, ascending
    std::size_t iterations = 0;

    [[nodiscard]] bool optimal() const noexcept { return status == qp_status::optimal; }
};

} // namespace tempo
