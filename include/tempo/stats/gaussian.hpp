// A multivariate normal distribution in a fixed dimension D: the component of every mixture
// tempo fits, and the density whose constrained maximiser is a small QP. It validates once
// at construction and caches what every evaluation needs (Cholesky factor, precision,
// log-normaliser), so evaluation never allocates, never throws and never refactors.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "tempo/core/cholesky.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"

namespace tempo {

namespace detail {

/// "[1, 2, 3]": a vector as its coordinates, for error messages.
template <class Derived>
std::string format_vector(const Eigen::MatrixBase<Derived>& values) {
    std::string text = "[";
    for (Eigen::Index at = 0; at < values.size(); ++at) {
        text += (at == 0 ? "" : ", ") + format_number(static_cast<double>(values(at)));
    }
    return text + "]";
}

/// "[[1, 0], [0, 1]]": a matrix row by row, for error messages.
template <class Derived>
std::string format_matrix(const Eigen::MatrixBase<Derived>& values) {
    std::string text = "[";
    for (Eigen::Index row = 0; row < values.rows(); ++row) {
        text += (row == 0 ? "" : ", ") + format_vector(values.row(row));
    }
    return text + "]";
}

} // namespace detail

template <int D, std::floating_point Scalar = double>
    requires(D >= 1)
class gaussian {
public:
    static constexpr int dimension = D;
    using scalar = Scalar;
    using vector = Eigen::Matrix<Scalar, D, 1>;
    using matrix = Eigen::Matrix<Scalar, D, D>;

    /// Raises input_error naming the offending values when the mean or the covariance holds a
    /// non-finite value, when the covariance is not symmetric (relative tolerance 1e-10 on
    /// each off-diagonal pair; the stored covariance is the exactly symmetric average) or when
    /// it is not positive definite (its Cholesky factorisation fails).
    gaussian(const vector& mean, const matrix& covariance) : mean_(mean) {
        check_finite(mean, covariance);
        covariance_ = symmetric_part(covariance);
        cholesky_.compute(covariance_);
        if (cholesky_.info() != Eigen::Success) {
            throw input_error("gaussian: covariance " + detail::format_matrix(covariance) +
                              " is not positive definite (" + failed_pivot(covariance_) + ")");
        }
        inverse_factor_ = cholesky_.matrixL().solve(matrix::Identity());
        // Σ⁻¹ = L⁻ᵀ L⁻¹, symmetric by construction.
        precision_ = inverse_factor_.transpose() * inverse_factor_;
        log_determinant_ = Scalar(2) * cholesky_.matrixLLT().diagonal().array().log().sum();
        // A factorisable covariance can still be too small to invert (a subnormal variance):
        // its precision would overflow, and every density, distance and QP built on it fail.
        if (!precision_.allFinite() || !std::isfinite(log_determinant_)) {
            throw input_error("gaussian: covariance " + detail::format_matrix(covariance) +
                              " is too close to singular: its inverse overflows");
        }
        log_normalizer_ =
            -(Scalar(D) * std::log(Scalar(2) * std::numbers::pi_v<Scalar>) + log_determinant_) /
            Scalar(2);
    }

    [[nodiscard]] const vector& mean() const noexcept { return mean_; }
    [[nodiscard]] const matrix& covariance() const noexcept { return covariance_; }

    /// The cached factorisation covariance = L Lᵀ.
    [[nodiscard]] const Eigen::LLT<matrix>& cholesky() const noexcept { return cholesky_; }

    /// The inverse covariance, cached (a QP over this density uses it as its Hessian).
    [[nodiscard]] const matrix& precision() const noexcept { return precision_; }

    /// L⁻¹ (lower triangular), cached: d²(x) = ‖L⁻¹(x − μ)‖², and the change of variables
    /// y = L⁻¹(x − μ) turns this density into a standard normal.
    [[nodiscard]] const matrix& inverse_cholesky_factor() const noexcept { return inverse_factor_; }

    /// log det(covariance), cached.
    [[nodiscard]] Scalar log_determinant() const noexcept { return log_determinant_; }

    /// −½ (D log 2π + log det covariance): log_density(x) = log_normalizer() − ½ d²(x).
    [[nodiscard]] Scalar log_normalizer() const noexcept { return log_normalizer_; }

    /// (x − μ)ᵀ Σ⁻¹ (x − μ) as ‖L⁻¹(x − μ)‖²: a sum of squares, so never negative, and better
    /// conditioned than the quadratic form with the precision matrix.
    [[nodiscard]] Scalar squared_mahalanobis(const Eigen::Ref<const vector>& x) const {
        const vector difference = x - mean_;
        const vector whitened = inverse_factor_ * difference;
        return whitened.squaredNorm();
    }

    [[nodiscard]] Scalar log_density(const Eigen::Ref<const vector>& x) const {
        return log_normalizer_ - squared_mahalanobis(x) / Scalar(2);
    }

    /// μ + L z with z standard normal; the sequence is deterministic for a seeded generator
    /// (std::normal_distribution is the standard library's, so it may differ between them).
    template <class Generator>
    [[nodiscard]] vector sample(Generator& generator) const {
        std::normal_distribution<Scalar> standard(Scalar(0), Scalar(1));
        vector standard_normal;
        for (int at = 0; at < D; ++at) {
            standard_normal(at) = standard(generator);
        }
        return mean_ + cholesky_.matrixL() * standard_normal;
    }

private:
    static void check_finite(const vector& mean, const matrix& covariance) {
        for (int at = 0; at < D; ++at) {
            if (!std::isfinite(mean(at))) {
                throw input_error("gaussian: mean coordinate " + std::to_string(at) + " is " +
                                  format_number(static_cast<double>(mean(at))) + " (mean " +
                                  detail::format_vector(mean) + ")");
            }
        }
        for (int row = 0; row < D; ++row) {
            for (int column = 0; column < D; ++column) {
                if (!std::isfinite(covariance(row, column))) {
                    throw input_error("gaussian: covariance entry (" + std::to_string(row) + ", " +
                                      std::to_string(column) + ") is " +
                                      format_number(static_cast<double>(covariance(row, column))) +
                                      " (covariance " + detail::format_matrix(covariance) + ")");
                }
            }
        }
    }

    /// "Cholesky pivot j is p": where the factorisation of a matrix that is not positive
    /// definite breaks down, so that the message says which leading block is at fault. Eigen's
    /// LLT does not say, and its operations are ordered otherwise, so at the border of
    /// definiteness the two may disagree.
    static std::string failed_pivot(const matrix& covariance) {
        matrix factor = covariance;
        const cholesky_outcome<Scalar> outcome = cholesky_in_place(factor, Scalar(0));
        if (outcome.succeeded()) {
            return "its Cholesky factorisation failed";
        }
        return "Cholesky pivot " + std::to_string(outcome.failed_pivot) + " is " +
               format_number(static_cast<double>(outcome.pivot));
    }

    /// Rounding in a caller's computation (A Aᵀ, a sum of outer products) leaves a covariance
    /// slightly asymmetric; anything beyond that is a caller's error, not rounding.
    static matrix symmetric_part(const matrix& covariance) {
        const Scalar tolerance =
            std::max(Scalar(1e-10), Scalar(64) * std::numeric_limits<Scalar>::epsilon());
        for (int row = 0; row < D; ++row) {
            for (int column = row + 1; column < D; ++column) {
                const Scalar upper = covariance(row, column);
                const Scalar lower = covariance(column, row);
                const Scalar scale = std::max(
                    {std::abs(upper), std::abs(lower),
                     std::sqrt(std::abs(covariance(row, row) * covariance(column, column)))});
                if (std::abs(upper - lower) > tolerance * scale) {
                    throw input_error("gaussian: covariance is not symmetric: entry (" +
                                      std::to_string(row) + ", " + std::to_string(column) +
                                      ") is " + format_number(static_cast<double>(upper)) +
                                      " but entry (" + std::to_string(column) + ", " +
                                      std::to_string(row) + ") is " +
                                      format_number(static_cast<double>(lower)) + " (covariance " +
                                      detail::format_matrix(covariance) + ")");
                }
            }
        }
        return (covariance + covariance.transpose()) / Scalar(2);
    }

    vector mean_;
    matrix covariance_;
    Eigen::LLT<matrix> cholesky_;
    matrix inverse_factor_;
    matrix precision_;
    Scalar log_determinant_{};
    Scalar log_normalizer_{};
};

} // namespace tempo
