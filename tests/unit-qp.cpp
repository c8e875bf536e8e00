// Runtime tests of the dense QP part: the dual active-set solver against problems whose
// optimum is known by construction or in closed form, against an exhaustive long-double
// active-set oracle (on small problems, and on 60,000 problems scaled far apart), on
// infeasible and non-convex input, its iteration limit and workspace reuse; kkt_residuals;
// the Givens helpers; and every validation path.
#include <doctest/doctest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/givens.hpp"
#include "tempo/qp/kkt.hpp"
#include "tempo/qp/problem.hpp"
#include "tempo/qp/qp_concepts.hpp"

#include "support/errors.hpp"
#include "support/planted_qp.hpp"
#include "support/repetitions.hpp"

namespace tempo_tests::qp {

TEST_SUITE_BEGIN("qp");

namespace {

using matrix = Eigen::MatrixXd;
using vector = Eigen::VectorXd;
using wide_matrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using wide_vector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
using problem = tempo::qp_problem<>;
using result = tempo::qp_result<>;
using solver = tempo::dual_active_set_solver<>;
using tempo::qp_status;
using tempo::testing::gaussian_matrix;
using tempo::testing::input_error_message;
using tempo::testing::make_planted;
using tempo::testing::planted_problem;
using tempo::testing::planted_shape;
using tempo::testing::random_orthonormal;
using tempo::testing::random_spd;
using tempo::testing::uniform;
using tempo::testing::uniform_index;

constexpr double kkt_tolerance = 1e-9;
constexpr double objective_tolerance = 1e-6;

double objective_at(const problem& qp, const vector& x) {
    return 0.5 * x.dot(qp.hessian * x) + qp.gradient.dot(x);
}

/// A feasible problem without a planted optimum: a point x0 is chosen first, every
/// constraint holds at it (a fifth of the inequalities exactly), and the gradient pulls
/// far away from it so that many constraints become active.
problem random_feasible(Eigen::Index n, Eigen::Index equalities, Eigen::Index inequalities,
                        std::mt19937_64& random) {
    problem qp;
    qp.hessian = random_spd(n, 1e3, random);
    qp.gradient = 10.0 * gaussian_matrix(n, 1, random);
    const vector point = gaussian_matrix(n, 1, random);
    qp.equality_matrix = gaussian_matrix(equalities, n, random);
    qp.equality_rhs = qp.equality_matrix * point;
    qp.inequality_matrix = gaussian_matrix(inequalities, n, random);
    qp.inequality_rhs = qp.inequality_matrix * point;
    for (Eigen::Index i = 0; i < inequalities; ++i) {
        if (i % 5 != 0) {
            qp.inequality_rhs(i) += uniform(random, 0.0, 2.0);
        }
    }
    return qp;
}

void check_optimal(const problem& qp, const result& answer) {
    REQUIRE(answer.status == qp_status::optimal);
    CHECK(answer.optimal());
    const tempo::kkt_report report = tempo::kkt_residuals(qp, answer);
    CHECK(report.max() < kkt_tolerance);
    CHECK(answer.objective == doctest::Approx(objective_at(qp, answer.x)).epsilon(1e-12));
    for (Eigen::Index i = 0; i < answer.inequality_multipliers.size(); ++i) {
        const bool active = std::find(answer.active_set.begin(), answer.active_set.end(), i) !=
                            answer.active_set.end();
        if (!active) {
            CHECK(answer.inequality_multipliers(i) == 0.0);
        }
        CHECK(answer.inequality_multipliers(i) >= 0.0);
    }
    CHECK(std::is_sorted(answer.active_set.begin(), answer.active_set.end()));
}

void check_planted(const planted_problem& planted, const result& answer) {
    check_optimal(planted.qp, answer);
    const double scale = 1.0 + planted.optimum.lpNorm<Eigen::Infinity>();
    CHECK((answer.x - planted.optimum).lpNorm<Eigen::Infinity>() <= 1e-8 * scale);
    const double expected = objective_at(planted.qp, planted.optimum);
    CHECK(std::abs(answer.objective - expected) <= 1e-9 * (1.0 + std::abs(expected)));
}

/// The second qp_solver model, an independent oracle for small problems, computed in long
/// double by the null-space method rather than the solver's dual active set. Every subset of
/// at most n - rank(A_e) inequalities, together with all equalities, is tried as the active
/// set: the point that minimises the objective on the affine set where those rows hold with
/// equality is a candidate when it satisfies every constraint. Each candidate is feasible, so
/// none is better than the optimum; the optimum is a candidate, since some optimal active set
/// has independent rows (Caratheodory). So the best candidate is the optimum, and none means
/// infeasible. Among candidates of the same objective (a degenerate vertex) the one whose
/// multipliers are least negative is kept. The null-space method keeps nearly dependent rows
/// apart where a KKT system would be too ill-conditioned to solve (its condition number is
/// the square of the rows').
class enumeration_oracle {
public:
    static constexpr Eigen::Index max_variables = 5;
    static constexpr Eigen::Index max_inequalities = 10;
    /// A candidate may violate a constraint by this much, measured as worst_violation does:
    /// rounding of long double on the tester's scales, far below the solver's 1.5e-10, so
    /// that every candidate is feasible for the problem as given.
    static constexpr long double feasibility_tolerance = 1e-12L;

    result solve(const problem& qp) {
        tempo::validate(qp);
        const Eigen::Index n = qp.variables();
        const Eigen::Index equalities = qp.equality_rhs.rows();
        const Eigen::Index inequalities = qp.inequality_rhs.rows();
        REQUIRE(n <= max_variables);
        REQUIRE(inequalities <= max_inequalities);
        result answer;
        answer.x = vector::Zero(n);
        answer.equality_multipliers = vector::Zero(equalities);
        answer.inequality_multipliers = vector::Zero(inequalities);
        const wide_matrix hessian = qp.hessian.cast<long double>();
        if (!positive_definite(hessian)) {
            answer.status = qp_status::not_convex;
            return answer;
        }
        const Eigen::Index free_dimensions =
            n - (equalities == 0 ? 0 : decompose(qp.equality_matrix.cast<long double>()).rank());
        answer.status = qp_status::infeasible;
        long double best = 0;
        long double best_least_multiplier = 0;
        for (unsigned mask = 0; mask < (1u << inequalities); ++mask) {
            const auto chosen_count = static_cast<Eigen::Index>(std::popcount(mask));
            if (chosen_count > free_dimensions) {
                continue;
            }
            std::vector<Eigen::Index> chosen;
            for (Eigen::Index row = 0; row < inequalities; ++row) {
                if ((mask >> row) & 1u) {
                    chosen.push_back(row);
                }
            }
            ++answer.iterations;
            wide_matrix rows(equalities + chosen_count, n);
            wide_vector rhs(equalities + chosen_count);
            for (Eigen::Index row = 0; row < equalities; ++row) {
                rows.row(row) = qp.equality_matrix.row(row).cast<long double>();
                rhs(row) = qp.equality_rhs(row);
            }
            for (Eigen::Index i = 0; i < chosen_count; ++i) {
                const Eigen::Index row = chosen[static_cast<std::size_t>(i)];
                rows.row(equalities + i) = qp.inequality_matrix.row(row).cast<long double>();
                rhs(equalities + i) = qp.inequality_rhs(row);
            }
            const wide_vector gradient = qp.gradient.cast<long double>();
            const wide_vector x = minimiser_on(hessian, gradient, rows, rhs);
            if (!x.allFinite() || !(worst_violation(qp, x) <= feasibility_tolerance)) {
                continue;
            }
            // A_S' lambda = -(G x + g) in the least-squares sense: exact at a minimiser.
            const wide_vector multipliers =
                rows.rows() == 0 ? wide_vector()
                                 : wide_vector(decompose(rows.transpose())
                                                   .solve(wide_vector(-(hessian * x + gradient))));
            const long double value = 0.5L * x.dot(hessian * x) + gradient.dot(x);
            const long double least_multiplier =
                chosen_count == 0 ? 0.0L : multipliers.tail(chosen_count).minCoeff();
            if (answer.status == qp_status::optimal) {
                const long double tie = 1e-15L * (1.0L + std::abs(value) + std::abs(best));
                const bool better =
                    value < best - tie ||
                    (value <= best + tie && least_multiplier > best_least_multiplier);
                if (!better) {
                    continue;
                }
            }
            best = answer.status == qp_status::optimal ? std::min(best, value) : value;
            best_least_multiplier = least_multiplier;
            answer.status = qp_status::optimal;
            answer.x = x.cast<double>();
            answer.objective = static_cast<double>(value);
            answer.equality_multipliers = multipliers.head(equalities).cast<double>();
            answer.inequality_multipliers.setZero();
            for (Eigen::Index i = 0; i < chosen_count; ++i) {
                answer.inequality_multipliers(chosen[static_cast<std::size_t>(i)]) =
                    std::max(0.0, static_cast<double>(multipliers(equalities + i)));
            }
            answer.active_set = chosen;
        }
        return answer;
    }

    /// The worst violation of x over the problem's constraints, in long double, as the
    /// solver's tolerance measures it: (a'x - b) / (||a|| (1 + ||x||_inf) + |b|).
    static long double worst_violation(const problem& qp, const wide_vector& x) {
        const long double x_scale = 1.0L + x.lpNorm<Eigen::Infinity>();
        long double worst = 0.0L;
        const auto residual = [&](const matrix& rows, const vector& rhs, Eigen::Index row) {
            const wide_vector coefficients = rows.row(row).transpose().cast<long double>();
            const long double b = rhs(row);
            return (coefficients.dot(x) - b) / (coefficients.norm() * x_scale + std::abs(b));
        };
        for (Eigen::Index row = 0; row < qp.equality_rhs.rows(); ++row) {
            worst = std::max(worst, std::abs(residual(qp.equality_matrix, qp.equality_rhs, row)));
        }
        for (Eigen::Index row = 0; row < qp.inequality_rhs.rows(); ++row) {
            worst = std::max(worst, residual(qp.inequality_matrix, qp.inequality_rhs, row));
        }
        return worst;
    }

private:
    using orthogonal_factor = Eigen::CompleteOrthogonalDecomposition<wide_matrix>;

    /// Rows count as dependent only at rounding level, far below the 1e-9 that separates the
    /// tester's near-parallel rows.
    static orthogonal_factor decompose(const wide_matrix& rows) {
        orthogonal_factor factor;
        factor.setThreshold(1e-15L);
        factor.compute(rows);
        return factor;
    }

    /// The minimiser of x'Gx/2 + g'x on {x : rows x = rhs}: x = x0 + Z y with x0 the
    /// least-norm solution of the rows and Z an orthonormal basis of their null space, and
    /// (Z'GZ) y = -Z'(G x0 + g). Inconsistent rows give a point that violates one of them.
    static wide_vector minimiser_on(const wide_matrix& hessian, const wide_vector& gradient,
                                    const wide_matrix& rows, const wide_vector& rhs) {
        const Eigen::Index n = hessian.rows();
        if (rows.rows() == 0) {
            return hessian.ldlt().solve(-gradient);
        }
        const wide_vector particular = decompose(rows).solve(rhs);
        Eigen::ColPivHouseholderQR<wide_matrix> transposed(rows.transpose());
        transposed.setThreshold(1e-15L);
        const Eigen::Index rank = transposed.rank();
        if (rank == n) {
            return particular;
        }
        const wide_matrix basis = wide_matrix(transposed.householderQ()).rightCols(n - rank);
        const wide_matrix reduced = basis.transpose() * hessian * basis;
        const wide_vector step =
            reduced.ldlt().solve(-(basis.transpose() * (hessian * particular + gradient)));
        return particular + basis * step;
    }

    /// LDLT's pivots, all positive and none below rounding of the largest diagonal entry.
    static bool positive_definite(const wide_matrix& hessian) {
        if (hessian.rows() == 0) {
            return true;
        }
        const Eigen::LDLT<wide_matrix> factor(hessian);
        const long double floor = static_cast<long double>(hessian.rows()) *
                                  std::numeric_limits<long double>::epsilon() *
                                  hessian.diagonal().cwiseAbs().maxCoeff();
        return factor.info() == Eigen::Success && factor.isPositive() &&
               factor.vectorD().minCoeff() > floor;
    }
};

static_assert(tempo::qp_solver<tempo::dual_active_set_solver<>>);
static_assert(tempo::qp_solver<tempo::dual_active_set_solver<float>, float>);
static_assert(tempo::qp_solver<enumeration_oracle>);
static_assert(!tempo::qp_solver<enumeration_oracle, float>);

/// The largest problems each qp_solver model of the conformance suite is given: the oracle
/// tries every subset of the inequalities.
template <class Solver>
struct solver_reach {
    static constexpr Eigen::Index variables = 200;
    static constexpr Eigen::Index inequalities = 400;
};
template <>
struct solver_reach<enumeration_oracle> {
    static constexpr Eigen::Index variables = enumeration_oracle::max_variables;
    static constexpr Eigen::Index inequalities = enumeration_oracle::max_inequalities;
};

} // namespace
} // namespace tempo_tests::qp

// doctest names a type through a specialisation in namespace doctest, written at global scope.
TYPE_TO_STRING_AS("dual active set", tempo::dual_active_set_solver<double>);
TYPE_TO_STRING_AS("enumeration oracle", tempo_tests::qp::enumeration_oracle);

namespace tempo_tests::qp {
namespace {

/// A tiny problem with small integer data, so that duplicate, parallel, dependent and
/// degenerate constraints (and infeasible sets) are common.
problem tiny_integer_problem(std::mt19937_64& random) {
    const Eigen::Index n = uniform_index(random, 1, 4);
    const Eigen::Index equalities = uniform_index(random, 0, 2);
    const Eigen::Index inequalities = uniform_index(random, 0, 6);
    std::uniform_int_distribution<int> entry(-2, 2);
    problem qp;
    qp.hessian = random_spd(n, 10.0, random);
    qp.gradient = 3.0 * gaussian_matrix(n, 1, random);
    qp.equality_matrix.resize(equalities, n);
    qp.equality_rhs.resize(equalities);
    qp.inequality_matrix.resize(inequalities, n);
    qp.inequality_rhs.resize(inequalities);
    for (Eigen::Index i = 0; i < equalities; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
            qp.equality_matrix(i, j) = entry(random);
        }
        qp.equality_rhs(i) = entry(random);
    }
    for (Eigen::Index i = 0; i < inequalities; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
            qp.inequality_matrix(i, j) = entry(random);
        }
        qp.inequality_rhs(i) = entry(random);
    }
    return qp;
}

/// Euclidean projection of `point` onto the probability simplex (sort-based closed form).
vector simplex_projection(const vector& point) {
    std::vector<double> sorted(point.data(), point.data() + point.size());
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    double running = 0;
    double threshold = 0;
    for (std::size_t k = 0; k < sorted.size(); ++k) {
        running += sorted[k];
        const double candidate = (running - 1.0) / static_cast<double>(k + 1);
        if (sorted[k] - candidate > 0) {
            threshold = candidate;
        }
    }
    return (point.array() - threshold).cwiseMax(0.0);
}

} // namespace

// The conformance suite: what the qp_solver concept promises, checked for each model on the
// problems within its reach.

TEST_CASE_TEMPLATE("qp conformance: unconstrained problems return -G^-1 g", Solver, solver,
                   enumeration_oracle) {
    std::mt19937_64 random(11);
    Solver qp_solver;
    for (const Eigen::Index n : {1, 2, 3, 4, 5, 17, 64, 200}) {
        if (n > solver_reach<Solver>::variables) {
            continue;
        }
        problem qp;
        qp.hessian = random_spd(n, 1e4, random);
        qp.gradient = gaussian_matrix(n, 1, random);
        const result answer = qp_solver.solve(qp);
        check_optimal(qp, answer);
        const vector expected = -Eigen::FullPivLU<matrix>(qp.hessian).solve(qp.gradient);
        CHECK((answer.x - expected).norm() <= 1e-10 * (1.0 + expected.norm()));
        CHECK(answer.active_set.empty());
        if constexpr (std::is_same_v<Solver, solver>) {
            CHECK(answer.iterations == 0); // the unconstrained minimiser is the dual start
        }
    }
}

TEST_CASE_TEMPLATE("qp conformance: equality-only problems match the KKT system's solution", Solver,
                   solver, enumeration_oracle) {
    std::mt19937_64 random(12);
    Solver qp_solver;
    for (const Eigen::Index n : {1, 3, 4, 8, 40, 120}) {
        if (n > solver_reach<Solver>::variables) {
            continue;
        }
        for (const Eigen::Index equalities : {Eigen::Index{1}, n / 2, n}) {
            if (equalities == 0) {
                continue;
            }
            problem qp;
            qp.hessian = random_spd(n, 1e3, random);
            qp.gradient = gaussian_matrix(n, 1, random);
            qp.equality_matrix = gaussian_matrix(equalities, n, random);
            qp.equality_rhs = gaussian_matrix(equalities, 1, random);
            const result answer = qp_solver.solve(qp);
            check_optimal(qp, answer);
            matrix kkt = matrix::Zero(n + equalities, n + equalities);
            kkt.topLeftCorner(n, n) = qp.hessian;
            kkt.topRightCorner(n, equalities) = qp.equality_matrix.transpose();
            kkt.bottomLeftCorner(equalities, n) = qp.equality_matrix;
            vector right(n + equalities);
            right << -qp.gradient, qp.equality_rhs;
            const vector solution = Eigen::FullPivLU<matrix>(kkt).solve(right);
            CHECK((answer.x - solution.head(n)).norm() <= 1e-8 * (1.0 + solution.norm()));
            CHECK((answer.equality_multipliers - solution.tail(equalities)).norm() <=
                  1e-7 * (1.0 + solution.norm()));
        }
    }
}

TEST_CASE_TEMPLATE(
    "qp conformance: projections onto a box, a halfspace and the simplex have their closed forms",
    Solver, solver, enumeration_oracle) {
    std::mt19937_64 random(13);
    Solver qp_solver;
    for (const Eigen::Index n : {1, 2, 3, 6, 30, 150}) {
        if (n > solver_reach<Solver>::variables || 2 * n > solver_reach<Solver>::inequalities) {
            continue;
        }
        CAPTURE(n);
        const vector point = 2.0 * gaussian_matrix(n, 1, random);
        problem qp;
        qp.hessian = matrix::Identity(n, n);
        qp.gradient = -point;

        problem box = qp;
        box.inequality_matrix.resize(2 * n, n);
        box.inequality_matrix << matrix::Identity(n, n), -matrix::Identity(n, n);
        box.inequality_rhs = vector::Ones(2 * n);
        const result in_box = qp_solver.solve(box);
        check_optimal(box, in_box);
        CHECK((in_box.x - point.cwiseMax(-1.0).cwiseMin(1.0)).lpNorm<Eigen::Infinity>() <= 1e-12);
        if constexpr (std::is_same_v<Solver, solver>) {
            // The oracle may report a superset of equal objective up to rounding.
            CHECK(static_cast<Eigen::Index>(in_box.active_set.size()) ==
                  (point.array().abs() > 1.0).count());
        }

        problem halfspace = qp;
        const vector normal = gaussian_matrix(n, 1, random);
        const double offset = normal.dot(point) - 1.0;
        halfspace.inequality_matrix = normal.transpose();
        halfspace.inequality_rhs = vector::Constant(1, offset);
        const result in_halfspace = qp_solver.solve(halfspace);
        check_optimal(halfspace, in_halfspace);
        const vector projected =
            point - (normal.dot(point) - offset) / normal.squaredNorm() * normal;
        CHECK((in_halfspace.x - projected).lpNorm<Eigen::Infinity>() <=
              1e-12 * (1.0 + point.norm()));
        CHECK(in_halfspace.inequality_multipliers(0) ==
              doctest::Approx(1.0 / normal.squaredNorm()).epsilon(1e-10));

        problem simplex = qp;
        simplex.equality_matrix = matrix::Ones(1, n);
        simplex.equality_rhs = vector::Ones(1);
        simplex.inequality_matrix = -matrix::Identity(n, n);
        simplex.inequality_rhs = vector::Zero(n);
        const result in_simplex = qp_solver.solve(simplex);
        check_optimal(simplex, in_simplex);
        CHECK((in_simplex.x - simplex_projection(point)).lpNorm<Eigen::Infinity>() <= 1e-12);
    }
}

TEST_CASE("qp: random planted problems with every active-set size are solved to 1e-9") {
    std::mt19937_64 random(14);
    solver qp_solver;
    std::size_t solved = 0;
    for (Eigen::Index n = 1; n <= 12; ++n) {
        for (Eigen::Index tight = 0; tight <= n; ++tight) {
            planted_shape shape;
            shape.n = n;
            shape.equalities = uniform_index(random, 0, tight);
            shape.active = tight - shape.equalities;
            shape.inactive = uniform_index(random, 0, 3 * n);
            const planted_problem planted = make_planted(shape, random);
            check_planted(planted, qp_solver.solve(planted.qp));
            ++solved;
        }
    }
    for (const Eigen::Index n : {25, 60, 100, 200}) {
        for (const Eigen::Index tight : {Eigen::Index{0}, Eigen::Index{1}, n / 3, n - 1, n}) {
            planted_shape shape;
            shape.n = n;
            shape.equalities = tight / 4;
            shape.active = tight - shape.equalities;
            shape.inactive = 2 * n;
            shape.condition = 1e3;
            const planted_problem planted = make_planted(shape, random);
            check_planted(planted, qp_solver.solve(planted.qp));
            ++solved;
        }
    }
    CHECK(solved == 110);
}

TEST_CASE("qp: redundant, duplicate and degenerate constraints do not disturb the optimum") {
    std::mt19937_64 random(15);
    solver qp_solver;
    for (int trial = 0; trial < 60; ++trial) {
        planted_shape shape;
        shape.n = trial < 50 ? uniform_index(random, 2, 12) : uniform_index(random, 40, 120);
        shape.equalities = uniform_index(random, 0, shape.n / 3);
        shape.active = uniform_index(random, 0, shape.n - shape.equalities);
        shape.weakly_active = uniform_index(
            random, 0, std::min<Eigen::Index>(3, shape.n - shape.equalities - shape.active));
        shape.inactive = uniform_index(random, 0, 2 * shape.n);
        shape.copies = uniform_index(random, 0, shape.n);
        shape.combinations = uniform_index(random, 0, shape.n);
        shape.equality_copies = shape.equalities > 0 ? uniform_index(random, 0, 3) : 0;
        CAPTURE(trial);
        const planted_problem planted = make_planted(shape, random);
        check_planted(planted, qp_solver.solve(planted.qp));
    }
}

TEST_CASE("qp: a vertex where far more than n constraints meet is solved") {
    std::mt19937_64 random(16);
    solver qp_solver;
    for (const Eigen::Index n : {2, 3, 6, 20}) {
        planted_shape shape;
        shape.n = n;
        shape.active = n;
        shape.combinations = 4 * n;
        shape.copies = n;
        const planted_problem planted = make_planted(shape, random);
        const result answer = qp_solver.solve(planted.qp);
        check_planted(planted, answer);
        // Every one of the 6n rows built tight is still tight at the answer.
        const vector slack = planted.qp.inequality_rhs - planted.qp.inequality_matrix * answer.x;
        CHECK((slack.array().abs() <= 1e-9).count() == 6 * n);
    }
    // The corner of the square [0, 1]^2 approached from outside along its diagonal, with the
    // corner's two facets repeated and a third facet x + y <= 2 through the same corner.
    problem corner;
    corner.hessian = matrix::Identity(2, 2);
    corner.gradient = vector::Constant(2, -3.0);
    corner.inequality_matrix.resize(6, 2);
    corner.inequality_matrix << 1, 0, 0, 1, 1, 1, 2, 0, 0, 3, 1, 0;
    corner.inequality_rhs.resize(6);
    corner.inequality_rhs << 1, 1, 2, 2, 3, 1;
    const result answer = qp_solver.solve(corner);
    check_optimal(corner, answer);
    CHECK((answer.x - vector::Ones(2)).norm() <= 1e-14);
}

TEST_CASE("qp: random feasible problems from a chosen feasible point are never infeasible") {
    std::mt19937_64 random(17);
    solver qp_solver;
    for (int trial = 0; trial < 80; ++trial) {
        const Eigen::Index n =
            trial < 70 ? uniform_index(random, 1, 25) : uniform_index(random, 50, 200);
        const Eigen::Index equalities = uniform_index(random, 0, n / 2);
        const Eigen::Index inequalities = uniform_index(random, 0, 4 * n);
        CAPTURE(trial);
        const problem qp = random_feasible(n, equalities, inequalities, random);
        check_optimal(qp, qp_solver.solve(qp));
    }
}

TEST_CASE("qp: the solver agrees with exhaustive active-set enumeration on tiny problems") {
    std::mt19937_64 random(18);
    solver qp_solver;
    enumeration_oracle oracle;
    std::size_t optimal = 0;
    std::size_t infeasible = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const problem qp = tiny_integer_problem(random);
        const result expected = oracle.solve(qp);
        const result answer = qp_solver.solve(qp);
        CAPTURE(trial);
        REQUIRE(answer.status == expected.status);
        if (expected.optimal()) {
            ++optimal;
            check_optimal(qp, answer);
            CHECK(tempo::kkt_residuals(qp, expected).max() < kkt_tolerance);
            CHECK((answer.x - expected.x).norm() <= 1e-8 * (1.0 + expected.x.norm()));
            CHECK(std::abs(answer.objective - expected.objective) <=
                  1e-9 * (1.0 + std::abs(expected.objective)));
        } else {
            ++infeasible;
        }
    }
    // Both outcomes must be well represented for the comparison to mean something.
    CHECK(optimal > 500);
    CHECK(infeasible > 200);
}

TEST_CASE_TEMPLATE("qp conformance: contradictory inequalities are reported infeasible", Solver,
                   solver, enumeration_oracle) {
    Solver qp_solver;
    problem qp;
    qp.hessian = matrix::Identity(3, 3);
    qp.gradient = vector::Zero(3);

    SUBCASE("x0 <= 0 and x0 >= 1") {
        qp.inequality_matrix.resize(2, 3);
        qp.inequality_matrix << 1, 0, 0, -1, 0, 0;
        qp.inequality_rhs.resize(2);
        qp.inequality_rhs << 0, -1;
    }
    SUBCASE("x >= 0 componentwise and x0 + x1 + x2 <= -1") {
        qp.inequality_matrix.resize(4, 3);
        qp.inequality_matrix << -matrix::Identity(3, 3), matrix::Ones(1, 3);
        qp.inequality_rhs.resize(4);
        qp.inequality_rhs << 0, 0, 0, -1;
    }
    SUBCASE("a zero row with a negative right-hand side") {
        qp.inequality_matrix = matrix::Zero(1, 3);
        qp.inequality_rhs = vector::Constant(1, -1e-3);
    }
    SUBCASE("an equality outside an inequality's halfspace") {
        qp.equality_matrix = matrix::Identity(1, 3);
        qp.equality_rhs = vector::Constant(1, 2.0);
        qp.inequality_matrix = matrix::Identity(1, 3);
        qp.inequality_rhs = vector::Constant(1, 1.0);
    }
    const result answer = qp_solver.solve(qp);
    CHECK(answer.status == qp_status::infeasible);
    CHECK_FALSE(answer.optimal());
    CHECK(answer.x.size() == 3);
    CHECK(answer.inequality_multipliers.size() == qp.inequality_rhs.size());
}

TEST_CASE("qp: random problems with a Farkas certificate of infeasibility are infeasible") {
    std::mt19937_64 random(19);
    solver qp_solver;
    for (int trial = 0; trial < 60; ++trial) {
        const Eigen::Index n =
            trial < 50 ? uniform_index(random, 1, 15) : uniform_index(random, 40, 100);
        problem qp = random_feasible(n, uniform_index(random, 0, n / 2),
                                     uniform_index(random, 2, 3 * n), random);
        // A nonnegative combination of some rows, negated and with a right-hand side one
        // below the combination's: no x satisfies all of them.
        const Eigen::Index m = qp.inequality_rhs.rows();
        vector row = vector::Zero(n);
        double rhs = 0;
        const Eigen::Index terms = uniform_index(random, 1, std::min<Eigen::Index>(m, 4));
        for (Eigen::Index term = 0; term < terms; ++term) {
            const Eigen::Index source = uniform_index(random, 0, m - 1);
            const double weight = uniform(random, 0.1, 2.0);
            row += weight * qp.inequality_matrix.row(source).transpose();
            rhs += weight * qp.inequality_rhs(source);
        }
        qp.inequality_matrix.conservativeResize(m + 1, n);
        qp.inequality_matrix.row(m) = -row.transpose();
        qp.inequality_rhs.conservativeResize(m + 1);
        qp.inequality_rhs(m) = -rhs - 1.0;
        CAPTURE(trial);
        CHECK(qp_solver.solve(qp).status == qp_status::infeasible);
    }
}

TEST_CASE("qp: inconsistent equalities are infeasible, consistent redundant ones are not") {
    solver qp_solver;
    problem qp;
    qp.hessian = matrix::Identity(2, 2);
    qp.gradient = vector::Zero(2);
    qp.equality_matrix.resize(2, 2);
    qp.equality_matrix << 1, 1, 2, 2;
    qp.equality_rhs.resize(2);

    qp.equality_rhs << 1, 3;
    CHECK(qp_solver.solve(qp).status == qp_status::infeasible);

    qp.equality_rhs << 1, 2;
    const result answer = qp_solver.solve(qp);
    check_optimal(qp, answer);
    CHECK((answer.x - vector::Constant(2, 0.5)).norm() <= 1e-15);

    std::mt19937_64 random(20);
    for (const Eigen::Index n : {3, 10, 60}) {
        problem random_qp = random_feasible(n, n / 2, n, random);
        const Eigen::Index m = random_qp.equality_rhs.rows();
        random_qp.equality_matrix.conservativeResize(m + 2, n);
        random_qp.equality_rhs.conservativeResize(m + 2);
        random_qp.equality_matrix.row(m) =
            random_qp.equality_matrix.row(0) - 2.0 * random_qp.equality_matrix.row(1);
        random_qp.equality_rhs(m) = random_qp.equality_rhs(0) - 2.0 * random_qp.equality_rhs(1);
        random_qp.equality_matrix.row(m + 1) = random_qp.equality_matrix.row(1);
        random_qp.equality_rhs(m + 1) = random_qp.equality_rhs(1);
        check_optimal(random_qp, qp_solver.solve(random_qp));
        random_qp.equality_rhs(m) += 1e-3;
        CHECK(qp_solver.solve(random_qp).status == qp_status::infeasible);
    }

    // More equalities than variables, in general position: no common point.
    problem overdetermined;
    overdetermined.hessian = matrix::Identity(4, 4);
    overdetermined.gradient = vector::Zero(4);
    overdetermined.equality_matrix = gaussian_matrix(5, 4, random);
    overdetermined.equality_rhs = gaussian_matrix(5, 1, random);
    CHECK(qp_solver.solve(overdetermined).status == qp_status::infeasible);
    // A zero equality row is redundant with a zero right-hand side and inconsistent otherwise.
    overdetermined.equality_matrix = matrix::Zero(1, 4);
    overdetermined.equality_rhs = vector::Zero(1);
    CHECK(qp_solver.solve(overdetermined).optimal());
    overdetermined.equality_rhs(0) = 1.0;
    CHECK(qp_solver.solve(overdetermined).status == qp_status::infeasible);
}

TEST_CASE("qp: a Hessian that is not positive definite is reported not_convex") {
    std::mt19937_64 random(21);
    solver qp_solver;
    const auto solve_with = [&](const matrix& hessian) {
        problem qp;
        qp.hessian = hessian;
        qp.gradient = vector::Ones(hessian.rows());
        qp.inequality_matrix = matrix::Identity(hessian.rows(), hessian.rows());
        qp.inequality_rhs = vector::Ones(hessian.rows());
        const result answer = qp_solver.solve(qp);
        CHECK_FALSE(answer.optimal());
        CHECK(answer.x.size() == hessian.rows());
        CHECK(tempo::kkt_residuals(qp, answer).max() >= 0.0);
        return answer.status;
    };
    matrix indefinite = matrix::Identity(2, 2);
    indefinite(1, 1) = -1;
    CHECK(solve_with(indefinite) == qp_status::not_convex);
    CHECK(solve_with(-matrix::Identity(3, 3)) == qp_status::not_convex);
    CHECK(solve_with(matrix::Zero(4, 4)) == qp_status::not_convex);
    matrix singular = matrix::Identity(3, 3);
    singular(2, 2) = 0;
    CHECK(solve_with(singular) == qp_status::not_convex);
    for (const Eigen::Index n : {3, 6, 40}) {
        // Rank n/2 by construction: exact zero pivots are rounded to tiny ones either way.
        const matrix factor = gaussian_matrix(n, n / 2, random);
        CHECK(solve_with(factor * factor.transpose()) == qp_status::not_convex);
        // Positive definite except for one direction with eigenvalue -1e-3.
        const matrix basis = random_orthonormal(n, random);
        vector eigenvalues = vector::Ones(n);
        eigenvalues(n - 1) = -1e-3;
        const matrix nearly = basis * eigenvalues.asDiagonal() * basis.transpose();
        CHECK(solve_with(0.5 * (nearly + nearly.transpose())) == qp_status::not_convex);
    }
    // Badly scaled but positive definite: the pivot test is relative to each diagonal entry.
    matrix scaled = matrix::Zero(2, 2);
    scaled(0, 0) = 1e8;
    scaled(1, 1) = 1e-8;
    problem qp;
    qp.hessian = scaled;
    qp.gradient = vector::Ones(2);
    check_optimal(qp, qp_solver.solve(qp));
}

TEST_CASE("qp: the iteration limit is respected and reported") {
    std::mt19937_64 random(22);
    planted_shape shape;
    shape.n = 30;
    shape.active = 20;
    shape.inactive = 40;
    const planted_problem planted = make_planted(shape, random);
    solver unlimited;
    const result full = unlimited.solve(planted.qp);
    check_planted(planted, full);
    REQUIRE(full.iterations >= 20);

    for (const std::size_t limit : {std::size_t{1}, std::size_t{5}, full.iterations - 1}) {
        solver::options settings;
        settings.max_iterations = limit;
        solver limited(settings);
        const result stopped = limited.solve(planted.qp);
        CHECK(stopped.status == qp_status::iteration_limit);
        CHECK(stopped.iterations == limit);
        CHECK(stopped.x.size() == shape.n);
        CHECK(stopped.objective == doctest::Approx(objective_at(planted.qp, stopped.x)));
    }
    solver::options exact;
    exact.max_iterations = full.iterations;
    solver enough(exact);
    const result answer = enough.solve(planted.qp);
    check_planted(planted, answer);
    CHECK(answer.iterations == full.iterations);
}

TEST_CASE("qp: a solver reused across problems of different sizes answers like fresh ones") {
    std::mt19937_64 random(23);
    std::vector<problem> problems;
    for (const Eigen::Index n : {5, 40, 3, 40, 120, 1, 5}) {
        problems.push_back(random_feasible(n, n / 4, 2 * n, random));
    }
    problem empty;
    empty.hessian.resize(0, 0);
    empty.gradient.resize(0);
    problems.push_back(empty);
    problems.push_back(problems[1]);
    solver reused;
    for (std::size_t at = 0; at < problems.size(); ++at) {
        CAPTURE(at);
        solver fresh;
        const result expected = fresh.solve(problems[at]);
        const result answer = reused.solve(problems[at]);
        CHECK(answer.status == expected.status);
        CHECK(answer.iterations == expected.iterations);
        CHECK(answer.active_set == expected.active_set);
        CHECK(answer.x == expected.x);
        CHECK(answer.inequality_multipliers == expected.inequality_multipliers);
        CHECK(answer.equality_multipliers == expected.equality_multipliers);
        CHECK(answer.objective == expected.objective);
    }
}

TEST_CASE("qp: a problem with no variables is solved or found infeasible") {
    solver qp_solver;
    problem qp;
    qp.hessian.resize(0, 0);
    qp.gradient.resize(0);
    result answer = qp_solver.solve(qp);
    CHECK(answer.optimal());
    CHECK(answer.objective == 0.0);
    qp.inequality_matrix.resize(2, 0);
    qp.inequality_rhs.resize(2);
    qp.inequality_rhs << 1, 0;
    CHECK(qp_solver.solve(qp).optimal());
    qp.inequality_rhs << 1, -1;
    answer = qp_solver.solve(qp);
    CHECK(answer.status == qp_status::infeasible);
}

TEST_CASE("qp: ill-conditioned Hessians still give KKT points") {
    std::mt19937_64 random(25);
    solver qp_solver;
    for (const double condition : {1e6, 1e8}) {
        for (int trial = 0; trial < 6; ++trial) {
            planted_shape shape;
            shape.n = uniform_index(random, 5, 60);
            shape.equalities = uniform_index(random, 0, shape.n / 4);
            shape.active = uniform_index(random, 0, shape.n - shape.equalities);
            shape.inactive = 2 * shape.n;
            shape.combinations = 3;
            shape.condition = condition;
            const planted_problem planted = make_planted(shape, random);
            const result answer = qp_solver.solve(planted.qp);
            CAPTURE(condition);
            CAPTURE(trial);
            check_optimal(planted.qp, answer);
        }
    }
}

TEST_CASE("qp: kkt_residuals measures violations of each condition") {
    problem qp;
    qp.hessian = matrix::Identity(2, 2);
    qp.gradient = vector::Constant(2, -2.0);
    qp.inequality_matrix = matrix::Identity(2, 2);
    qp.inequality_rhs = vector::Ones(2);
    solver qp_solver;
    const result answer = qp_solver.solve(qp);
    check_optimal(qp, answer);
    CHECK((answer.x - vector::Ones(2)).norm() <= 1e-15);
    CHECK((answer.inequality_multipliers - vector::Ones(2)).norm() <= 1e-15);

    result wrong = answer;
    wrong.x(0) = 1.5; // violates x0 <= 1
    tempo::kkt_report report = tempo::kkt_residuals(qp, wrong);
    // residual 0.5 over ||a|| (1 + ||x||_inf) + |b| = 2.5 + 1
    CHECK(report.primal == doctest::Approx(0.5 / 3.5).epsilon(1e-12));
    CHECK(report.max() > 0.1);

    wrong = answer;
    wrong.inequality_multipliers(1) = -1.0;
    report = tempo::kkt_residuals(qp, wrong);
    CHECK(report.dual > 0.1);
    CHECK(report.stationarity > 0.1);

    wrong = answer;
    wrong.x(1) = 0.0; // inactive now, yet its multiplier is 1
    report = tempo::kkt_residuals(qp, wrong);
    CHECK(report.complementarity > 0.1);

    wrong = answer;
    wrong.x(0) = std::numeric_limits<double>::quiet_NaN();
    CHECK(tempo::kkt_residuals(qp, wrong).max() == std::numeric_limits<double>::infinity());
    problem unconstrained = qp;
    unconstrained.inequality_matrix.resize(0, 0);
    unconstrained.inequality_rhs.resize(0);
    result unconstrained_wrong = qp_solver.solve(unconstrained);
    unconstrained_wrong.x(1) = std::numeric_limits<double>::quiet_NaN();
    CHECK(tempo::kkt_residuals(unconstrained, unconstrained_wrong).stationarity ==
          std::numeric_limits<double>::infinity());

    wrong = answer;
    wrong.x.resize(3);
    CHECK(input_error_message([&] { (void)tempo::kkt_residuals(qp, wrong); }) ==
          "kkt_residuals: result.x has 3 rows, the problem has 2 variables");
    wrong = answer;
    wrong.inequality_multipliers.resize(1);
    CHECK(input_error_message([&] { (void)tempo::kkt_residuals(qp, wrong); }) ==
          "kkt_residuals: result.inequality_multipliers has 1 row, the problem has 2 "
          "inequalities");
    wrong = answer;
    wrong.equality_multipliers.resize(1);
    CHECK(input_error_message([&] { (void)tempo::kkt_residuals(qp, wrong); }) ==
          "kkt_residuals: result.equality_multipliers has 1 row, the problem has 0 equalities");
}

TEST_CASE("qp: malformed problems raise input_error naming the field and the values") {
    problem good;
    good.hessian = matrix::Identity(3, 3);
    good.gradient = vector::Zero(3);
    good.equality_matrix = matrix::Ones(1, 3);
    good.equality_rhs = vector::Ones(1);
    good.inequality_matrix = matrix::Identity(3, 3);
    good.inequality_rhs = vector::Ones(3);
    CHECK_NOTHROW(tempo::validate(good));
    solver qp_solver;
    const auto message = [&](const problem& qp) {
        const std::string validated = input_error_message([&] { tempo::validate(qp); });
        CHECK(input_error_message([&] { (void)qp_solver.solve(qp); }) == validated);
        return validated;
    };

    problem bad = good;
    bad.hessian = matrix::Identity(3, 4);
    CHECK(message(bad) == "qp_problem: hessian is 3 x 4, it must be square");
    bad = good;
    bad.gradient = vector::Zero(2);
    CHECK(message(bad) == "qp_problem: gradient has 2 rows, hessian has 3");
    bad = good;
    bad.equality_matrix = matrix::Ones(1, 2);
    CHECK(message(bad) ==
          "qp_problem: equality_matrix has 2 columns, the problem has 3 variables (hessian is "
          "3 x 3)");
    bad = good;
    bad.equality_rhs = vector::Ones(2);
    CHECK(message(bad) == "qp_problem: equality_rhs has 2 rows, equality_matrix has 1");
    bad = good;
    bad.inequality_matrix = matrix::Identity(4, 4);
    CHECK(message(bad) ==
          "qp_problem: inequality_matrix has 4 columns, the problem has 3 variables (hessian "
          "is 3 x 3)");
    bad = good;
    bad.inequality_rhs = vector::Ones(4);
    CHECK(message(bad) == "qp_problem: inequality_rhs has 4 rows, inequality_matrix has 3");
    bad = good;
    bad.inequality_matrix.resize(0, 0);
    bad.inequality_rhs.resize(0);
    CHECK_NOTHROW(tempo::validate(bad));
    bad.inequality_rhs = vector::Ones(1);
    CHECK(message(bad) == "qp_problem: inequality_rhs has 1 row, inequality_matrix has 0");

    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    bad = good;
    bad.hessian(2, 1) = nan;
    CHECK(message(bad) == "qp_problem: hessian has a non-finite entry nan at row 2, column 1");
    bad = good;
    bad.gradient(1) = inf;
    CHECK(message(bad) == "qp_problem: gradient has a non-finite entry inf at row 1");
    bad = good;
    bad.equality_matrix(0, 2) = -inf;
    CHECK(message(bad) ==
          "qp_problem: equality_matrix has a non-finite entry -inf at row 0, column 2");
    bad = good;
    bad.equality_rhs(0) = nan;
    CHECK(message(bad) == "qp_problem: equality_rhs has a non-finite entry nan at row 0");
    bad = good;
    bad.inequality_matrix(1, 0) = inf;
    CHECK(message(bad) ==
          "qp_problem: inequality_matrix has a non-finite entry inf at row 1, column 0");
    bad = good;
    bad.inequality_rhs(2) = -inf;
    CHECK(message(bad) == "qp_problem: inequality_rhs has a non-finite entry -inf at row 2");

    bad = good;
    bad.hessian(0, 2) = 0.25;
    CHECK(message(bad) ==
          "qp_problem: hessian is not symmetric: entry (2, 0) = 0 but entry (0, 2) = 0.25");
    bad.hessian(2, 0) = 0.25 + 1e-12; // within rounding of symmetric: accepted
    CHECK_NOTHROW(tempo::validate(bad));
}

TEST_CASE("qp: solver options out of range raise input_error") {
    solver::options settings;
    settings.feasibility_tolerance = -1e-9;
    CHECK(input_error_message([&] { solver rejected(settings); }) ==
          "dual_active_set_solver: feasibility_tolerance must be a positive finite number, got "
          "-1e-09");
    settings.feasibility_tolerance = std::numeric_limits<double>::quiet_NaN();
    CHECK(input_error_message([&] { solver rejected(settings); }) ==
          "dual_active_set_solver: feasibility_tolerance must be a positive finite number, got "
          "nan");
    settings = solver::options{};
    settings.dependence_tolerance = 1.0;
    CHECK(input_error_message([&] { solver rejected(settings); }) ==
          "dual_active_set_solver: dependence_tolerance must be in [0, 1), got 1");
    settings = solver::options{};
    CHECK(solver(settings).settings().feasibility_tolerance == settings.feasibility_tolerance);
}

namespace {

/// 10^u for u uniform in [log10 low, log10 high].
double log_uniform(std::mt19937_64& random, double low, double high) {
    return std::pow(10.0, uniform(random, std::log10(low), std::log10(high)));
}

/// `count` random rows of `n` entries, each after the first possibly a duplicate, the
/// opposite, a near-parallel copy (1e-9 apart) or a scaled copy (1e-6..1e6) of the one before.
matrix awkward_rows(Eigen::Index count, Eigen::Index n, std::mt19937_64& random) {
    matrix rows = gaussian_matrix(count, n, random);
    for (Eigen::Index row = 1; row < count; ++row) {
        switch (uniform_index(random, 0, 5)) {
        case 0: rows.row(row) = rows.row(row - 1); break;
        case 1: rows.row(row) = -rows.row(row - 1); break;
        case 2: rows.row(row) = rows.row(row - 1) + 1e-9 * gaussian_matrix(1, n, random); break;
        case 3: rows.row(row) *= log_uniform(random, 1e-6, 1e6); break;
        default: break;
        }
    }
    return rows;
}

/// How much worse the objective at x is than at `reference`, in long double, relative to the
/// size of the objective's two terms at the reference: 1 + |x'Gx / 2| + |g'x|. Negative where
/// x is better.
double relative_excess(const problem& qp, const vector& x, const vector& reference) {
    const auto terms = [&](const vector& point) {
        const wide_vector wide = point.cast<long double>();
        return std::pair{0.5L * wide.dot(qp.hessian.cast<long double>() * wide),
                         qp.gradient.cast<long double>().dot(wide)};
    };
    const auto [quadratic, linear] = terms(x);
    const auto [reference_quadratic, reference_linear] = terms(reference);
    const long double scale = 1.0L + std::abs(reference_quadratic) + std::abs(reference_linear);
    return static_cast<double>(((quadratic + linear) - (reference_quadratic + reference_linear)) /
                               scale);
}

} // namespace

TEST_CASE("qp: on problems scaled far apart the solver never claims what it cannot stand behind") {
    // The distribution: n 1-5, up to 2 equalities and 7 inequalities; G well conditioned,
    // ill-conditioned (eigenvalues 1e-8..1), diagonal 1e-6..1e6, or scaled by 1e-8..1e8;
    // gradients up to 1e8; rows duplicate, opposite, near-parallel or scaled; every problem
    // feasible by construction (with the witness point that makes it so) or made infeasible
    // by a row and its opposite a gap apart. Each is also solved by the long-double oracle.
    // What must hold: an `optimal` x violates no constraint by more than 1e-8 of its scale
    // (the solver's tolerance is 1.5e-10), and on a feasible problem its objective is no
    // worse than the oracle's optimum (or the witness's, where the oracle has no candidate)
    // by more than objective_tolerance relative; a feasible problem is never called
    // infeasible; where accuracy is lost the answer is numerical_failure, on a bounded share
    // (most of them have rows 1e-9 from parallel, with multipliers of 1e9 and beyond).
    std::mt19937_64 random(2026);
    solver qp_solver;
    enumeration_oracle oracle;
    std::size_t oracle_undecided = 0;
    std::size_t optimal = 0;
    std::size_t infeasible = 0;
    std::size_t failures = 0;
    std::size_t feasible_problems = 0;
    const std::size_t trials = tempo::testing::repetitions(60'000, 100);
    for (std::size_t trial = 0; trial < trials; ++trial) {
        CAPTURE(trial);
        const Eigen::Index n = uniform_index(random, 1, 5);
        const Eigen::Index equalities = uniform_index(random, 0, 2);
        const Eigen::Index inequalities = uniform_index(random, 0, 7);
        const std::size_t kind = static_cast<std::size_t>(uniform_index(random, 0, 3));
        matrix hessian;
        if (kind == 0) {
            hessian = random_spd(n, 10.0, random);
        } else if (kind == 1) {
            const matrix basis = random_orthonormal(n, random);
            vector eigenvalues(n);
            for (Eigen::Index i = 0; i < n; ++i) {
                eigenvalues(i) = log_uniform(random, 1e-8, 1.0);
            }
            hessian = basis * eigenvalues.asDiagonal() * basis.transpose();
        } else if (kind == 2) {
            vector diagonal(n);
            for (Eigen::Index i = 0; i < n; ++i) {
                diagonal(i) = log_uniform(random, 1e-6, 1e6);
            }
            hessian = diagonal.asDiagonal();
        } else {
            hessian = random_spd(n, 10.0, random) * log_uniform(random, 1e-8, 1e8);
        }
        problem qp;
        qp.hessian = (hessian + hessian.transpose()) / 2.0;
        qp.gradient = gaussian_matrix(n, 1, random) * log_uniform(random, 1e-3, 1e8);
        const vector witness = gaussian_matrix(n, 1, random) * log_uniform(random, 1e-2, 1e3);
        qp.equality_matrix = awkward_rows(equalities, n, random);
        qp.equality_rhs = qp.equality_matrix * witness;
        qp.inequality_matrix = awkward_rows(inequalities, n, random);
        qp.inequality_rhs = qp.inequality_matrix * witness;
        for (Eigen::Index row = 0; row < inequalities; ++row) {
            if (uniform_index(random, 0, 1) == 1) {
                qp.inequality_rhs(row) +=
                    uniform(random, 0.0, 1.0) * qp.inequality_matrix.row(row).norm();
            }
        }
        const bool feasible = inequalities == 0 || uniform_index(random, 0, 3) != 0;
        if (!feasible) {
            // a'x <= b and -a'x <= -b - gap: no point satisfies both.
            qp.inequality_matrix.conservativeResize(inequalities + 1, n);
            qp.inequality_rhs.conservativeResize(inequalities + 1);
            const double norm = qp.inequality_matrix.row(0).norm();
            qp.inequality_matrix.row(inequalities) = -qp.inequality_matrix.row(0);
            qp.inequality_rhs(inequalities) =
                -qp.inequality_rhs(0) - (1e-3 + uniform(random, 0.0, 1.0)) * norm;
        }
        const result answer = qp_solver.solve(qp);
        const result expected = oracle.solve(qp);
        CAPTURE(tempo::to_string(answer.status));
        CAPTURE(tempo::to_string(expected.status));
        // Where rows are nearly dependent (1e-9 apart), the exact solution of the data as
        // rounded to double can miss every constraint by more than the oracle's tolerance
        // while the witness holds them all to 1e-17: the oracle has no candidate then. It
        // must have one on almost every feasible problem.
        const bool oracle_decided = expected.status == qp_status::optimal;
        oracle_undecided += feasible && !oracle_decided ? 1 : 0;
        CHECK((answer.status == qp_status::optimal || answer.status == qp_status::infeasible ||
               answer.status == qp_status::numerical_failure));
        feasible_problems += feasible ? 1 : 0;
        if (answer.status == qp_status::optimal) {
            ++optimal;
            CHECK(enumeration_oracle::worst_violation(qp, answer.x.cast<long double>()) <= 1e-8L);
            if (feasible) {
                // No worse than the best exactly feasible point known: the oracle's optimum,
                // or the witness where the oracle has none. It may be better by what its
                // tolerance buys (along nearly dependent rows that can be far).
                const bool oracle_better =
                    oracle_decided && objective_at(qp, expected.x) <= objective_at(qp, witness);
                const double excess =
                    relative_excess(qp, answer.x, oracle_better ? expected.x : witness);
                CHECK(excess <= objective_tolerance);
            }
        } else if (answer.status == qp_status::infeasible) {
            ++infeasible;
            CHECK_FALSE(feasible);
        } else {
            ++failures;
        }
    }
    // Most answers are answers: the honest status is for what doubles cannot resolve.
    CHECK(optimal > feasible_problems / 2);
    CHECK(infeasible > (trials - feasible_problems) / 2);
    CHECK(failures < trials / 8);
    CHECK(oracle_undecided < feasible_problems / 50);
}

TEST_CASE("qp: answers the issue found false are honest now") {
    // min 1e-300 x^2 / 2 - 5.29 x s.t. -1e8 x = 0: residual and scale overflow to inf, and
    // inf <= tolerance * inf passed the final check with the equality violated.
    problem overflow;
    overflow.hessian = matrix::Constant(1, 1, 1e-300);
    overflow.gradient = vector::Constant(1, -5.29);
    overflow.equality_matrix = matrix::Constant(1, 1, -1e8);
    overflow.equality_rhs = vector::Zero(1);
    overflow.inequality_matrix.resize(0, 1);
    overflow.inequality_rhs.resize(0);
    const result overflowed = solver().solve(overflow);
    CHECK(overflowed.status != qp_status::optimal);
    CHECK(overflowed.status != qp_status::infeasible);
    // min 1e-6 x^2 / 2 + 1e8 x s.t. x >= 1: the start at -1e14 and the step back lose 1e-2 to
    // rounding; refinement on the active set recovers x = 1 instead of calling it infeasible.
    problem far_start;
    far_start.hessian = matrix::Constant(1, 1, 1e-6);
    far_start.gradient = vector::Constant(1, 1e8);
    far_start.equality_matrix.resize(0, 1);
    far_start.equality_rhs.resize(0);
    far_start.inequality_matrix = matrix::Constant(1, 1, -1.0);
    far_start.inequality_rhs = vector::Constant(1, -1.0);
    const result refined = solver().solve(far_start);
    REQUIRE(refined.status == qp_status::optimal);
    CHECK(refined.x(0) == doctest::Approx(1.0).epsilon(1e-12));
    // A subnormal curvature puts the unconstrained minimiser at infinity.
    problem subnormal = far_start;
    subnormal.hessian = matrix::Constant(1, 1, 1e-320);
    subnormal.gradient = vector::Constant(1, 1.0);
    CHECK(solver().solve(subnormal).status == qp_status::numerical_failure);
}

TEST_CASE("qp: statuses have names and print them") {
    CHECK(tempo::to_string(qp_status::optimal) == "optimal");
    CHECK(tempo::to_string(qp_status::infeasible) == "infeasible");
    CHECK(tempo::to_string(qp_status::iteration_limit) == "iteration_limit");
    CHECK(tempo::to_string(qp_status::not_convex) == "not_convex");
    CHECK(tempo::to_string(qp_status::numerical_failure) == "numerical_failure");
    std::ostringstream out;
    out << qp_status::not_convex;
    CHECK(out.str() == "not_convex");
}

TEST_CASE("qp: Givens rotations zero their second entry and chains match one-by-one rotation") {
    double r = 0;
    for (const auto& [a, b] : std::vector<std::pair<double, double>>{
             {3, 4}, {-3, 4}, {0, 2}, {2, 0}, {0, 0}, {1e-300, 1e-300}, {1e300, -1e300}}) {
        const auto rotation = tempo::givens_rotation<double>::zeroing(a, b, r);
        double x = a;
        double y = b;
        rotation.apply(x, y);
        CHECK(std::abs(y) <= 1e-15 * std::max(std::abs(a), std::abs(b)));
        CHECK(x == doctest::Approx(r));
        CHECK(r == doctest::Approx(std::hypot(a, b)));
        CHECK(rotation.c * rotation.c + rotation.s * rotation.s == doctest::Approx(1.0));
    }

    std::mt19937_64 random(26);
    for (const Eigen::Index rows : {1, 3, 8, 13, 31}) {
        const Eigen::Index columns = 9;
        const matrix original = gaussian_matrix(rows, columns, random);
        vector cosines(columns);
        vector sines(columns);
        for (Eigen::Index k = 0; k < columns; ++k) {
            const double angle = uniform(random, -3.0, 3.0);
            cosines(k) = std::cos(angle);
            sines(k) = std::sin(angle);
        }
        matrix chained = original;
        tempo::rotate_columns_upward(chained.data(), rows, rows, 2, 7, cosines.data(),
                                     sines.data());
        matrix expected = original;
        for (Eigen::Index at = 7; at > 2; --at) {
            const tempo::givens_rotation<double> rotation{cosines(at), sines(at)};
            for (Eigen::Index row = 0; row < rows; ++row) {
                rotation.apply(expected(row, at - 1), expected(row, at));
            }
        }
        CHECK((chained - expected).norm() <= 1e-14 * original.norm());

        chained = original;
        tempo::rotate_columns_downward(chained.data(), rows, rows, 1, 8, cosines.data(),
                                       sines.data());
        expected = original;
        for (Eigen::Index at = 1; at < 8; ++at) {
            const tempo::givens_rotation<double> rotation{cosines(at), sines(at)};
            for (Eigen::Index row = 0; row < rows; ++row) {
                rotation.apply(expected(row, at), expected(row, at + 1));
            }
        }
        CHECK((chained - expected).norm() <= 1e-14 * original.norm());
    }
}

TEST_SUITE_END();

} // namespace tempo_tests::qp
