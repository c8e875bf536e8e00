// The Cholesky factorisation A = L Lᵀ of a small dense symmetric matrix, written out as plain
// loops: the mixtures' covariances (fixed D, one factorisation per component and M-step) and
// the plan parametrizer's Hessians (a few dozen unknowns) are far below the sizes where Eigen's
// LLT, built for any size, pays for its generality (for 3 x 3 it costs several times more). It
// factors in place and reports the first pivot that fails, so that a caller can say which
// leading block is at fault. It never allocates and never reorders its floating-point
// operations: a mixture fit and a plan are reproducible to the bit only while every caller gets
// the same L from the same A.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <concepts>

namespace tempo {

/// How a Cholesky factorisation ended: at the first pivot that failed its test, or with none.
template <std::floating_point Scalar>
struct cholesky_outcome {
    /// The index j of the first failing pivot; −1 when every pivot passed.
    Eigen::Index failed_pivot = -1;
    /// The value that failed, A_jj − Σ_{m<j} L_jm²; 0 when none did.
    Scalar pivot = 0;

    [[nodiscard]] bool succeeded() const noexcept { return failed_pivot < 0; }
};

/// Overwrites the lower triangle of the square `matrix`, read as the lower triangle of a
/// symmetric A, with L; the strictly upper triangle is neither read nor written. Pivot j passes
/// when it is positive and exceeds relative_floor · A_jj: a floor relative to the diagonal makes
/// the test invariant under diagonal scaling of A, and a floor above rounding turns a matrix
/// that is singular up to rounding into a failure instead of a huge, meaningless L⁻¹. After a
/// failure at j, columns 0..j−1 hold L and the rest is partly updated.
///
/// Column k is finished before column k + 1 is touched, and each of its entries subtracts the
/// products L_im L_km in increasing m, then divides by L_kk.
template <class Derived>
[[nodiscard]] cholesky_outcome<typename Derived::Scalar> cholesky_in_place(
    Eigen::MatrixBase<Derived>& matrix, typename Derived::Scalar relative_floor) {
    using Scalar = typename Derived::Scalar;
    const Eigen::Index n = matrix.rows();
    for (Eigen::Index k = 0; k < n; ++k) {
        Scalar pivot = matrix(k, k);
        for (Eigen::Index m = 0; m < k; ++m) {
            pivot -= matrix(k, m) * matrix(k, m);
        }
        if (!(pivot > 0 && pivot > relative_floor * matrix(k, k))) {
            return {k, pivot};
        }
        const Scalar root = std::sqrt(pivot);
        matrix(k, k) = root;
        for (Eigen::Index i = k + 1; i < n; ++i) {
            Scalar entry = matrix(i, k);
            for (Eigen::Index m = 0; m < k; ++m) {
                entry -= matrix(i, m) * matrix(k, m);
            }
            matrix(i, k) = entry / root;
        }
    }
    return {};
}

} // namespace tempo
