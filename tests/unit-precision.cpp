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

TEST_CASE("qp: the solver works in single and extended precision") {
    std::mt19937_64 random(24);
    planted_shape shape;
    shape.n = 12;
    shape.equalities = 2;
    shape.active = 5;
    shape.inactive = 20;
    shape.condition = 10;
    const planted_problem planted = make_planted(shape, random);

    tempo::qp_problem<float> single;
    single.hessian = planted.qp.hessian.cast<float>();
    single.hessian = (0.5f * (single.hessian + single.hessian.transpose())).eval();
    single.gradient = planted.qp.gradient.cast<float>();
    single.equality_matrix = planted.qp.equality_matrix.cast<float>();
    single.equality_rhs = planted.qp.equality_rhs.cast<float>();
    single.inequality_matrix = planted.qp.inequality_matrix.cast<float>();
    single.inequality_rhs = planted.qp.inequality_rhs.cast<float>();
    tempo::dual_active_set_solver<float> single_solver;
    const tempo::qp_result<float> single_answer = single_solver.solve(single);
    REQUIRE(single_answer.optimal());
    CHECK(tempo::kkt_residuals(single, single_answer).max() < 1e-4);
    CHECK((single_answer.x.cast<double>() - planted.optimum).lpNorm<Eigen::Infinity>() < 1e-3);

    tempo::qp_problem<long double> extended;
    extended.hessian = planted.qp.hessian.cast<long double>();
    extended.gradient = planted.qp.gradient.cast<long double>();
    extended.equality_matrix = planted.qp.equality_matrix.cast<long double>();
    extended.equality_rhs = planted.qp.equality_rhs.cast<long double>();
    extended.inequality_matrix = planted.qp.inequality_matrix.cast<long double>();
    extended.inequality_rhs = planted.qp.inequality_rhs.cast<long double>();
    tempo::dual_active_set_solver<long double> extended_solver;
    const tempo::qp_result<long double> extended_answer = extended_solver.solve(extended);
    REQUIRE(extended_answer.optimal());
    CHECK(tempo::kkt_residuals(extended, extended_answer).max() < 1e-12);
}

TEST_SUITE_END();

} // namespace tempo_tests::precision
