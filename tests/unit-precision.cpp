// The QP solver in the scalar types other than double: the same planted problem solved in
// single and extended precision. Its own file because it instantiates the whole solver twice
// more and runs in a blink, so it belongs to the light unit-test group (tests/CMakeLists.txt).
#include <doctest/doctest.h>

#include <Eigen/Core>

#include <random>

#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/kkt.hpp"
#include "tempo/qp/problem.hpp"

#include "support/planted_qp.hpp"

namespace tempo_tests::precision {

TEST_SUITE_BEGIN("qp");

using tempo::testing::make_planted;
using tempo::testing::planted_problem;
using tempo::testing::planted_shape;

/// `problem` in another scalar type, entry by entry (a symmetric Hessian stays symmetric).
template <class Scalar>
tempo::qp_problem<Scalar> converted(const tempo::qp_problem<>& problem) {
    tempo::qp_problem<Scalar> result;
    result.hessian = problem.hessian.cast<Scalar>();
    result.gradient = problem.gradient.cast<Scalar>();
    result.equality_matrix = problem.equality_matrix.cast<Scalar>();
    result.equality_rhs = problem.equality_rhs.cast<Scalar>();
    result.inequality_matrix = problem.inequality_matrix.cast<Scalar>();
    result.inequality_rhs = problem.inequality_rhs.cast<Scalar>();
    return result;
}

TEST_CASE("qp: the solver works in single and extended precision") {
    std::mt19937_64 random(24);
    planted_shape shape;
    shape.n = 12;
    shape.equalities = 2;
    shape.active = 5;
    shape.inactive = 20;
    shape.condition = 10;
    const planted_problem planted = make_planted(shape, random);

    const tempo::qp_problem<float> single = converted<float>(planted.qp);
    tempo::dual_active_set_solver<float> single_solver;
    const tempo::qp_result<float> single_answer = single_solver.solve(single);
    REQUIRE(single_answer.optimal());
    CHECK(tempo::kkt_residuals(single, single_answer).max() < 1e-4);
    CHECK((single_answer.x.cast<double>() - planted.optimum).lpNorm<Eigen::Infinity>() < 1e-3);

    const tempo::qp_problem<long double> extended = converted<long double>(planted.qp);
    tempo::dual_active_set_solver<long double> extended_solver;
    const tempo::qp_result<long double> extended_answer = extended_solver.solve(extended);
    REQUIRE(extended_answer.optimal());
    CHECK(tempo::kkt_residuals(extended, extended_answer).max() < 1e-12);
}

TEST_SUITE_END();

} // namespace tempo_tests::precision
