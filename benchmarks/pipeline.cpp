// Benchmarks of the whole pipeline (demonstrations → task model → ranked assignments →
// parametrized plan) with the default pipeline_options, and of the per-subtask learning curve.
// pipeline_kit times run_pipeline on the KIT Bimanual Actions tasks 5 and 6 already in memory;
// pipeline_kit_from_file adds loading segments.csv, which is what the CLI pays.
// pipeline_synthetic runs it on random tasks of 10, 20 and 40 actions, 60 demonstrations each.
// Each subtask's search stops after 0.5 s of wall time, so a subtask whose search is cut short
// (counter incomplete_searches) measures the budget, not the search. learning_curve_kit runs
// subtask_learning_curve (50 repetitions, all cores) for every subtask, timed in real time as
// it is multi-threaded (its CPU column is the whole process's). Counters: actions, subtasks,
// demonstrations or pairs; for the learning curve also repetitions, plan_better_from_3 (mean
// over subtasks of the share of points with k ≥ 3 where the plan is closer than the most
// characteristic demonstration) and mean_ratio (mean over subtasks of plan / baseline mean
// distance). The QP alone is parametrization_qp_solve in plan.cpp.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>

#include "tempo/eval/learning_curve.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/pipeline/experiments.hpp"
#include "tempo/pipeline/pipeline.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/synth/random_task.hpp"

namespace {

const std::filesystem::path segments_csv =
    std::filesystem::path(TEMPO_BIMACS_DIR) / "kit_bimacs_marusta" / "segments.csv";

/// The task's demonstrations, or nothing after skipping the benchmark with the reason.
std::optional<tempo::task_demonstrations> load_kit_task(benchmark::State& state) {
    if (!std::filesystem::is_regular_file(segments_csv)) {
        state.SkipWithError(
            ("the KIT Bimanual Actions data is not at " + segments_csv.string()).c_str());
        return std::nullopt;
    }
    try {
        return tempo::load_bimacs_segments(segments_csv, static_cast<int>(state.range(0)));
    } catch (const std::exception& failure) {
        state.SkipWithError(failure.what());
        return std::nullopt;
    }
}

/// The pipeline's result, or nothing after skipping the benchmark: a plan without subtasks is
/// a failure too, since it would time nothing.
std::optional<tempo::pipeline_result<>> plan_or_skip(
    benchmark::State& state, const tempo::task_demonstrations& demonstrations) {
    try {
        tempo::pipeline_result<> result =
            tempo::run_pipeline(demonstrations, tempo::pipeline_options{});
        if (result.subtasks.empty()) {
            state.SkipWithError(
                ("run_pipeline planned no subtask for " + demonstrations.name).c_str());
            return std::nullopt;
        }
        return result;
    } catch (const std::exception& failure) {
        state.SkipWithError(failure.what());
        return std::nullopt;
    }
}

/// size_counter names what the task size is counted in: demonstrations or pairs.
void report(benchmark::State& state, const tempo::pipeline_result<>& result,
            const std::string& size_counter, std::size_t value) {
    state.counters[size_counter] = static_cast<double>(value);
    state.counters["actions"] = static_cast<double>(result.model.actions());
    state.counters["subtasks"] = static_cast<double>(result.subtasks.size());
    double incomplete = 0;
    for (const tempo::ranked_subtask& ranked : result.ranked) {
        incomplete += ranked.report.complete() ? 0.0 : 1.0;
    }
    state.counters["incomplete_searches"] = incomplete;
}

void pipeline_kit(benchmark::State& state) {
    const std::optional<tempo::task_demonstrations> demonstrations = load_kit_task(state);
    if (!demonstrations) {
        return;
    }
    std::optional<tempo::pipeline_result<>> result;
    for (auto _ : state) {
        result = plan_or_skip(state, *demonstrations);
        if (!result) {
            break;
        }
        benchmark::DoNotOptimize(result->plan.actions.data());
    }
    if (result) {
        report(state, *result, "demonstrations", demonstrations->demonstrations.size());
    }
}
BENCHMARK(pipeline_kit)->Arg(5)->Arg(6)->Iterations(5)->Unit(benchmark::kMillisecond);

void pipeline_kit_from_file(benchmark::State& state) {
    std::optional<tempo::task_demonstrations> demonstrations;
    std::optional<tempo::pipeline_result<>> result;
    for (auto _ : state) {
        demonstrations = load_kit_task(state);
        result = demonstrations ? plan_or_skip(state, *demonstrations) : std::nullopt;
        if (!result) {
            break;
        }
        benchmark::DoNotOptimize(result->plan.actions.data());
    }
    if (result) {
        report(state, *result, "demonstrations", demonstrations->demonstrations.size());
    }
}
BENCHMARK(pipeline_kit_from_file)->Arg(5)->Arg(6)->Iterations(5)->Unit(benchmark::kMillisecond);

void pipeline_synthetic(benchmark::State& state) {
    tempo::random_task_options options;
    options.actions = static_cast<std::size_t>(state.range(0));
    const tempo::task_demonstrations demonstrations =
        tempo::generate_demonstrations(tempo::random_bimanual_task(options, 17), 60, 23);
    std::optional<tempo::pipeline_result<>> result;
    for (auto _ : state) {
        result = plan_or_skip(state, demonstrations);
        if (!result) {
            break;
        }
        benchmark::DoNotOptimize(result->plan.actions.data());
    }
    if (result) {
        report(state, *result, "pairs", result->model.statistics.pairs.observed().size());
    }
}
BENCHMARK(pipeline_synthetic)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

void learning_curve_kit(benchmark::State& state) {
    const std::optional<tempo::task_demonstrations> demonstrations = load_kit_task(state);
    const std::optional<tempo::pipeline_result<>> result =
        demonstrations ? plan_or_skip(state, *demonstrations) : std::nullopt;
    if (!result) {
        return;
    }
    tempo::learning_curve_options curve;
    curve.repetitions = 50;
    curve.seed = 1;
    curve.threads = 0;
    double better_share = 0.0;
    double ratio = 0.0;
    for (auto _ : state) {
        better_share = 0.0;
        ratio = 0.0;
        try {
            for (std::size_t s = 0; s < result->subtasks.size(); ++s) {
                const tempo::learning_curve_result learned =
                    tempo::subtask_learning_curve(*result, s, curve, tempo::pipeline_options{});
                better_share += learned.summary.plan_better_share_from_3;
                ratio += learned.summary.mean_ratio;
            }
        } catch (const std::exception& failure) {
            state.SkipWithError(failure.what());
            return;
        }
    }
    const double subtasks = static_cast<double>(result->subtasks.size());
    report(state, *result, "demonstrations", demonstrations->demonstrations.size());
    state.counters["repetitions"] = static_cast<double>(curve.repetitions);
    state.counters["plan_better_from_3"] = better_share / subtasks;
    state.counters["mean_ratio"] = ratio / subtasks;
}
BENCHMARK(learning_curve_kit)
    ->Arg(5)
    ->Arg(6)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

} // namespace
