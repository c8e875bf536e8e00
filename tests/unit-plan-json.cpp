// Tests of io/plan_json.hpp: the tempo.plan and tempo.assignments formats. Round trips through
// memory, text and files with exact doubles (random plans included); the documented examples;
// one case per malformed field checking that the message names source and JSON pointer; plans
// whose times contradict their relations, for every pair and every wrong relation; and, as an
// oracle for the consistency check, atomic networks realisable by intervals on a small grid
// (exactly A055203's 409 of the 2197 on three actions) against what the writer accepts.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/io/plan_json.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/timing/relation_of.hpp"

#include "support/errors.hpp"
#include "support/files.hpp"
#include "support/text.hpp"

namespace tempo_tests::plan_json {

TEST_SUITE_BEGIN("plan-json");

namespace {

namespace fs = std::filesystem;
using tempo::allen::relation;
using tempo::testing::contains;
using tempo::testing::input_error_message;
using tempo::testing::scratch_folder;
using tempo::testing::write_file;
using json = nlohmann::json;
using network = tempo::constraint_network<tempo::interval_algebra>;
using assignment = tempo::scored_assignment<tempo::interval_algebra>;

struct action_spec {
    tempo::hand performer;
    std::string verb;
    std::string object;
    std::size_t subtask;
    double start;
    double end;
};

/// A plan of the given actions whose relations are the ones their times have, which is what
/// the reader checks (same function, same tolerance).
tempo::plan plan_of(const std::vector<action_spec>& specs, std::vector<double> scores) {
    tempo::plan result;
    for (std::size_t a = 0; a < specs.size(); ++a) {
        const action_spec& spec = specs[a];
        const tempo::action what{spec.verb, spec.object};
        result.actions.push_back(
            {a,
             std::string(tempo::to_string(spec.performer)) + ": " + what.label(),
             what,
             spec.performer,
             spec.subtask,
             {spec.start, spec.end}});
    }
    result.relations = network(specs.size());
    for (std::size_t i = 0; i < specs.size(); ++i) {
        for (std::size_t j = i + 1; j < specs.size(); ++j) {
            result.relations.set(
                i, j,
                tempo::allen::relation_set{tempo::allen::relation_of(
                    result.actions[i].time, result.actions[j].time, tempo::plan_time_tolerance)});
        }
    }
    result.scores = std::move(scores);
    return result;
}

using tempo::hand;

tempo::plan cereal_plan() {
    return plan_of({{hand::left, "hold", "bowl", 0, 0.0, 4.1},
                    {hand::right, "grasp", "cereals", 0, 0.5, 1.5},
                    {hand::right, "pour", "cereals", 0, 1.5, 4.1},
                    {hand::left, "place", "bowl", 1, 5.1, 6.0},
                    {hand::right, "place", "cereals", 1, 5.1, 5.5},
                    {hand::right, "wipe", "", 1, 6.0, 7.25}},
                   {3.2, 0.5});
}

/// Times and names that stress the shortest-form number output and the string escapes.
/// An awkward plan is also one of a task mode.
tempo::plan awkward_plan() {
    tempo::plan result =
        plan_of({{hand::left, "schütten", "Müsli 🥣", 0, 0.1 + 0.2, 1.0 / 3.0 + 1.0},
                 {hand::right, "hold", "\"bowl\"\t\\", 0, 1e-3 / 7.0, 2.0 / 3.0},
                 {hand::right, "place", "", 1, 1e5 / 7.0, 1e5 / 7.0 + 1e-3},
                 {hand::left, "準備", "x", 1, 1e5 / 7.0 + 0.125, 1e300}},
                {-0.0, 1.0 / 3.0});
    result.actions[0].label = "";
    result.actions[2].label = "a label that says \"whatever\"\n";
    result.mode = tempo::plan_mode{3, 19, 60};
    tempo::shown_timing shown;
    shown.low_quantile = 0.1 + 0.2;
    shown.high_quantile = 2.0 / 3.0;
    shown.length = {1.0 / 3.0, 0.5, 1e300, 19};
    shown.durations = {{0.0, 0.0, 0.0, 1},
                       {1e-3 / 7.0, 0.1 + 0.2, 1.0, 19},
                       {1.0, 1.0, 1.0 / 0.3, 2},
                       {0.125, 1e5 / 7.0, 1e300, 7}};
    result.shown = shown;
    result.chains = tempo::chain_membership{2, {0, 0, 1, 1}, {{0}, {0, 1}, {1}, {1}}};
    return result;
}

/// A valid "chain_subtasks" member for the six actions of cereal_plan: the bowl's hold spans
/// both subtasks.
json cereal_chains() {
    return {
        {"count", 2}, {"home", {0, 0, 0, 1, 1, 1}}, {"spans", {{0, 1}, {0}, {0}, {1}, {1}, {1}}}};
}

/// A valid "shown" member for the six actions of cereal_plan.
json cereal_shown() {
    json durations = json::array();
    for (int a = 0; a < 6; ++a) {
        durations.push_back({{"low", 0.5}, {"median", 1.0}, {"high", 2.0}, {"demonstrations", 6}});
    }
    return {{"quantiles", {0.1, 0.9}},
            {"length", {{"low", 5.0}, {"median", 6.0}, {"high", 7.0}, {"demonstrations", 6}}},
            {"durations", durations}};
}

/// Random plans: up to 3 subtasks laid out in order, per hand random sequences with exact
/// meets, equal starts across hands, and times on no grid; indices shuffled across hands.
tempo::plan random_plan(std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::uniform_int_distribution<int> subtask_count(1, 3);
    std::uniform_int_distribution<int> per_hand(0, 3);
    std::uniform_real_distribution<double> length(0.01, 2.0);
    std::uniform_real_distribution<double> gap(0.01, 1.0);
    std::uniform_real_distribution<double> score(-5.0, 5.0);
    std::bernoulli_distribution exact(0.3);
    std::vector<action_spec> specs;
    std::vector<double> scores;
    double clock = std::uniform_real_distribution<double>(0.0, 2.0)(random);
    const int subtasks = subtask_count(random);
    for (int s = 0; s < subtasks; ++s) {
        double subtask_end = clock;
        for (const hand h : tempo::both_hands) {
            double time = exact(random) ? clock : clock + gap(random);
            const int count = per_hand(random);
            for (int k = 0; k < count; ++k) {
                const double end = time + length(random);
                specs.push_back({h, "verb" + std::to_string(k), k % 2 == 0 ? "thing" : "",
                                 std::size_t(s), time, end});
                subtask_end = std::max(subtask_end, end);
                time = exact(random) ? end : end + gap(random);
            }
        }
        scores.push_back(score(random));
        clock = subtask_end + gap(random);
    }
    std::shuffle(specs.begin(), specs.end(), random);
    return plan_of(specs, scores);
}

void check_same_plan(const tempo::plan& read, const tempo::plan& written) {
    REQUIRE(read.actions.size() == written.actions.size());
    for (std::size_t a = 0; a < read.actions.size(); ++a) {
        CAPTURE(a);
        const tempo::planned_action& x = read.actions[a];
        const tempo::planned_action& y = written.actions[a];
        CHECK(x.action == y.action);
        CHECK(x.label == y.label);
        CHECK(x.what == y.what);
        CHECK(x.performer == y.performer);
        CHECK(x.subtask == y.subtask);
        // Exact, bit for bit: the shortest form must read back as the same double.
        CHECK(x.time == y.time);
        CHECK(std::signbit(x.time.start) == std::signbit(y.time.start));
    }
    CHECK(read.mode == written.mode);
    CHECK(read.shown == written.shown);
    CHECK(read.chains == written.chains);
    CHECK(read.relations == written.relations);
    REQUIRE(read.scores.size() == written.scores.size());
    for (std::size_t s = 0; s < read.scores.size(); ++s) {
        CHECK(read.scores[s] == written.scores[s]);
        CHECK(std::signbit(read.scores[s]) == std::signbit(written.scores[s]));
    }
}

constexpr std::string_view documented_plan =
    R"({"format": "tempo.plan", "version": 1, "task": "prepare cereals",
 "subtasks": [{"score": 3.2}, {"score": 0.5}],
 "actions": [
   {"action": 0, "label": "left: hold bowl", "verb": "hold", "object": "bowl",
    "hand": "left", "subtask": 0, "start": 0.0, "end": 4.1},
   {"action": 1, "label": "right: pour cereals", "verb": "pour", "object": "cereals",
    "hand": "right", "subtask": 0, "start": 1.0, "end": 4.1},
   {"action": 2, "label": "left: place bowl", "verb": "place", "object": "bowl",
    "hand": "left", "subtask": 1, "start": 5.1, "end": 6.0}],
 "relations": [[0, 1, "fi"], [0, 2, "<"], [1, 2, "<"]]})";

constexpr std::string_view documented_assignments =
    R"({"format": "tempo.assignments", "version": 1,
 "actions": ["left: hold bowl", "right: pour cereals", "left: place bowl"],
 "assignments": [
   {"rank": 0, "score": 3.2, "relations": [[0, 1, "fi"], [0, 2, "m"], [1, 2, "m"]]},
   {"rank": 1, "score": 2.9, "relations": [[0, 1, "di"], [0, 2, "<"], [1, 2, "<"]]}]})";

network atomic_network(std::size_t size, const std::vector<relation>& row_by_row) {
    network result(size);
    std::size_t next = 0;
    for (std::size_t i = 0; i < size; ++i) {
        for (std::size_t j = i + 1; j < size; ++j) {
            result.set(i, j, tempo::allen::relation_set{row_by_row.at(next++)});
        }
    }
    return result;
}

/// The relations, row by row, of every configuration of `size` intervals with integer
/// endpoints in [0, grid): with grid >= 2 * size every configuration occurs up to an
/// order-preserving relabelling, so this is the set of consistent atomic networks.
std::set<std::vector<relation>> realisable_networks(std::size_t size, int grid) {
    std::vector<tempo::interval> spans;
    for (int start = 0; start < grid; ++start) {
        for (int end = start + 1; end < grid; ++end) {
            spans.push_back({double(start), double(end)});
        }
    }
    std::set<std::vector<relation>> found;
    std::vector<std::size_t> chosen(size, 0);
    while (true) {
        std::vector<relation> relations;
        for (std::size_t i = 0; i < size; ++i) {
            for (std::size_t j = i + 1; j < size; ++j) {
                relations.push_back(tempo::allen::relation_of(spans[chosen[i]], spans[chosen[j]]));
            }
        }
        found.insert(std::move(relations));
        std::size_t digit = 0;
        while (digit < size && ++chosen[digit] == spans.size()) {
            chosen[digit++] = 0;
        }
        if (digit == size) {
            return found;
        }
    }
}

struct malformed_case {
    std::string pointer;
    std::string fragment;
    std::function<void(json&)> change;
};

void check_malformed(const json& valid, const std::vector<malformed_case>& cases,
                     const std::function<void(const json&)>& read) {
    for (const malformed_case& entry : cases) {
        json document = valid;
        entry.change(document);
        const std::string message = input_error_message([&] { read(document); });
        CAPTURE(entry.pointer);
        CAPTURE(message);
        CHECK(message.starts_with("case.json: " + entry.pointer + ": "));
        CHECK(contains(message, entry.fragment));
    }
}

} // namespace

TEST_CASE("plan json: the documented example reads as documented") {
    std::string task;
    const tempo::plan read = tempo::parse_plan(documented_plan, "example.json", &task);
    CHECK(task == "prepare cereals");
    const tempo::plan expected = plan_of({{hand::left, "hold", "bowl", 0, 0.0, 4.1},
                                          {hand::right, "pour", "cereals", 0, 1.0, 4.1},
                                          {hand::left, "place", "bowl", 1, 5.1, 6.0}},
                                         {3.2, 0.5});
    check_same_plan(read, expected);
    CHECK(read.relations(0, 1).front() == relation::finished_by);
    CHECK(read.sequence(hand::left) == std::vector<std::size_t>{0, 2});

    std::vector<std::string> labels;
    const std::vector<assignment> ranked =
        tempo::parse_assignments(documented_assignments, "example.json", &labels);
    CHECK(labels ==
          std::vector<std::string>{"left: hold bowl", "right: pour cereals", "left: place bowl"});
    REQUIRE(ranked.size() == 2);
    CHECK(ranked[0].score == 3.2);
    CHECK(ranked[0].network ==
          atomic_network(3, {relation::finished_by, relation::meets, relation::meets}));
    CHECK(ranked[1].relation(0, 1) == relation::contains);
    CHECK(ranked[1].relation(2, 0) == relation::after);
}

TEST_CASE("plan json: write then read returns an equal plan, awkward values included") {
    scratch_folder folder;
    for (const tempo::plan& original : {cereal_plan(), awkward_plan(), tempo::plan{}}) {
        const std::string task_name = "Müsli zubereiten — \"準備\"";
        const json document = tempo::to_json(original, task_name);
        std::string task;
        check_same_plan(tempo::plan_from_json(document, "memory", &task), original);
        CHECK(task == task_name);
        // The laid-out text is the same document as to_json's.
        const std::string text = tempo::dump_plan(original, task_name);
        CHECK(json::parse(text) == document);
        CHECK(text.ends_with("\n}\n"));

        const fs::path file = folder.path() / "plan.json";
        tempo::write_plan(file, original, task_name);
        task.clear();
        check_same_plan(tempo::read_plan(file, &task), original);
        CHECK(task == task_name);
        CHECK_FALSE(fs::exists(folder.path() / "plan.json.tmp"));
        CHECK(tempo::read_plan(file).actions.size() == original.actions.size());
    }
    // The written document carries the header and omits empty objects.
    const json document = tempo::to_json(cereal_plan(), "t");
    CHECK(document["format"] == "tempo.plan");
    CHECK(document["version"] == 1);
    CHECK_FALSE(document["actions"][5].contains("object"));
    CHECK(document["actions"][4]["object"] == "cereals");
    CHECK(document["relations"].size() == 15);
}

TEST_CASE("plan json: random plans round-trip exactly through text") {
    std::size_t pairs = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        CAPTURE(seed);
        const tempo::plan original = random_plan(seed);
        pairs += original.actions.size() *
                 (original.actions.size() - (original.actions.empty() ? 0 : 1)) / 2;
        std::string task;
        check_same_plan(tempo::parse_plan(tempo::dump_plan(original, "random"), "r.json", &task),
                        original);
        CHECK(task == "random");
    }
    CHECK(pairs > 300); // the generator is not degenerate
}

TEST_CASE("plan json: format and version may be left out, long relation names are read") {
    json document = json::parse(documented_plan);
    document.erase("format");
    document.erase("version");
    document["relations"][0][2] = "finished-by";
    document["relations"][1][2] = "before";
    const tempo::plan read = tempo::plan_from_json(document, "x.json");
    CHECK(read.relations(0, 1).front() == relation::finished_by);
    CHECK(read.relations(0, 2).front() == relation::before);
    // Pairs may come in any order.
    document["relations"] = json::parse(R"([[1, 2, "<"], [0, 2, "<"], [0, 1, "fi"]])");
    CHECK(tempo::plan_from_json(document, "x.json").relations == read.relations);
}

TEST_CASE("plan json: every malformed plan field is reported with source and JSON pointer") {
    const json valid = tempo::to_json(cereal_plan(), "prepare cereals");
    json with_shown = valid;
    with_shown["shown"] = cereal_shown();
    CHECK(tempo::plan_from_json(with_shown, "case.json").shown->durations.size() == 6);
    json with_chains = valid;
    with_chains["chain_subtasks"] = cereal_chains();
    CHECK(tempo::plan_from_json(with_chains, "case.json").chains->spanning(0));
    // Relations, row by row: (0,1)=0 (0,2)=1 (0,3)=2 (0,4)=3 (0,5)=4 (1,2)=5 (1,3)=6 (1,4)=7
    // (1,5)=8 (2,3)=9 (2,4)=10 (2,5)=11 (3,4)=12 (3,5)=13 (4,5)=14.
    const std::vector<malformed_case> cases = {
        {"top level", "expected an object, got array", [](json& d) { d = json::array(); }},
        {"top level", "unknown member \"extra\"", [](json& d) { d["extra"] = 1; }},
        {"top level", "missing member \"task\"", [](json& d) { d.erase("task"); }},
        {"/mode", "a mode of 0 of 60 demonstrations (it needs 1 to all of them)",
         [](json& d) { d["mode"] = {{"mode", 0}, {"demonstrations", 0}, {"of", 60}}; }},
        {"/mode", "a mode of 61 of 60 demonstrations",
         [](json& d) { d["mode"] = {{"mode", 0}, {"demonstrations", 61}, {"of", 60}}; }},
        {"/mode", "missing member \"of\"",
         [](json& d) { d["mode"] = {{"mode", 0}, {"demonstrations", 6}}; }},
        {"/mode/mode", "expected",
         [](json& d) { d["mode"] = {{"mode", -1}, {"demonstrations", 6}, {"of", 6}}; }},
        {"/shown", "missing member \"durations\"",
         [](json& d) {
             d["shown"] = cereal_shown();
             d["shown"].erase("durations");
         }},
        {"/shown/durations", "5 ranges for 6 actions",
         [](json& d) {
             d["shown"] = cereal_shown();
             d["shown"]["durations"].erase(0);
         }},
        {"/shown/quantiles", "[0.9, 0.1] must satisfy 0 <= low <= high <= 1",
         [](json& d) {
             d["shown"] = cereal_shown();
             d["shown"]["quantiles"] = {0.9, 0.1};
         }},
        {"/shown/quantiles", "expected [low, high], got 3 numbers",
         [](json& d) {
             d["shown"] = cereal_shown();
             d["shown"]["quantiles"] = {0.1, 0.5, 0.9};
         }},
        {"/shown/durations/2",
         "low 0.5, median 0.25 and high 2 must satisfy 0 <= low <= "
         "median <= high",
         [](json& d) {
             d["shown"] = cereal_shown();
             d["shown"]["durations"][2]["median"] = 0.25;
         }},
        {"/shown/durations/3/demonstrations", "a range over 0 demonstrations (at least 1 needed)",
         [](json& d) {
             d["shown"] = cereal_shown();
             d["shown"]["durations"][3]["demonstrations"] = 0;
         }},
        {"/shown/length", "unknown member \"mean\"",
         [](json& d) {
             d["shown"] = cereal_shown();
             d["shown"]["length"]["mean"] = 6.0;
         }},
        {"/shown/length/high", "expected a number, got string",
         [](json& d) {
             d["shown"] = cereal_shown();
             d["shown"]["length"]["high"] = "long";
         }},
        {"/chain_subtasks", "missing member \"spans\"",
         [](json& d) {
             d["chain_subtasks"] = cereal_chains();
             d["chain_subtasks"].erase("spans");
         }},
        {"/chain_subtasks/home", "5 entries for 6 actions (one per action)",
         [](json& d) {
             d["chain_subtasks"] = cereal_chains();
             d["chain_subtasks"]["home"].erase(5);
         }},
        {"/chain_subtasks/home/2", "subtask 2 is out of range (count 2)",
         [](json& d) {
             d["chain_subtasks"] = cereal_chains();
             d["chain_subtasks"]["home"][2] = 2;
         }},
        {"/chain_subtasks/spans/0/1", "out of range or out of order",
         [](json& d) {
             d["chain_subtasks"] = cereal_chains();
             d["chain_subtasks"]["spans"][0] = {1, 0};
         }},
        {"/chain_subtasks/spans/3", "do not hold the action's home subtask 1",
         [](json& d) {
             d["chain_subtasks"] = cereal_chains();
             d["chain_subtasks"]["spans"][3] = {0};
         }},
        {"/chain_subtasks/count", "subtask 2 is the home of no action",
         [](json& d) {
             d["chain_subtasks"] = cereal_chains();
             d["chain_subtasks"]["count"] = 3;
         }},
        {"top level", "missing member \"subtasks\"", [](json& d) { d.erase("subtasks"); }},
        {"top level", "missing member \"actions\"", [](json& d) { d.erase("actions"); }},
        {"top level", "missing member \"relations\"", [](json& d) { d.erase("relations"); }},
        {"/format", "unknown format \"tempo.demonstrations\" (expected \"tempo.plan\")",
         [](json& d) { d["format"] = "tempo.demonstrations"; }},
        {"/format", "expected a string, got number 3", [](json& d) { d["format"] = 3; }},
        {"/version", "unsupported version 2", [](json& d) { d["version"] = 2; }},
        {"/version", "expected an integer, got string \"1\"", [](json& d) { d["version"] = "1"; }},
        {"/task", "expected a string, got number 7", [](json& d) { d["task"] = 7; }},
        {"/subtasks", "expected an array, got string", [](json& d) { d["subtasks"] = "x"; }},
        {"/subtasks/1", "expected an object, got number 3", [](json& d) { d["subtasks"][1] = 3; }},
        {"/subtasks/0", "unknown member \"weight\"",
         [](json& d) { d["subtasks"][0]["weight"] = 1; }},
        {"/subtasks/0", "missing member \"score\"",
         [](json& d) { d["subtasks"][0].erase("score"); }},
        {"/subtasks/1/score", "expected a number, got string \"high\"",
         [](json& d) { d["subtasks"][1]["score"] = "high"; }},
        {"/subtasks/1/score", "the number inf is not finite",
         [](json& d) { d["subtasks"][1]["score"] = std::numeric_limits<double>::infinity(); }},
        {"/actions/3/subtask", "subtask 1 is out of range (there are 1 subtasks)",
         [](json& d) { d["subtasks"].erase(1); }},
        {"/actions", "expected an array, got object",
         [](json& d) { d["actions"] = json::object(); }},
        {"/actions/2", "expected an object, got string \"a\"",
         [](json& d) { d["actions"][2] = "a"; }},
        {"/actions/2", "unknown member \"duration\"",
         [](json& d) { d["actions"][2]["duration"] = 1; }},
        {"/actions/2", "missing member \"action\"",
         [](json& d) { d["actions"][2].erase("action"); }},
        {"/actions/2/action", "expected a non-negative integer, got number -1",
         [](json& d) { d["actions"][2]["action"] = -1; }},
        {"/actions/2/action", "expected a non-negative integer, got number 2.0",
         [](json& d) { d["actions"][2]["action"] = 2.0; }},
        {"/actions/2/action", "expected 2, got 3", [](json& d) { d["actions"][2]["action"] = 3; }},
        {"/actions/1/action", "expected 1, got 2 (actions are listed by index, each once)",
         [](json& d) { std::swap(d["actions"][1], d["actions"][2]); }},
        {"/actions/6/action", "expected 6, got 0",
         [](json& d) { d["actions"].push_back(d["actions"][0]); }},
        {"/relations/4/1", "action 5 is out of range (there are 5 actions)",
         [](json& d) { d["actions"].erase(5); }},
        {"/actions/2", "missing member \"label\"", [](json& d) { d["actions"][2].erase("label"); }},
        {"/actions/2/label", "expected a string, got number 5",
         [](json& d) { d["actions"][2]["label"] = 5; }},
        {"/actions/2", "missing member \"verb\"", [](json& d) { d["actions"][2].erase("verb"); }},
        {"/actions/2/verb", "the verb is empty", [](json& d) { d["actions"][2]["verb"] = ""; }},
        {"/actions/2/object", "expected a string, got number 3",
         [](json& d) { d["actions"][2]["object"] = 3; }},
        {"/actions/2", "missing member \"hand\"", [](json& d) { d["actions"][2].erase("hand"); }},
        {"/actions/2/hand", "unknown hand \"middle\" (expected \"left\" or \"right\")",
         [](json& d) { d["actions"][2]["hand"] = "middle"; }},
        {"/actions/2/hand", "expected a string, got number 0",
         [](json& d) { d["actions"][2]["hand"] = 0; }},
        {"/actions/2", "missing member \"subtask\"",
         [](json& d) { d["actions"][2].erase("subtask"); }},
        {"/actions/2/subtask", "expected a non-negative integer, got string \"0\"",
         [](json& d) { d["actions"][2]["subtask"] = "0"; }},
        {"/actions/2/subtask", "subtask 2 is out of range (there are 2 subtasks)",
         [](json& d) { d["actions"][2]["subtask"] = 2; }},
        {"/actions/2", "missing member \"start\"", [](json& d) { d["actions"][2].erase("start"); }},
        {"/actions/2/start", "expected a number, got string \"1.5s\"",
         [](json& d) { d["actions"][2]["start"] = "1.5s"; }},
        {"/actions/2/start", "the number -inf is not finite",
         [](json& d) { d["actions"][2]["start"] = -std::numeric_limits<double>::infinity(); }},
        {"/actions/2/end", "expected a number, got null",
         [](json& d) { d["actions"][2]["end"] = nullptr; }},
        {"/actions/2/end", "the end 1.5 is not after the start 1.5",
         [](json& d) { d["actions"][2]["end"] = 1.5; }},
        {"/actions/2/end", "the end 1 is not after the start 1.5",
         [](json& d) { d["actions"][2]["end"] = 1; }},
        {"/actions/2",
         "action 2 (right: pour cereals) = [1.4, 4.1] overlaps action 1 (right: grasp cereals) = "
         "[0.5, 1.5] of the same hand (right): 1 \"o\" (overlaps) 2",
         [](json& d) { d["actions"][2]["start"] = 1.4; }},
        {"/actions/4", "of the same hand (right): 2 \"fi\" (finished-by) 4",
         [](json& d) {
             d["actions"][4]["start"] = 3.0;
             d["actions"][4]["end"] = 4.1;
             d["actions"][4]["subtask"] = 0;
         }},
        {"/relations", "expected an array, got string", [](json& d) { d["relations"] = "x"; }},
        {"/relations/3", "expected an array, got string",
         [](json& d) { d["relations"][3] = "0<4"; }},
        {"/relations/3", "expected 3 entries, got 2",
         [](json& d) { d["relations"][3] = json::array({0, 4}); }},
        {"/relations/3/0", "expected a non-negative integer, got string \"0\"",
         [](json& d) { d["relations"][3][0] = "0"; }},
        {"/relations/3/1", "action 9 is out of range (there are 6 actions)",
         [](json& d) { d["relations"][3][1] = 9; }},
        {"/relations/3", "the pair (4, 0) must name the lower action first",
         [](json& d) { d["relations"][3] = json::array({4, 0, ">"}); }},
        {"/relations/3", "the pair (4, 4) must name the lower action first",
         [](json& d) { d["relations"][3] = json::array({4, 4, "="}); }},
        {"/relations/3/2", "unknown Allen relation \"before-ish\"",
         [](json& d) { d["relations"][3][2] = "before-ish"; }},
        {"/relations/3/2", "expected a string, got number 1",
         [](json& d) { d["relations"][3][2] = 1; }},
        {"/relations/15", "repeats the pair (0, 1) of /relations/0",
         [](json& d) { d["relations"].push_back(d["relations"][0]); }},
        {"/relations/7", "repeats the pair (0, 1) of /relations/0",
         [](json& d) { d["relations"][7] = d["relations"][0]; }},
        {"/relations", "the pair (1, 4) is missing (every pair of actions i < j is listed once)",
         [](json& d) { d["relations"].erase(7); }},
        {"/relations", "the pair (0, 1) is missing",
         [](json& d) { d["relations"] = json::array(); }},
        {"/relations/12",
         "the times give actions 3 (left: place bowl) = [5.1, 6] and 4 (right: place cereals) = "
         "[5.1, 5.5] the relation \"si\" (started-by), not the stated \"=\" (equals)",
         [](json& d) { d["relations"][12][2] = "="; }},
        {"/relations/0",
         "actions 0 (subtask 0) and 1 (subtask 1) belong to different subtasks, so the action of "
         "the earlier subtask must be before or meet the other, but the relation is \"di\"",
         [](json& d) { d["actions"][1]["subtask"] = 1; }},
        {"/relations/2", "actions 0 (subtask 1) and 3 (subtask 0) belong to different subtasks",
         [](json& d) {
             for (json& action : d["actions"]) {
                 action["subtask"] = action["subtask"] == 0 ? 1 : 0;
             }
         }},
    };
    check_malformed(valid, cases, [](const json& document) {
        static_cast<void>(tempo::plan_from_json(document, "case.json"));
    });
    // Meeting across subtasks is precedence too.
    json meeting = valid;
    meeting["actions"][3]["start"] = 4.1;
    meeting["relations"][2][2] = "m";
    meeting["relations"][9][2] = "m";
    meeting["relations"][12][2] = "di";
    CHECK(tempo::plan_from_json(meeting, "case.json").relations(2, 3).front() == relation::meets);
}

TEST_CASE("plan json: times that contradict any stated relation are rejected naming the pair") {
    const tempo::plan original = cereal_plan();
    const json valid = tempo::to_json(original, "t");
    std::size_t rejected = 0;
    for (std::size_t entry = 0; entry < valid["relations"].size(); ++entry) {
        const std::size_t i = valid["relations"][entry][0];
        const std::size_t j = valid["relations"][entry][1];
        const relation realised = original.relations(i, j).front();
        for (const relation stated : tempo::allen::all_relations) {
            if (stated == realised) {
                continue;
            }
            json document = valid;
            document["relations"][entry][2] = tempo::allen::short_name(stated);
            const std::string message = input_error_message(
                [&] { static_cast<void>(tempo::plan_from_json(document, "p.json")); });
            CAPTURE(message);
            CHECK(message.starts_with("p.json: /relations/" + std::to_string(entry) +
                                      ": the times give actions " + std::to_string(i) + " (" +
                                      original.actions[i].label + ")"));
            CHECK(contains(message,
                           " and " + std::to_string(j) + " (" + original.actions[j].label + ")"));
            CHECK(contains(message, "the relation \"" +
                                        std::string(tempo::allen::short_name(realised)) + "\""));
            CHECK(contains(message, "not the stated \"" +
                                        std::string(tempo::allen::short_name(stated)) + "\""));
            ++rejected;
        }
    }
    CHECK(rejected == 15 * 12);

    // Within the tolerance a meet is a meet; beyond it, it is not.
    json nearly = valid;
    nearly["actions"][2]["start"] = 1.5 + 0.5 * tempo::plan_time_tolerance;
    CHECK(tempo::plan_from_json(nearly, "p.json").actions[2].time.start ==
          1.5 + 0.5 * tempo::plan_time_tolerance);
    nearly["actions"][2]["start"] = 1.5 + 2 * tempo::plan_time_tolerance;
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::plan_from_json(nearly, "p.json"));
          }).starts_with("p.json: /relations/5: the times give actions 1"));
}

TEST_CASE("plan json: syntax errors and unreadable files are reported with their path") {
    scratch_folder folder;
    CHECK(input_error_message([] {
              static_cast<void>(tempo::parse_plan("{\"task\": ", "s.json"));
          }).starts_with("s.json: invalid JSON at byte "));
    CHECK(input_error_message([] {
              static_cast<void>(tempo::parse_plan("", "e.json"));
          }).starts_with("e.json: invalid JSON at byte 1"));
    const fs::path missing = folder.path() / "missing.json";
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_plan(missing)); }) ==
          missing.string() + ": the file does not exist");
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_assignments(missing)); }) ==
          missing.string() + ": the file does not exist");
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_plan(folder.path())); }) ==
          folder.path().string() + ": is not a regular file");
    const fs::path broken = folder.path() / "broken.json";
    write_file(broken, "{\"format\": \"tempo.plan\", \"task\": [");
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::read_plan(broken));
          }).starts_with(broken.string() + ": invalid JSON at byte "));
    const fs::path wrong = folder.path() / "wrong.json";
    write_file(wrong, documented_assignments);
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_plan(wrong)); }) ==
          wrong.string() +
              ": /format: unknown format \"tempo.assignments\" (expected \"tempo.plan\")");
    // A file's content is checked like a document, naming the file.
    std::string contradicted(documented_plan);
    contradicted.replace(contradicted.find("[0, 1, \"fi\"]"), 12, "[0, 1, \"o\"]");
    write_file(wrong, contradicted);
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::read_plan(wrong));
          }).starts_with(wrong.string() + ": /relations/0: the times give actions 0"));
}

TEST_CASE("plan json: writing refuses what could not be read back and leaves no file") {
    scratch_folder folder;
    const fs::path file = folder.path() / "out.json";
    struct refused_case {
        tempo::plan shown;
        std::string pointer;
        std::string reason;
    };
    std::vector<refused_case> cases;
    {
        tempo::plan shown = cereal_plan();
        shown.relations = network(5);
        cases.push_back(
            {shown, "/relations", "the relation network has 5 variables, but there are 6 actions"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.relations = network(6);
        cases.push_back(
            {shown, "/relations",
             "the pair (0, 1) holds {<, m, o, fi, di, si, =, s, d, f, oi, mi, >}; a plan "
             "states exactly one relation"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.relations.set(1, 2, tempo::allen::relation_set{relation::before});
        cases.push_back({shown, "/relations/5", "not the stated \"<\" (before)"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.actions[3].action = 4;
        cases.push_back({shown, "/actions/3/action", "expected 3, got 4"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.actions[0].time.start = std::numeric_limits<double>::quiet_NaN();
        cases.push_back({shown, "/actions/0/start", "the number nan is not finite"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.scores[1] = std::numeric_limits<double>::infinity();
        cases.push_back({shown, "/subtasks/1/score", "the number inf is not finite"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.scores.pop_back();
        cases.push_back({shown, "/actions/3/subtask", "out of range (there are 1 subtasks)"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.actions[4].time.start = 3.0;
        shown.actions[4].subtask = 0;
        cases.push_back({shown, "/actions/4", "of the same hand (right)"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.actions[2].label = "bad \xc3";
        cases.push_back({shown, "/actions/2/label", "the text is not valid UTF-8"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.actions[5].what.object = "\xff";
        cases.push_back({shown, "/actions/5/object", "the text is not valid UTF-8"});
    }
    {
        tempo::plan shown = cereal_plan();
        shown.actions[1].what.verb.clear();
        cases.push_back({shown, "/actions/1/verb", "the verb is empty"});
    }
    for (const refused_case& entry : cases) {
        const std::string in_memory =
            input_error_message([&] { static_cast<void>(tempo::to_json(entry.shown, "t")); });
        CAPTURE(in_memory);
        CHECK(in_memory.starts_with(entry.pointer + ": "));
        CHECK(contains(in_memory, entry.reason));
        CHECK(input_error_message([&] { static_cast<void>(tempo::dump_plan(entry.shown, "t")); }) ==
              in_memory);
        CHECK(input_error_message([&] { tempo::write_plan(file, entry.shown, "t"); }) ==
              file.string() + ": cannot write: " + in_memory);
        CHECK_FALSE(fs::exists(file));
    }
    CHECK(input_error_message([] { static_cast<void>(tempo::to_json(cereal_plan(), "\xfe")); }) ==
          "/task: the text is not valid UTF-8");
    const fs::path unwritable = folder.path() / "no such folder" / "out.json";
    CHECK(input_error_message([&] { tempo::write_plan(unwritable, cereal_plan(), "t"); }) ==
          unwritable.string() + ": cannot be opened for writing");
    CHECK(input_error_message([&] { tempo::write_assignments(unwritable, {}, {}); }) ==
          unwritable.string() + ": cannot be opened for writing");
    CHECK_FALSE(fs::exists(unwritable.parent_path()));
    // Replacing a file that exists leaves only the new content.
    tempo::write_plan(file, awkward_plan(), "first");
    tempo::write_plan(file, cereal_plan(), "second");
    std::string task;
    check_same_plan(tempo::read_plan(file, &task), cereal_plan());
    CHECK(task == "second");
    // A failed write leaves the previous file as it was.
    CHECK(input_error_message([&] {
              tempo::write_plan(file, cases.front().shown, "third");
          }).starts_with(file.string() + ": cannot write: "));
    check_same_plan(tempo::read_plan(file, &task), cereal_plan());
    CHECK(task == "second");
}

TEST_CASE("plan json: ranked assignments round-trip exactly through memory, text and files") {
    scratch_folder folder;
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    std::uniform_real_distribution<double> length(0.1, 3.0);
    for (std::size_t size = 0; size <= 6; ++size) {
        CAPTURE(size);
        std::vector<std::string> labels;
        for (std::size_t a = 0; a < size; ++a) {
            labels.push_back(a % 2 == 0 ? "left: hold \"bowl\" " + std::to_string(a)
                                        : "right: schütten " + std::to_string(a));
        }
        // Networks of random (or snapped, so that equalities occur) intervals are consistent.
        std::vector<assignment> ranked;
        double score = 10.0 / 3.0;
        for (int k = 0; k < 5; ++k) {
            std::vector<tempo::interval> spans;
            for (std::size_t a = 0; a < size; ++a) {
                const double start =
                    k % 2 == 0 ? std::round(coordinate(random)) : coordinate(random);
                spans.push_back({start, k % 2 == 0 ? start + std::round(length(random)) + 1.0
                                                   : start + length(random)});
            }
            network relations(size);
            for (std::size_t i = 0; i < size; ++i) {
                for (std::size_t j = i + 1; j < size; ++j) {
                    relations.set(
                        i, j,
                        tempo::allen::relation_set{tempo::allen::relation_of(spans[i], spans[j])});
                }
            }
            ranked.push_back({relations, score});
            score -= k == 2 ? 0.0 : 0.1; // ties are allowed
        }
        const json document = tempo::assignments_to_json(ranked, labels);
        std::vector<std::string> read_labels;
        CHECK(tempo::assignments_from_json(document, "m", &read_labels) == ranked);
        CHECK(read_labels == labels);
        const std::string text = tempo::dump_assignments(ranked, labels);
        CHECK(json::parse(text) == document);
        CHECK(tempo::parse_assignments(text, "t") == ranked);
        const fs::path file = folder.path() / "ranked.json";
        tempo::write_assignments(file, ranked, labels);
        read_labels.clear();
        CHECK(tempo::read_assignments(file, &read_labels) == ranked);
        CHECK(read_labels == labels);
        CHECK(document["assignments"][3]["rank"] == 3);
    }
    CHECK(tempo::dump_assignments({}, {}) ==
          "{\n  \"format\": \"tempo.assignments\",\n  \"version\": 1,\n  \"actions\": [],\n"
          "  \"assignments\": []\n}\n");
}

TEST_CASE("plan json: of the 2197 atomic networks on three actions exactly the 409 realisable "
          "ones are written") {
    const std::set<std::vector<relation>> realisable = realisable_networks(3, 6);
    REQUIRE(realisable.size() == 409); // A055203(3): the oracle itself is complete
    const std::vector<std::string> labels = {"a", "b", "c"};
    std::size_t written = 0;
    for (const relation first : tempo::allen::all_relations) {
        for (const relation second : tempo::allen::all_relations) {
            for (const relation third : tempo::allen::all_relations) {
                const std::vector<relation> relations = {first, second, third};
                const std::vector<assignment> ranked = {{atomic_network(3, relations), 1.5}};
                CAPTURE(tempo::allen::short_name(first));
                CAPTURE(tempo::allen::short_name(second));
                CAPTURE(tempo::allen::short_name(third));
                if (realisable.contains(relations)) {
                    CHECK(tempo::assignments_from_json(tempo::assignments_to_json(ranked, labels),
                                                       "") == ranked);
                    ++written;
                    continue;
                }
                const std::string message = input_error_message(
                    [&] { static_cast<void>(tempo::assignments_to_json(ranked, labels)); });
                CHECK(message.starts_with("/assignments/0/relations/"));
                CHECK(contains(message, "the relations are inconsistent"));
                CHECK(contains(message, "allow only {"));
            }
        }
    }
    CHECK(written == 409);
}

TEST_CASE("plan json: random atomic networks on four actions are read iff realisable") {
    const std::set<std::vector<relation>> realisable = realisable_networks(4, 8);
    REQUIRE(realisable.size() == 23917); // A055203(4)
    std::mt19937_64 random(11);
    std::uniform_int_distribution<std::size_t> pick(0, tempo::allen::relation_count - 1);
    const std::vector<std::string> labels = {"a", "b", "c", "d"};
    std::vector<std::vector<relation>> samples(realisable.begin(), realisable.end());
    std::shuffle(samples.begin(), samples.end(), random);
    samples.resize(300);
    for (int k = 0; k < 1500; ++k) {
        std::vector<relation> relations;
        for (int pair = 0; pair < 6; ++pair) {
            relations.push_back(tempo::allen::all_relations[pick(random)]);
        }
        samples.push_back(std::move(relations));
    }
    std::size_t inconsistent = 0;
    for (const std::vector<relation>& relations : samples) {
        json ranked_entry = json::object();
        ranked_entry["rank"] = 0;
        ranked_entry["score"] = 0.0;
        ranked_entry["relations"] = json::array();
        json document = json::object();
        document["actions"] = labels;
        document["assignments"] = json::array();
        document["assignments"].push_back(std::move(ranked_entry));
        json& entries = document["assignments"][0]["relations"];
        std::size_t next = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            for (std::size_t j = i + 1; j < 4; ++j) {
                entries.push_back(
                    json::array({i, j, std::string(tempo::allen::short_name(relations[next++]))}));
            }
        }
        const std::string message = input_error_message(
            [&] { static_cast<void>(tempo::assignments_from_json(document, "four.json")); });
        if (realisable.contains(relations)) {
            CHECK(message == "no input_error");
            continue;
        }
        ++inconsistent;
        // The pointer names an entry; the message names that entry's pair and labels.
        const std::string prefix = "four.json: /assignments/0/relations/";
        REQUIRE(message.starts_with(prefix));
        const std::size_t entry = std::stoul(message.substr(prefix.size()));
        REQUIRE(entry < 6);
        const std::size_t i = entries[entry][0];
        const std::size_t j = entries[entry][1];
        CAPTURE(message);
        CHECK(contains(message, "actions " + std::to_string(i) + " (" + labels[i] + ") and " +
                                    std::to_string(j) + " (" + labels[j] + "), stated \"" +
                                    entries[entry][2].get<std::string>() + "\""));
    }
    CHECK(inconsistent > 1000); // most random networks on four intervals are inconsistent
}

TEST_CASE("plan json: an inconsistent assignment names the pair and a triangle") {
    json document = json::parse(documented_assignments);
    document["assignments"][1]["relations"] =
        json::parse(R"([[0, 1, "<"], [0, 2, ">"], [1, 2, "<"]])");
    const std::string message = input_error_message(
        [&] { static_cast<void>(tempo::assignments_from_json(document, "a.json")); });
    CAPTURE(message);
    CHECK(message.starts_with("a.json: /assignments/1/relations/"));
    CHECK(contains(message, "the relations are inconsistent: path consistency leaves no relation "
                            "for actions "));
    // Whichever pair propagation empties, the triangle shown rules out its stated relation.
    CHECK((contains(message, "allow only {<}") || contains(message, "allow only {>}")));
}

TEST_CASE("plan json: every malformed assignments field is reported with source and JSON pointer") {
    const json valid = json::parse(documented_assignments);
    const std::vector<malformed_case> cases = {
        {"top level", "expected an object, got string", [](json& d) { d = "x"; }},
        {"top level", "unknown member \"task\"", [](json& d) { d["task"] = "t"; }},
        {"top level", "missing member \"actions\"", [](json& d) { d.erase("actions"); }},
        {"top level", "missing member \"assignments\"", [](json& d) { d.erase("assignments"); }},
        {"/format", "unknown format \"tempo.plan\" (expected \"tempo.assignments\")",
         [](json& d) { d["format"] = "tempo.plan"; }},
        {"/version", "unsupported version 0", [](json& d) { d["version"] = 0; }},
        {"/actions", "expected an array, got number 3", [](json& d) { d["actions"] = 3; }},
        {"/actions/1", "expected a string, got number 3", [](json& d) { d["actions"][1] = 3; }},
        {"/assignments/0/relations/1/1", "action 2 is out of range (there are 2 actions)",
         [](json& d) { d["actions"].erase(2); }},
        {"/assignments", "expected an array, got object",
         [](json& d) { d["assignments"] = json::object(); }},
        {"/assignments/1", "expected an object, got null",
         [](json& d) { d["assignments"][1] = nullptr; }},
        {"/assignments/1", "unknown member \"scores\"",
         [](json& d) { d["assignments"][1]["scores"] = 1; }},
        {"/assignments/1", "missing member \"rank\"",
         [](json& d) { d["assignments"][1].erase("rank"); }},
        {"/assignments/1", "missing member \"score\"",
         [](json& d) { d["assignments"][1].erase("score"); }},
        {"/assignments/1", "missing member \"relations\"",
         [](json& d) { d["assignments"][1].erase("relations"); }},
        {"/assignments/0/rank", "expected 0, got 1 (the rank is the position in the list)",
         [](json& d) { d["assignments"][0]["rank"] = 1; }},
        {"/assignments/1/rank", "expected a non-negative integer, got number -1",
         [](json& d) { d["assignments"][1]["rank"] = -1; }},
        {"/assignments/1/score", "expected a number, got string \"2.9\"",
         [](json& d) { d["assignments"][1]["score"] = "2.9"; }},
        {"/assignments/1/score",
         "the score 4 is higher than the score 3.2 of rank 0 (assignments are listed best first)",
         [](json& d) { d["assignments"][1]["score"] = 4; }},
        {"/assignments/0/relations", "expected an array, got string",
         [](json& d) { d["assignments"][0]["relations"] = "fi m m"; }},
        {"/assignments/1/relations", "the pair (1, 2) is missing",
         [](json& d) { d["assignments"][1]["relations"].erase(2); }},
        {"/assignments/1/relations/3", "repeats the pair (0, 2) of /assignments/1/relations/1",
         [](json& d) { d["assignments"][1]["relations"].push_back(json::array({0, 2, "<"})); }},
        {"/assignments/1/relations/0/2", "unknown Allen relation \"contains?\"",
         [](json& d) { d["assignments"][1]["relations"][0][2] = "contains?"; }},
        {"/assignments/1/relations/0", "the pair (1, 0) must name the lower action first",
         [](json& d) { d["assignments"][1]["relations"][0] = json::array({1, 0, "d"}); }},
    };
    check_malformed(valid, cases, [](const json& document) {
        static_cast<void>(tempo::assignments_from_json(document, "case.json"));
    });
}

TEST_CASE("plan json: writing assignments refuses what could not be read back") {
    const std::vector<std::string> labels = {"a", "b", "c"};
    const network good = atomic_network(3, {relation::before, relation::before, relation::meets});
    const network contradictory =
        atomic_network(3, {relation::before, relation::after, relation::before});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct refused_case {
        std::vector<assignment> ranked;
        std::vector<std::string> labels;
        std::string message;
    };
    const std::vector<refused_case> cases = {
        {{{good, 1.0}, {network(2), 0.5}},
         labels,
         "/assignments/1/relations: the relation network has 2 variables, but there are 3 actions"},
        {{{network(3), 1.0}},
         labels,
         "/assignments/0/relations: the pair (0, 1) holds {<, m, o, fi, di, si, =, s, d, f, oi, "
         "mi, >}; an assignment states exactly one relation"},
        {{{good, 1.0}, {contradictory, 0.5}}, labels, "/assignments/1/relations/"},
        {{{good, nan}}, labels, "/assignments/0/score: the number nan is not finite"},
        {{{good, 1.0}, {good, 1.5}},
         labels,
         "/assignments/1/score: the score 1.5 is higher than the score 1 of rank 0"},
        {{{good, 1.0}}, {"a", "\xc3\x28", "c"}, "/actions/1: the text is not valid UTF-8"},
    };
    for (const refused_case& entry : cases) {
        const std::string message = input_error_message(
            [&] { static_cast<void>(tempo::assignments_to_json(entry.ranked, entry.labels)); });
        CAPTURE(message);
        CHECK(message.starts_with(entry.message));
        CHECK(input_error_message([&] {
                  static_cast<void>(tempo::dump_assignments(entry.ranked, entry.labels));
              }) == message);
    }
    scratch_folder folder;
    const fs::path file = folder.path() / "ranked.json";
    CHECK(input_error_message([&] {
              tempo::write_assignments(file, cases[2].ranked, labels);
          }).starts_with(file.string() + ": cannot write: /assignments/1/relations/"));
    CHECK_FALSE(fs::exists(file));
}

TEST_SUITE_END();

} // namespace tempo_tests::plan_json
