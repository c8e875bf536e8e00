// Tests of the whole pipeline on the built-in synthetic task: the plan realises its assignment
// exactly, no hand overlaps itself, subtasks follow each other with the gap, the plan reads
// back from JSON, and bad options are named.
#include <doctest/doctest.h>

#include <cstddef>
#include <string>

#include "tempo/allen/relation_of.hpp"
#include "tempo/io/plan_json.hpp"
#include "tempo/plan/pipeline.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/generator.hpp"

#include "support.hpp"

namespace {

const tempo::task_demonstrations& cereal_demonstrations() {
    static const tempo::task_demonstrations demonstrations =
        tempo::generate_demonstrations(tempo::cereal_task(), 40, 7);
    return demonstrations;
}

} // namespace

TEST_CASE("pipeline: the plan of the built-in task realises its assignment and keeps the hands apart") {
    const tempo::pipeline_options options;
    const tempo::pipeline_result result = tempo::run_pipeline(cereal_demonstrations(), options);
    const tempo::plan& planned = result.result;
    REQUIRE(planned.actions.size() == result.model.actions());
    REQUIRE(result.subtasks.size() == result.model.subtasks.subtasks.size());
    CHECK(result.subtasks.size() >= 2);
    const double tolerance = options.parametrization.margin / 2.0;
    for (std::size_t a = 0; a < planned.actions.size(); ++a) {
        CHECK(planned.actions[a].action == a);
        CHECK(planned.actions[a].time.length() >= options.parametrization.min_length - 1e-9);
        for (std::size_t b = a + 1; b < planned.actions.size(); ++b) {
            CAPTURE(planned.actions[a].label);
            CAPTURE(planned.actions[b].label);
            CHECK(tempo::allen::relation_of(planned.actions[a].time, planned.actions[b].time, tolerance) ==
                  planned.relations(a, b).front());
        }
    }
    for (const tempo::hand h : tempo::both_hands) {
        const auto sequence = planned.sequence(h);
        for (std::size_t at = 1; at < sequence.size(); ++at) {
            CHECK(planned.actions[sequence[at - 1]].time.end <= planned.actions[sequence[at]].time.start + 1e-9);
        }
    }
    // Subtask s + 1 starts subtask_gap after the end of subtask s.
    for (std::size_t s = 0; s + 1 < result.subtasks.size(); ++s) {
        double end = 0.0;
        double next_start = 1e300;
        for (const tempo::planned_action& step : planned.actions) {
            if (step.subtask == s) {
                end = std::max(end, step.time.end);
            } else if (step.subtask == s + 1) {
                next_start = std::min(next_start, step.time.start);
            }
        }
        CHECK(next_start - end == doctest::Approx(options.subtask_gap).epsilon(1e-9));
    }
    CHECK(planned.start() == 0.0);
    const tempo::plan again = tempo::parse_plan(tempo::dump_plan(planned, result.model.name), "plan.json");
    CHECK(again.intervals() == planned.intervals());
}

TEST_CASE("pipeline: every ranked assignment of a subtask can be planned, and the choice is honoured") {
    tempo::pipeline_options options;
    options.assignments = 3;
    options.choice = {1};
    const tempo::pipeline_result result = tempo::run_pipeline(cereal_demonstrations(), options);
    REQUIRE(result.ranked.front().assignments.size() >= 2);
    CHECK(result.subtasks.front().relations == result.ranked.front().assignments[1].network);
    CHECK(result.result.scores.front() == result.ranked.front().assignments[1].score);
    CHECK(result.ranked.front().assignments[0].score >= result.ranked.front().assignments[1].score);
}

TEST_CASE("pipeline: bad options are named") {
    tempo::pipeline_options options;
    options.min_degree = 2.0;
    CHECK(tempo::testing::input_error_message([&] { (void)tempo::run_pipeline(cereal_demonstrations(), options); }) ==
          "pipeline_options.min_degree = 2 is not in [0, 1]");
    options = {};
    options.subtask_gap = 0.0;
    CHECK(tempo::testing::input_error_message([&] { (void)tempo::run_pipeline(cereal_demonstrations(), options); })
              .find("pipeline_options.subtask_gap = 0 is invalid") == 0);
    options = {};
    options.choice = {99};
    CHECK(tempo::testing::input_error_message([&] { (void)tempo::run_pipeline(cereal_demonstrations(), options); })
              .find("pipeline_options.choice[0] = 99") == 0);
}
