// Benchmarks of the plan parametrizer on random two-handed tasks of 5, 10, 20 and 40 actions:
// each hand's actions in sequence (some meeting), the hands independent, every pair and every
// action targeted with timings read off a random plan of that assignment and jittered by
// 0.3 s, so targets conflict with the assignment and constraints become active.
// parametrization_qp_solve times the QP alone (a reused dual active-set solver on the built
// problem); parametrize times the whole call (input checks, endpoint classes, QP assembly,
// solve, KKT residuals). Counters: classes (unknowns), rows (inequalities), solver_iterations
// (active-set changes per solve), active (final active set), failures (must be 0).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/pair_index.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/qp/dual_active_set.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/timing_space.hpp"

namespace {

struct task_instance {
    tempo::constraint_network<tempo::interval_algebra> relations;
    tempo::parametrization_targets targets;
};

task_instance random_instance(std::size_t actions, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::bernoulli_distribution left(0.5);
    std::uniform_real_distribution<double> gap(0.0, 1.0);
    std::uniform_real_distribution<double> length(0.5, 3.0);
    std::bernoulli_distribution meets(0.3);
    std::normal_distribution<double> jitter(0.0, 0.3);

    task_instance instance;
    instance.targets.hands.resize(actions);
    std::vector<tempo::interval> plan(actions);
    double cursor[2] = {gap(random), gap(random)};
    for (std::size_t a = 0; a < actions; ++a) {
        const tempo::hand h = left(random) ? tempo::hand::left : tempo::hand::right;
        instance.targets.hands[a] = h;
        double& time = cursor[h == tempo::hand::left ? 0 : 1];
        const double start = time + (meets(random) ? 0.0 : gap(random));
        time = start + length(random);
        plan[a] = {start, time};
    }
    instance.relations = tempo::constraint_network<tempo::interval_algebra>(actions);
    const tempo::pair_index pairs(actions);
    for (std::size_t pair = 0; pair < pairs.size(); ++pair) {
        const auto [i, j] = pairs.endpoints(pair);
        instance.relations.set(i, j,
                               tempo::allen::relation_set{tempo::allen::exact_relation(
                                   plan[i].start, plan[i].end, plan[j].start, plan[j].end)});
        tempo::timing3 tau = tempo::to_timing3(plan[i], plan[j]);
        tau(0) = std::max(0.1, tau(0) + jitter(random));
        tau(1) = std::max(0.1, tau(1) + jitter(random));
        tau(2) += jitter(random);
        instance.targets.pair_timings.emplace_back(tau);
    }
    for (const tempo::interval& span : plan) {
        instance.targets.durations.emplace_back(std::max(0.1, span.length() + jitter(random)));
    }
    return instance;
}

constexpr std::size_t instances = 16;

void parametrization_qp_solve(benchmark::State& state) {
    const auto actions = static_cast<std::size_t>(state.range(0));
    std::vector<tempo::parametrization_qp> problems;
    for (std::size_t k = 0; k < instances; ++k) {
        const task_instance instance = random_instance(actions, 1000 + k);
        problems.push_back(tempo::build_parametrization_qp(instance.relations, instance.targets));
    }
    tempo::dual_active_set_solver<double> solver;
    std::size_t next = 0;
    std::size_t solves = 0;
    double iterations = 0;
    double active = 0;
    double failures = 0;
    for (auto _ : state) {
        const tempo::qp_result<double> result = solver.solve(problems[next].problem);
        benchmark::DoNotOptimize(result.x.data());
        iterations += static_cast<double>(result.iterations);
        active += static_cast<double>(result.active_set.size());
        failures += result.optimal() ? 0.0 : 1.0;
        ++solves;
        next = (next + 1) % instances;
    }
    double classes = 0;
    double rows = 0;
    for (const tempo::parametrization_qp& qp : problems) {
        classes += static_cast<double>(qp.classes.count);
        rows += static_cast<double>(qp.inequality_rows.size());
    }
    const double count = static_cast<double>(std::max<std::size_t>(solves, 1));
    state.counters["classes"] = classes / static_cast<double>(instances);
    state.counters["rows"] = rows / static_cast<double>(instances);
    state.counters["solver_iterations"] = iterations / count;
    state.counters["active"] = active / count;
    state.counters["failures"] = failures;
}

void parametrize(benchmark::State& state) {
    const auto actions = static_cast<std::size_t>(state.range(0));
    std::vector<task_instance> tasks;
    for (std::size_t k = 0; k < instances; ++k) {
        tasks.push_back(random_instance(actions, 1000 + k));
    }
    tempo::dual_active_set_solver<double> solver;
    std::size_t next = 0;
    double failures = 0;
    for (auto _ : state) {
        const tempo::parametrization_result result =
            tempo::parametrize(tasks[next].relations, tasks[next].targets, {}, solver);
        benchmark::DoNotOptimize(result.times.data());
        failures += result.ok() ? 0.0 : 1.0;
        next = (next + 1) % instances;
    }
    state.counters["failures"] = failures;
}

} // namespace

BENCHMARK(parametrization_qp_solve)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(parametrize)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMicrosecond);
