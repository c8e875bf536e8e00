// Benchmarks of the assignment search: counting every scenario (OEIS A055203; the lean
// hand-written enumeration as a peer), the paper's 5-action benchmark against the paper's
// literal algorithm, and best-k on larger random problems with and without the same-hand
// restrictions of a bimanual task.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/search/assignment_list.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/ranked_assignments.hpp"
#include "tempo/search/reference_dpll.hpp"
#include "tempo/search/scorers.hpp"
#include "tempo/timing/relation_of.hpp"

namespace {

using tempo::interval_algebra;
using tempo::allen::relation;
using tempo::allen::relation_set;
using problem = tempo::assignment_problem<interval_algebra>;
using degrees = tempo::degree_table<interval_algebra>;

/// The scenarios counted and the time per scenario, for the counter and its lean peer alike.
void report_scenarios(benchmark::State& state, std::uint64_t solutions) {
    state.counters["scenarios"] = static_cast<double>(solutions);
    state.counters["ns_per_scenario"] = benchmark::Counter(
        static_cast<double>(solutions) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

/// Counts every scenario with the propagation `Propagation`; the argument is the actions.
template <class Propagation>
void count_scenarios(benchmark::State& state) {
    const problem task(static_cast<std::size_t>(state.range(0)));
    state.SetLabel(std::string(Propagation::name));
    std::size_t solutions = 0;
    for (auto _ : state) {
        solutions = tempo::count_assignments<Propagation>(task).solutions;
        benchmark::DoNotOptimize(solutions);
    }
    report_scenarios(state, solutions);
}
BENCHMARK(count_scenarios<tempo::propagation::forward_checking>)
    ->ArgName("actions")
    ->Arg(5)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(count_scenarios<tempo::propagation::backward_checking>)
    ->ArgName("actions")
    ->Arg(5)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond);

/// The peer of count_scenarios: the lean enumeration of the search issue's notes, written
/// for this one job. Pairs in the fixed order (0,1), (0,2), (1,2), (0,3), ...; each pair's
/// domain is the universe narrowed through every decided triangle; the last pair is counted,
/// not enumerated. The library's backward-checking engine does the same with a budget, a
/// visitor and scores around it.
class lean_counter {
public:
    explicit lean_counter(std::size_t variables) : variables_(variables) {
        decided_.resize(variables * variables);
        for (std::size_t j = 1; j < variables; ++j) {
            for (std::size_t i = 0; i < j; ++i) {
                steps_.emplace_back(i, j);
            }
        }
    }

    [[nodiscard]] std::uint64_t count() { return steps_.empty() ? 1 : count_from(0); }

private:
    std::uint64_t count_from(std::size_t depth) {
        const auto [i, j] = steps_[depth];
        relation_set domain = relation_set::universe();
        for (std::size_t k = 0; k < i; ++k) {
            domain &= tempo::allen::compose(tempo::allen::converse(decided_[k * variables_ + i]),
                                            decided_[k * variables_ + j]);
        }
        if (depth + 1 == steps_.size()) {
            return domain.size();
        }
        std::uint64_t total = 0;
        for (const relation r : domain) {
            decided_[i * variables_ + j] = r;
            total += count_from(depth + 1);
        }
        return total;
    }

    std::size_t variables_;
    std::vector<std::pair<std::size_t, std::size_t>> steps_;
    std::vector<relation> decided_;
};

void count_scenarios_lean_peer(benchmark::State& state) {
    lean_counter counter(static_cast<std::size_t>(state.range(0)));
    std::uint64_t solutions = 0;
    for (auto _ : state) {
        solutions = counter.count();
        benchmark::DoNotOptimize(solutions);
    }
    report_scenarios(state, solutions);
}
BENCHMARK(count_scenarios_lean_peer)
    ->ArgNames({"actions"})
    ->Arg(5)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond);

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

void paper_benchmark_fast(benchmark::State& state) {
    const problem task = paper_subtask();
    const degrees table = random_degrees(5, 3);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    std::size_t found = 0;
    for (auto _ : state) {
        const tempo::assignment_list<interval_algebra> all =
            tempo::rank_all_assignments<tempo::propagation::backward_checking>(task, scorer);
        found = all.size();
        benchmark::DoNotOptimize(all[0].score());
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
    const relation_set sequential{relation::before, relation::meets, relation::met_by,
                                  relation::after};
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            if (i % 2 == j % 2) {
                task.restrict(i, j, sequential);
            }
        }
    }
    return task;
}

/// Degrees like a relation assessment gives them: the relation of a random bimanual
/// scenario (each hand's actions in sequence, the hands interleaved) scores high, and each
/// other relation is confused with it, at a low degree, with probability `confusion`.
degrees assessment_like_degrees(std::size_t n, double confusion, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<tempo::interval> spans(n);
    double clock[2] = {0.0, 0.0};
    for (std::size_t action = 0; action < n; ++action) {
        double& now = clock[action % 2];
        now += unit(random) < 0.5 ? 0.0 : std::round(unit(random) * 4.0);
        const double length = 1.0 + std::round(unit(random) * 4.0);
        spans[action] = {now, now + length};
        now += length;
    }
    degrees table(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const relation truth = tempo::allen::relation_of(spans[i], spans[j], 1e-9);
            table.set(i, j, truth, 0.5 + 0.5 * unit(random));
            for (const relation r : tempo::allen::all_relations) {
                if (r != truth && unit(random) < confusion) {
                    table.set(i, j, r, 0.5 * unit(random));
                }
            }
        }
    }
    return table;
}

/// Best 10 by branch and bound. Arguments: actions, bimanual restrictions (0/1), degrees:
/// 0 uniform random on every relation (the hard case), else like an assessment with that
/// percentage of confusions. Stops after 10 s; "complete" says whether the search finished.
void best_ten(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const problem task = state.range(1) != 0 ? bimanual(n) : problem(n);
    const double confusion = static_cast<double>(state.range(2)) / 100.0;
    const degrees table =
        confusion > 0.0 ? assessment_like_degrees(n, confusion, 5 + n) : random_degrees(n, 5 + n);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    tempo::search_options options;
    options.time_limit = std::chrono::duration<double>(10.0);
    std::size_t nodes = 0;
    bool complete = false;
    for (auto _ : state) {
        const auto best = tempo::best_assignments(task, scorer, 10, options);
        nodes = best.report.nodes;
        complete = best.report.complete();
        benchmark::DoNotOptimize(best.assignments.data());
    }
    state.counters["nodes"] = static_cast<double>(nodes);
    state.counters["complete"] = complete ? 1.0 : 0.0;
}
BENCHMARK(best_ten)
    ->ArgNames({"actions", "bimanual", "confusion"})
    ->ArgsProduct({{8, 10, 12, 16}, {0, 1}, {0, 5, 20}})
    ->Unit(benchmark::kMillisecond);

/// The first 10 of the lazy ranked enumeration (exact, best first: batches of best k by
/// branch and bound with the triangle bound), bimanual restrictions, degrees like an
/// assessment with 5 % confusions.
void ranked_first_ten(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const problem task = bimanual(n);
    const degrees table = assessment_like_degrees(n, 0.05, 5 + n);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    for (auto _ : state) {
        tempo::ranked_assignments<interval_algebra, tempo::paper_scorer<interval_algebra>> ranked(
            task, scorer);
        for (int taken = 0; taken < 10 && ranked.next(); ++taken) {
        }
        benchmark::DoNotOptimize(ranked.report().nodes);
    }
}
BENCHMARK(ranked_first_ten)->Arg(8)->Arg(10)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond);

} // namespace
