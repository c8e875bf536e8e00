// Random QPs whose optimum is known by construction, for the tests of the QP solver: the
// optimum x* is drawn first, then constraints active, weakly active and slack at it, with
// multipliers that make x* satisfy the KKT conditions.
#pragma once

#include <doctest/doctest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <random>
#include <vector>

#include "tempo/qp/problem.hpp"

namespace tempo::testing {

inline Eigen::MatrixXd gaussian_matrix(Eigen::Index rows, Eigen::Index cols,
                                       std::mt19937_64& random) {
    std::normal_distribution<double> normal;
    Eigen::MatrixXd values(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j) {
        for (Eigen::Index i = 0; i < rows; ++i) {
            values(i, j) = normal(random);
        }
    }
    return values;
}

inline double uniform(std::mt19937_64& random, double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random);
}

inline Eigen::Index uniform_index(std::mt19937_64& random, Eigen::Index low, Eigen::Index high) {
    return std::uniform_int_distribution<Eigen::Index>(low, high)(random);
}

/// A random orthonormal basis: Gram-Schmidt, applied twice, on a Gaussian matrix. (Eigen's
/// QR and eigen decompositions set off g++ 12's -Wmaybe-uninitialized inside Eigen.)
inline Eigen::MatrixXd random_orthonormal(Eigen::Index n, std::mt19937_64& random) {
    Eigen::MatrixXd basis = gaussian_matrix(n, n, random);
    for (Eigen::Index j = 0; j < n; ++j) {
        for (int pass = 0; pass < 2; ++pass) {
            for (Eigen::Index k = 0; k < j; ++k) {
                basis.col(j) -= basis.col(k).dot(basis.col(j)) * basis.col(k);
            }
        }
        basis.col(j).normalize();
    }
    return basis;
}

/// A symmetric positive definite matrix with eigenvalues spread log-uniformly over
/// [1, condition] in a random orthonormal basis.
inline Eigen::MatrixXd random_spd(Eigen::Index n, double condition, std::mt19937_64& random) {
    const Eigen::MatrixXd basis = random_orthonormal(n, random);
    Eigen::VectorXd eigenvalues(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        eigenvalues(i) = std::pow(condition, uniform(random, 0.0, 1.0));
    }
    const Eigen::MatrixXd spd = basis * eigenvalues.asDiagonal() * basis.transpose();
    return 0.5 * (spd + spd.transpose());
}

/// The shape of a problem built around a known optimum x*: `equalities` equality rows and
/// `active` inequality rows with nonzero multipliers (together linearly independent, so at
/// most n), `weakly_active` rows active with a zero multiplier, `inactive` rows with slack,
/// and redundant rows: exact or positively scaled copies, nonnegative combinations of active
/// rows (active too: a degenerate vertex), and copies of equality rows.
struct planted_shape {
    Eigen::Index n = 1;
    Eigen::Index equalities = 0;
    Eigen::Index active = 0;
    Eigen::Index weakly_active = 0;
    Eigen::Index inactive = 0;
    Eigen::Index copies = 0;
    Eigen::Index combinations = 0;
    Eigen::Index equality_copies = 0;
    double condition = 100;
};

struct planted_problem {
    qp_problem<> qp;
    Eigen::VectorXd optimum;
};

inline planted_problem make_planted(const planted_shape& shape, std::mt19937_64& random) {
    const Eigen::Index n = shape.n;
    const Eigen::Index independent = shape.equalities + shape.active + shape.weakly_active;
    REQUIRE(independent <= n);
    planted_problem planted;
    qp_problem<>& qp = planted.qp;
    qp.hessian = random_spd(n, shape.condition, random);
    planted.optimum = gaussian_matrix(n, 1, random);
    const Eigen::VectorXd& optimum = planted.optimum;

    const Eigen::MatrixXd rows = gaussian_matrix(independent, n, random);
    Eigen::MatrixXd equality_rows(shape.equalities + shape.equality_copies, n);
    equality_rows.topRows(shape.equalities) = rows.topRows(shape.equalities);
    for (Eigen::Index copy = 0; copy < shape.equality_copies; ++copy) {
        const Eigen::Index source = uniform_index(random, 0, shape.equalities - 1);
        equality_rows.row(shape.equalities + copy) = uniform(random, -3.0, 3.0) * rows.row(source);
    }
    qp.equality_matrix = equality_rows;
    qp.equality_rhs = qp.equality_matrix * optimum;
    Eigen::VectorXd equality_multipliers = Eigen::VectorXd::Zero(qp.equality_matrix.rows());
    for (Eigen::Index i = 0; i < shape.equalities; ++i) {
        equality_multipliers(i) = uniform(random, -2.0, 2.0);
    }

    std::vector<Eigen::VectorXd> inequality_rows;
    std::vector<double> slacks;
    std::vector<double> multipliers;
    for (Eigen::Index i = shape.equalities; i < independent; ++i) {
        inequality_rows.push_back(rows.row(i).transpose());
        slacks.push_back(0.0);
        multipliers.push_back(i < shape.equalities + shape.active ? uniform(random, 0.1, 2.0)
                                                                  : 0.0);
    }
    for (Eigen::Index i = 0; i < shape.inactive; ++i) {
        const Eigen::VectorXd row = gaussian_matrix(n, 1, random);
        inequality_rows.push_back(row);
        slacks.push_back(uniform(random, 0.05, 1.0) * row.norm());
        multipliers.push_back(0.0);
    }
    const std::size_t base_rows = inequality_rows.size();
    for (Eigen::Index copy = 0; copy < shape.copies && base_rows > 0; ++copy) {
        const auto source = static_cast<std::size_t>(
            uniform_index(random, 0, static_cast<Eigen::Index>(base_rows) - 1));
        const double scale = copy % 2 == 0 ? 1.0 : uniform(random, 0.5, 4.0);
        inequality_rows.push_back(scale * inequality_rows[source]);
        slacks.push_back(scale * slacks[source]);
        multipliers.push_back(0.0);
    }
    const Eigen::Index tight = shape.active + shape.weakly_active;
    for (Eigen::Index combination = 0; combination < shape.combinations && tight > 0;
         ++combination) {
        Eigen::VectorXd row = Eigen::VectorXd::Zero(n);
        const Eigen::Index terms = uniform_index(random, 1, std::min<Eigen::Index>(tight, 3));
        for (Eigen::Index term = 0; term < terms; ++term) {
            row += uniform(random, 0.2, 2.0) *
                   inequality_rows[static_cast<std::size_t>(uniform_index(random, 0, tight - 1))];
        }
        inequality_rows.push_back(row);
        slacks.push_back(0.0);
        multipliers.push_back(0.0);
    }

    std::vector<std::size_t> order(inequality_rows.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), random);
    const auto m = static_cast<Eigen::Index>(order.size());
    qp.inequality_matrix.resize(m, n);
    qp.inequality_rhs.resize(m);
    Eigen::VectorXd inequality_multipliers(m);
    for (Eigen::Index i = 0; i < m; ++i) {
        const std::size_t source = order[static_cast<std::size_t>(i)];
        qp.inequality_matrix.row(i) = inequality_rows[source].transpose();
        qp.inequality_rhs(i) = inequality_rows[source].dot(optimum) + slacks[source];
        inequality_multipliers(i) = multipliers[source];
    }
    qp.gradient = -qp.hessian * optimum;
    if (qp.equality_matrix.rows() > 0) {
        qp.gradient -= qp.equality_matrix.transpose() * equality_multipliers;
    }
    if (m > 0) {
        qp.gradient -= qp.inequality_matrix.transpose() * inequality_multipliers;
    }
    return planted;
}

} // namespace tempo::testing
