// Benchmarks of correspondence and task modes: finding the modes of KIT task 5 and learning the
// largest one with the aligned identity (the budget: 200 ms on one core), and aligning
// 100 to 500 demonstrations of 40 actions (budget: 2 s for 500), whose cost the pairwise
// distances that order the alignment make quadratic in the demonstrations.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "tempo/io/bimacs.hpp"
#include "tempo/task/correspondence.hpp"
#include "tempo/task/modes.hpp"
#include "tempo/task/task_model.hpp"

namespace {

void modes_and_learning_kit_task(benchmark::State& state) {
    const std::filesystem::path segments =
        std::filesystem::path(TEMPO_BIMACS_DIR) / "kit_bimacs_marusta" / "segments.csv";
    if (!std::filesystem::exists(segments)) {
        state.SkipWithError(
            ("the KIT Bimanual Actions data is not at " + segments.string()).c_str());
        return;
    }
    const tempo::task_demonstrations task =
        tempo::load_bimacs_segments(segments, static_cast<int>(state.range(0)));
    for (auto _ : state) {
        const tempo::task_modes found = tempo::find_modes(task);
        const tempo::task_model<tempo::aligned_identity> model =
            tempo::learn_task_model<tempo::aligned_identity>(found.demonstrations_of(0));
        benchmark::DoNotOptimize(model.statistics.degrees());
    }
}
BENCHMARK(modes_and_learning_kit_task)->ArgName("task")->Arg(5)->Unit(benchmark::kMillisecond);

/// `count` demonstrations of 20 actions per hand drawn from 12 kinds, each a variation of one
/// sequence: every action skipped or replaced with probability 0.1.
tempo::task_demonstrations varied_demonstrations(std::size_t count) {
    std::mt19937_64 random(31);
    std::uniform_int_distribution<int> kind(0, 11);
    std::uniform_int_distribution<int> tenth(0, 9);
    std::vector<int> base(20);
    for (int& step : base) {
        step = kind(random);
    }
    tempo::task_demonstrations task{"varied", {}};
    for (std::size_t d = 0; d < count; ++d) {
        tempo::demonstration demo{"demo_" + std::to_string(d), {}, {}};
        for (const tempo::hand h : tempo::both_hands) {
            double time = 0.0;
            for (const int step : base) {
                const int roll = tenth(random);
                if (roll == 0) {
                    continue;
                }
                const int performed = roll == 1 ? kind(random) : step;
                demo.of(h).push_back(
                    {{"verb_" + std::to_string(performed), h == tempo::hand::left ? "cup" : "bowl"},
                     {time, time + 1.0}});
                time += 2.0;
            }
        }
        task.demonstrations.push_back(std::move(demo));
    }
    return task;
}

void align_demonstrations(benchmark::State& state) {
    const tempo::task_demonstrations task =
        varied_demonstrations(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        benchmark::DoNotOptimize(tempo::align_actions(task, true));
    }
    state.SetComplexityN(state.range(0));
}
BENCHMARK(align_demonstrations)
    ->ArgName("demonstrations")
    ->Arg(100)
    ->Arg(250)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNSquared);

void find_modes_of_demonstrations(benchmark::State& state) {
    const tempo::task_demonstrations task =
        varied_demonstrations(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        benchmark::DoNotOptimize(tempo::find_modes(task));
    }
}
BENCHMARK(find_modes_of_demonstrations)
    ->ArgName("demonstrations")
    ->Arg(100)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond);

} // namespace
