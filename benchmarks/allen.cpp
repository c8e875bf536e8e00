// Benchmarks of the interval algebra's hot operations: set composition (the search's inner
// loop) and path consistency on random scenario-derived networks.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/relation_of.hpp"

namespace {

using tempo::allen::relation_set;

std::vector<relation_set> random_sets(std::size_t count, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::uniform_int_distribution<unsigned> bits(0, relation_set::all_bits);
    std::vector<relation_set> sets;
    sets.reserve(count);
    for (std::size_t at = 0; at < count; ++at) {
        sets.push_back(relation_set::from_bits(static_cast<relation_set::bits_type>(bits(random))));
    }
    return sets;
}

void compose_random_sets(benchmark::State& state) {
    const std::vector<relation_set> sets = random_sets(4096, 1);
    std::size_t at = 0;
    for (auto _ : state) {
        const relation_set composed = tempo::allen::compose(sets[at], sets[(at + 1) & 4095]);
        benchmark::DoNotOptimize(composed);
        at = (at + 1) & 4095;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(compose_random_sets);

void compose_relation_with_set(benchmark::State& state) {
    const std::vector<relation_set> sets = random_sets(4096, 2);
    std::size_t at = 0;
    for (auto _ : state) {
        const auto basic = static_cast<tempo::allen::relation>(at % 13);
        const relation_set composed = tempo::allen::compose(basic, sets[at]);
        benchmark::DoNotOptimize(composed);
        at = (at + 1) & 4095;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(compose_relation_with_set);

/// Random intervals give a consistent scenario; each pair is then widened by random relations
/// (about half of the 13), so path consistency has work to do but the network stays consistent.
tempo::constraint_network<tempo::interval_algebra> widened_scenario(std::size_t size,
                                                                    std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> position(0.0, 100.0);
    std::uniform_int_distribution<unsigned> bits(0, relation_set::all_bits);
    std::vector<tempo::interval> intervals;
    for (std::size_t at = 0; at < size; ++at) {
        const double start = position(random);
        intervals.push_back({start, start + 1.0 + position(random) / 5.0});
    }
    tempo::constraint_network<tempo::interval_algebra> network(size);
    for (std::size_t i = 0; i < size; ++i) {
        for (std::size_t j = i + 1; j < size; ++j) {
            relation_set widened =
                relation_set::from_bits(static_cast<relation_set::bits_type>(bits(random)));
            widened.insert(tempo::allen::relation_of(intervals[i], intervals[j]));
            network.set(i, j, widened);
        }
    }
    return network;
}

void path_consistency(benchmark::State& state) {
    const auto size = static_cast<std::size_t>(state.range(0));
    const auto original = widened_scenario(size, 3);
    std::size_t compositions = 0;
    for (auto _ : state) {
        state.PauseTiming();
        auto network = original;
        state.ResumeTiming();
        const tempo::path_consistency_result result = tempo::enforce_path_consistency(network);
        benchmark::DoNotOptimize(result);
        compositions += result.compositions;
    }
    state.counters["compositions"] =
        benchmark::Counter(static_cast<double>(compositions), benchmark::Counter::kAvgIterations);
}
BENCHMARK(path_consistency)->Arg(10)->Arg(40)->Arg(100)->Unit(benchmark::kMicrosecond);

} // namespace
