// Benchmarks of the assignment search: counting every scenario (OEIS A055203), the paper's
// 5-action benchmark against the paper's literal algorithm, and best-k on larger random
// problems with and without the same-hand restrictions of a bimanual task.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <vector>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/ranked_assignments.hpp"
#include "tempo/search/reference_dpll.hpp"
#include "tempo/search/scorers.hpp"

namespace {

using tempo::interval_algebra;
using tempo::allen::relation;
using tempo::allen::relation_set;
using problem = tempo::assignment_problem<interval_algebra>;
using degrees = tempo::degree_table<interval_algebra>;

void count_scenarios(benchmark::State& state) {
    const problem task(static_cast<std::size_t>(state.range(0)));
    std::size_t solutions = 0;
    for (auto _ : state) {
        solutions = tempo::count_assignments(task).solutions;
        benchmark::DoNotOptimize(solutions);
    }
    state.counters["scenarios"] = static_cast<double>(solutions);
    state.counters["ns_per_scenario"] = benchmark::Counter(
        static_cast<double>(solutions) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}
BENCHMARK(count_scenarios)->Arg(5)->Arg(6)->Unit(benchmark::kMillisecond);

degrees random_degrees(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> degree(0.0, 1.0);
    degrees table(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            for (const relation r : tempo::allen::all_relations) {
                table.set(i, j, r, degree(random));
            }
        }
    }
    return table;
}

/// The paper's benchmark (Dreher et al. 2026, §V): a 5-action subtask, one pair pre-assigned,
/// all 13 relations on the other nine; every assignment enumerated, scored and sorted.
problem paper_subtask() {
    problem task(5);
    task.assign(0, 1, relation::meets);
    return task;
}

struct collecting_visitor : tempo::null_search_visitor<interval_algebra> {
    std::vector<tempo::scored_assignment<interval_algebra>> found;
    void solution(const tempo::assignment_view<interval_algebra>& view) { found.push_back(view.to_result()); }
};

void paper_benchmark_fast(benchmark::State& state) {
    const problem task = paper_subtask();
    const degrees table = random_degrees(5, 3);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    std::size_t found = 0;
    for (auto _ : state) {
        collecting_visitor visitor;
        tempo::enumerate_assignments(task, scorer, visitor);
        std::sort(visitor.found.begin(), visitor.found.end(),
                  [](const auto& left, const auto& right) { return left.score > right.score; });
        found = visitor.found.size();
        benchmark::DoNotOptimize(visitor.found.data());
    }
    state.counters["assignments"] = static_cast<double>(found);
}
BENCHMARK(paper_benchmark_fast)->Unit(benchmark::kMillisecond);

void paper_benchmark_reference(benchmark::State& state) {
    const problem task = paper_subtask();
    const degrees table = random_degrees(5, 3);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    std::size_t found = 0;
    for (auto _ : state) {
        const auto all = tempo::reference::find_assignments(task, scorer);
        found = all.size();
        benchmark::DoNotOptimize(all.data());
    }
    state.counters["assignments"] = static_cast<double>(found);
}
BENCHMARK(paper_benchmark_reference)->Unit(benchmark::kMillisecond);

/// Half the actions on each hand: same-hand pairs can only be <, m, mi or >.
problem bimanual(std::size_t n) {
    problem task(n);
    const relation_set sequential{relation::before, relation::meets, relation::met_by, relation::after};
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            if (i % 2 == j % 2) {
                task.restrict(i, j, sequential);
            }
        }
    }
    return task;
}

void best_ten(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const problem task = state.range(1) != 0 ? bimanual(n) : problem(n);
    const degrees table = random_degrees(n, 5 + n);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    std::size_t nodes = 0;
    for (auto _ : state) {
        const auto best = tempo::best_assignments(task, scorer, 10);
        nodes = best.report.nodes;
        benchmark::DoNotOptimize(best.assignments.data());
    }
    state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(best_ten)
    ->ArgNames({"actions", "bimanual"})
    ->Args({8, 0})->Args({10, 0})->Args({12, 0})->Args({16, 0})
    ->Args({8, 1})->Args({10, 1})->Args({12, 1})->Args({16, 1})
    ->Unit(benchmark::kMillisecond);

void ranked_first_ten(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const problem task = bimanual(n);
    const degrees table = random_degrees(n, 5 + n);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    for (auto _ : state) {
        tempo::ranked_assignments<interval_algebra, tempo::paper_scorer<interval_algebra>> ranked(task, scorer);
        for (int taken = 0; taken < 10 && ranked.next(); ++taken) {
        }
        benchmark::DoNotOptimize(ranked.report().nodes);
    }
}
BENCHMARK(ranked_first_ten)->Arg(8)->Arg(12)->Unit(benchmark::kMillisecond);

} // namespace
