// Tests of the paper's subtasks from chains of meets (task/chains.hpp): a synthetic task whose
// subtasks and spanning hold are known is recovered exactly, whatever the jitter of its takes;
// the episode policy decides where a hand's chain ends; the spans a plan's relations add; bad
// options and sizes; and KIT tasks 5 and 6 from both loaders split into several subtasks of
// at most ten actions (the paper's largest subtask of task 5 has five).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/pipeline/selection.hpp"
#include "tempo/task/chains.hpp"
#include "tempo/task/task_model.hpp"

#include "support/errors.hpp"
#include "support/kit_data.hpp"

namespace tempo_tests::chains {

TEST_SUITE_BEGIN("chains");

namespace {

using tempo::hand;
using tempo::allen::relation;

struct scripted_action {
    hand performer;
    tempo::action what;
    double start;
    double end;
};

// Three subtasks. 0: the left hand approaches the bowl while the right pours cereals;
// 1: the right pours milk, the left still holding the bowl (the hold spans 0 and 1), then
// retreats from it; 2: the left holds the banana while the right cuts it.
const std::vector<scripted_action> script = {
    {hand::left, {"approach", "bowl"}, 0.0, 0.6},
    {hand::left, {"hold", "bowl"}, 0.6, 8.2},
    {hand::left, {"retreat", "bowl"}, 8.2, 8.8},
    {hand::left, {"approach", "banana"}, 9.6, 10.2},
    {hand::left, {"hold", "banana"}, 10.2, 14.0},
    {hand::left, {"retreat", "banana"}, 14.0, 14.5},
    {hand::right, {"approach", "cereals"}, 0.2, 0.7},
    {hand::right, {"lift", "cereals"}, 0.7, 1.5},
    {hand::right, {"pour", "cereals"}, 1.5, 3.5},
    {hand::right, {"place", "cereals"}, 3.5, 4.1},
    {hand::right, {"retreat", "cereals"}, 4.1, 4.4},
    {hand::right, {"approach", "milk"}, 4.4, 4.9},
    {hand::right, {"lift", "milk"}, 4.9, 5.5},
    {hand::right, {"pour", "milk"}, 5.5, 7.1},
    {hand::right, {"place", "milk"}, 7.1, 7.7},
    {hand::right, {"retreat", "milk"}, 7.7, 8.0},
    {hand::right, {"approach", "knife"}, 9.8, 10.4},
    {hand::right, {"cut", "banana"}, 10.4, 13.2},
    {hand::right, {"retreat", "knife"}, 13.2, 13.6},
};

/// The script's subtask of each action (by script index) and the one spanning action.
const std::vector<std::size_t> script_subtask = {0, 0, 1, 2, 2, 2, 0, 0, 0, 0,
                                                 0, 1, 1, 1, 1, 1, 2, 2, 2};
constexpr std::size_t spanning_hold = 1;

/// `count` takes of the script, each stretched by a random pace and with every boundary moved
/// by up to `jitter` seconds (one move per boundary, so that meeting actions still meet).
tempo::task_demonstrations scripted_takes(std::size_t count, double jitter, unsigned seed) {
    std::mt19937 engine(seed);
    std::uniform_real_distribution<double> pace(0.8, 1.25);
    std::uniform_real_distribution<double> move(-jitter, jitter);
    tempo::task_demonstrations task;
    task.name = "scripted";
    for (std::size_t take = 0; take < count; ++take) {
        const double stretch = pace(engine);
        std::map<double, double> moved;
        for (const scripted_action& step : script) {
            for (const double t : {step.start, step.end}) {
                moved.emplace(t, 0.0);
            }
        }
        for (auto& [t, shifted] : moved) {
            shifted = stretch * t + (t == 0.0 ? 0.0 : move(engine));
        }
        tempo::demonstration demo;
        demo.name = "take " + std::to_string(take);
        for (const scripted_action& step : script) {
            demo.of(step.performer).push_back({step.what, {moved[step.start], moved[step.end]}});
        }
        task.demonstrations.push_back(std::move(demo));
    }
    return task;
}

/// The script index of each learned action.
std::vector<std::size_t> script_indices(const tempo::task_model<>& model) {
    std::vector<std::size_t> indices;
    for (const auto& learned : model.statistics.actions.actions()) {
        const auto found = std::find_if(script.begin(), script.end(), [&](const auto& step) {
            return step.performer == learned.performer && step.what == learned.what;
        });
        REQUIRE(found != script.end());
        indices.push_back(static_cast<std::size_t>(found - script.begin()));
    }
    return indices;
}

} // namespace

TEST_CASE("the subtasks and the spanning hold of a scripted task are recovered exactly") {
    for (const unsigned seed : {1U, 2U, 3U, 4U, 5U}) {
        CAPTURE(seed);
        const tempo::task_model<> model = tempo::learn_task_model(scripted_takes(20, 0.08, seed));
        const tempo::chain_decomposition& found = model.chains;
        const std::vector<std::size_t> index = script_indices(model);
        REQUIRE(found.subtasks.size() == 3);
        CHECK(found.largest() == 7);
        for (std::size_t a = 0; a < model.actions(); ++a) {
            CAPTURE(script[index[a]].what.label());
            CHECK(found.subtask_of[a] == script_subtask[index[a]]);
            if (index[a] == spanning_hold) {
                CHECK(found.long_spanning[a]);
                CHECK(found.spans[a] == std::vector<std::size_t>{0, 1});
            } else {
                CHECK_FALSE(found.spanning(a));
            }
        }
        // Members are listed by typical start.
        for (const tempo::chain_subtask& part : found.subtasks) {
            for (std::size_t k = 1; k < part.actions.size(); ++k) {
                CHECK(script[index[part.actions[k - 1]]].start <=
                      script[index[part.actions[k]]].start);
            }
        }
    }
}

TEST_CASE("the episode policy decides where a hand's chain of meets ends") {
    const tempo::task_model<> model = tempo::learn_task_model(scripted_takes(12, 0.1, 7));
    const tempo::task_statistics<>& learned = model.statistics;
    const tempo::chain_decomposition by_episodes =
        tempo::find_chain_subtasks(learned.actions, learned.options.tolerance);
    const tempo::chain_decomposition by_pauses = tempo::find_chain_subtasks(
        learned.actions, learned.options.tolerance, {}, tempo::pause_boundary{});
    // Episodes: bowl, banana (left); cereals, milk, knife (right). Pauses: the left pauses
    // between the bowl and the banana, the right between the milk and the knife.
    CHECK(by_episodes.chains.size() == 5);
    CHECK(by_pauses.chains.size() == 4);
    // Empty verb lists are the pause policy.
    const tempo::chain_decomposition no_verbs = tempo::find_chain_subtasks(
        learned.actions, learned.options.tolerance, {}, tempo::episode_verbs{{}, {}});
    CHECK(no_verbs.chains.size() == by_pauses.chains.size());
    std::size_t chained = 0;
    for (const tempo::action_chain& chain : by_pauses.chains) {
        chained += chain.actions.size();
    }
    CHECK(chained == model.actions());
}

TEST_CASE("a plan's relations widen the spans of the actions that overlap another subtask") {
    const tempo::task_model<> model = tempo::learn_task_model(scripted_takes(12, 0.1, 9));
    const std::vector<std::size_t> index = script_indices(model);
    const std::size_t n = model.actions();
    tempo::constraint_network<tempo::interval_algebra> relations(n);
    const auto find = [&](std::size_t script_index) {
        return static_cast<std::size_t>(std::find(index.begin(), index.end(), script_index) -
                                        index.begin());
    };
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            const bool a_first = script[index[a]].start < script[index[b]].start;
            relations.set(a, b,
                          tempo::allen::relation_set{a_first ? relation::before : relation::after});
        }
    }
    // The retreat from the cereals (subtask 0) overlaps the approach to the milk (subtask 1);
    // the spanning hold overlaps the milk's pour, which spans nothing more because of it.
    const std::size_t retreat_cereals = find(10);
    const std::size_t approach_milk = find(11);
    relations.set(retreat_cereals, approach_milk, tempo::allen::relation_set{relation::overlaps});
    relations.set(find(spanning_hold), find(13), tempo::allen::relation_set{relation::contains});
    const tempo::chain_decomposition spanned = tempo::with_plan_spans(model.chains, relations);
    CHECK(spanned.spans[retreat_cereals] == std::vector<std::size_t>{0, 1});
    CHECK(spanned.spans[approach_milk] == std::vector<std::size_t>{0, 1});
    CHECK(spanned.spans[find(13)] == std::vector<std::size_t>{1});
    CHECK(spanned.spans[find(spanning_hold)] == std::vector<std::size_t>{0, 1});
    std::size_t spanning = 0;
    for (std::size_t a = 0; a < n; ++a) {
        spanning += spanned.spanning(a) ? 1 : 0;
    }
    CHECK(spanning == 3);
    CHECK(tempo::testing::input_error_message([&] {
              static_cast<void>(tempo::with_plan_spans(
                  model.chains, tempo::constraint_network<tempo::interval_algebra>(n - 1)));
          }).find("relations are over") != std::string::npos);
}

TEST_CASE("bad chain options and sizes are refused, naming the field") {
    const tempo::task_model<> model = tempo::learn_task_model(scripted_takes(4, 0.1, 11));
    const auto& actions = model.statistics.actions;
    const auto message = [&](tempo::chain_options options) {
        return tempo::testing::input_error_message(
            [&] { static_cast<void>(tempo::find_chain_subtasks(actions, 0.03, options)); });
    };
    CHECK(message({.link_share = 0.0}).find("chain_options.link_share = 0") != std::string::npos);
    CHECK(message({.overlap = 1.5}).find("chain_options.overlap = 1.5") != std::string::npos);
    CHECK(message({.partner_share = -1.0}).find("chain_options.partner_share") !=
          std::string::npos);
    CHECK(tempo::testing::input_error_message([&] {
              static_cast<void>(tempo::find_chain_subtasks(actions, -1.0));
          }).find("tolerance") != std::string::npos);
    CHECK(tempo::testing::input_error_message([&] {
              static_cast<void>(
                  tempo::find_chain_subtasks(actions.occurrences(), {hand::left}, {}, 0.03));
          }).find("1 hands and 0 actions") != std::string::npos);
    // A task with no actions has no subtasks.
    const tempo::chain_decomposition empty =
        tempo::find_chain_subtasks(tempo::occurrence_table(3, 0), {}, {}, 0.03);
    CHECK(empty.subtasks.empty());
    CHECK(empty.largest() == 0);
}

TEST_CASE("KIT tasks 5 and 6 split into several subtasks of at most ten actions") {
    const std::optional<std::filesystem::path> root = tempo::testing::kit_data();
    if (!root) {
        return;
    }
    for (const bool from_segments : {true, false}) {
        for (const int task_number : {5, 6}) {
            CAPTURE(from_segments);
            CAPTURE(task_number);
            const tempo::task_demonstrations task =
                from_segments ? tempo::load_bimacs_segments(*root / "segments.csv", task_number)
                              : tempo::load_bimacs_ground_truth(
                                    *root / "reconstructed_ground_truth", task_number);
            const tempo::selected_demonstrations chosen = tempo::select_demonstrations(task, {});
            const tempo::task_model<tempo::aligned_identity> model = tempo::learn_task_model(
                chosen.learned_from, {}, tempo::learning_policies<tempo::aligned_identity>{});
            CHECK(model.chains.subtasks.size() >= 4);
            CHECK(model.chains.largest() <= 10);
            std::size_t members = 0;
            for (const tempo::chain_subtask& part : model.chains.subtasks) {
                CHECK_FALSE(part.actions.empty());
                members += part.actions.size();
            }
            CHECK(members == model.actions());
        }
    }
}

TEST_SUITE_END();

} // namespace tempo_tests::chains
