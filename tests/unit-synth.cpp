// Tests of the synthetic task model and generator: every validation path names the task,
// mode, action or pair at fault; generated demonstrations are valid and realise their mode's
// relations exactly (also frame-quantised); output is a function of the seed; modes follow
// their weights and free action lengths their distributions; the built-in cereal task is a
// valid ground truth with several modes and subtasks. Random prototype timelines on an
// integer grid serve as the oracle for arbitrary atomic networks (many equal endpoints).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/synth/task_model.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/relation_of.hpp"

#include "support/errors.hpp"
#include "support/text.hpp"
#include "support/union_find.hpp"

namespace tempo_tests::synth {

TEST_SUITE_BEGIN("synth");

namespace {

using tempo::hand;
using tempo::interval;
using tempo::synthetic_action;
using tempo::synthetic_task;
using tempo::task_mode;
using tempo::allen::relation;
using tempo::testing::contains;
using tempo::testing::input_error_message;
using tempo::testing::union_find;
using network = tempo::constraint_network<tempo::interval_algebra>;

/// The interval of every model action in `demo`, in model order; each must occur once.
std::vector<interval> intervals_of(const synthetic_task& model, const tempo::demonstration& demo) {
    const std::vector<synthetic_action>& actions = model.actions();
    std::vector<interval> found(actions.size());
    std::vector<int> seen(actions.size(), 0);
    for (const hand h : tempo::both_hands) {
        for (const tempo::timed_action& timed : demo.of(h)) {
            std::size_t match = actions.size();
            for (std::size_t i = 0; i < actions.size(); ++i) {
                if (actions[i].performer == h && actions[i].what == timed.what) {
                    match = i;
                }
            }
            REQUIRE(match < actions.size());
            ++seen[match];
            found[match] = timed.time;
        }
    }
    for (const int count : seen) {
        REQUIRE(count == 1);
    }
    return found;
}

/// Three actions: two of the left hand in sequence, one of the right overlapping both.
std::vector<synthetic_action> three_actions() {
    return {
        {{"reach", "cup"}, hand::left, {1.0, 0.2, 0.3}},
        {{"lift", "cup"}, hand::left, {1.5, 0.3, 0.5}},
        {{"pour", "water"}, hand::right, {2.0, 0.4, 0.5}},
    };
}

network three_relations() {
    const std::vector<interval> prototype = {{0.0, 1.0}, {2.0, 3.0}, {0.5, 2.5}};
    return tempo::relations_of(prototype);
}

std::vector<task_mode> two_modes() {
    const std::vector<interval> later_pour = {{0.0, 1.0}, {1.0, 3.0}, {2.0, 4.0}};
    return {{"A", 1.0, three_relations()}, {"B", 2.0, tempo::relations_of(later_pour)}};
}

std::string construction_error(std::vector<synthetic_action> actions, std::vector<task_mode> modes,
                               tempo::synthetic_timing timing = {}) {
    return input_error_message(
        [&] { const synthetic_task model("toy", std::move(actions), std::move(modes), timing); });
}

/// A random timeline on an integer grid: each hand's actions in a random order, separated by
/// gaps of 0 (meets) or 1 frame, so equal endpoints across hands are common.
std::vector<interval> random_prototype(const std::vector<hand>& hands, std::mt19937_64& random) {
    std::vector<interval> timeline(hands.size());
    std::uniform_int_distribution<int> gap(0, 1);
    std::uniform_int_distribution<int> length(1, 3);
    std::uniform_int_distribution<int> start(0, 2);
    for (const hand h : tempo::both_hands) {
        std::vector<std::size_t> order;
        for (std::size_t i = 0; i < hands.size(); ++i) {
            if (hands[i] == h) {
                order.push_back(i);
            }
        }
        std::shuffle(order.begin(), order.end(), random);
        int time = start(random);
        for (const std::size_t i : order) {
            const int begin = time + gap(random);
            time = begin + length(random);
            timeline[i] = {double(begin), double(time)};
        }
    }
    return timeline;
}

synthetic_task random_task(std::mt19937_64& random) {
    std::uniform_int_distribution<std::size_t> action_count(2, 6);
    std::uniform_int_distribution<std::size_t> mode_count(1, 3);
    std::uniform_real_distribution<double> mean(0.5, 2.5);
    std::bernoulli_distribution left(0.5);
    const std::size_t n = action_count(random);
    std::vector<synthetic_action> actions;
    std::vector<hand> hands;
    for (std::size_t i = 0; i < n; ++i) {
        const hand h = left(random) ? hand::left : hand::right;
        const double average = mean(random);
        actions.push_back(
            {{"act", "object " + std::to_string(i)}, h, {average, 0.4 * average, 0.5 * average}});
        hands.push_back(h);
    }
    std::vector<task_mode> modes;
    const std::size_t m = mode_count(random);
    for (std::size_t mode = 0; mode < m; ++mode) {
        const std::vector<interval> prototype = random_prototype(hands, random);
        modes.push_back(
            {"mode " + std::to_string(mode), 1.0 + double(mode), tempo::relations_of(prototype)});
    }
    return synthetic_task("random", std::move(actions), std::move(modes),
                          tempo::synthetic_timing{{0.3, 0.1, 0.05}, {0.2, 0.1, 0.0}});
}

/// Rank of a small dense matrix by Gaussian elimination with partial pivoting.
std::size_t matrix_rank(std::vector<std::vector<double>> rows) {
    std::size_t rank = 0;
    const std::size_t columns = rows.empty() ? 0 : rows.front().size();
    for (std::size_t column = 0; column < columns && rank < rows.size(); ++column) {
        std::size_t pivot = rank;
        for (std::size_t row = rank; row < rows.size(); ++row) {
            if (std::abs(rows[row][column]) > std::abs(rows[pivot][column])) {
                pivot = row;
            }
        }
        if (std::abs(rows[pivot][column]) < 1e-9) {
            continue;
        }
        std::swap(rows[pivot], rows[rank]);
        for (std::size_t row = rank + 1; row < rows.size(); ++row) {
            const double factor = rows[row][column] / rows[rank][column];
            for (std::size_t at = column; at < columns; ++at) {
                rows[row][at] -= factor * rows[rank][at];
            }
        }
        ++rank;
    }
    return rank;
}

/// For each action: whether its length is free of the others', read off one demonstration.
/// Row i marks the elementary segments (between consecutive distinct endpoint times) action
/// i covers; the length of i is tied to the others exactly when row i is a combination of the
/// other rows.
std::vector<bool> free_lengths(const std::vector<interval>& intervals) {
    std::vector<double> times;
    for (const interval& span : intervals) {
        times.push_back(span.start);
        times.push_back(span.end);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    std::vector<std::vector<double>> rows;
    for (const interval& span : intervals) {
        std::vector<double> row;
        for (std::size_t k = 0; k + 1 < times.size(); ++k) {
            row.push_back(span.start <= times[k] && times[k + 1] <= span.end ? 1.0 : 0.0);
        }
        rows.push_back(row);
    }
    const std::size_t full = matrix_rank(rows);
    std::vector<bool> free(intervals.size());
    for (std::size_t i = 0; i < intervals.size(); ++i) {
        std::vector<std::vector<double>> others = rows;
        others.erase(others.begin() + static_cast<std::ptrdiff_t>(i));
        free[i] = matrix_rank(others) < full;
    }
    return free;
}

} // namespace

TEST_CASE("synth: a valid toy model keeps what it was given") {
    const synthetic_task model("toy", three_actions(), two_modes());
    CHECK(model.name() == "toy");
    REQUIRE(model.actions().size() == 3);
    REQUIRE(model.modes().size() == 2);
    CHECK(model.relation(0, 0, 1) == relation::before);
    CHECK(model.relation(0, 0, 2) == relation::overlaps);
    CHECK(model.relation(0, 2, 1) == relation::overlaps);
    CHECK(model.relation(1, 0, 1) == relation::meets);
    CHECK(model.relation(1, 2, 1) == relation::overlapped_by);
    CHECK(model.order(1).distinct_times == 5);
}

TEST_CASE("synth: action and distribution errors name the task, action and field") {
    CHECK(construction_error({}, two_modes()) == "synthetic task \"toy\" has no actions");

    std::vector<synthetic_action> actions = three_actions();
    actions[1].what.verb.clear();
    CHECK(construction_error(actions, two_modes()) ==
          "synthetic task \"toy\", action 1 (left hand:  cup): the verb is empty");

    actions = three_actions();
    actions[1].what = actions[0].what;
    CHECK(contains(construction_error(actions, two_modes()),
                   "action 1 (left hand: reach cup) repeats action 0 (left hand: reach cup)"));
    actions[1].performer = hand::right;
    CHECK(construction_error(actions, two_modes()) != "no input_error");

    const std::string pour = "synthetic task \"toy\", action 2 (right hand: pour water) duration: ";
    actions = three_actions();
    actions[2].duration = {-1.0, 0.1, 0.5};
    CHECK(construction_error(actions, two_modes()) == pour + "mean = -1 must be positive");
    actions[2].duration = {std::numeric_limits<double>::quiet_NaN(), 0.1, 0.5};
    CHECK(construction_error(actions, two_modes()) == pour + "mean = nan must be finite");
    actions[2].duration = {2.0, -0.5, 0.5};
    CHECK(construction_error(actions, two_modes()) ==
          pour + "standard_deviation = -0.5 must be finite and non-negative");
    actions[2].duration = {2.0, 0.1, 0.0};
    CHECK(construction_error(actions, two_modes()) == pour + "minimum = 0 must be positive");
    actions[2].duration = {2.0, 0.1, std::numeric_limits<double>::infinity()};
    CHECK(construction_error(actions, two_modes()) == pour + "minimum = inf must be finite");
    actions[2].duration = {2.0, 0.1, 2.5};
    CHECK(contains(construction_error(actions, two_modes()),
                   pour + "minimum = 2.5 exceeds mean = 2"));

    tempo::synthetic_timing timing;
    timing.slack = {0.3, 0.1, 0.0};
    CHECK(construction_error(three_actions(), two_modes(), timing) ==
          "synthetic task \"toy\", slack: minimum = 0 must be positive");
    timing = {};
    timing.start_offset = {0.5, 0.1, -1.0};
    CHECK(construction_error(three_actions(), two_modes(), timing) ==
          "synthetic task \"toy\", start_offset: minimum = -1 must be non-negative");
    timing.start_offset = {0.0, 0.0, 0.0};
    CHECK(construction_error(three_actions(), two_modes(), timing) == "no input_error");
}

TEST_CASE("synth: mode errors name the mode and, for relations, the pair") {
    CHECK(construction_error(three_actions(), {}) == "synthetic task \"toy\" has no task modes");

    std::vector<task_mode> modes = two_modes();
    modes[1].name.clear();
    CHECK(construction_error(three_actions(), modes) ==
          "synthetic task \"toy\", mode 1 \"\": the mode has no name");
    modes[1].name = "A";
    CHECK(construction_error(three_actions(), modes) ==
          "synthetic task \"toy\", mode 1 \"A\": mode 0 has the same name");

    for (const double weight : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()}) {
        modes = two_modes();
        modes[1].weight = weight;
        CHECK(construction_error(three_actions(), modes) ==
              "synthetic task \"toy\", mode 1 \"B\": weight = " + tempo::format_number(weight) +
                  " must be positive and finite");
    }

    modes = two_modes();
    modes[0].relations = network(2);
    CHECK(construction_error(three_actions(), modes) ==
          "synthetic task \"toy\", mode 0 \"A\": its network has 2 variables, the task has 3 "
          "actions");

    modes = two_modes();
    modes[1].relations.set(0, 2, {relation::before, relation::meets});
    CHECK(construction_error(three_actions(), modes) ==
          "synthetic task \"toy\", mode 1 \"B\": pair (action 0 (left hand: reach cup), action 2 "
          "(right hand: pour water)) has relations {<, m}; a task mode needs exactly one "
          "relation per pair");
    modes[1].relations = network(3);
    CHECK(contains(construction_error(three_actions(), modes),
                   "mode 1 \"B\": pair (action 0 (left hand: reach cup), action 1 (left hand: "
                   "lift cup)) has relations {<, m, o, fi, di, si, =, s, d, f, oi, mi, >}"));

    // The two left-hand actions overlap in this timeline.
    modes = two_modes();
    const std::vector<interval> overlapping = {{0.0, 2.0}, {1.0, 3.0}, {0.5, 2.5}};
    modes[0].relations = tempo::relations_of(overlapping);
    CHECK(construction_error(three_actions(), modes) ==
          "synthetic task \"toy\", mode 0 \"A\": pair (action 0 (left hand: reach cup), action 1 "
          "(left hand: lift cup)) has relation o, but both are left-hand actions, which cannot "
          "overlap (allowed: <, m, mi, >)");

    // 0 o 2 and 2 o 1 force 0 before, meeting or overlapping 1; "after" cannot hold.
    modes = two_modes();
    modes[0].relations.set(0, 1, {relation::after});
    CHECK(construction_error(three_actions(), modes) ==
          "synthetic task \"toy\", mode 0 \"A\": pair (action 0 (left hand: reach cup), action 1 "
          "(left hand: lift cup)) has relation >, which is not path-consistent: action 0 o "
          "action 2 and action 2 o action 1 allow only {<, m, o}");
}

TEST_CASE("synth: relations_of and order_endpoints against prototype timelines") {
    CHECK(input_error_message([] {
              const std::vector<interval> bad = {{0.0, 1.0}, {2.0, 2.0}};
              static_cast<void>(tempo::relations_of(bad));
          }) == "relations_of: interval 1 = [2, 2] is not a valid interval: its end must be "
                "greater than its start");
    CHECK(input_error_message([] { static_cast<void>(tempo::order_endpoints(network(2))); }) ==
          "order_endpoints: pair (0, 1) does not hold exactly one relation");
    network impossible = three_relations();
    impossible.set(0, 1, {relation::after});
    CHECK(contains(
        input_error_message([&] { static_cast<void>(tempo::order_endpoints(impossible)); }),
        "order_endpoints: the relations cannot all hold at once"));

    std::mt19937_64 random(11);
    for (int round = 0; round < 200; ++round) {
        std::vector<hand> hands(std::uniform_int_distribution<std::size_t>(1, 7)(random));
        for (hand& h : hands) {
            h = std::bernoulli_distribution(0.5)(random) ? hand::left : hand::right;
        }
        const std::vector<interval> prototype = random_prototype(hands, random);
        const network relations = tempo::relations_of(prototype);
        for (std::size_t i = 0; i < prototype.size(); ++i) {
            for (std::size_t j = 0; j < prototype.size(); ++j) {
                if (i != j) {
                    CHECK(relations(i, j) == tempo::allen::relation_set{tempo::allen::relation_of(
                                                 prototype[i], prototype[j])});
                }
            }
        }
        std::vector<double> times;
        for (const interval& span : prototype) {
            times.push_back(span.start);
            times.push_back(span.end);
        }
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
        const auto rank_of = [&](double time) {
            return static_cast<std::size_t>(std::lower_bound(times.begin(), times.end(), time) -
                                            times.begin());
        };
        const tempo::endpoint_order order = tempo::order_endpoints(relations);
        CHECK(order.distinct_times == times.size());
        for (std::size_t i = 0; i < prototype.size(); ++i) {
            CHECK(order.start_rank[i] == rank_of(prototype[i].start));
            CHECK(order.end_rank[i] == rank_of(prototype[i].end));
        }
    }
}

TEST_CASE("synth: generated demonstrations are valid and realise their mode exactly") {
    std::mt19937_64 random(5);
    for (int round = 0; round < 60; ++round) {
        const synthetic_task model = random_task(random);
        const tempo::labelled_demonstrations generated =
            tempo::generate_labelled_demonstrations(model, 25, 1000 + std::uint64_t(round));
        CHECK_NOTHROW(tempo::validate(generated.demonstrations));
        REQUIRE(generated.demonstrations.demonstrations.size() == 25);
        REQUIRE(generated.modes.size() == 25);
        CHECK(generated.demonstrations.name == "random");
        for (std::size_t d = 0; d < 25; ++d) {
            const tempo::demonstration& demo = generated.demonstrations.demonstrations[d];
            CHECK(demo.name == "random/synthetic_" + std::to_string(d));
            const std::size_t mode = generated.modes[d];
            REQUIRE(mode < model.modes().size());
            const std::vector<interval> intervals = intervals_of(model, demo);
            for (std::size_t i = 0; i < intervals.size(); ++i) {
                CHECK(intervals[i].length() >= model.actions()[i].duration.minimum - 1e-9);
                for (std::size_t j = 0; j < intervals.size(); ++j) {
                    if (i == j) {
                        continue;
                    }
                    CHECK(tempo::allen::relation_of(intervals[i], intervals[j]) ==
                          model.relation(mode, i, j));
                    CHECK(tempo::allen::relation_of(intervals[i], intervals[j], 1e-6) ==
                          model.relation(mode, i, j));
                }
            }
        }
    }
}

TEST_CASE("synth: frame-quantised demonstrations keep their relations at one frame") {
    const synthetic_task model = tempo::cereal_task();
    for (const double fps : {30.0, 15.0}) {
        const tempo::labelled_demonstrations generated =
            tempo::generate_labelled_demonstrations(model, 200, 3, {fps});
        CHECK_NOTHROW(tempo::validate(generated.demonstrations));
        for (std::size_t d = 0; d < generated.modes.size(); ++d) {
            const std::vector<interval> intervals =
                intervals_of(model, generated.demonstrations.demonstrations[d]);
            for (std::size_t i = 0; i < intervals.size(); ++i) {
                for (const double time : {intervals[i].start, intervals[i].end}) {
                    CHECK(std::abs(time * fps - std::round(time * fps)) < 1e-9);
                }
                for (std::size_t j = 0; j < intervals.size(); ++j) {
                    if (i != j) {
                        const relation expected = model.relation(generated.modes[d], i, j);
                        CHECK(tempo::allen::relation_of(intervals[i], intervals[j]) == expected);
                        CHECK(tempo::allen::relation_of(intervals[i], intervals[j], 1.0 / fps) ==
                              expected);
                    }
                }
            }
        }
    }
}

TEST_CASE("synth: generation is a function of the seed, and longer runs extend shorter ones") {
    const synthetic_task model = tempo::cereal_task();
    const tempo::task_demonstrations first = tempo::generate_demonstrations(model, 20, 42);
    const tempo::task_demonstrations again = tempo::generate_demonstrations(model, 20, 42);
    const tempo::task_demonstrations other = tempo::generate_demonstrations(model, 20, 43);
    const tempo::task_demonstrations prefix = tempo::generate_demonstrations(model, 5, 42);
    CHECK(first.demonstrations == again.demonstrations);
    REQUIRE(other.demonstrations.size() == 20);
    for (std::size_t d = 0; d < 20; ++d) {
        CHECK(first.demonstrations[d].left != other.demonstrations[d].left);
    }
    for (std::size_t d = 0; d < 5; ++d) {
        CHECK(prefix.demonstrations[d] == first.demonstrations[d]);
    }
    // No two demonstrations of one run are alike.
    for (std::size_t d = 1; d < 20; ++d) {
        CHECK(first.demonstrations[d].right != first.demonstrations[d - 1].right);
    }
}

TEST_CASE("synth: modes are realised as often as their weights say") {
    const synthetic_task model = tempo::cereal_task();
    const std::size_t count = 3000;
    const tempo::labelled_demonstrations generated =
        tempo::generate_labelled_demonstrations(model, count, 9);
    std::vector<double> observed(model.modes().size(), 0.0);
    for (const std::size_t mode : generated.modes) {
        observed[mode] += 1.0;
    }
    double total_weight = 0.0;
    for (const task_mode& mode : model.modes()) {
        total_weight += mode.weight;
    }
    double chi_square = 0.0;
    for (std::size_t mode = 0; mode < observed.size(); ++mode) {
        const double expected = double(count) * model.modes()[mode].weight / total_weight;
        chi_square += (observed[mode] - expected) * (observed[mode] - expected) / expected;
    }
    // The 99.9% quantile of chi-square with 2 degrees of freedom.
    CHECK(chi_square < 13.82);

    // A single mode is always chosen; very unequal weights still show up.
    std::vector<task_mode> lopsided = two_modes();
    lopsided[0].weight = 1.0;
    lopsided[1].weight = 99.0;
    const synthetic_task toy("toy", three_actions(), lopsided);
    const tempo::labelled_demonstrations toy_runs =
        tempo::generate_labelled_demonstrations(toy, 2000, 1);
    const std::size_t rare = static_cast<std::size_t>(
        std::count(toy_runs.modes.begin(), toy_runs.modes.end(), std::size_t{0}));
    CHECK(rare >= 5);
    CHECK(rare <= 40);
}

TEST_CASE("synth: lengths the relations leave free follow their distributions") {
    const synthetic_task model = tempo::cereal_task();
    const std::size_t count = 2000;
    const tempo::labelled_demonstrations generated =
        tempo::generate_labelled_demonstrations(model, count, 17);
    const std::size_t n = model.actions().size();
    std::vector<std::vector<bool>> free_in_mode(model.modes().size());
    std::vector<double> sum(n, 0.0);
    std::vector<double> sum_of_squares(n, 0.0);
    for (std::size_t d = 0; d < count; ++d) {
        const std::vector<interval> intervals =
            intervals_of(model, generated.demonstrations.demonstrations[d]);
        std::vector<bool>& free = free_in_mode[generated.modes[d]];
        if (free.empty()) {
            free = free_lengths(intervals);
        }
        CHECK(free == free_lengths(intervals));
        for (std::size_t i = 0; i < n; ++i) {
            sum[i] += intervals[i].length();
            sum_of_squares[i] += intervals[i].length() * intervals[i].length();
        }
    }
    std::size_t tested = 0;
    for (std::size_t i = 0; i < n; ++i) {
        bool free_everywhere = true;
        for (const std::vector<bool>& free : free_in_mode) {
            REQUIRE(free.size() == n);
            free_everywhere = free_everywhere && free[i];
        }
        if (!free_everywhere) {
            continue;
        }
        ++tested;
        const tempo::truncated_normal& duration = model.actions()[i].duration;
        const double mean = sum[i] / double(count);
        const double deviation = std::sqrt(sum_of_squares[i] / double(count) - mean * mean);
        INFO(model.actions()[i].label() << ": mean " << mean << ", deviation " << deviation);
        // Four standard errors, plus 0.02 s for the rare draws the relations cannot take.
        CHECK(std::abs(mean - duration.mean) <=
              4.0 * duration.standard_deviation / std::sqrt(double(count)) + 0.02);
        CHECK(std::abs(deviation - duration.standard_deviation) <=
              0.1 * duration.standard_deviation + 0.01);
    }
    CHECK(tested == n);
}

TEST_CASE("synth: lengths tied by the relations agree with each other") {
    // a equals b: both lengths come out identical, between the two targets on average.
    std::vector<synthetic_action> actions = {
        {{"hold", "lid"}, hand::left, {1.0, 0.1, 0.5}},
        {{"turn", "jar"}, hand::right, {3.0, 0.1, 0.5}},
    };
    const std::vector<interval> together = {{0.0, 2.0}, {0.0, 2.0}};
    const synthetic_task model("tied", actions, {{"together", 1.0, tempo::relations_of(together)}});
    const tempo::task_demonstrations runs = tempo::generate_demonstrations(model, 200, 2);
    double total = 0.0;
    for (const tempo::demonstration& demo : runs.demonstrations) {
        const std::vector<interval> intervals = intervals_of(model, demo);
        CHECK(intervals[0] == intervals[1]);
        total += intervals[0].length();
    }
    CHECK(total / 200.0 == doctest::Approx(2.0).epsilon(0.02));
}

TEST_CASE("synth: generator input errors name the argument") {
    const synthetic_task model = tempo::cereal_task();
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::generate_demonstrations(model, 0, 1));
          }) == "generate_demonstrations: count = 0; ask for at least one demonstration");
    for (const double fps : {0.0, -30.0, std::numeric_limits<double>::quiet_NaN()}) {
        CHECK(input_error_message([&] {
                  static_cast<void>(tempo::generate_demonstrations(model, 3, 1, {fps}));
              }) == "generate_demonstrations: frames_per_second = " + tempo::format_number(fps) +
                        " must be positive and finite");
    }
}

TEST_CASE("synth: the cereal task is a ground truth with several modes and subtasks") {
    const synthetic_task model = tempo::cereal_task();
    const std::size_t n = model.actions().size();
    CHECK(n >= 8);
    CHECK(n <= 12);
    std::set<hand> hands;
    for (const synthetic_action& act : model.actions()) {
        hands.insert(act.performer);
    }
    CHECK(hands.size() == 2);
    REQUIRE(model.modes().size() >= 2);

    // Subtasks: components of the graph of pairs that are not the same strict precedence in
    // every mode.
    union_find components(n);
    bool some_pair_differs = false;
    bool some_meets_everywhere = false;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const relation first = model.relation(0, i, j);
            bool same_everywhere = true;
            for (std::size_t mode = 1; mode < model.modes().size(); ++mode) {
                same_everywhere = same_everywhere && model.relation(mode, i, j) == first;
            }
            some_pair_differs = some_pair_differs || !same_everywhere;
            some_meets_everywhere =
                some_meets_everywhere || (same_everywhere && first == relation::meets);
            if (!same_everywhere || (first != relation::before && first != relation::after)) {
                components.join(i, j);
            }
        }
    }
    std::set<std::size_t> roots;
    for (std::size_t i = 0; i < n; ++i) {
        roots.insert(components.find(i));
    }
    CHECK(roots.size() >= 2);
    CHECK(some_pair_differs);
    CHECK(some_meets_everywhere);
    // Every mode differs from every other in some pair.
    for (std::size_t a = 0; a < model.modes().size(); ++a) {
        for (std::size_t b = a + 1; b < model.modes().size(); ++b) {
            bool differ = false;
            for (std::size_t i = 0; i < n; ++i) {
                for (std::size_t j = i + 1; j < n; ++j) {
                    differ = differ || model.relation(a, i, j) != model.relation(b, i, j);
                }
            }
            CHECK(differ);
        }
    }
    // A few facts the header documents and learning tests rely on.
    CHECK(model.relation(0, 1, 5) == relation::contains);
    CHECK(model.relation(1, 1, 5) == relation::started_by);
    CHECK(model.relation(2, 6, 7) == relation::after);
    CHECK(model.relation(0, 3, 11) == relation::contains);
    CHECK(model.relation(0, 1, 2) == relation::before);

    const tempo::task_demonstrations runs = tempo::generate_demonstrations(model, 50, 1);
    CHECK(runs.name == "prepare cereals");
    CHECK_NOTHROW(tempo::validate(runs));
}

TEST_SUITE_END();

} // namespace tempo_tests::synth
