// Runtime tests of core/cholesky.hpp, the small Cholesky factorisation the mixtures and the plan
// parametrizer share: L Lᵀ reproduces A and L agrees with Eigen's LLT at every size from 1 up,
// fixed and dynamic; L is bit for bit the textbook recurrence in its documented order (what
// keeps the fits and plans reproducible); the failing pivot of a matrix that is not positive
// definite is named with its exact value; the floor is relative to the diagonal; the strictly
// upper triangle is never read.
#include <doctest/doctest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>

#include "tempo/core/cholesky.hpp"

namespace tempo_tests::cholesky {

TEST_SUITE_BEGIN("cholesky");

namespace {

template <class Scalar>
using dynamic_matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

/// B Bᵀ + n I for a random B: symmetric, positive definite and well conditioned.
template <class Scalar>
dynamic_matrix<Scalar> random_positive_definite(Eigen::Index n, std::mt19937_64& random) {
    std::uniform_real_distribution<double> entry(-1.0, 1.0);
    dynamic_matrix<Scalar> b(n, n);
    for (Eigen::Index row = 0; row < n; ++row) {
        for (Eigen::Index column = 0; column < n; ++column) {
            b(row, column) = static_cast<Scalar>(entry(random));
        }
    }
    dynamic_matrix<Scalar> a = b * b.transpose();
    a.diagonal().array() += static_cast<Scalar>(n);
    return a;
}

/// L_ik = (A_ik − Σ_{m<k} L_im L_km) / L_kk with the sum subtracted term by term in increasing m,
/// and L_kk the square root of the same difference for i = k: the order the header promises.
template <class Scalar>
dynamic_matrix<Scalar> textbook_factor(const dynamic_matrix<Scalar>& a) {
    const Eigen::Index n = a.rows();
    dynamic_matrix<Scalar> l = dynamic_matrix<Scalar>::Zero(n, n);
    for (Eigen::Index k = 0; k < n; ++k) {
        Scalar pivot = a(k, k);
        for (Eigen::Index m = 0; m < k; ++m) {
            pivot -= l(k, m) * l(k, m);
        }
        l(k, k) = std::sqrt(pivot);
        for (Eigen::Index i = k + 1; i < n; ++i) {
            Scalar entry = a(i, k);
            for (Eigen::Index m = 0; m < k; ++m) {
                entry -= l(i, m) * l(k, m);
            }
            l(i, k) = entry / l(k, k);
        }
    }
    return l;
}

/// Factors random positive definite matrices of size n stored as Matrix (fixed or dynamic),
/// with NaN in the strictly upper triangle to show it is not read, and checks every oracle.
/// Only the factorisation runs on Matrix: the oracles run on dynamic matrices of its scalar,
/// so that each fixed size instantiates the code under test and nothing else (Eigen's LLT at
/// every fixed size would cost more to compile than the rest of the light test group).
template <class Matrix>
void check_factorisation(Eigen::Index n, std::mt19937_64& random) {
    using Scalar = typename Matrix::Scalar;
    const Scalar epsilon = std::numeric_limits<Scalar>::epsilon();
    for (int instance = 0; instance < 10; ++instance) {
        CAPTURE(n);
        CAPTURE(instance);
        const dynamic_matrix<Scalar> a = random_positive_definite<Scalar>(n, random);
        Matrix stored = a;
        stored.template triangularView<Eigen::StrictlyUpper>().setConstant(
            std::numeric_limits<Scalar>::quiet_NaN());
        const tempo::cholesky_outcome<Scalar> outcome = tempo::cholesky_in_place(stored, Scalar(0));
        REQUIRE(outcome.succeeded());
        CHECK(outcome.failed_pivot == -1);
        CHECK(outcome.pivot == Scalar(0));
        const dynamic_matrix<Scalar> factor = stored;
        const dynamic_matrix<Scalar> upper = factor.template triangularView<Eigen::StrictlyUpper>();
        CHECK(upper.array().isNaN().count() == n * (n - 1) / 2);
        const dynamic_matrix<Scalar> l = factor.template triangularView<Eigen::Lower>();
        CHECK((l.diagonal().array() > Scalar(0)).all());

        const Scalar scale = Scalar(16) * Scalar(n) * epsilon;
        CHECK((l * l.transpose() - a).norm() <= scale * a.norm());
        const Eigen::LLT<dynamic_matrix<Scalar>> eigen(a);
        REQUIRE(eigen.info() == Eigen::Success);
        const dynamic_matrix<Scalar> eigen_l = eigen.matrixL();
        CHECK((l - eigen_l).norm() <= scale * l.norm());
        // Exactly, not within a tolerance: the order of the operations is the contract.
        CHECK((l == textbook_factor(a)));
    }
}

/// A = U diag(d) Uᵀ with U unit lower triangular of small integers and d = 4, 1, 9, 4, 1, 9, ...
/// except d_j = `bad`. Every pivot before j is the square d_m, so the factorisation runs in
/// exact arithmetic and pivot j comes out as exactly `bad`.
dynamic_matrix<double> with_pivot(Eigen::Index n, Eigen::Index j, double bad) {
    dynamic_matrix<double> unit = dynamic_matrix<double>::Identity(n, n);
    for (Eigen::Index row = 0; row < n; ++row) {
        for (Eigen::Index column = 0; column < row; ++column) {
            unit(row, column) = static_cast<double>((row + 2 * column) % 5) - 2.0;
        }
    }
    Eigen::VectorXd d(n);
    for (Eigen::Index m = 0; m < n; ++m) {
        d(m) = m == j ? bad : std::array<double, 3>{4.0, 1.0, 9.0}[static_cast<std::size_t>(m % 3)];
    }
    return unit * d.asDiagonal() * unit.transpose();
}

} // namespace

TEST_CASE("core: cholesky_in_place reproduces A and agrees with Eigen's LLT at fixed sizes 1..4") {
    std::mt19937_64 random(12);
    check_factorisation<Eigen::Matrix<double, 1, 1>>(1, random);
    check_factorisation<Eigen::Matrix<double, 2, 2>>(2, random);
    check_factorisation<Eigen::Matrix<double, 3, 3>>(3, random);
    check_factorisation<Eigen::Matrix<double, 4, 4>>(4, random);
    check_factorisation<Eigen::Matrix<float, 3, 3>>(3, random);
}

TEST_CASE("core: cholesky_in_place reproduces A and agrees with Eigen's LLT at dynamic sizes") {
    std::mt19937_64 random(13);
    for (Eigen::Index n = 1; n <= 40; ++n) {
        check_factorisation<dynamic_matrix<double>>(n, random);
    }
    for (Eigen::Index n = 1; n <= 8; ++n) {
        check_factorisation<dynamic_matrix<float>>(n, random);
    }
}

TEST_CASE("core: cholesky_in_place names the first failing pivot and its exact value") {
    for (Eigen::Index n = 1; n <= 8; ++n) {
        for (Eigen::Index j = 0; j < n; ++j) {
            for (const double bad : {-3.0, 0.0}) {
                CAPTURE(n);
                CAPTURE(j);
                CAPTURE(bad);
                const dynamic_matrix<double> a = with_pivot(n, j, bad);
                dynamic_matrix<double> factor = a;
                const tempo::cholesky_outcome<double> outcome =
                    tempo::cholesky_in_place(factor, 0.0);
                CHECK_FALSE(outcome.succeeded());
                CHECK(outcome.failed_pivot == j);
                CHECK(outcome.pivot == bad);
                // The columns before the failure are L of the leading block, which is positive
                // definite: Eigen's LLT of that block agrees.
                const Eigen::LLT<dynamic_matrix<double>> leading(a.topLeftCorner(j, j));
                const dynamic_matrix<double> leading_l = leading.matrixL();
                const dynamic_matrix<double> head =
                    factor.topLeftCorner(j, j).triangularView<Eigen::Lower>();
                CHECK((head == leading_l));
                CHECK(Eigen::LLT<dynamic_matrix<double>>(a).info() == Eigen::NumericalIssue);
            }
        }
    }
}

TEST_CASE("core: cholesky_in_place's floor is relative to the diagonal entry") {
    // Pivot 1 of [[1, 1], [1, 1 + t]] is t exactly for t = 2^-20, against a diagonal of 1 + t.
    const double t = std::ldexp(1.0, -20);
    Eigen::Matrix2d a{{1.0, 1.0}, {1.0, 1.0 + t}};
    for (const double scale : {1.0, std::ldexp(1.0, -40), std::ldexp(1.0, 40)}) {
        CAPTURE(scale);
        // Scaling rows and columns by a power of two scales pivot and diagonal alike.
        const Eigen::Matrix2d scaled = scale * a * scale;
        Eigen::Matrix2d factor = scaled;
        CHECK(tempo::cholesky_in_place(factor, std::ldexp(1.0, -21)).succeeded());
        factor = scaled;
        const tempo::cholesky_outcome<double> outcome =
            tempo::cholesky_in_place(factor, std::ldexp(1.0, -19));
        CHECK(outcome.failed_pivot == 1);
        CHECK(outcome.pivot == scale * scale * t);
    }
    // Above 1, floor · A_jj is below a negative A_jj; the pivot must still be positive.
    Eigen::Matrix<double, 1, 1> negative;
    negative(0, 0) = -1.0;
    const tempo::cholesky_outcome<double> indefinite = tempo::cholesky_in_place(negative, 2.0);
    CHECK(indefinite.failed_pivot == 0);
    CHECK(indefinite.pivot == -1.0);
    Eigen::Matrix<double, 1, 1> not_a_number;
    not_a_number(0, 0) = std::numeric_limits<double>::quiet_NaN();
    CHECK(tempo::cholesky_in_place(not_a_number, 0.0).failed_pivot == 0);
}

TEST_SUITE_END();

} // namespace tempo_tests::cholesky
