// Scaled residuals of the Karush-Kuhn-Tucker conditions of a qp_problem at a qp_result, so
// that any caller can check any solver's answer independently of how it was computed. It
// only measures: it never changes the result or decides a status.
//
// With the Lagrangian L = 1/2 x'Gx + g'x + lambda_e'(A_e x - b_e) + lambda_i'(A_i x - b_i),
// x and the multipliers solve the problem iff
//     A_e x = b_e, A_i x <= b_i                    (primal feasibility)
//     lambda_i >= 0                                (dual feasibility)
//     lambda_i,j (A_i x - b_i)_j = 0 for every j   (complementarity)
//     G x + g + A_e' lambda_e + A_i' lambda_i = 0  (stationarity)
// Each residual is made relative to the size of the terms it compares (see kkt_report), with
// a floor of 1 under the sizes of x and of the gradient terms: scaling a constraint row does
// not change it, and large numbers are not held to an absolute tolerance.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <string>

#include "tempo/core/error.hpp"
#include "tempo/qp/problem.hpp"

namespace tempo {

/// The four scaled residuals; every one is >= 0 and 0 at an exact solution. For a constraint
/// row a'x <= b (or = b) with residual res = a'x - b:
///  - primal: the largest violation |res| (equalities) or max(res, 0) (inequalities), each
///    divided by ||a||_2 (1 + ||x||_inf) + |b|: a distance to the constraint's hyperplane,
///    relative to the size of x and of the row's offset;
///  - stationarity: ||G x + g + A_e' lambda_e + A_i' lambda_i||_inf divided by
///    s = 1 + max(||G x||_inf, ||g||_inf, ||A_e' lambda_e||_inf, ||A_i' lambda_i||_inf);
///  - dual: the largest max(-lambda_j, 0) ||a_j||_inf / s, a negative multiplier measured
///    by the size of its term in the stationarity sum;
///  - complementarity: the largest (|lambda_j| ||a_j||_inf / s) times (|res_j| divided as in
///    primal), over the inequalities.
/// A non-finite residual (NaN in the result) is reported as infinity.
struct kkt_report {
    double primal = 0;
    double dual = 0;
    double complementarity = 0;
    double stationarity = 0;

    [[nodiscard]] double max() const noexcept {
        return std::max({primal, dual, complementarity, stationarity});
    }
};

namespace detail {

/// NaN must not vanish in a max (std::max keeps its first argument when compared with NaN).
[[nodiscard]] inline double worst(double current, double term) noexcept {
    if (std::isnan(term)) {
        return std::numeric_limits<double>::infinity();
    }
    return std::max(current, term);
}

inline void check_result_size(Eigen::Index actual, Eigen::Index expected, const char* field,
                              const char* what, const char* what_plural) {
    if (actual != expected) {
        throw input_error("kkt_residuals: result." + std::string(field) + " has " +
                          count_text(actual, "row") + ", the problem has " +
                          count_text(expected, what, what_plural));
    }
}

/// NaN when any entry is NaN, so that the residual built from it reports infinity.
template <class Vector>
[[nodiscard]] double inf_norm(const Vector& values) {
    return values.size() == 0
               ? 0.0
               : static_cast<double>(values.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>());
}

/// The residual of one constraint row divided as kkt_report's primal residual describes.
[[nodiscard]] inline double relative_residual(double residual, double row_norm, double rhs,
                                              double x_scale) noexcept {
    const double denominator = row_norm * x_scale + std::abs(rhs);
    return denominator > 0 ? residual / denominator : 0.0;
}

} // namespace detail

/// Throws input_error when the problem is malformed (see validate) or the result's sizes do
/// not match it. G is read through its lower triangle, as the solvers read it.
template <std::floating_point Scalar>
[[nodiscard]] kkt_report kkt_residuals(const qp_problem<Scalar>& problem,
                                       const qp_result<Scalar>& result) {
    using matrix = typename qp_problem<Scalar>::matrix;
    using vector = typename qp_problem<Scalar>::vector;
    validate(problem);
    const Eigen::Index n = problem.variables();
    const Eigen::Index equalities = problem.equality_rhs.rows();
    const Eigen::Index inequalities = problem.inequality_rhs.rows();
    detail::check_result_size(result.x.rows(), n, "x", "variable", "variables");
    detail::check_result_size(result.equality_multipliers.rows(), equalities,
                              "equality_multipliers", "equality", "equalities");
    detail::check_result_size(result.inequality_multipliers.rows(), inequalities,
                              "inequality_multipliers", "inequality", "inequalities");

    const vector& x = result.x;
    const vector& lambda_e = result.equality_multipliers;
    const vector& lambda_i = result.inequality_multipliers;

    const matrix hessian = problem.hessian.template selfadjointView<Eigen::Lower>();
    const vector curvature = hessian * x;
    // A 0 x 0 placeholder constraint matrix cannot multiply x; its terms are empty anyway.
    vector equality_term = vector::Zero(n);
    vector equality_residual = vector::Zero(equalities);
    if (equalities > 0) {
        equality_term.noalias() = problem.equality_matrix.transpose() * lambda_e;
        equality_residual.noalias() = problem.equality_matrix * x;
        equality_residual -= problem.equality_rhs;
    }
    vector inequality_term = vector::Zero(n);
    vector inequality_residual = vector::Zero(inequalities);
    if (inequalities > 0) {
        inequality_term.noalias() = problem.inequality_matrix.transpose() * lambda_i;
        inequality_residual.noalias() = problem.inequality_matrix * x;
        inequality_residual -= problem.inequality_rhs;
    }

    kkt_report report;
    const double gradient_scale =
        1.0 + std::max({detail::inf_norm(curvature), detail::inf_norm(problem.gradient),
                        detail::inf_norm(equality_term), detail::inf_norm(inequality_term)});
    const vector stationarity = curvature + problem.gradient + equality_term + inequality_term;
    report.stationarity = detail::worst(0.0, detail::inf_norm(stationarity) / gradient_scale);

    const double x_scale = 1.0 + detail::inf_norm(x);
    for (Eigen::Index row = 0; row < equalities; ++row) {
        const double relative =
            detail::relative_residual(static_cast<double>(equality_residual(row)),
                                      static_cast<double>(problem.equality_matrix.row(row).norm()),
                                      static_cast<double>(problem.equality_rhs(row)), x_scale);
        report.primal = detail::worst(report.primal, std::abs(relative));
    }
    for (Eigen::Index row = 0; row < inequalities; ++row) {
        const double relative = detail::relative_residual(
            static_cast<double>(inequality_residual(row)),
            static_cast<double>(problem.inequality_matrix.row(row).norm()),
            static_cast<double>(problem.inequality_rhs(row)), x_scale);
        report.primal = detail::worst(report.primal, std::max(relative, 0.0));
        const double row_size = detail::inf_norm(problem.inequality_matrix.row(row));
        const double multiplier = static_cast<double>(lambda_i(row));
        report.dual =
            detail::worst(report.dual, std::max(-multiplier, 0.0) * row_size / gradient_scale);
        report.complementarity =
            detail::worst(report.complementarity,
                          std::abs(multiplier) * row_size / gradient_scale * std::abs(relative));
    }
    return report;
}

} // namespace tempo
