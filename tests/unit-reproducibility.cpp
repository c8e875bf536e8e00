// The same input, options and seed give the byte-identical plan whatever the order of the
// demonstrations, however slow the search runs, and whatever the thread count: budgets that
// decide results count decisions, the clock is only a safety cap, and everything learned is
// learned in a canonical order.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tempo/eval/learning_curve.hpp"
#include "tempo/io/plan_json.hpp"
#include "tempo/pipeline/experiments.hpp"
#include "tempo/pipeline/pipeline.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/either_hand_task.hpp"
#include "tempo/synth/generator.hpp"

#include "support/errors.hpp"

namespace {

template <class Policies = tempo::pipeline_policies<>>
std::string plan_text(const tempo::task_demonstrations& task,
                      const tempo::pipeline_options& options = {}, const Policies& policies = {}) {
    const auto result = tempo::run_pipeline(task, options, policies);
    return tempo::dump_plan(result.plan, result.model.name);
}

/// `task` with its demonstrations in the order of a shuffle seeded with `seed`.
tempo::task_demonstrations shuffled(tempo::task_demonstrations task, unsigned seed) {
    std::mt19937 engine(seed);
    std::shuffle(task.demonstrations.begin(), task.demonstrations.end(), engine);
    return task;
}

} // namespace

TEST_CASE("reproducibility: the plan does not depend on the order of the demonstrations") {
    // Two built-in tasks, one with two task modes and mirrored takes.
    for (const tempo::task_demonstrations& task :
         {tempo::generate_demonstrations(tempo::cereal_task(), 30, 3),
          tempo::generate_demonstrations(tempo::either_hand_task(), 30, 4)}) {
        CAPTURE(task.name);
        const std::string given = plan_text(task);
        for (unsigned seed = 1; seed <= 3; ++seed) {
            CAPTURE(seed);
            CHECK(plan_text(shuffled(task, seed)) == given);
        }
        tempo::task_demonstrations reversed = task;
        std::reverse(reversed.demonstrations.begin(), reversed.demonstrations.end());
        CHECK(plan_text(reversed) == given);
    }
}

TEST_CASE("reproducibility: the paper's objective learns from a set, not from an order") {
    // The learning curve trains on the first k of a shuffle: the same k demonstrations in
    // another order must give the same plan (the mixture fits would differ).
    const tempo::task_demonstrations task =
        tempo::generate_demonstrations(tempo::cereal_task(), 20, 5);
    const tempo::pipeline_policies<tempo::learning_policies<>, tempo::degree_sum_score,
                                   tempo::pair_models_objective>
        policies;
    const auto result = tempo::run_pipeline(task, {}, policies);
    const tempo::subtask_planner<tempo::per_hand_identity, tempo::pair_models_objective> planner{
        &result, tempo::part_actions(result.model, 0), {}, policies.objective};
    std::vector<std::size_t> training(12);
    std::iota(training.begin(), training.end(), std::size_t{3});
    const tempo::timeline in_order = planner(training);
    std::mt19937 engine(9);
    for (int shuffle = 0; shuffle < 3; ++shuffle) {
        std::shuffle(training.begin(), training.end(), engine);
        CHECK(planner(training) == in_order);
    }
}

TEST_CASE("reproducibility: a slowed search gives the same plan") {
    // A progress callback that sleeps makes every search many times slower, as a loaded
    // machine would; the node budget decides, so nothing changes. Once with the default budget
    // (every search proven) and once with a budget that stops the search early.
    const tempo::task_demonstrations task =
        tempo::generate_demonstrations(tempo::cereal_task(), 30, 6);
    std::size_t needed = 0;
    for (const tempo::ranked_subtask& ranked : tempo::run_pipeline(task).ranked) {
        needed = std::max(needed, ranked.report.nodes);
    }
    REQUIRE(needed > 2);
    for (const std::size_t nodes : {tempo::default_search_nodes, needed - 1}) {
        CAPTURE(nodes);
        tempo::pipeline_options options;
        options.search.node_limit = nodes;
        const auto quick = tempo::run_pipeline(task, options);
        options.search.progress_interval = std::chrono::duration<double>(0.0);
        std::size_t calls = 0;
        options.search.progress = [&calls](const tempo::search_progress&) {
            ++calls;
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        };
        const auto slowed = tempo::run_pipeline(task, options);
        CHECK(calls > 0);
        CHECK(tempo::dump_plan(slowed.plan, slowed.model.name) ==
              tempo::dump_plan(quick.plan, quick.model.name));
        REQUIRE(slowed.ranked.size() == quick.ranked.size());
        for (std::size_t part = 0; part < quick.ranked.size(); ++part) {
            CHECK(slowed.ranked[part].report.nodes == quick.ranked[part].report.nodes);
            CHECK(slowed.ranked[part].report.stop == quick.ranked[part].report.stop);
        }
        if (nodes == tempo::default_search_nodes) {
            for (const tempo::ranked_subtask& ranked : quick.ranked) {
                CHECK(ranked.report.complete());
            }
        } else {
            CHECK(std::any_of(quick.ranked.begin(), quick.ranked.end(),
                              [](const tempo::ranked_subtask& ranked) {
                                  return ranked.report.stop == tempo::search_stop::node_limit;
                              }));
        }
    }
}

TEST_CASE("reproducibility: the wall-clock cap is an error, never a different plan") {
    const tempo::task_demonstrations task =
        tempo::generate_demonstrations(tempo::cereal_task(), 30, 6);
    tempo::pipeline_options options;
    options.search.time_limit = std::chrono::duration<double>(1e-3);
    options.search.progress_interval = std::chrono::duration<double>(0.0);
    options.search.progress = [](const tempo::search_progress&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    };
    const std::string message = tempo::testing::failure_message(
        [&] { static_cast<void>(tempo::run_pipeline(task, options)); });
    CAPTURE(message);
    CHECK(message.find("subtask 0 {") == 0);
    CHECK(message.find(": the search reached its wall-clock safety cap after ") !=
          std::string::npos);
    CHECK(message.find("would depend on the machine's speed and load") != std::string::npos);
}

TEST_CASE("reproducibility: the learning curve does not depend on the thread count") {
    const tempo::task_demonstrations task =
        tempo::generate_demonstrations(tempo::cereal_task(), 12, 8);
    const auto result = tempo::run_pipeline(task);
    tempo::learning_curve_options curve;
    curve.repetitions = 4;
    curve.threads = 1;
    const tempo::learning_curve_result one =
        tempo::learning_curve_of(result, tempo::part_actions(result.model, 0), curve);
    curve.threads = 3;
    const tempo::learning_curve_result three =
        tempo::learning_curve_of(result, tempo::part_actions(result.model, 0), curve);
    REQUIRE(one.rows.size() == three.rows.size());
    for (std::size_t r = 0; r < one.rows.size(); ++r) {
        CAPTURE(r);
        CHECK(one.rows[r].plan_mean_distance == three.rows[r].plan_mean_distance);
        CHECK(one.rows[r].baseline_mean_distance == three.rows[r].baseline_mean_distance);
    }
}

TEST_CASE("reproducibility: the canonical order goes by name, then by what the hands do") {
    const auto step = [](const char* verb, double start, double end) {
        return tempo::timed_action{{verb, "cup"}, {start, end}};
    };
    const tempo::demonstration a{"a", {step("lift", 0.0, 1.0)}, {}};
    const tempo::demonstration b_early{"b", {step("lift", 0.0, 1.0)}, {}};
    const tempo::demonstration b_late{"b", {step("lift", 0.5, 1.0)}, {}};
    const tempo::demonstration b_right{"b", {step("lift", 0.5, 1.0)}, {step("hold", 0.0, 2.0)}};
    CHECK(tempo::canonically_before(a, b_early));
    CHECK(tempo::canonically_before(b_early, b_late));
    CHECK(tempo::canonically_before(b_late, b_right));
    CHECK_FALSE(tempo::canonically_before(b_right, b_late));
    CHECK_FALSE(tempo::canonically_before(b_late, b_late));
    const tempo::task_demonstrations sorted =
        tempo::in_canonical_order({"task", {b_right, b_late, a, b_early}});
    CHECK(sorted.demonstrations == std::vector<tempo::demonstration>{a, b_early, b_late, b_right});
}
