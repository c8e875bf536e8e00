// Benchmarks of the dual active-set QP solver on random strictly convex problems with n
// variables and 2n inequalities, built around a known optimum at which n/2 of them (a quarter)
// are active with positive multipliers, so every solve has to find a sizeable active set.
// Each timed solve pays the solver's full set-up: a freshly constructed solver (workspace
// allocation, validation, Cholesky factorisation, J = L^-T) in fresh_solver; all but the
// allocation in reused_solver, which solves the next of 16 problems with the workspace of the
// previous one. Counters: solver_iterations (active-set changes per solve), active (size of
// the final active set), failures (solves not reported optimal; must be 0).
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/problem.hpp"

namespace {

using tempo::qp_problem;

/// G = M M'/n + I (eigenvalues within about [1, 5]), A with standard normal rows; a chosen
/// set of n/2 rows is made active at a random x* with multipliers in [0.1, 1] by setting
/// g = -G x* - A_S' lambda, the rest have slack between 0.1 and 1 times their row norm.
qp_problem<> planted_problem(Eigen::Index n, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform(0.1, 1.0);
    const auto gaussian = [&](Eigen::Index rows, Eigen::Index cols) {
        Eigen::MatrixXd values(rows, cols);
        for (Eigen::Index j = 0; j < cols; ++j) {
            for (Eigen::Index i = 0; i < rows; ++i) {
                values(i, j) = normal(random);
            }
        }
        return values;
    };
    const Eigen::Index m = 2 * n;
    const Eigen::Index active = n / 2;

    qp_problem<> problem;
    const Eigen::MatrixXd root = gaussian(n, n);
    problem.hessian = root * root.transpose() / static_cast<double>(n);
    problem.hessian.diagonal().array() += 1.0;
    problem.inequality_matrix = gaussian(m, n);
    const Eigen::VectorXd optimum = gaussian(n, 1);

    std::vector<Eigen::Index> rows(static_cast<std::size_t>(m));
    std::iota(rows.begin(), rows.end(), Eigen::Index{0});
    std::shuffle(rows.begin(), rows.end(), random);
    Eigen::VectorXd multipliers = Eigen::VectorXd::Zero(m);
    problem.inequality_rhs = problem.inequality_matrix * optimum;
    for (Eigen::Index at = 0; at < m; ++at) {
        const Eigen::Index row = rows[static_cast<std::size_t>(at)];
        if (at < active) {
            multipliers(row) = uniform(random);
        } else {
            problem.inequality_rhs(row) +=
                uniform(random) * problem.inequality_matrix.row(row).norm();
        }
    }
    problem.gradient =
        -problem.hessian * optimum - problem.inequality_matrix.transpose() * multipliers;
    return problem;
}

constexpr std::size_t problem_count = 16;

std::vector<qp_problem<>> planted_problems(Eigen::Index n) {
    std::vector<qp_problem<>> problems;
    problems.reserve(problem_count);
    for (std::size_t seed = 0; seed < problem_count; ++seed) {
        problems.push_back(planted_problem(n, 1000 * static_cast<std::uint64_t>(n) + seed));
    }
    return problems;
}

void report(benchmark::State& state, std::size_t iterations, std::size_t active,
            std::size_t failures) {
    const double solves = static_cast<double>(state.iterations());
    state.counters["solver_iterations"] = static_cast<double>(iterations) / solves;
    state.counters["active"] = static_cast<double>(active) / solves;
    state.counters["failures"] = static_cast<double>(failures);
    state.SetItemsProcessed(state.iterations());
}

void fresh_solver(benchmark::State& state) {
    const std::vector<qp_problem<>> problems = planted_problems(state.range(0));
    std::size_t at = 0;
    std::size_t iterations = 0;
    std::size_t active = 0;
    std::size_t failures = 0;
    for (auto _ : state) {
        tempo::dual_active_set_solver<> solver;
        const tempo::qp_result<> result = solver.solve(problems[at]);
        benchmark::DoNotOptimize(result.x.data());
        iterations += result.iterations;
        active += result.active_set.size();
        failures += result.optimal() ? 0 : 1;
        at = (at + 1) % problem_count;
    }
    report(state, iterations, active, failures);
}
BENCHMARK(fresh_solver)->Arg(10)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

void reused_solver(benchmark::State& state) {
    const std::vector<qp_problem<>> problems = planted_problems(state.range(0));
    tempo::dual_active_set_solver<> solver;
    std::size_t at = 0;
    std::size_t iterations = 0;
    std::size_t active = 0;
    std::size_t failures = 0;
    for (auto _ : state) {
        const tempo::qp_result<> result = solver.solve(problems[at]);
        benchmark::DoNotOptimize(result.x.data());
        iterations += result.iterations;
        active += result.active_set.size();
        failures += result.optimal() ? 0 : 1;
        at = (at + 1) % problem_count;
    }
    report(state, iterations, active, failures);
}
BENCHMARK(reused_solver)->Arg(10)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

} // namespace
