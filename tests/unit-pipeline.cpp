// Tests of the whole pipeline on the built-in synthetic task: the plan realises its assignment
// exactly, no hand overlaps itself, subtasks follow each other with the gap, the plan reads
// back from JSON, and bad options are named.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tempo/eval/distance.hpp"
#include "tempo/eval/learning_curve.hpp"
#include "tempo/eval/realism.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/io/plan_json.hpp"
#include "tempo/pipeline/experiments.hpp"
#include "tempo/pipeline/pipeline.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/either_hand_task.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/synth/random_task.hpp"
#include "tempo/timing/relation_of.hpp"

#include "support/errors.hpp"
#include "support/kit_data.hpp"
#include "support/repetitions.hpp"

namespace tempo_tests::pipeline {

TEST_SUITE_BEGIN("pipeline");

namespace {

const tempo::task_demonstrations& cereal_demonstrations() {
    static const tempo::task_demonstrations demonstrations =
        tempo::generate_demonstrations(tempo::cereal_task(), 40, 7);
    return demonstrations;
}

/// Every pair of the plan holds its assigned relation, every action its minimum length, and
/// no hand overlaps itself.
template <class Identity>
void check_plan_realises(const tempo::pipeline_result<Identity>& result,
                         const tempo::pipeline_options& options) {
    const tempo::plan& planned = result.plan;
    REQUIRE(planned.actions.size() == result.model.actions());
    REQUIRE(result.subtasks.size() == result.model.subtasks.subtasks.size());
    const double tolerance = options.parametrization.margin / 2.0;
    for (std::size_t a = 0; a < planned.actions.size(); ++a) {
        CHECK(planned.actions[a].action == a);
        CHECK(planned.actions[a].time.length() >= options.parametrization.min_length - 1e-9);
        for (std::size_t b = a + 1; b < planned.actions.size(); ++b) {
            CAPTURE(planned.actions[a].label);
            CAPTURE(planned.actions[b].label);
            CHECK(tempo::allen::relation_of(planned.actions[a].time, planned.actions[b].time,
                                            tolerance) == planned.relations(a, b).front());
        }
    }
    for (const tempo::hand h : tempo::both_hands) {
        const auto sequence = planned.sequence(h);
        for (std::size_t at = 1; at < sequence.size(); ++at) {
            CHECK(planned.actions[sequence[at - 1]].time.end <=
                  planned.actions[sequence[at]].time.start + 1e-9);
        }
    }
}

} // namespace

TEST_CASE(
    "pipeline: the plan of the built-in task realises its assignment and keeps the hands apart") {
    const tempo::pipeline_options options;
    const tempo::pipeline_result<> result = tempo::run_pipeline(cereal_demonstrations(), options);
    check_plan_realises(result, options);
    CHECK(result.subtasks.size() >= 2);
    const tempo::plan& planned = result.plan;
    // Part s + 1 starts the demonstrations' median gap after the end of part s (a brute-force
    // median of the gaps, every take performing both), or subtask_gap when asked.
    tempo::pipeline_options fixed = options;
    fixed.gaps_from_demonstrations = false;
    const tempo::plan fixed_plan =
        tempo::assemble_plan(result.model, result.subtasks, planned.scores, fixed);
    const tempo::occurrence_table& occurrences = result.model.statistics.actions.occurrences();
    for (std::size_t s = 0; s + 1 < result.subtasks.size(); ++s) {
        CAPTURE(s);
        const auto gap_in = [&](const tempo::plan& laid_out) {
            double end = 0.0;
            double next_start = 1e300;
            for (const tempo::planned_action& step : laid_out.actions) {
                if (step.subtask == s) {
                    end = std::max(end, step.time.end);
                } else if (step.subtask == s + 1) {
                    next_start = std::min(next_start, step.time.start);
                }
            }
            return next_start - end;
        };
        std::vector<double> gaps;
        for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
            double end = -1e300;
            double next_start = 1e300;
            for (const tempo::planned_action& step : planned.actions) {
                if (const auto& at = occurrences(d, step.action)) {
                    if (step.subtask == s) {
                        end = std::max(end, at->time.end);
                    } else if (step.subtask == s + 1) {
                        next_start = std::min(next_start, at->time.start);
                    }
                }
            }
            gaps.push_back(next_start - end);
        }
        std::sort(gaps.begin(), gaps.end());
        const double median = gaps.size() % 2 == 1
                                  ? gaps[gaps.size() / 2]
                                  : 0.5 * (gaps[gaps.size() / 2 - 1] + gaps[gaps.size() / 2]);
        CHECK(median > 0.1); // the built-in task leaves 0.3 s between the bowl and the banana
        CHECK(gap_in(planned) == doctest::Approx(median).epsilon(1e-9));
        CHECK(gap_in(fixed_plan) == doctest::Approx(options.subtask_gap).epsilon(1e-9));
    }
    CHECK(planned.start() == 0.0);
    const tempo::plan again =
        tempo::parse_plan(tempo::dump_plan(planned, result.model.name), "plan.json");
    CHECK(again.intervals() == planned.intervals());
    CHECK(again.chains == planned.chains);
    // The paper's subtasks: the bowl and the cereals, the milk, the banana; the bowl's hold
    // spans the first two, and no other action spans anything in the plan.
    REQUIRE(planned.chains.has_value());
    CHECK(planned.chains->count == 3);
    for (const tempo::planned_action& step : planned.actions) {
        CAPTURE(step.label);
        const bool hold_bowl = step.what == tempo::action{"hold", "bowl"};
        CHECK(planned.chains->spanning(step.action) == hold_bowl);
        if (hold_bowl) {
            CHECK(planned.chains->spans[step.action] == std::vector<std::size_t>{0, 1});
        }
        const std::size_t expected =
            step.what.object == "milk"
                ? 1
                : (step.what.object == "banana" || step.what.object == "knife" ? 2 : 0);
        CHECK(planned.chains->home[step.action] == expected);
    }
}

TEST_CASE("pipeline: any action identity policy is planned end to end") {
    const tempo::pipeline_options options;
    const tempo::pipeline_result<tempo::either_hand_identity> result = tempo::run_pipeline(
        cereal_demonstrations(), options,
        tempo::pipeline_policies<tempo::learning_policies<tempo::either_hand_identity>>{});
    check_plan_realises(result, options);
    const tempo::task_model<tempo::either_hand_identity> model =
        tempo::learn_task_model(cereal_demonstrations(), options.model,
                                tempo::learning_policies<tempo::either_hand_identity>{});
    CHECK(result.model.actions() == model.actions());
    for (std::size_t a = 0; a < model.actions(); ++a) {
        CHECK(result.plan.actions[a].label == model.statistics.actions[a].label());
    }
}

TEST_CASE(
    "pipeline: every ranked assignment of a subtask can be planned, and the choice is honoured") {
    tempo::pipeline_options options;
    options.assignments = 3;
    options.choice = {1};
    const tempo::pipeline_result<> result = tempo::run_pipeline(cereal_demonstrations(), options);
    REQUIRE(result.ranked.front().assignments.size() >= 2);
    CHECK(result.subtasks.front().relations == result.ranked.front().assignments[1].network);
    CHECK(result.plan.scores.front() == result.ranked.front().assignments[1].score);
    CHECK(result.ranked.front().assignments[0].score >= result.ranked.front().assignments[1].score);
}

TEST_CASE("pipeline: the paper's experiment per subtask plans the part and measures the subtask") {
    const tempo::pipeline_result<> result = tempo::run_pipeline(cereal_demonstrations());
    const tempo::task_model<>& model = result.model;
    REQUIRE(model.chains.subtasks.size() == 3);
    tempo::learning_curve_options curve;
    curve.repetitions = 4;
    curve.demonstrations_step = 6;
    curve.min_demonstrations = 3;
    for (std::size_t s = 0; s < model.chains.subtasks.size(); ++s) {
        CAPTURE(s);
        const tempo::evaluated_actions evaluated = tempo::chain_subtask_actions(model, s);
        CHECK(evaluated.members == model.chains.subtasks[s].actions);
        for (const std::size_t a : evaluated.members) {
            CHECK(model.subtasks.subtask_of[a] == evaluated.part);
        }
        // The planner's timeline holds the subtask's members only, at the times of the part's
        // plan learned from the same demonstrations.
        const tempo::subtask_planner<tempo::per_hand_identity> planner{&result, evaluated, {}};
        std::vector<std::size_t> everyone(cereal_demonstrations().demonstrations.size());
        for (std::size_t d = 0; d < everyone.size(); ++d) {
            everyone[d] = d;
        }
        const tempo::timeline planned = planner(everyone);
        const tempo::subtask_planner<tempo::per_hand_identity> whole_part{
            &result, tempo::part_actions(model, evaluated.part), {}};
        const tempo::timeline part = whole_part(everyone);
        for (std::size_t a = 0; a < model.actions(); ++a) {
            const bool member =
                std::count(evaluated.members.begin(), evaluated.members.end(), a) != 0;
            CHECK(planned[a].has_value() == member);
            if (member) {
                CHECK(*planned[a] == *part[a]);
            }
        }
        const tempo::learning_curve_result measured =
            tempo::learning_curve_of(result, evaluated, curve);
        CHECK(measured.summary.plan_better_from_3 == measured.summary.points_from_3);
    }
    CHECK(tempo::testing::input_error_message([&] {
              static_cast<void>(tempo::chain_subtask_actions(model, 3));
          }) == "chain_subtask_actions: subtask 3 is out of range (the task has 3 subtasks)");
}

TEST_CASE("pipeline: the consensus adds per-subtask targets only where a part holds several") {
    // The banana's part is one subtask: its plan is the same with and without the per-subtask
    // terms; the bowl's part holds two, and the terms move it.
    const tempo::pipeline_result<> with = tempo::run_pipeline(cereal_demonstrations());
    const tempo::pipeline_result<> without = tempo::run_pipeline(
        cereal_demonstrations(), {},
        tempo::pipeline_policies<>{.objective = tempo::consensus_objective{.per_subtask = false}});
    REQUIRE(with.subtasks.size() == 2);
    CHECK(with.subtasks[1].times == without.subtasks[1].times);
    CHECK(with.subtasks[0].times != without.subtasks[0].times);
    // One target per demonstration and subtask it performs some of.
    const tempo::task_model<>& model = with.model;
    const std::vector<std::size_t>& actions = model.subtasks.subtasks[0].actions;
    std::vector<std::size_t> subtask_of;
    for (const std::size_t a : actions) {
        subtask_of.push_back(model.chains.subtask_of[a]);
    }
    const std::vector<std::size_t> learned_from = {0, 1, 2};
    tempo::parametrization_targets targets;
    tempo::add_subtask_demonstration_targets(model.statistics.actions.occurrences(), actions,
                                             subtask_of, learned_from, targets);
    CHECK(targets.demonstrations.size() == 2 * learned_from.size());
    for (const tempo::demonstration_target& shown : targets.demonstrations) {
        std::vector<std::size_t> present;
        for (std::size_t a = 0; a < actions.size(); ++a) {
            if (shown.times[a]) {
                present.push_back(subtask_of[a]);
            }
        }
        REQUIRE_FALSE(present.empty());
        CHECK(std::count(present.begin(), present.end(), present.front()) ==
              static_cast<std::ptrdiff_t>(present.size()));
    }
    tempo::parametrization_targets none;
    tempo::add_subtask_demonstration_targets(model.statistics.actions.occurrences(), actions,
                                             std::vector<std::size_t>(actions.size(), 0),
                                             learned_from, none);
    CHECK(none.demonstrations.empty());
}

TEST_CASE("pipeline: leave-one-subject-out re-learns everything without the subject") {
    // The built-in task's demonstrations as four subjects of ten takes each.
    tempo::task_demonstrations task = cereal_demonstrations();
    for (std::size_t d = 0; d < task.demonstrations.size(); ++d) {
        task.demonstrations[d].name =
            "subject_" + std::to_string(d / 10) + "/take_" + std::to_string(d % 10);
    }
    // Read by labels, every take a model learned from is its row of the occurrence table.
    const tempo::pipeline_result<> all = tempo::run_pipeline(task);
    const tempo::occurrence_table& occurrences = all.model.statistics.actions.occurrences();
    for (std::size_t d = 0; d < occurrences.demonstrations(); ++d) {
        CHECK(tempo::timeline_by_labels(all.model, all.selection.learned_from.demonstrations[d]) ==
              tempo::timeline_of(occurrences, d));
    }
    const tempo::group_out_result out = tempo::relearned_leave_one_subject_out(task);
    REQUIRE(out.rows.size() == 4);
    for (std::size_t s = 0; s < 4; ++s) {
        CAPTURE(s);
        const tempo::group_out_row& row = out.rows[s];
        CHECK(row.group == "subject_" + std::to_string(s));
        CHECK(row.tested == 10);
        CHECK(row.training == 30);
        CHECK(std::isfinite(row.plan_mean_distance));
        CHECK(std::isfinite(row.baseline_mean_distance));
        // Every held-out take performs the same actions as the model it is read against.
        CHECK(row.plan_incomparable == 0);
    }
    // All subjects perform one model: learned without any one of them, the plan is closer to
    // that subject's takes than the most characteristic of the others.
    CHECK(out.summary.plan_closer == 4);
    CHECK(out.summary.compared_groups == 4);

    // Subject 3 recorded with the hands swapped, and a fifth subject who does something else:
    // the swapped takes are read mirrored, the others are of another mode and left out.
    tempo::task_demonstrations messy = task;
    for (std::size_t d = 30; d < 40; ++d) {
        messy.demonstrations[d] = tempo::mirrored(messy.demonstrations[d]);
    }
    for (std::size_t d = 0; d < 10; ++d) {
        tempo::demonstration other = task.demonstrations[d];
        other.name = "subject_4/take_" + std::to_string(d);
        for (const tempo::hand h : tempo::both_hands) {
            for (tempo::timed_action& step : other.of(h)) {
                step.what.verb = "wave";
            }
        }
        messy.demonstrations.push_back(std::move(other));
    }
    const tempo::group_out_result read = tempo::relearned_leave_one_subject_out(messy);
    REQUIRE(read.rows.size() == 5);
    for (std::size_t s = 0; s < 4; ++s) {
        CAPTURE(s);
        CHECK(read.rows[s].mirrored == (s == 3 ? 10 : 0));
        CHECK(read.rows[s].other_mode == 0);
        CHECK(read.rows[s].plan_incomparable == 0);
    }
    CHECK(read.rows[4].other_mode == 10);
    CHECK(std::isnan(read.rows[4].plan_mean_distance));
    CHECK(read.summary.groups == 5);
    CHECK(read.summary.compared_groups == 4);
    CHECK(read.summary.plan_closer == 4);
    CHECK(tempo::testing::input_error_message([&] {
              tempo::task_demonstrations one_subject = task;
              for (tempo::demonstration& demo : one_subject.demonstrations) {
                  demo.name = "subject_1/take";
              }
              static_cast<void>(tempo::relearned_leave_one_subject_out(one_subject));
          }).find("fewer than two subjects") != std::string::npos);
}

TEST_CASE("pipeline: demonstrations it cannot plan from are refused with the reason") {
    // Times in nanoseconds: the plan's 0.1-s minimum length would be 1e8 times too long.
    tempo::task_demonstrations nanoseconds = cereal_demonstrations();
    for (tempo::demonstration& demo : nanoseconds.demonstrations) {
        for (const tempo::hand h : tempo::both_hands) {
            for (tempo::timed_action& step : demo.of(h)) {
                step.time = {step.time.start * 1e-9, step.time.end * 1e-9};
            }
        }
    }
    const std::string scale = tempo::testing::input_error_message(
        [&] { static_cast<void>(tempo::run_pipeline(nanoseconds)); });
    CAPTURE(scale);
    CHECK(scale.find("the median action of the 40 demonstrations learned from lasts ") !=
          std::string::npos);
    CHECK(scale.find("below a tenth of the plan's minimum action length 0.1 s") !=
          std::string::npos);

    // Three takes that share no action, and takes with empty hands: nothing to plan.
    const auto take = [](std::string name, std::string object) {
        return tempo::demonstration{
            std::move(name), {tempo::timed_action{{"lift", std::move(object)}, {0.0, 1.0}}}, {}};
    };
    const tempo::task_demonstrations disjoint{
        "disjoint", {take("a", "cup"), take("b", "bowl"), take("c", "spoon")}};
    const tempo::task_demonstrations empty_hands{
        "empty", {tempo::demonstration{"a", {}, {}}, tempo::demonstration{"b", {}, {}}}};
    for (const tempo::task_demonstrations& task : {disjoint, empty_hands}) {
        CAPTURE(task.name);
        for (const bool by_mode : {true, false}) {
            tempo::pipeline_options options;
            if (!by_mode) {
                options.modes.mode = std::nullopt;
            }
            const std::string message = tempo::testing::input_error_message(
                [&] { static_cast<void>(tempo::run_pipeline(task, options)); });
            CAPTURE(message);
            CHECK(message.find("task \"" + task.name +
                               "\": no action is performed in at least 50 % "
                               "of the ") == 0);
            CHECK(message.find("so there is nothing to plan") != std::string::npos);
        }
    }
}

TEST_CASE("pipeline: a plan a robot could not execute is never returned") {
    const tempo::pipeline_result<> result = tempo::run_pipeline(cereal_demonstrations());
    const tempo::parametrization_options shape;
    CHECK_NOTHROW(tempo::detail::check_plan_executable(result.plan, shape));
    for (const tempo::interval bad :
         {tempo::interval{2.0, 1.0}, tempo::interval{1.0, 1.05},
          tempo::interval{0.0, std::numeric_limits<double>::infinity()},
          tempo::interval{std::numeric_limits<double>::quiet_NaN(), 1.0}}) {
        tempo::plan broken = result.plan;
        broken.actions[1].time = bad;
        const std::string message = tempo::testing::failure_message(
            [&] { tempo::detail::check_plan_executable(broken, shape); });
        CAPTURE(message);
        CHECK(message.find("the plan's action 1 \"" + broken.actions[1].label +
                           "\" is planned at [") == 0);
        CHECK(message.find("which is not at least 0.1 s long between finite ends") !=
              std::string::npos);
    }
}

TEST_CASE("pipeline: bad options are named") {
    tempo::pipeline_options options;
    options.min_degree = 2.0;
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::run_pipeline(cereal_demonstrations(), options);
          }) == "pipeline_options.min_degree = 2 is not in [0, 1]");
    options = {};
    options.subtask_gap = 0.0;
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::run_pipeline(cereal_demonstrations(), options);
          }).find("pipeline_options.subtask_gap = 0 is invalid") == 0);
    options = {};
    options.choice = {99};
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::run_pipeline(cereal_demonstrations(), options);
          }).find("pipeline_options.choice[0] = 99") == 0);
}

TEST_CASE("pipeline: the largest mode is planned by default, another on request, or all") {
    // either_hand_task's two modes give the bottle chain to different hands.
    const tempo::task_demonstrations task =
        tempo::generate_demonstrations(tempo::either_hand_task(), 30, 3);
    const tempo::task_modes found = tempo::find_modes(task);
    REQUIRE(found.modes.size() == 2);
    const auto bottle_hands = [](const tempo::plan& planned) {
        std::vector<tempo::hand> hands;
        for (const tempo::planned_action& step : planned.actions) {
            if (step.what.object == "bottle" &&
                std::find(hands.begin(), hands.end(), step.performer) == hands.end()) {
                hands.push_back(step.performer);
            }
        }
        return hands;
    };
    tempo::pipeline_options options;
    std::vector<std::vector<tempo::hand>> per_mode;
    for (std::size_t m = 0; m < found.modes.size(); ++m) {
        CAPTURE(m);
        if (m > 0) {
            options.modes.mode = m;
        }
        const tempo::pipeline_result<> result = tempo::run_pipeline(task, options);
        check_plan_realises(result, options);
        REQUIRE(result.plan.mode.has_value());
        CHECK(*result.plan.mode == tempo::plan_mode{m, found.modes[m].size(), 30});
        // In canonical order: the plan must not depend on the order of the input.
        const tempo::task_demonstrations members =
            tempo::in_canonical_order(found.demonstrations_of(m));
        REQUIRE(result.selection.learned_from.demonstrations.size() ==
                members.demonstrations.size());
        for (std::size_t d = 0; d < members.demonstrations.size(); ++d) {
            CHECK(result.selection.learned_from.demonstrations[d].name ==
                  members.demonstrations[d].name);
        }
        per_mode.push_back(bottle_hands(result.plan));
        CHECK(per_mode.back().size() == 1);
    }
    CHECK(per_mode[0] != per_mode[1]);
    options.modes.mode = std::nullopt;
    const tempo::pipeline_result<> everything = tempo::run_pipeline(task, options);
    CHECK_FALSE(everything.plan.mode.has_value());
    CHECK_FALSE(everything.selection.modes.has_value());
    CHECK(everything.selection.learned_from.demonstrations.size() == 30);
}

TEST_CASE("pipeline: a mode that does not exist or is too small to learn from is named") {
    const tempo::task_demonstrations task =
        tempo::generate_demonstrations(tempo::either_hand_task(), 30, 3);
    const tempo::task_modes found = tempo::find_modes(task);
    REQUIRE(found.modes.size() == 2);
    tempo::mode_selection selection;
    selection.mode = 2;
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::select_demonstrations(task, selection);
          }) == "mode 2 does not exist: task \"" + task.name + "\" has 2 mode(s), numbered from 0");
    selection.mode = 1;
    selection.min_demonstrations = found.modes[1].size() + 1;
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::select_demonstrations(task, selection);
          }) == "mode 1 of task \"" + task.name + "\" has " +
                    std::to_string(found.modes[1].size()) + " of the 30 demonstrations (" +
                    tempo::format_number(100.0 * found.modes[1].support) +
                    " %), too few to learn from: at least " +
                    std::to_string(selection.min_demonstrations) +
                    " are needed (pipeline_options.modes.min_demonstrations)");
    tempo::pipeline_options options;
    options.modes.min_demonstrations = 0;
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::run_pipeline(task, options);
          }).find("pipeline_options.modes.min_demonstrations = 0 is invalid") == 0);
}

TEST_CASE("pipeline: plan_subtask names timings that do not fit the model") {
    const tempo::pipeline_options options;
    const tempo::pipeline_result<> result = tempo::run_pipeline(cereal_demonstrations(), options);
    const auto& relations = result.subtasks.front().relations;
    tempo::planning_timings timings;
    timings.demonstrations = {0, 40};
    const std::string beyond = tempo::testing::input_error_message(
        [&] { (void)tempo::plan_subtask(result.model, 0, relations, timings, options); });
    CHECK(beyond.find("subtask 0 {") == 0);
    CHECK(beyond.find(
              ": planning_timings names demonstration 40, out of range (40 demonstrations)") !=
          std::string::npos);
    timings.demonstrations = {0, 1};
    const std::string no_models = tempo::testing::input_error_message([&] {
        (void)tempo::plan_subtask(result.model, 0, relations, timings, options,
                                  tempo::pair_models_objective{});
    });
    CHECK(no_models.find(
              ": the pair_models objective needs timing models for all 66 pairs and 12 actions; "
              "planning_timings has 0 and 0 (see fit_timings and timings_of)") !=
          std::string::npos);
    // Consensus needs only the demonstrations.
    const tempo::subtask_plan planned =
        tempo::plan_subtask(result.model, 0, relations, timings, options);
    CHECK(planned.times.size() == relations.size());
}

TEST_CASE("pipeline: a search stopped before its first assignment says which limit to raise") {
    tempo::pipeline_options options;
    options.search.node_limit = 1;
    const std::string message = tempo::testing::failure_message(
        [&] { static_cast<void>(tempo::run_pipeline(cereal_demonstrations(), options)); });
    CAPTURE(message);
    CHECK(message.find("subtask 0 {") == 0);
    CHECK(message.find(": no consistent assignment found (node limit after ") != std::string::npos);
    CHECK(message.find(" nodes); the search stopped before finding one: raise "
                       "pipeline_options.search.node_limit (tempo --node-limit)") !=
          std::string::npos);
}

namespace {

/// `task` with every spread removed: its one demonstration is the model's mean timing.
tempo::synthetic_task without_spread(const tempo::synthetic_task& task) {
    std::vector<tempo::synthetic_action> actions = task.actions();
    for (tempo::synthetic_action& action : actions) {
        action.duration.standard_deviation = 0.0;
    }
    tempo::synthetic_timing timing = task.timing();
    timing.slack.standard_deviation = 0.0;
    timing.start_offset.standard_deviation = 0.0;
    return tempo::synthetic_task(task.name(), std::move(actions), task.modes(), timing);
}

} // namespace

TEST_CASE("pipeline: plans learned from many synthetic demonstrations are close to the model's "
          "mean timing") {
    // One mode; spreads small enough that truncation at the minima changes no mean (durations
    // 10 % of the mean, 7 deviations above the minimum; gaps 0.5 ± 0.1 s above 0.1 s), so the
    // mean timing is the demonstration of the spread-free model.
    tempo::random_task_options shape;
    shape.actions = 8;
    shape.modes = 1;
    const tempo::synthetic_task random = tempo::random_bimanual_task(shape, 3);
    const tempo::synthetic_task task(random.name(), random.actions(), random.modes(),
                                     tempo::synthetic_timing{{0.5, 0.1, 0.1}, {0.5, 0.1, 0.0}});
    const tempo::task_demonstrations mean =
        tempo::generate_demonstrations(without_spread(task), 1, 1);
    const tempo::task_demonstrations demonstrations = tempo::generate_demonstrations(task, 200, 11);
    const auto check_objective = [&]<class Objective>(const Objective& objective) {
        CAPTURE(Objective::name);
        const tempo::pipeline_options options;
        const tempo::pipeline_result<> result = tempo::run_pipeline(
            demonstrations, options,
            tempo::pipeline_policies<tempo::learning_policies<>, tempo::degree_sum_score,
                                     Objective>{{}, {}, objective});
        check_plan_realises(result, options);
        const tempo::task_model<> expected = tempo::learn_task_model(mean);
        REQUIRE(expected.actions() == result.model.actions());
        // Both models number the actions in the task's order (one hand's, then the other's,
        // by first appearance); compare by label to be independent of it.
        tempo::timeline truth(result.model.actions());
        for (std::size_t a = 0; a < expected.actions(); ++a) {
            for (std::size_t b = 0; b < result.model.actions(); ++b) {
                if (result.model.statistics.actions[b].label() ==
                    expected.statistics.actions[a].label()) {
                    truth[b] = expected.statistics.actions.occurrences()(0, a)->time;
                }
            }
        }
        const tempo::timeline_distance off =
            tempo::distance(tempo::timeline_of(result.plan), truth);
        REQUIRE(off.common_actions == result.model.actions());
        // The stated bound: 0.15 s root mean square per endpoint. The mean of 200
        // demonstrations has about 0.02 s of sampling error per endpoint, and the geometric
        // median (consensus) or the mixtures' modes (pair_models) of symmetric spreads
        // estimate the same point.
        MESSAGE("rms per endpoint " << off.rms() << " s");
        CHECK(off.rms() < 0.15);
    };
    check_objective(tempo::consensus_objective{});
    check_objective(tempo::pair_models_objective{});
}

TEST_CASE("pipeline: consensus rounds never increase the mean distance, which ends below every "
          "demonstration's") {
    // Each round minimises a majoriser of Σ_D d(x, D) over the feasible plans (Weiszfeld's
    // scheme as majorise-minimise), so the mean distance to the demonstrations cannot grow
    // from one round to the next. Without duration targets: with them, the sum that never
    // grows has their terms too.
    const std::vector<std::size_t> rounds{0, 1, 2, 5, 20};
    std::vector<std::vector<double>> by_subtask;
    std::vector<std::vector<double>> demonstration_means;
    for (const std::size_t count : rounds) {
        const tempo::pipeline_result<> result = tempo::run_pipeline(
            cereal_demonstrations(), {},
            tempo::pipeline_policies<>{
                .objective = tempo::consensus_objective{
                    .rounds = count, .duration_share = 0.0, .per_subtask = false}});
        by_subtask.resize(result.subtasks.size());
        demonstration_means.resize(result.subtasks.size());
        for (std::size_t s = 0; s < result.subtasks.size(); ++s) {
            const std::vector<tempo::timeline> shown = tempo::subtask_timelines(result.model, s);
            by_subtask[s].push_back(
                tempo::mean_distance(tempo::timeline_of(result.plan), shown).mean);
            if (demonstration_means[s].empty()) {
                for (const tempo::timeline& one : shown) {
                    demonstration_means[s].push_back(tempo::mean_distance(one, shown).mean);
                }
            }
        }
    }
    for (std::size_t s = 0; s < by_subtask.size(); ++s) {
        CAPTURE(s);
        for (std::size_t at = 1; at < rounds.size(); ++at) {
            CAPTURE(rounds[at]);
            CHECK(by_subtask[s][at] <= by_subtask[s][at - 1] * (1.0 + 1e-9));
        }
        CHECK(by_subtask[s].back() < by_subtask[s].front());
        CHECK(by_subtask[s].back() <
              *std::min_element(demonstration_means[s].begin(), demonstration_means[s].end()));
    }
}

namespace {

/// On KIT task `task` (from segments.csv or the reconstructed ground truth): the plan realises
/// its assignment, and per subtask the learning curve's plans are closer than the most
/// characteristic demonstration at 90 % of the points from k = 3 on, and on average.
void check_kit_task_plans(int task, bool from_segments) {
    const std::optional<std::filesystem::path> kit = tempo::testing::kit_data();
    if (!kit) {
        return;
    }
    const std::filesystem::path segments = *kit / "segments.csv";
    // Ten repetitions: the share is of means over repetitions, which two would leave noisy.
    const std::size_t repetitions = 10;
    // The result is what is tested, not the speed: sanitizers slow the search down tenfold, a
    // busy machine (CI builds the sanitizer stage beside this one) as much, and half a second
    // would not always reach the first assignment of 32 actions. These searches end proven
    // long before a minute, so the limit changes no result.
    tempo::pipeline_options options;
    options.search.time_limit = std::chrono::duration<double>(60.0);
    const tempo::task_demonstrations demonstrations =
        from_segments ? tempo::load_bimacs_segments(segments, task)
                      : tempo::load_bimacs_ground_truth(
                            segments.parent_path() / "reconstructed_ground_truth", task);
    const tempo::pipeline_result<> result = tempo::run_pipeline(demonstrations, options);
    check_plan_realises(result, options);
    for (std::size_t s = 0; s < result.subtasks.size(); ++s) {
        CAPTURE(s);
        tempo::learning_curve_options curve;
        curve.repetitions = repetitions;
        curve.seed = 1;
        curve.demonstrations_step = tempo::testing::learning_curve_step;
        const tempo::learning_curve_result learned =
            tempo::subtask_learning_curve(result, s, curve, options);
        MESSAGE("task " << task << (from_segments ? " (segments.csv)" : " (ground truth)")
                        << ", subtask " << s << ": plan closer for "
                        << learned.summary.plan_better_from_3 << " of "
                        << learned.summary.points_from_3 << " k >= 3, mean ratio "
                        << learned.summary.mean_ratio);
        CHECK(learned.summary.plan_better_share_from_3 >= 0.9);
        CHECK(learned.summary.mean_ratio < 1.0);
    }
}

} // namespace

TEST_CASE("pipeline: the KIT plans keep the durations, lengths and relations people show") {
    // Tasks 1-6 from segments.csv, each planned from its largest mode with the aligned identity
    // (the command line's defaults): every search proven, at least 95 % of the planned durations
    // inside their demonstrated p10-p90 (101 of 111 without the consensus objective's duration
    // terms), every plan's length inside the demonstrations', and no action at the minimum length
    // unless its demonstrations are that short.
    const std::optional<std::filesystem::path> kit = tempo::testing::kit_data();
    if (!kit) {
        return;
    }
    tempo::pipeline_options options;
    options.search.time_limit = std::chrono::duration<double>(60.0);
    using aligned = tempo::learning_policies<tempo::aligned_identity>;
    std::size_t inside = 0;
    std::size_t planned = 0;
    for (int task = 1; task <= 6; ++task) {
        CAPTURE(task);
        const tempo::pipeline_result<tempo::aligned_identity> result =
            tempo::run_pipeline(tempo::load_bimacs_segments(*kit / "segments.csv", task), options,
                                tempo::pipeline_policies<aligned>{});
        // Every search ends proven (well inside the minute the test allows).
        for (const tempo::ranked_subtask& ranked : result.ranked) {
            CHECK(ranked.report.complete());
        }
        REQUIRE(result.plan.shown.has_value());
        CHECK(*result.plan.shown ==
              tempo::shown_timing_of(result.plan, result.model.statistics.actions.occurrences()));
        const tempo::realism_report realism =
            tempo::assess_realism(result.plan, *result.plan.shown);
        MESSAGE("task " << task << ": " << realism.summary());
        CHECK(realism.length_inside);
        for (const tempo::action_realism& action : realism.actions) {
            CAPTURE(result.plan.actions[action.action].label);
            CHECK((action.planned > options.parametrization.min_length + 1e-6 ||
                   action.shown.low <= options.parametrization.min_length));
        }
        inside += realism.inside();
        planned += realism.actions.size();
        // The paper's subtasks of the plan are those of its model, widened where the plan
        // relates actions of two subtasks by more than precedence.
        REQUIRE(result.plan.chains.has_value());
        CHECK(result.plan.chains->home == result.model.chains.subtask_of);
        for (std::size_t a = 0; a < result.plan.actions.size(); ++a) {
            for (std::size_t b = a + 1; b < result.plan.actions.size(); ++b) {
                const auto& spans = result.plan.chains->spans;
                const std::size_t home_a = result.plan.chains->home[a];
                const std::size_t home_b = result.plan.chains->home[b];
                if (home_a != home_b &&
                    !result.plan.relations(a, b).is_subset_of(tempo::non_overlapping_relations)) {
                    CHECK((std::count(spans[a].begin(), spans[a].end(), home_b) == 1 ||
                           std::count(spans[b].begin(), spans[b].end(), home_a) == 1));
                }
            }
        }
        // Every planned relation of two actions some demonstration performs together is one
        // such a demonstration shows.
        for (std::size_t a = 0; a < result.plan.actions.size(); ++a) {
            for (std::size_t b = a + 1; b < result.plan.actions.size(); ++b) {
                const tempo::observed_pair* together = result.model.statistics.pairs.find(a, b);
                if (together == nullptr) {
                    continue;
                }
                const tempo::allen::relation planned_relation = result.plan.relations(a, b).front();
                CAPTURE(result.plan.actions[a].label);
                CAPTURE(result.plan.actions[b].label);
                CAPTURE(planned_relation);
                CHECK(std::find(together->relations.begin(), together->relations.end(),
                                planned_relation) != together->relations.end());
            }
        }
    }
    CHECK(double(inside) >= 0.95 * double(planned));
}

TEST_CASE("pipeline: the consensus objective's duration bands are quantiles of who performs it") {
    // Three demonstrations of two actions; the second is performed by the first two only.
    tempo::occurrence_table occurrences(3, 2);
    for (std::size_t d = 0; d < 3; ++d) {
        occurrences.set(d, 0, {tempo::hand::left, 0, {0.0, 1.0 + double(d)}});
    }
    occurrences.set(0, 1, {tempo::hand::right, 0, {0.0, 0.5}});
    occurrences.set(1, 1, {tempo::hand::right, 0, {0.0, 1.5}});
    const std::vector<std::size_t> both{0, 1};
    const std::vector<std::size_t> learned_from{0, 1, 2};
    const auto bands = tempo::duration_bands(occurrences, both, learned_from, 0.25, 0.75);
    REQUIRE(bands.size() == 2);
    REQUIRE(bands[0].has_value());
    REQUIRE(bands[1].has_value());
    CHECK(bands[0]->low == doctest::Approx(1.5));
    CHECK(bands[0]->high == doctest::Approx(2.5));
    CHECK(bands[1]->low == doctest::Approx(0.75));
    CHECK(bands[1]->high == doctest::Approx(1.25));
    // Learned from the third alone, nobody performs the second action.
    const std::vector<std::size_t> third{2};
    const auto alone = tempo::duration_bands(occurrences, both, third, 0.25, 0.75);
    CHECK(alone[0]->low == 3.0);
    CHECK(alone[0]->high == 3.0);
    CHECK_FALSE(alone[1].has_value());

    const auto run_with = [](const tempo::consensus_objective& objective) {
        return tempo::testing::input_error_message([&] {
            (void)tempo::run_pipeline(
                cereal_demonstrations(), tempo::pipeline_options{},
                tempo::pipeline_policies<tempo::learning_policies<>, tempo::degree_sum_score,
                                         tempo::consensus_objective>{{}, {}, objective});
        });
    };
    CHECK(run_with({.duration_share = -1.0})
              .find("consensus_objective.duration_share = -1 is invalid") != std::string::npos);
    CHECK(run_with({.band_low = 0.8, .band_high = 0.2})
              .find("consensus_objective: band_low = 0.8 and band_high = 0.2 must satisfy") !=
          std::string::npos);
}

// One test case per task and source, so that a parallel test run spreads them over its cores.
TEST_CASE("pipeline: on KIT task 5 (segments.csv) plans realise their assignments and beat the "
          "most characteristic demonstration") {
    check_kit_task_plans(5, true);
}

TEST_CASE("pipeline: on KIT task 5 (ground truth) plans realise their assignments and beat the "
          "most characteristic demonstration") {
    check_kit_task_plans(5, false);
}

TEST_CASE("pipeline: on KIT task 6 (segments.csv) plans realise their assignments and beat the "
          "most characteristic demonstration") {
    check_kit_task_plans(6, true);
}

TEST_CASE("pipeline: on KIT task 6 (ground truth) plans realise their assignments and beat the "
          "most characteristic demonstration") {
    check_kit_task_plans(6, false);
}

TEST_SUITE_END();

} // namespace tempo_tests::pipeline
