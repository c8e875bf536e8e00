// Benchmarks of learning a task model from demonstrations: the KIT Bimanual Actions tasks 5
// and 6 (60 demonstrations each, when the data is present) and random synthetic tasks of 10,
// 20 and 40 actions, to show that the cost grows with pairs × demonstrations.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <filesystem>
#include <string>

#include "tempo/io/bimacs.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/synth/random_task.hpp"
#include "tempo/task/task_model.hpp"

namespace {

void report(benchmark::State& state, const tempo::task_model<>& model, std::size_t demonstrations) {
    const auto pairs = static_cast<double>(model.statistics.pairs.observed().size());
    state.counters["actions"] = static_cast<double>(model.actions());
    state.counters["pairs"] = pairs;
    state.counters["subtasks"] = static_cast<double>(model.subtasks.subtasks.size());
    // Time per (pair, demonstration): flat when learning is linear in both.
    state.counters["per_pair_demonstration"] = benchmark::Counter(
        pairs * static_cast<double>(demonstrations) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void learn_kit_task(benchmark::State& state) {
    const std::filesystem::path root = std::filesystem::path(TEMPO_BIMACS_DIR) /
                                       "kit_bimacs_marusta" / "reconstructed_ground_truth";
    if (!std::filesystem::is_directory(root)) {
        state.SkipWithError(("the KIT Bimanual Actions data is not at " + root.string()).c_str());
        return;
    }
    const tempo::task_demonstrations task =
        tempo::load_bimacs_ground_truth(root, static_cast<int>(state.range(0)));
    tempo::task_model<> model;
    for (auto _ : state) {
        model = tempo::learn_task_model(task);
        benchmark::DoNotOptimize(model.statistics.degrees());
    }
    report(state, model, task.demonstrations.size());
}
BENCHMARK(learn_kit_task)->ArgName("task")->Arg(5)->Arg(6)->Unit(benchmark::kMillisecond);

void learn_synthetic_task(benchmark::State& state) {
    tempo::random_task_options options;
    options.actions = static_cast<std::size_t>(state.range(0));
    const std::size_t demonstrations = 60;
    const tempo::task_demonstrations task = tempo::generate_demonstrations(
        tempo::random_bimanual_task(options, 17), demonstrations, 23);
    tempo::task_model<> model;
    for (auto _ : state) {
        model = tempo::learn_task_model(task);
        benchmark::DoNotOptimize(model.statistics.degrees());
    }
    report(state, model, demonstrations);
}
// 30 actions: KIT task 5's size.
BENCHMARK(learn_synthetic_task)
    ->ArgName("actions")
    ->Arg(10)
    ->Arg(20)
    ->Arg(30)
    ->Arg(40)
    ->Unit(benchmark::kMillisecond);

} // namespace
