// Benchmarks of the timing models: BIC selection of a 3-D mixture over K = 1..4 (default
// options) on 60 samples, the size of one KIT Bimanual Actions task (6 subjects x 10 takes),
// and on 1,000 and 100,000 samples, for two-mode pair timings and for one-mode timings (where
// every K > 1 overfits); one EM fit of a fixed K; and a single log_density evaluation of a
// K = 3, D = 3 mixture (the inner operation of the most-likely-timing search).
// scripts/bench-peers-gmm.py times scikit-learn on the same kind of data.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "tempo/stats/em.hpp"
#include "tempo/stats/gaussian.hpp"
#include "tempo/stats/gaussian_mixture.hpp"

namespace {

using mixture3 = tempo::gaussian_mixture<3>;
using samples3 = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// Two modes of a pair's timing (λa, λb, ω) in seconds: b mostly well after a, sometimes
/// started while a is still running. Lengths and offset are correlated, as in real pairs.
mixture3 pair_timing_model() {
    Eigen::Matrix3d early;
    early << 0.04, 0.01, 0.02, 0.01, 0.03, 0.00, 0.02, 0.00, 0.09;
    Eigen::Matrix3d late;
    late << 0.02, 0.00, 0.01, 0.00, 0.05, 0.02, 0.01, 0.02, 0.16;
    return mixture3({0.65, 0.35}, {tempo::gaussian<3>(Eigen::Vector3d(1.1, 0.8, 1.6), early),
                                   tempo::gaussian<3>(Eigen::Vector3d(0.9, 1.0, -0.3), late)});
}

samples3 pair_timings(std::size_t count, std::uint64_t seed) {
    std::mt19937_64 generator(seed);
    return pair_timing_model().sample(generator, count);
}

/// One consistent timing: the hard case for the selection, as every K > 1 overfits and EM
/// crawls along the flat directions of the overlapping components.
samples3 unimodal_timings(std::size_t count, std::uint64_t seed) {
    Eigen::Matrix3d spread;
    spread << 0.04, 0.01, 0.02, 0.01, 0.03, 0.00, 0.02, 0.00, 0.09;
    const mixture3 model({1.0}, {tempo::gaussian<3>(Eigen::Vector3d(1.1, 0.8, 1.6), spread)});
    std::mt19937_64 generator(seed);
    return model.sample(generator, count);
}

/// The time of one selection varies several-fold between datasets of 60 (EM's iteration
/// count does), so the small benchmarks cycle through 16 datasets and report the mean.
constexpr std::size_t dataset_count = 16;

template <class Generate>
void select_over_datasets(benchmark::State& state, Generate generate) {
    std::vector<samples3> datasets;
    const std::size_t cycle = state.range(0) <= 1000 ? dataset_count : 1;
    for (std::size_t seed = 0; seed < cycle; ++seed) {
        datasets.push_back(generate(std::size_t(state.range(0)), 100 + seed));
    }
    const tempo::model_selection_options options;
    std::size_t at = 0;
    for (auto _ : state) {
        tempo::model_selection_result<3> selected =
            tempo::select_gaussian_mixture(datasets[at], options);
        benchmark::DoNotOptimize(selected.best.log_likelihood);
        at = (at + 1) % datasets.size();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void select_k1_to_k4(benchmark::State& state) { select_over_datasets(state, pair_timings); }
BENCHMARK(select_k1_to_k4)->Arg(60)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);

void select_k1_to_k4_unimodal(benchmark::State& state) {
    select_over_datasets(state, unimodal_timings);
}
BENCHMARK(select_k1_to_k4_unimodal)->Arg(60)->Arg(1000)->Unit(benchmark::kMicrosecond);

void fit_k2(benchmark::State& state) {
    const samples3 samples = pair_timings(std::size_t(state.range(0)), 7);
    tempo::em_options options;
    options.components = 2;
    for (auto _ : state) {
        tempo::em_result<3> fitted = tempo::fit_gaussian_mixture(samples, options);
        benchmark::DoNotOptimize(fitted.log_likelihood);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(fit_k2)->Arg(60)->Arg(1000)->Unit(benchmark::kMicrosecond);

void log_density_k3_d3(benchmark::State& state) {
    Eigen::Matrix3d spread;
    spread << 0.05, 0.01, 0.02, 0.01, 0.04, 0.01, 0.02, 0.01, 0.10;
    const mixture3 mixture({0.5, 0.3, 0.2},
                           {tempo::gaussian<3>(Eigen::Vector3d(1.0, 0.8, 1.5), spread),
                            tempo::gaussian<3>(Eigen::Vector3d(0.9, 1.1, -0.4), 2.0 * spread),
                            tempo::gaussian<3>(Eigen::Vector3d(0.5, 0.5, 0.0), 0.5 * spread)});
    const samples3 points = pair_timings(1024, 11);
    Eigen::Index at = 0;
    for (auto _ : state) {
        const double value = mixture.log_density(points.col(at));
        benchmark::DoNotOptimize(value);
        at = (at + 1) & 1023;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(log_density_k3_d3);

} // namespace
