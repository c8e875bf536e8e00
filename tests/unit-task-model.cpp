// Tests of learning a whole task model: against the ground truth of synthetic demonstrations
// (the relation every mode agrees on comes out on top, relations that differ between modes
// share the degree, the subtasks are the generating task's) and on the real KIT Bimanual
// Actions data (every task learns, degrees stay in [0, 1], a seed fixes the result).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tempo/io/bimacs.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/task/task_model.hpp"

#include "support/errors.hpp"
#include "support/kit_data.hpp"

namespace tempo_tests::task_model {

TEST_SUITE_BEGIN("task-model");

namespace {

using tempo::allen::relation;

/// For each learned action, the index of the synthetic action with the same hand, verb and
/// object (every cereal action occurs once, so the occurrence is always 0).
std::vector<std::size_t> ground_truth_indices(const tempo::task_model<>& model,
                                              const tempo::synthetic_task& truth) {
    std::vector<std::size_t> indices;
    for (const auto& learned : model.statistics.actions.actions()) {
        const auto found =
            std::find_if(truth.actions().begin(), truth.actions().end(), [&](const auto& a) {
                return a.performer == learned.performer && a.what == learned.what;
            });
        REQUIRE(found != truth.actions().end());
        indices.push_back(static_cast<std::size_t>(found - truth.actions().begin()));
    }
    return indices;
}

/// The subtasks of the ground truth: components of the graph of pairs that are not in strict
/// precedence in every mode, as sets of synthetic action indices.
std::set<std::set<std::size_t>> ground_truth_subtasks(const tempo::synthetic_task& truth) {
    const std::size_t n = truth.actions().size();
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    const auto root = [&](std::size_t a) {
        while (parent[a] != a) {
            a = parent[a];
        }
        return a;
    };
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            bool always_ordered = true;
            for (std::size_t mode = 0; mode < truth.modes().size(); ++mode) {
                const relation r = truth.relation(mode, i, j);
                always_ordered = always_ordered && (r == relation::before || r == relation::after);
            }
            if (!always_ordered) {
                parent[root(i)] = root(j);
            }
        }
    }
    std::map<std::size_t, std::set<std::size_t>> components;
    for (std::size_t a = 0; a < n; ++a) {
        components[root(a)].insert(a);
    }
    std::set<std::set<std::size_t>> result;
    for (const auto& [key, members] : components) {
        result.insert(members);
    }
    return result;
}

} // namespace

TEST_CASE(
    "task model: learned from synthetic demonstrations, it recovers the generating relations") {
    const tempo::synthetic_task truth = tempo::cereal_task();
    const tempo::task_demonstrations demonstrations = tempo::generate_demonstrations(truth, 60, 11);
    const tempo::task_model<> model = tempo::learn_task_model(demonstrations);
    REQUIRE(model.actions() == truth.actions().size());
    CHECK(model.statistics.actions.left_out().empty());
    const std::vector<std::size_t> truth_of = ground_truth_indices(model, truth);
    const auto& degrees = model.statistics.degrees();

    std::size_t agreeing = 0;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < model.actions(); ++i) {
        for (std::size_t j = i + 1; j < model.actions(); ++j) {
            std::set<relation> generated;
            for (std::size_t mode = 0; mode < truth.modes().size(); ++mode) {
                generated.insert(truth.relation(mode, truth_of[i], truth_of[j]));
            }
            CAPTURE(model.action_labels()[i]);
            CAPTURE(model.action_labels()[j]);
            std::vector<double> of_pair;
            for (const relation r : tempo::allen::all_relations) {
                of_pair.push_back(degrees(i, j, r));
                CHECK(degrees(i, j, r) >= 0.0);
                CHECK(degrees(i, j, r) <= 1.0);
            }
            const auto top = static_cast<relation>(
                std::max_element(of_pair.begin(), of_pair.end()) - of_pair.begin());
            if (generated.size() == 1) {
                ++agreeing;
                CHECK(top == *generated.begin());
                CHECK(degrees(i, j, top) > 0.9);
            } else {
                // Each mode is drawn with weight 0.2 or more, so each of its relations holds
                // in a sizeable share of the demonstrations and must show in the degrees.
                ++differing;
                for (const relation r : generated) {
                    CHECK(degrees(i, j, r) > 0.05);
                }
            }
        }
    }
    CHECK(agreeing > 0);
    CHECK(differing > 0);
}

TEST_CASE("task model: the subtasks of synthetic demonstrations are the generating task's") {
    const tempo::synthetic_task truth = tempo::cereal_task();
    const tempo::task_model<> model =
        tempo::learn_task_model(tempo::generate_demonstrations(truth, 40, 5));
    const std::vector<std::size_t> truth_of = ground_truth_indices(model, truth);
    const tempo::subtask_decomposition& subtasks = model.ordered_subtasks();
    std::set<std::set<std::size_t>> learned;
    for (const tempo::subtask& part : subtasks.subtasks) {
        std::set<std::size_t> members;
        for (const std::size_t action : part.actions) {
            members.insert(truth_of[action]);
        }
        learned.insert(members);
    }
    CHECK(learned == ground_truth_subtasks(truth));
    CHECK(subtasks.subtasks.size() >= 2);
    // Earlier subtasks end before later ones start in every demonstration.
    for (const tempo::subtask_precedence& order : subtasks.precedences) {
        for (const std::size_t a : subtasks.subtasks[order.earlier].actions) {
            for (const std::size_t b : subtasks.subtasks[order.later].actions) {
                for (const tempo::observed_pair& pair : model.statistics.pairs.observed()) {
                    if ((pair.first == a && pair.second == b) ||
                        (pair.first == b && pair.second == a)) {
                        const relation expected =
                            pair.first == a ? relation::before : relation::after;
                        CHECK(std::all_of(pair.relations.begin(), pair.relations.end(),
                                          [&](relation r) { return r == expected; }));
                    }
                }
            }
        }
    }
}

TEST_CASE(
    "task model: the same demonstrations and seed give the same model, another seed may not") {
    const tempo::task_demonstrations demonstrations =
        tempo::generate_demonstrations(tempo::cereal_task(), 30, 3);
    tempo::task_model_options options;
    options.learning.seed = 9;
    const tempo::task_model<> first = tempo::learn_task_model(demonstrations, options);
    const tempo::task_model<> second = tempo::learn_task_model(demonstrations, options);
    for (std::size_t i = 0; i < first.actions(); ++i) {
        for (std::size_t j = i + 1; j < first.actions(); ++j) {
            for (const relation r : tempo::allen::all_relations) {
                CHECK(first.statistics.degrees()(i, j, r) == second.statistics.degrees()(i, j, r));
            }
        }
    }
    CHECK(first.subtasks.subtask_of == second.subtasks.subtask_of);
}

TEST_CASE("task model: bad options are named") {
    const tempo::task_demonstrations demonstrations =
        tempo::generate_demonstrations(tempo::cereal_task(), 5, 1);
    tempo::task_model_options options;
    options.learning.kept_share = 1.5;
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::learn_task_model(demonstrations, options);
          }).find("kept_share = 1.5") != std::string::npos);
    options = {};
    options.pre_assignment.share = 0.2;
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::learn_task_model(demonstrations, options);
          }).find("share = 0.2") != std::string::npos);
}

TEST_CASE(
    "task model: every KIT task (1-6) learns, with degrees in [0, 1] and a fixed result per seed") {
    const std::optional<std::filesystem::path> kit = tempo::testing::kit_data();
    if (!kit) {
        return;
    }
    const std::filesystem::path root = *kit / "reconstructed_ground_truth";
    for (int task = 1; task <= 6; ++task) {
        CAPTURE(task);
        const tempo::task_demonstrations demonstrations =
            tempo::load_bimacs_ground_truth(root, task);
        CHECK(demonstrations.demonstrations.size() == 60);
        const tempo::task_model<> model = tempo::learn_task_model(demonstrations);
        CHECK(model.actions() > 2);
        std::size_t outside = 0;
        for (const tempo::observed_pair& pair : model.statistics.pairs.observed()) {
            for (const relation r : tempo::allen::all_relations) {
                const double degree = model.statistics.degrees()(pair.first, pair.second, r);
                outside += degree >= 0.0 && degree <= 1.0 ? 0 : 1;
            }
        }
        CHECK(outside == 0);
        CHECK(std::accumulate(model.subtasks.subtasks.begin(), model.subtasks.subtasks.end(),
                              std::size_t{0}, [](std::size_t sum, const tempo::subtask& part) {
                                  return sum + part.actions.size();
                              }) == model.actions());
        if (task == 5) {
            const tempo::task_model<> again = tempo::learn_task_model(demonstrations);
            for (const tempo::observed_pair& pair : model.statistics.pairs.observed()) {
                for (const relation r : tempo::allen::all_relations) {
                    CHECK(model.statistics.degrees()(pair.first, pair.second, r) ==
                          again.statistics.degrees()(pair.first, pair.second, r));
                }
            }
        }
    }
}

TEST_SUITE_END();

} // namespace tempo_tests::task_model
