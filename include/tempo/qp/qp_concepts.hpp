// The concept generic code over QP solvers (the plan parametrizer, the tests' cross-checks) is
// written against: anything that takes a qp_problem and returns a qp_result. Models:
// dual_active_set_solver, and the exhaustive active-set oracle in the unit tests.
#pragma once

#include <concepts>

#include "tempo/qp/problem.hpp"

namespace tempo {

/// A solver is stateful (it may keep a workspace between calls), so solve() is non-const.
template <class Solver, class Scalar = double>
concept qp_solver = requires(Solver& solver, const qp_problem<Scalar>& problem) {
    { solver.solve(problem) } -> std::same_as<qp_result<Scalar>>;
};

} // namespace tempo
