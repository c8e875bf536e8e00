// Benchmarks of loading the KIT Bimanual Actions data (when it is present): one task's 60 takes
// from the official per-take ground truth (a JSON file per take) and from segments.csv (one file
// for all tasks, so it is read whole and filtered).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <filesystem>
#include <string>

#include "tempo/io/bimacs.hpp"

namespace {

const std::filesystem::path kit_dir =
    std::filesystem::path(TEMPO_BIMACS_DIR) / "kit_bimacs_marusta";

template <class Loader>
void load_kit_task(benchmark::State& state, const std::filesystem::path& source, Loader load) {
    if (!std::filesystem::exists(source)) {
        state.SkipWithError(("the KIT Bimanual Actions data is not at " + source.string()).c_str());
        return;
    }
    std::size_t takes = 0;
    for (auto _ : state) {
        const tempo::task_demonstrations task = load(source, static_cast<int>(state.range(0)));
        takes = task.demonstrations.size();
        benchmark::DoNotOptimize(task.demonstrations.data());
    }
    state.counters["takes"] = static_cast<double>(takes);
}

void load_kit_ground_truth(benchmark::State& state) {
    load_kit_task(state, kit_dir / "reconstructed_ground_truth",
                  [](const std::filesystem::path& path, int task) {
                      return tempo::load_bimacs_ground_truth(path, task);
                  });
}
BENCHMARK(load_kit_ground_truth)->ArgName("task")->Arg(5)->Unit(benchmark::kMillisecond);

void load_kit_segments(benchmark::State& state) {
    load_kit_task(state, kit_dir / "segments.csv", [](const std::filesystem::path& path, int task) {
        return tempo::load_bimacs_segments(path, task);
    });
}
BENCHMARK(load_kit_segments)->ArgName("task")->Arg(5)->Unit(benchmark::kMillisecond);

} // namespace
