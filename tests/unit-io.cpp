// Tests of the io/ loaders: the tempo.demonstrations JSON format (round trips, the documented
// example, one test per malformed case checking the message names source and JSON pointer)
// and the KIT Bimanual Actions loaders (synthetic inputs for every error path; on the real
// data, agreement of the per-take JSON, segments.csv and manifest.csv).
#include <doctest/doctest.h>

#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/point_algebra.hpp"
#include "tempo/allen/random_network.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/io/qualitative_network.hpp"
#include "tempo/io/text_file.hpp"
#include "tempo/task/demonstration.hpp"

#include "support/errors.hpp"
#include "support/files.hpp"
#include "support/text.hpp"

namespace tempo_tests::io {

TEST_SUITE_BEGIN("io");

namespace {

namespace fs = std::filesystem;
using tempo::testing::contains;
using tempo::testing::input_error_message;
using tempo::testing::scratch_folder;
using tempo::testing::write_file;

tempo::timed_action act(std::string verb, std::string object, double start, double end) {
    return {{std::move(verb), std::move(object)}, {start, end}};
}

tempo::task_demonstrations awkward_task() {
    tempo::task_demonstrations task;
    task.name = "Müsli zubereiten — 準備";
    tempo::demonstration first;
    first.name = "take \"0\"\t\\ ünïcødé 🥣";
    first.left = {act("hold", "bowl", 0.1 + 0.2, 4.0),
                  act("place", "", 4.0, tempo::max_demonstration_time)};
    first.right = {act("pour", "cereals", 1e-300, 5e-324 + 1.0),
                   act("schütten", "Milch", 1.5, 2.0 / 3.0 + 2.0)};
    tempo::demonstration second;
    second.name = "";
    second.left = {act("approach", "", 0.0, std::nextafter(0.0, 1.0))};
    task.demonstrations = {first, second, tempo::demonstration{"empty hands", {}, {}}};
    return task;
}

/// Random demonstrations with times on no grid, to stress the shortest-form number output.
tempo::task_demonstrations random_task(std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> gap(0.0, 3.0);
    std::uniform_real_distribution<double> length(1e-9, 5.0);
    std::uniform_int_distribution<int> count(0, 6);
    tempo::task_demonstrations task;
    task.name = "random " + std::to_string(seed);
    for (int index = 0; index < 5; ++index) {
        tempo::demonstration demo;
        demo.name = "demo " + std::to_string(index);
        for (const tempo::hand h : tempo::both_hands) {
            double time = gap(random);
            const int actions = count(random);
            for (int position = 0; position < actions; ++position) {
                const double end = time + length(random);
                demo.of(h).push_back(
                    act("verb" + std::to_string(position), position % 2 ? "thing" : "", time, end));
                time = end + (position % 3 == 0 ? 0.0 : gap(random));
            }
        }
        task.demonstrations.push_back(std::move(demo));
    }
    return task;
}

bool same(const tempo::task_demonstrations& a, const tempo::task_demonstrations& b) {
    return a.name == b.name && a.demonstrations == b.demonstrations;
}

constexpr std::string_view documented_example =
    R"({"format": "tempo.demonstrations", "version": 1, "task": "prepare cereals",
 "demonstrations": [
   {"name": "take 0",
    "left":  [{"verb": "hold", "object": "bowl",    "start": 0.5, "end": 4.0}],
    "right": [{"verb": "pour", "object": "cereals", "start": 1.0, "end": 2.5},
              {"verb": "place",                     "start": 2.5, "end": 3.0}]}]})";

/// The documented example with `replacement` put in place of `original` (which must occur).
std::string example_with(std::string_view original, std::string_view replacement) {
    std::string text(documented_example);
    const std::size_t at = text.find(original);
    REQUIRE(at != std::string::npos);
    text.replace(at, original.size(), replacement);
    return text;
}

} // namespace

TEST_CASE("io json: the documented example reads as documented") {
    const tempo::task_demonstrations task =
        tempo::parse_demonstrations(documented_example, "example.json");
    CHECK(task.name == "prepare cereals");
    REQUIRE(task.demonstrations.size() == 1);
    const tempo::demonstration& demo = task.demonstrations[0];
    CHECK(demo.name == "take 0");
    CHECK(demo.left == std::vector<tempo::timed_action>{act("hold", "bowl", 0.5, 4.0)});
    CHECK(demo.right == std::vector<tempo::timed_action>{act("pour", "cereals", 1.0, 2.5),
                                                         act("place", "", 2.5, 3.0)});
}

TEST_CASE("io json: format and version may be left out") {
    const tempo::task_demonstrations task = tempo::parse_demonstrations(
        R"({"task": "t", "demonstrations": [{"name": "d", "left": [], "right": [
            {"verb": "v", "start": 0, "end": 1}]}]})",
        "bare.json");
    REQUIRE(task.demonstrations.size() == 1);
    CHECK(task.demonstrations[0].right == std::vector<tempo::timed_action>{act("v", "", 0, 1)});
    // No demonstration: said while the file is known, not later by the learning.
    CHECK(input_error_message([] {
              static_cast<void>(
                  tempo::parse_demonstrations(R"({"task": "", "demonstrations": []})", "x.json"));
          }) == "x.json: /demonstrations: the array is empty: a task needs at least one "
                "demonstration to learn from");
}

TEST_CASE("io json: write then read returns equal demonstrations, awkward values included") {
    scratch_folder folder;
    const fs::path file = folder.path() / "awkward.json";
    const tempo::task_demonstrations task = awkward_task();
    tempo::write_demonstrations(file, task);
    const tempo::task_demonstrations back = tempo::read_demonstrations(file);
    CHECK(same(back, task));
    CHECK(back.demonstrations[0].right[0].time.start == 1e-300);
    CHECK(back.demonstrations[0].left[0].time.start == 0.1 + 0.2);
    CHECK(back.demonstrations[1].left[0].time.end == std::nextafter(0.0, 1.0));
    CHECK_FALSE(fs::exists(folder.path() / "awkward.json.tmp"));

    // Writing again replaces the file rather than appending to it.
    tempo::write_demonstrations(file, random_task(3));
    CHECK(same(tempo::read_demonstrations(file), random_task(3)));
}

TEST_CASE("io json: to_json and dump_demonstrations round-trip random demonstrations") {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const tempo::task_demonstrations task = random_task(seed);
        CHECK(same(tempo::demonstrations_from_json(tempo::to_json(task), "memory"), task));
        const std::string text = tempo::dump_demonstrations(task);
        CHECK(same(tempo::parse_demonstrations(text, "text"), task));
        // The text and the JSON value describe the same document.
        CHECK(nlohmann::json::parse(text) == tempo::to_json(task));
    }
}

TEST_CASE("io json: the written document carries format, version and omits empty objects") {
    const nlohmann::json document = tempo::to_json(awkward_task());
    CHECK(document.at("format") == "tempo.demonstrations");
    CHECK(document.at("version") == 1);
    const nlohmann::json& place = document.at("demonstrations").at(0).at("left").at(1);
    CHECK_FALSE(place.contains("object"));
    CHECK(document.at("demonstrations").at(0).at("left").at(0).at("object") == "bowl");
}

TEST_CASE("io json: every malformed field is reported with source and JSON pointer") {
    struct malformed_case {
        std::string text;
        std::string pointer;
        std::string reason;
    };
    const std::vector<malformed_case> cases{
        {"[1, 2]", "top level", "expected an object, got array"},
        {example_with(R"("format": "tempo.demonstrations")", R"("format": "tempo.plans")"),
         "/format", "unknown format \"tempo.plans\""},
        {example_with(R"("format": "tempo.demonstrations")", R"("format": 7)"), "/format",
         "expected a string, got number 7"},
        {example_with(R"("version": 1)", R"("version": 2)"), "/version", "unsupported version 2"},
        {example_with(R"("version": 1)", R"("version": "1")"), "/version",
         "expected an integer, got string \"1\""},
        {example_with(R"("version": 1)", R"("version": 1.0)"), "/version",
         "expected an integer, got number"},
        {example_with(R"("task": "prepare cereals",)", ""), "top level", "missing member \"task\""},
        {example_with(R"("task": "prepare cereals")", R"("task": null)"), "/task",
         "expected a string, got null"},
        {example_with(R"("version": 1)", R"("version": 1, "comment": "x")"), "top level",
         "unknown member \"comment\""},
        {R"({"task": "t"})", "top level", "missing member \"demonstrations\""},
        {R"({"task": "t", "demonstrations": {}})", "/demonstrations",
         "expected an array, got object"},
        {R"({"task": "t", "demonstrations": [3]})", "/demonstrations/0",
         "expected an object, got number 3"},
        {example_with(R"("name": "take 0",)", ""), "/demonstrations/0", "missing member \"name\""},
        {example_with(R"("name": "take 0")", R"("name": ["take 0"])"), "/demonstrations/0/name",
         "expected a string, got array"},
        {example_with(
             R"("left":  [{"verb": "hold", "object": "bowl",    "start": 0.5, "end": 4.0}],)", ""),
         "/demonstrations/0", "missing member \"left\""},
        {example_with(R"("left":  [)", R"("left": "none", "unused": [)"), "/demonstrations/0",
         "unknown member \"unused\""},
        {example_with(R"("right": [{"verb": "pour")", R"("right": 5, "x": [{"verb": "pour")"),
         "/demonstrations/0", "unknown member \"x\""},
        {example_with(R"("left":  [{"verb")", R"("left":  [7, {"verb")"),
         "/demonstrations/0/left/0", "expected an object, got number 7"},
        {example_with(R"("verb": "hold", )", ""), "/demonstrations/0/left/0",
         "missing member \"verb\""},
        {example_with(R"("verb": "hold")", R"("verb": "")"), "/demonstrations/0/left/0/verb",
         "the verb is empty"},
        {example_with(R"("verb": "hold")", R"("verb": 1)"), "/demonstrations/0/left/0/verb",
         "expected a string, got number 1"},
        {example_with(R"("object": "bowl")", R"("object": null)"),
         "/demonstrations/0/left/0/object", "expected a string, got null"},
        {example_with(R"("object": "bowl")", R"("objetc": "bowl")"), "/demonstrations/0/left/0",
         "unknown member \"objetc\""},
        {example_with(R"("start": 0.5, )", ""), "/demonstrations/0/left/0",
         "missing member \"start\""},
        {example_with(R"(, "end": 4.0)", ""), "/demonstrations/0/left/0", "missing member \"end\""},
        {example_with(R"("end": 4.0)", R"("end": "4s")"), "/demonstrations/0/left/0/end",
         "expected a number, got string \"4s\""},
        {example_with(R"("end": 4.0)", R"("end": true)"), "/demonstrations/0/left/0/end",
         "expected a number, got boolean true"},
        {example_with(R"("start": 0.5)", R"("start": -0.5)"), "/demonstrations/0/left/0/start",
         "the time -0.5 is negative"},
        {example_with(R"("start": 0.5)", R"("start": 4.5)"), "/demonstrations/0/left/0/end",
         "the end 4 is not after the start 4.5"},
        {example_with(R"("start": 0.5)", R"("start": 4.0)"), "/demonstrations/0/left/0/end",
         "the end 4 is not after the start 4"},
        {example_with(R"("start": 2.5, "end": 3.0)", R"("start": 2.0, "end": 3.0)"),
         "/demonstrations/0",
         "demonstration \"take 0\", right hand, action 1 (place) starts at 2 before the previous "
         "action of the same hand ends at 2.5"},
        // Times far beyond any recording: a unit error, refused where read.
        {example_with(R"("end": 4.0)", R"("end": 1e308)"), "/demonstrations/0/left/0/end",
         "the time 1e+308 s is beyond 1e9 s (31 years)"},
        // nlohmann would keep the last of two equal members.
        {example_with(R"("task": "prepare cereals")", R"("task": "a", "task": "b")"), "/task",
         "this member is given twice (each member may appear once)"},
        {example_with(R"("verb": "hold")", R"("verb": "hold", "verb": "lift")"),
         "/demonstrations/0/left/0/verb", "this member is given twice"},
    };
    for (const malformed_case& entry : cases) {
        CAPTURE(entry.text);
        const std::string message = input_error_message(
            [&] { static_cast<void>(tempo::parse_demonstrations(entry.text, "cereals.json")); });
        CAPTURE(message);
        CHECK(message.starts_with("cereals.json: " + entry.pointer + ": "));
        CHECK(contains(message, entry.reason));
    }
}

TEST_CASE("io json: the pointer names the demonstration and action index deep in a file") {
    tempo::task_demonstrations task = random_task(11);
    task.demonstrations[2].left = {act("a", "", 0, 1), act("b", "", 1, 2)};
    nlohmann::json document = tempo::to_json(task);
    document["demonstrations"][2]["left"][1]["end"] = "late";
    const std::string message = input_error_message(
        [&] { static_cast<void>(tempo::demonstrations_from_json(document, "cereals.json")); });
    CHECK(message ==
          "cereals.json: /demonstrations/2/left/1/end: expected a number, got string \"late\"");
}

TEST_CASE("io json: non-finite times built in memory are rejected with their pointer") {
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        nlohmann::json document = tempo::to_json(awkward_task());
        document["demonstrations"][1]["left"][0]["start"] = bad;
        const std::string message = input_error_message(
            [&] { static_cast<void>(tempo::demonstrations_from_json(document, "mem")); });
        CHECK(message.starts_with("mem: /demonstrations/1/left/0/start: the time "));
        CHECK(contains(message, "is not finite"));
    }
}

TEST_CASE("io json: syntax errors name the source and the byte") {
    const std::string truncated(documented_example.substr(0, 60));
    const std::string message = input_error_message(
        [&] { static_cast<void>(tempo::parse_demonstrations(truncated, "cereals.json")); });
    CHECK(message.starts_with("cereals.json: invalid JSON at byte "));
    CHECK_FALSE(contains(message, "[json.exception"));

    const std::string invalid_literal = input_error_message(
        [] { static_cast<void>(tempo::parse_demonstrations(R"({"task": nope})", "s.json")); });
    CHECK(invalid_literal.starts_with(
        "s.json: invalid JSON at byte 11: parse error at line 1, column 11"));

    const std::string overflow = input_error_message([] {
        static_cast<void>(tempo::parse_demonstrations(
            R"({"task": "t", "demonstrations": [{"name": "d", "left": [], "right": [
                {"verb": "v", "start": 0, "end": 1e400}]}]})",
            "big.json"));
    });
    CHECK(overflow.starts_with("big.json: invalid JSON"));
    CHECK(contains(overflow, "1e400"));

    // nlohmann's parser ends the text at a NUL: what follows it would be lost silently.
    std::string with_nul(documented_example);
    with_nul += '\0';
    with_nul += R"(, {"name": "take 1", "left": [], "right": []})";
    const std::string nul = input_error_message(
        [&] { static_cast<void>(tempo::parse_demonstrations(with_nul, "nul.json")); });
    CHECK(nul.starts_with("nul.json: invalid JSON at byte "));
    CHECK(contains(nul, "a NUL character"));

    const std::string bad_utf8 = input_error_message(
        [] { static_cast<void>(tempo::parse_demonstrations("{\"task\": \"\xff\"}", "u.json")); });
    CHECK(bad_utf8.starts_with("u.json: invalid JSON at byte "));

    CHECK(input_error_message([] {
              static_cast<void>(tempo::parse_demonstrations("", "e.json"));
          }).starts_with("e.json: invalid JSON at byte 1"));
}

TEST_CASE("io json: unreadable files are reported with their path") {
    scratch_folder folder;
    const fs::path missing = folder.path() / "missing.json";
    const std::string absent =
        input_error_message([&] { static_cast<void>(tempo::read_demonstrations(missing)); });
    CHECK(absent == missing.string() + ": the file does not exist");
    const std::string directory =
        input_error_message([&] { static_cast<void>(tempo::read_demonstrations(folder.path())); });
    CHECK(directory == folder.path().string() + ": is not a regular file");

    const fs::path broken = folder.path() / "broken.json";
    write_file(broken, R"({"task": "t", "demonstrations": [)");
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::read_demonstrations(broken));
          }).starts_with(broken.string() + ": invalid JSON at byte "));

    const fs::path overlapping = folder.path() / "overlap.json";
    write_file(overlapping,
               example_with(R"("start": 2.5, "end": 3.0)", R"("start": 2.4, "end": 3.0)"));
    const std::string overlap =
        input_error_message([&] { static_cast<void>(tempo::read_demonstrations(overlapping)); });
    CHECK(overlap.starts_with(overlapping.string() + ": /demonstrations/0: "));
    CHECK(contains(overlap, "starts at 2.4"));
}

TEST_CASE("io json: writing refuses what could not be read back and leaves no file") {
    scratch_folder folder;
    const fs::path file = folder.path() / "out.json";
    struct refused_case {
        tempo::task_demonstrations task;
        std::string pointer;
        std::string reason;
    };
    std::vector<refused_case> cases;
    {
        tempo::task_demonstrations task = awkward_task();
        task.demonstrations[1].left[0].time.start = -1.0;
        cases.push_back({task, "/demonstrations/1/left/0/start", "negative"});
    }
    {
        tempo::task_demonstrations task = awkward_task();
        task.demonstrations[0].right[1].time.start = 0.5;
        cases.push_back({task, "/demonstrations/0", "starts at 0.5"});
    }
    {
        tempo::task_demonstrations task = awkward_task();
        task.demonstrations[0].left[1].time.end = std::numeric_limits<double>::infinity();
        cases.push_back({task, "/demonstrations/0", "its ends must be finite"});
    }
    {
        tempo::task_demonstrations task = awkward_task();
        task.demonstrations[2].name = "bad \xc3";
        cases.push_back({task, "/demonstrations/2/name", "not valid UTF-8"});
    }
    {
        tempo::task_demonstrations task = awkward_task();
        task.demonstrations[0].right[0].what.object = "\xff";
        cases.push_back({task, "/demonstrations/0/right/0/object", "not valid UTF-8"});
    }
    for (const refused_case& entry : cases) {
        const std::string in_memory =
            input_error_message([&] { static_cast<void>(tempo::to_json(entry.task)); });
        CAPTURE(in_memory);
        CHECK(in_memory.starts_with(entry.pointer + ": "));
        CHECK(contains(in_memory, entry.reason));
        const std::string written =
            input_error_message([&] { tempo::write_demonstrations(file, entry.task); });
        CHECK(written.starts_with(file.string() + ": cannot write: " + entry.pointer + ": "));
        CHECK_FALSE(fs::exists(file));
    }
    const fs::path unwritable = folder.path() / "no such folder" / "out.json";
    CHECK(input_error_message([&] { tempo::write_demonstrations(unwritable, awkward_task()); }) ==
          unwritable.string() + ": cannot be opened for writing");
}

TEST_CASE("io files: a write replaces a regular file or nothing, and never half of one") {
    scratch_folder folder;
    const fs::path file = folder.path() / "out.txt";
    tempo::write_text_file(file, "old");
    tempo::write_text_file(file, "new text");
    CHECK(tempo::read_text_file(file) == "new text");
    CHECK_FALSE(fs::exists(folder.path() / "out.txt.tmp"));

    // What is not a regular file is refused and left as it is: renaming over a link would
    // replace the link, and a device would become a regular file.
    const fs::path target = folder.path() / "target.txt";
    tempo::write_text_file(target, "target");
    const fs::path link = folder.path() / "link.txt";
    fs::create_symlink(target, link);
    const fs::path directory = folder.path() / "folder";
    fs::create_directory(directory);
    struct refused_case {
        fs::path path;
        std::string kind;
    };
    for (const refused_case& entry :
         {refused_case{link, "a symbolic link"}, refused_case{directory, "a directory"},
          refused_case{"/dev/null", "a device"}}) {
        CAPTURE(entry.path);
        CHECK(input_error_message([&] { tempo::write_text_file(entry.path, "x"); }) ==
              entry.path.string() + ": " + entry.kind +
                  ", not a regular file: tempo writes regular files only and does not replace it");
    }
    CHECK(fs::is_symlink(link));
    CHECK(tempo::read_text_file(target) == "target");
    CHECK(fs::is_directory(directory));

    // A full device, as a file-size limit makes one: the failure is reported and the old
    // file is kept whole.
    rlimit previous{};
    REQUIRE(getrlimit(RLIMIT_FSIZE, &previous) == 0);
    const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = previous;
    small.rlim_cur = 4096;
    REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
    const std::string full =
        input_error_message([&] { tempo::write_text_file(file, std::string(100'000, 'x')); });
    REQUIRE(setrlimit(RLIMIT_FSIZE, &previous) == 0);
    std::signal(SIGXFSZ, previous_handler);
    CHECK(full == file.string() + ": could not be written completely");
    CHECK(tempo::read_text_file(file) == "new text");
    CHECK_FALSE(fs::exists(folder.path() / "out.txt.tmp"));
}

// ---- Bimacs -----------------------------------------------------------------------------

TEST_CASE("io bimacs: the id tables follow the dataset's manual") {
    CHECK(tempo::bimacs_action_name(0) == "idle");
    CHECK(tempo::bimacs_action_name(1) == "approach");
    CHECK(tempo::bimacs_action_name(10) == "stir");
    CHECK(tempo::bimacs_action_name(13) == "wipe");
    CHECK(tempo::bimacs_object_class_name(3) == "cuttingboard");
    CHECK(tempo::bimacs_object_class_name(15) == "RightHand");
    CHECK(tempo::bimacs_task_name(1) == "task_1_k_cooking");
    CHECK(tempo::bimacs_task_name(9) == "task_9_w_sawing");
    for (int task = 1; task <= 9; ++task) {
        CHECK(tempo::bimacs_task_name(task).starts_with("task_" + std::to_string(task) + "_"));
    }
    CHECK(input_error_message([] { static_cast<void>(tempo::bimacs_action_name(14)); }) ==
          "unknown Bimacs action id 14 (expected 0..13)");
    CHECK(contains(
        input_error_message([] { static_cast<void>(tempo::bimacs_object_class_name(-1)); }),
        "object class id -1"));
    CHECK(contains(input_error_message([] { static_cast<void>(tempo::bimacs_task_name(0)); }),
                   "task number 0"));
    CHECK(contains(input_error_message([] { static_cast<void>(tempo::bimacs_task_name(10)); }),
                   "task number 10"));
}

TEST_CASE("io bimacs: an official take becomes its non-idle, labelled segments in seconds") {
    const nlohmann::json take = nlohmann::json::parse(
        R"({"right_hand": [0, 0, 66, 1, 91, 3, 106, 10, 848, 4, 887, 2, 908, 0, 1014],
            "left_hand":  [0, 0, 66, 1, 90, null, 315, 2, 318]})");
    const tempo::bimacs_take_segments raw = tempo::bimacs_segments_of(take, "t.json");
    CHECK(raw.right.size() == 7);
    REQUIRE(raw.left.size() == 4);
    CHECK(raw.left[2] == tempo::bimacs_segment{90, 315, std::nullopt, std::nullopt, ""});
    for (const double fps : {30.0, 15.0}) {
        const tempo::demonstration demo = tempo::bimacs_take_from_json(take, "s1/t1/k0", fps);
        CHECK(demo.name == "s1/t1/k0");
        // Oracle: every labelled, non-idle raw segment, frame / fps, in order.
        for (const tempo::hand h : tempo::both_hands) {
            std::vector<tempo::timed_action> expected;
            for (const tempo::bimacs_segment& segment : raw.of(h)) {
                if (segment.action_id && *segment.action_id != 0) {
                    expected.push_back(act(
                        std::string(tempo::bimacs_action_names[std::size_t(*segment.action_id)]),
                        "", segment.start_frame / fps, segment.end_frame / fps));
                }
            }
            CHECK(demo.of(h) == expected);
        }
        CHECK(demo.right.size() == 5);
        CHECK(demo.right[2] == act("stir", "", 106 / fps, 848 / fps));
        CHECK(demo.left ==
              std::vector<tempo::timed_action>{act("approach", "", 66 / fps, 90 / fps),
                                               act("retreat", "", 315 / fps, 318 / fps)});
    }
}

TEST_CASE("io bimacs: empty and truncated hands are taken as they are") {
    const tempo::demonstration empty = tempo::bimacs_take_from_json(
        nlohmann::json::parse(R"({"right_hand": [0, 0, 43, 13, 163, 0, 180], "left_hand": []})"),
        "wipe");
    CHECK(empty.left.empty());
    CHECK(empty.right == std::vector<tempo::timed_action>{act("wipe", "", 43 / 30.0, 163 / 30.0)});
    const tempo::demonstration single = tempo::bimacs_take_from_json(
        nlohmann::json::parse(R"({"right_hand": [12], "left_hand": [5, 6, 9]})"), "short");
    CHECK(single.right.empty());
    CHECK(single.left == std::vector<tempo::timed_action>{act("pour", "", 5 / 30.0, 9 / 30.0)});
}

TEST_CASE("io bimacs: the Elaine9010 labels give objects by class name") {
    const nlohmann::json take = nlohmann::json::parse(
        R"({"right_hand": [0, [0, null, null], 33, [1, 4, "whisk_1"], 58, [10, 0, "bowl_1"], 403,
                           [4, null, null], 410, [null, 3, "x"], 420],
            "left_hand": [0, [5, 14, "LeftHand_1"], 60]})");
    const tempo::bimacs_take_segments raw = tempo::bimacs_segments_of(take);
    REQUIRE(raw.right.size() == 5);
    CHECK(raw.right[1] == tempo::bimacs_segment{33, 58, 1, 4, "whisk_1"});
    CHECK(raw.right[4] == tempo::bimacs_segment{410, 420, std::nullopt, 3, "x"});
    const tempo::demonstration demo = tempo::bimacs_take_from_json(take, "elaine", 60.0);
    CHECK(demo.right ==
          std::vector<tempo::timed_action>{act("approach", "whisk", 33 / 60.0, 58 / 60.0),
                                           act("stir", "bowl", 58 / 60.0, 403 / 60.0),
                                           act("place", "", 403 / 60.0, 410 / 60.0)});
    CHECK(demo.left == std::vector<tempo::timed_action>{act("hold", "LeftHand", 0, 1.0)});
}

TEST_CASE("io bimacs: malformed per-take JSON is reported with hand and index") {
    struct malformed_case {
        std::string text;
        std::string pointer;
        std::string reason;
    };
    const std::vector<malformed_case> cases{
        {R"([0, 0, 5])", "top level", "expected an object, got array"},
        {R"({"right_hand": [0, 0, 5]})", "top level", "missing member \"left_hand\""},
        {R"({"left_hand": []})", "top level", "missing member \"right_hand\""},
        {R"({"right_hand": [], "left_hand": [], "objects": []})", "top level",
         "unknown member \"objects\""},
        {R"({"right_hand": {}, "left_hand": []})", "/right_hand", "expected an array, got object"},
        {R"({"right_hand": [], "left_hand": [0, 1, 5, 2]})", "/left_hand", "has even length 4"},
        {R"({"right_hand": [0, 1, 5, 2, 5], "left_hand": []})", "/right_hand/4",
         "key frame 5 is not greater than the previous key frame 5"},
        {R"({"right_hand": [0, 1, 112, 3, 96], "left_hand": []})", "/right_hand/4",
         "key frame 96 is not greater than the previous key frame 112"},
        {R"({"right_hand": [-3, 1, 5], "left_hand": []})", "/right_hand/0",
         "expected a key frame (an integer >= 0), got number -3"},
        {R"({"right_hand": [0, 1, "5"], "left_hand": []})", "/right_hand/2",
         "expected a key frame (an integer >= 0), got string \"5\""},
        {R"({"right_hand": [0, 1, 5.5], "left_hand": []})", "/right_hand/2",
         "expected a key frame (an integer >= 0), got number 5.5"},
        {R"({"right_hand": [0, 1, 99999999999], "left_hand": []})", "/right_hand/2",
         "expected a key frame"},
        {R"({"right_hand": [], "left_hand": [0, 14, 5]})", "/left_hand/1",
         "expected an action id (0..13) or null, got number 14"},
        {R"({"right_hand": [], "left_hand": [0, -1, 5]})", "/left_hand/1",
         "expected an action id (0..13) or null, got number -1"},
        {R"({"right_hand": [0, true, 5], "left_hand": []})", "/right_hand/1",
         "expected an action id (0..13) or null, got boolean true"},
        {R"({"right_hand": [0, "stir", 5], "left_hand": []})", "/right_hand/1",
         "got string \"stir\""},
        {R"({"right_hand": [0, {"id": 1}, 5], "left_hand": []})", "/right_hand/1", "got object"},
        {R"({"right_hand": [0, [1, 4], 5], "left_hand": []})", "/right_hand/1",
         "expected a label [action_id, object_class_id, instance], got 2 elements"},
        {R"({"right_hand": [0, [20, 4, "w"], 5], "left_hand": []})", "/right_hand/1/0",
         "expected an action id (0..13) or null, got number 20"},
        {R"({"right_hand": [0, [1, 16, "w"], 5], "left_hand": []})", "/right_hand/1/1",
         "expected an object class id (0..15) or null, got number 16"},
        {R"({"right_hand": [0, [1, "whisk", "w"], 5], "left_hand": []})", "/right_hand/1/1",
         "expected an object class id (0..15) or null, got string"},
        {R"({"right_hand": [0, [1, 4, 1], 5], "left_hand": []})", "/right_hand/1/2",
         "expected an instance name or null, got number 1"},
    };
    for (const malformed_case& entry : cases) {
        CAPTURE(entry.text);
        const nlohmann::json take = nlohmann::json::parse(entry.text);
        const std::string message = input_error_message(
            [&] { static_cast<void>(tempo::bimacs_take_from_json(take, "take_3.json")); });
        CAPTURE(message);
        CHECK(message.starts_with("take_3.json: " + entry.pointer + ": "));
        CHECK(contains(message, entry.reason));
    }
    const nlohmann::json good =
        nlohmann::json::parse(R"({"right_hand": [0, 1, 5], "left_hand": []})");
    for (const double fps : {0.0, -30.0, std::numeric_limits<double>::quiet_NaN()}) {
        CHECK(contains(input_error_message([&] {
                           static_cast<void>(tempo::bimacs_take_from_json(good, "k", fps));
                       }),
                       "k: frames_per_second = "));
    }
}

namespace {

/// A valid take whose first action starts at frame 1 + shift (shift < 49).
std::string official_take(int shift) {
    return R"({"right_hand": [0, 0, )" + std::to_string(1 + shift) +
           R"(, 1, 50, 3, 60, 0, 70], "left_hand": [0, 5, 25]})";
}

} // namespace

TEST_CASE("io bimacs: the ground-truth folder loads in subject then take order") {
    scratch_folder folder;
    const fs::path root = folder.path() / "reconstructed_ground_truth";
    const std::string task_folder(tempo::bimacs_task_name(5));
    for (const int subject : {10, 2}) {
        for (const int take : {10, 9, 0}) {
            write_file(root / ("subject_" + std::to_string(subject)) / task_folder /
                           ("take_" + std::to_string(take) + ".json"),
                       official_take(subject + take));
        }
        write_file(root / ("subject_" + std::to_string(subject)) / task_folder / ".hidden", "x");
        fs::create_directories(root / ("subject_" + std::to_string(subject)) /
                               std::string(tempo::bimacs_task_name(1)));
    }
    write_file(root / "README.md", "not a subject");
    const tempo::task_demonstrations task = tempo::load_bimacs_ground_truth(root, 5);
    CHECK(task.name == "task_5_k_cereals");
    std::vector<std::string> names;
    for (const tempo::demonstration& demo : task.demonstrations) {
        names.push_back(demo.name);
    }
    CHECK(names == std::vector<std::string>{"subject_2/task_5/take_0", "subject_2/task_5/take_9",
                                            "subject_2/task_5/take_10", "subject_10/task_5/take_0",
                                            "subject_10/task_5/take_9",
                                            "subject_10/task_5/take_10"});
    // Each demonstration holds its own file's content.
    CHECK(task.demonstrations[2].right[0].time.start == (1 + 12) / 30.0);
    CHECK(task.demonstrations[4].right[0].time.start == (1 + 19) / 30.0);

    const std::string no_takes =
        input_error_message([&] { static_cast<void>(tempo::load_bimacs_ground_truth(root, 1)); });
    CHECK(no_takes == (root / "subject_2" / "task_1_k_cooking").string() +
                          ": holds no take_<number>.json files");
    const std::string missing_task =
        input_error_message([&] { static_cast<void>(tempo::load_bimacs_ground_truth(root, 2)); });
    CHECK(missing_task == (root / "subject_2" / "task_2_k_cooking_with_bowls").string() +
                              ": the task folder does not exist");
    CHECK(contains(
        input_error_message([&] { static_cast<void>(tempo::load_bimacs_ground_truth(root, 12)); }),
        "unknown Bimacs task number 12"));
    CHECK(contains(input_error_message(
                       [&] { static_cast<void>(tempo::load_bimacs_ground_truth(root, 5, 0.0)); }),
                   "frames_per_second = 0"));
    const fs::path nowhere = folder.path() / "nowhere";
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::load_bimacs_ground_truth(nowhere, 5));
          }) == nowhere.string() + ": the Bimacs ground-truth folder does not exist");
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::load_bimacs_ground_truth(root / "README.md", 5));
          }) == (root / "README.md").string() + ": the Bimacs ground-truth folder is not a folder");
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::load_bimacs_ground_truth(root / "subject_2", 5));
          }) == (root / "subject_2").string() + ": holds no subject_<number> folders");
}

TEST_CASE("io bimacs: a bad file in the ground-truth folder is named") {
    scratch_folder folder;
    const fs::path root = folder.path();
    const fs::path takes = root / "subject_1" / "task_3_k_pouring";
    write_file(takes / "take_0.json", official_take(0));
    write_file(takes / "take_1.json", R"({"right_hand": [0, 1, 5, 2, 3], "left_hand": []})");
    const std::string bad_frames =
        input_error_message([&] { static_cast<void>(tempo::load_bimacs_ground_truth(root, 3)); });
    CHECK(bad_frames == (takes / "take_1.json").string() +
                            ": /right_hand/4: key frame 3 is not greater than the previous key "
                            "frame 5");
    write_file(takes / "take_1.json", R"({"right_hand": [0, 1, 5)");
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::load_bimacs_ground_truth(root, 3));
          }).starts_with((takes / "take_1.json").string() + ": invalid JSON at byte "));
    fs::remove(takes / "take_1.json");
    write_file(takes / "notes.txt", "x");
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::load_bimacs_ground_truth(root, 3));
          }) == (takes / "notes.txt").string() +
                    ": unexpected entry (a task folder holds only take_<number>.json files)");
    fs::remove(takes / "notes.txt");
    write_file(takes / "take_00.json", official_take(0));
    CHECK(contains(
        input_error_message([&] { static_cast<void>(tempo::load_bimacs_ground_truth(root, 3)); }),
        "has the same number as"));
    fs::remove(takes / "take_00.json");
    CHECK(tempo::load_bimacs_ground_truth(root, 3).demonstrations.size() == 1);
    CHECK(tempo::read_bimacs_take(takes / "take_0.json", "one").name == "one");
    CHECK(input_error_message([&] {
              static_cast<void>(tempo::read_bimacs_take(takes / "take_9.json", "nine"));
          }) == (takes / "take_9.json").string() + ": the file does not exist");
}

namespace {

constexpr std::string_view segments_header =
    "subject,task,take,task_name,hand,start_frame,end_frame,action_id,action,object_heuristic,"
    "object_heuristic_id,object_curated,object_curated_id,source\n";

constexpr std::string_view good_segments =
    "1,1,0,task_1_k_cooking,right_hand,0,66,0,idle,,-1,,-1,transformed_data\n"
    "1,1,0,task_1_k_cooking,right_hand,66,91,1,approach,whisk+bowl,-2,whisk,4,transformed_data\n"
    "1,1,0,task_1_k_cooking,left_hand,0,30,5,hold,cup+cup,-2,cup+cup,-2,transformed_data\n"
    "1,1,0,task_1_k_cooking,right_hand,91,100,-1,null,,-1,,-1,transformed_data\n"
    "1,1,0,task_1_k_cooking,right_hand,100,120,2,retreat,,-1,,-1,all_sequences\n"
    "2,3,4,task_3_k_pouring,right_hand,0,10,6,pour,bottle,6,bottle,6,transformed_data\n"
    "1,1,10,task_1_k_cooking,right_hand,5,10,3,lift,bowl,0,bowl,0,transformed_data\n"
    "1,1,2,task_1_k_cooking,left_hand,5,10,4,place,bowl,0,cup,7,transformed_data\n";

} // namespace

TEST_CASE("io bimacs: segments.csv gives actions with the chosen objects, in take order") {
    scratch_folder folder;
    const fs::path file = folder.path() / "segments.csv";
    write_file(file, std::string(segments_header) + std::string(good_segments));
    const std::vector<tempo::bimacs_segment_row> rows = tempo::read_bimacs_segment_rows(file);
    REQUIRE(rows.size() == 8);
    CHECK(rows[3].line == 5);
    CHECK_FALSE(rows[3].action_id.has_value());
    CHECK(rows[1].object_heuristic == "whisk+bowl");
    CHECK(rows[1].object_heuristic_id == -2);
    CHECK(rows[2].which == tempo::hand::left);

    const tempo::task_demonstrations curated = tempo::load_bimacs_segments(file, 1);
    CHECK(curated.name == "task_1_k_cooking");
    REQUIRE(curated.demonstrations.size() == 3);
    CHECK(curated.demonstrations[0].name == "subject_1/task_1/take_0");
    CHECK(curated.demonstrations[1].name == "subject_1/task_1/take_2");
    CHECK(curated.demonstrations[2].name == "subject_1/task_1/take_10");
    const tempo::demonstration& first = curated.demonstrations[0];
    CHECK(first.right ==
          std::vector<tempo::timed_action>{act("approach", "whisk", 66 / 30.0, 91 / 30.0),
                                           act("retreat", "", 100 / 30.0, 120 / 30.0)});
    CHECK(first.left == std::vector<tempo::timed_action>{act("hold", "cup+cup", 0, 1.0)});
    CHECK(curated.demonstrations[1].left[0].what.object == "cup");

    const tempo::task_demonstrations heuristic =
        tempo::load_bimacs_segments(file, 1, 15.0, tempo::bimacs_object_source::heuristic);
    CHECK(heuristic.demonstrations[0].right[0] ==
          act("approach", "whisk+bowl", 66 / 15.0, 91 / 15.0));
    CHECK(heuristic.demonstrations[1].left[0].what.object == "bowl");

    CHECK(input_error_message([&] { static_cast<void>(tempo::load_bimacs_segments(file, 2)); }) ==
          file.string() + ": holds no segments of task 2 (task_2_k_cooking_with_bowls)");
    CHECK(contains(
        input_error_message([&] { static_cast<void>(tempo::load_bimacs_segments(file, 0)); }),
        "unknown Bimacs task number 0"));
    CHECK(contains(
        input_error_message([&] { static_cast<void>(tempo::load_bimacs_segments(file, 1, -1.0)); }),
        file.string() + ": frames_per_second = -1"));
}

TEST_CASE("io bimacs: segments.csv tolerates reordered columns, CRLF and blank lines") {
    scratch_folder folder;
    const fs::path file = folder.path() / "segments.csv";
    write_file(
        file,
        "\xEF\xBB\xBF"
        "source,subject,task,take,task_name,hand,start_frame,end_frame,action_id,"
        "action,object_heuristic,object_heuristic_id,object_curated,object_curated_id,extra\r\n"
        "s,1,4,0,task_4_k_wiping,left_hand,0,9,13,wipe,sponge,10,sponge,10,x\r\n\r\n");
    const tempo::task_demonstrations task = tempo::load_bimacs_segments(file, 4);
    REQUIRE(task.demonstrations.size() == 1);
    CHECK(task.demonstrations[0].left ==
          std::vector<tempo::timed_action>{act("wipe", "sponge", 0, 0.3)});
}

TEST_CASE("io bimacs: bad segments.csv rows name file, line and column") {
    scratch_folder folder;
    const fs::path file = folder.path() / "segments.csv";
    const std::string good_row =
        "1,1,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,whisk,4,transformed_data";
    struct bad_row_case {
        std::string row;
        std::string column;
        std::string reason;
    };
    const std::vector<bad_row_case> cases{
        {"x,1,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,whisk,4,t", "subject",
         "expected an integer, got \"x\""},
        {"1,10,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,whisk,4,t", "task",
         "10 is out of range (expected 1..9)"},
        {"1,2,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,whisk,4,t", "task_name",
         "\"task_1_k_cooking\" does not match task 2 (task_2_k_cooking_with_bowls)"},
        {"1,1,-1,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,whisk,4,t", "take",
         "-1 is out of range"},
        {"1,1,0,task_1_k_cooking,right,0,66,1,approach,whisk,4,whisk,4,t", "hand",
         "unknown hand \"right\""},
        {"1,1,0,task_1_k_cooking,right_hand,,66,1,approach,whisk,4,whisk,4,t", "start_frame",
         "expected an integer, got \"\""},
        {"1,1,0,task_1_k_cooking,right_hand,0,6.5,1,approach,whisk,4,whisk,4,t", "end_frame",
         "expected an integer, got \"6.5\""},
        {"1,1,0,task_1_k_cooking,right_hand,66,66,1,approach,whisk,4,whisk,4,t", "end_frame",
         "66 is not greater than start_frame 66"},
        {"1,1,0,task_1_k_cooking,right_hand,0,66,14,approach,whisk,4,whisk,4,t", "action_id",
         "14 is out of range (expected -1..13)"},
        {"1,1,0,task_1_k_cooking,right_hand,0,66,1,lift,whisk,4,whisk,4,t", "action",
         "\"lift\" does not match action_id 1 (approach)"},
        {"1,1,0,task_1_k_cooking,right_hand,0,66,-1,idle,whisk,4,whisk,4,t", "action",
         "does not match action_id -1 (null)"},
        {"1,1,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,3,whisk,4,t",
         "object_heuristic_id", "3 does not agree with the object \"whisk\""},
        {"1,1,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,,4,t", "object_curated_id",
         "4 does not agree with the object \"\""},
        {"1,1,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,whisk,-1,t",
         "object_curated_id", "-1 does not agree"},
        {"1,1,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,bowl,-2,t", "object_curated_id",
         "-2 does not agree with the object \"bowl\""},
        {"1,1,0,task_1_k_cooking,right_hand,0,66,1,approach,whisk,4,whisk,16,t",
         "object_curated_id", "16 is out of range (expected -2..15)"},
        {"1,1,0,task_1_k_cooking,right_hand,60,70,1,approach,whisk,4,whisk,4,t", "start_frame",
         "60 is before the end frame 66 of the previous right-hand segment of "
         "subject_1/task_1/take_0"},
    };
    for (const bad_row_case& entry : cases) {
        CAPTURE(entry.row);
        write_file(file, std::string(segments_header) + good_row + "\n" + entry.row + "\n");
        const std::string message =
            input_error_message([&] { static_cast<void>(tempo::load_bimacs_segments(file, 1)); });
        CAPTURE(message);
        CHECK(message.starts_with(file.string() + ":3: column " + entry.column + ": "));
        CHECK(contains(message, entry.reason));
    }

    write_file(file, std::string(segments_header) + good_row + ",extra\n");
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_bimacs_segment_rows(file)); }) ==
          file.string() + ":2: has 15 fields, the header has 14");
    write_file(file, std::string(segments_header) + "\"1\"" + good_row.substr(1) + "\n");
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_bimacs_segment_rows(file)); }) ==
          file.string() + ":2: quoted fields are not supported");
    // A repeated column: which copy would be read is not the file's to decide.
    write_file(file, "subject,task,subject,take\n1,1,1,0\n");
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_bimacs_segment_rows(file)); }) ==
          file.string() + ":1: column \"subject\" appears twice in the header (columns 1 and 3)");
    write_file(file, "subject,task,take\n1,1,0\n");
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_bimacs_segment_rows(file)); }) ==
          file.string() + ":1: missing column \"task_name\"");
    write_file(file, "");
    CHECK(input_error_message([&] { static_cast<void>(tempo::read_bimacs_segment_rows(file)); }) ==
          file.string() + ": the file is empty (expected a header line)");
    fs::remove(file);
    CHECK(input_error_message([&] { static_cast<void>(tempo::load_bimacs_segments(file, 1)); }) ==
          file.string() + ": the file does not exist");
}

TEST_CASE("io bimacs: manifest.csv rows are read and checked") {
    scratch_folder folder;
    const fs::path file = folder.path() / "manifest.csv";
    const std::string header =
        "subject,task,take,task_name,n_frames,right_segments,right_complete,left_segments_known,"
        "left_complete,left_known_until_frame\n";
    write_file(file, header + "1,1,0,task_1_k_cooking,1014,7,1,14,0,912\n"
                              "6,4,4,task_4_k_wiping,277,5,1,0,0,0\n");
    const std::vector<tempo::bimacs_manifest_row> rows = tempo::read_bimacs_manifest(file);
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].subject == 1);
    CHECK(rows[0].n_frames == 1014);
    CHECK(rows[0].right_segments == 7);
    CHECK(rows[0].right_complete);
    CHECK(rows[0].left_segments_known == 14);
    CHECK_FALSE(rows[0].left_complete);
    CHECK(rows[0].left_known_until_frame == 912);
    CHECK(rows[1].task_name == "task_4_k_wiping");
    CHECK(rows[1].line == 3);

    const std::vector<std::tuple<std::string, std::string, std::string>> cases{
        {"1,1,0,task_1_k_cooking,0,7,1,14,0,0", "n_frames", "0 is out of range"},
        {"1,1,0,task_1_k_cooking,1014,7,yes,14,0,912", "right_complete",
         "expected 0 or 1, got \"yes\""},
        {"1,1,0,task_1_k_cooking,1014,7,1,14,2,912", "left_complete", "expected 0 or 1"},
        {"1,1,0,task_1_k_cooking,1014,7,1,14,0,1015", "left_known_until_frame",
         "1015 is out of range (expected 0..1014)"},
        {"1,1,0,task_3_k_pouring,1014,7,1,14,0,912", "task_name", "does not match task 1"},
        {"1,1,0,task_1_k_cooking,1014,-7,1,14,0,912", "right_segments", "-7 is out of range"},
    };
    for (const auto& [row, column, reason] : cases) {
        write_file(file, header + row + "\n");
        const std::string message =
            input_error_message([&] { static_cast<void>(tempo::read_bimacs_manifest(file)); });
        CAPTURE(message);
        CHECK(message.starts_with(file.string() + ":2: column " + column + ": "));
        CHECK(contains(message, reason));
    }
}

// ---- the real KIT data -----------------------------------------------------------------

namespace {

const fs::path bimacs_dir{TEMPO_BIMACS_DIR};

bool bimacs_data_present() {
    std::error_code ignored;
    if (fs::is_directory(bimacs_dir / "kit_bimacs_marusta", ignored)) {
        return true;
    }
    MESSAGE("skipped: the KIT Bimanual Actions data is not at " << bimacs_dir.string()
                                                                << "/kit_bimacs_marusta");
    return false;
}

} // namespace

TEST_CASE("io bimacs data: per-take JSON, segments.csv and manifest.csv agree on tasks 1-6") {
    if (!bimacs_data_present()) {
        return;
    }
    const fs::path kit = bimacs_dir / "kit_bimacs_marusta";
    const fs::path root = kit / "reconstructed_ground_truth";
    const std::vector<tempo::bimacs_manifest_row> manifest =
        tempo::read_bimacs_manifest(kit / "manifest.csv");
    REQUIRE(manifest.size() == 360);
    std::map<std::tuple<int, int, int>, tempo::bimacs_manifest_row> by_take;
    for (const tempo::bimacs_manifest_row& row : manifest) {
        by_take[{row.subject, row.task, row.take}] = row;
    }
    REQUIRE(by_take.size() == 360);

    // Raw CSV rows counted per take and hand, idle and null included.
    std::map<std::tuple<int, int, int>, std::pair<int, int>> csv_counts;
    for (const tempo::bimacs_segment_row& row :
         tempo::read_bimacs_segment_rows(kit / "segments.csv")) {
        std::pair<int, int>& counts = csv_counts[{row.subject, row.task, row.take}];
        ++(row.which == tempo::hand::right ? counts.first : counts.second);
    }
    CHECK(csv_counts.size() == 360);

    std::size_t takes = 0;
    for (int task = 1; task <= 6; ++task) {
        CAPTURE(task);
        const tempo::task_demonstrations from_json = tempo::load_bimacs_ground_truth(root, task);
        const tempo::task_demonstrations from_csv =
            tempo::load_bimacs_segments(kit / "segments.csv", task);
        REQUIRE(from_json.demonstrations.size() == 60);
        REQUIRE(from_csv.demonstrations.size() == 60);
        CHECK(from_json.name == tempo::bimacs_task_name(task));
        CHECK(from_csv.name == from_json.name);
        tempo::validate(from_json);
        tempo::validate(from_csv);
        takes += from_json.demonstrations.size();
        for (std::size_t index = 0; index < 60; ++index) {
            const tempo::demonstration& json_demo = from_json.demonstrations[index];
            const tempo::demonstration& csv_demo = from_csv.demonstrations[index];
            CAPTURE(json_demo.name);
            REQUIRE(json_demo.name == csv_demo.name);
            const int subject = int(index / 10) + 1;
            const int take = int(index % 10);
            CHECK(json_demo.name == "subject_" + std::to_string(subject) + "/task_" +
                                        std::to_string(task) + "/take_" + std::to_string(take));
            const tempo::bimacs_manifest_row& expected = by_take.at({subject, task, take});

            const fs::path file = root / ("subject_" + std::to_string(subject)) /
                                  std::string(tempo::bimacs_task_name(task)) /
                                  ("take_" + std::to_string(take) + ".json");
            std::ifstream stream(file);
            const tempo::bimacs_take_segments raw =
                tempo::bimacs_segments_of(nlohmann::json::parse(stream), file.string());
            CHECK(int(raw.right.size()) == expected.right_segments);
            CHECK(int(raw.left.size()) == expected.left_segments_known);
            CHECK(raw.right.back().end_frame == expected.n_frames);
            if (!raw.left.empty()) {
                CHECK(raw.left.back().end_frame == expected.left_known_until_frame);
            }
            const std::pair<int, int> counts = csv_counts.at({subject, task, take});
            CHECK(counts.first == expected.right_segments);
            CHECK(counts.second == expected.left_segments_known);

            // Same verbs and frames from both sources; only the CSV has objects.
            for (const tempo::hand h : tempo::both_hands) {
                const std::vector<tempo::timed_action>& a = json_demo.of(h);
                const std::vector<tempo::timed_action>& b = csv_demo.of(h);
                REQUIRE(a.size() == b.size());
                for (std::size_t position = 0; position < a.size(); ++position) {
                    CHECK(a[position].what.verb == b[position].what.verb);
                    CHECK(a[position].time == b[position].time);
                    CHECK(a[position].what.object.empty());
                }
            }
        }
    }
    CHECK(takes == 360);
}

TEST_CASE(
    "io bimacs data: the Elaine9010 recordings load with objects, and their bad take is named") {
    if (!bimacs_data_present()) {
        return;
    }
    const fs::path zed =
        bimacs_dir / "elaine9010_bimacs_zed_data" / "zed_data" / "zed_data_ground_truth";
    const tempo::task_demonstrations cooking = tempo::load_bimacs_ground_truth(zed, 1);
    CHECK(cooking.demonstrations.size() == 20);
    CHECK(cooking.demonstrations.front().name == "subject_2/task_1/take_0");
    for (const tempo::demonstration& demo : cooking.demonstrations) {
        CHECK(demo.size() > 0);
        for (const tempo::hand h : tempo::both_hands) {
            for (const tempo::timed_action& action : demo.of(h)) {
                CHECK_FALSE(action.what.object.empty());
            }
        }
    }
    // The OptiTrack set holds one take whose key frames go backwards (112 then 96).
    const fs::path optitrack =
        bimacs_dir / "elaine9010_bimacs_optitrack_data" / "optitrack_data_ground_truth";
    const std::string message = input_error_message(
        [&] { static_cast<void>(tempo::load_bimacs_ground_truth(optitrack, 1, 60.0)); });
    CHECK(message == (optitrack / "subject_0" / "task_1_k_cooking" / "take_5.json").string() +
                         ": /right_hand/4: key frame 96 is not greater than the previous key "
                         "frame 112");
}

TEST_CASE("qualitative networks: GQR files are read, and written back the same") {
    using tempo::interval_algebra;
    using tempo::allen::relation;
    using tempo::allen::relation_set;
    const auto networks = tempo::parse_qualitative_networks<interval_algebra>(
        "# a file of two networks\n"
        "2 #first one  \r\n"
        "0 1 (< m)\n"
        "\n"
        "1 0 ( mi oi )\n" // the converse orientation, intersected with the line above
        "1 2 ( d )\n"
        ".\n"
        "1\n"
        "0 1 ( )\n"
        ".",
        "two.csp");
    REQUIRE(networks.size() == 2);
    CHECK(networks[0].name == "first one");
    CHECK(networks[0].network.size() == 3);
    CHECK(networks[0].network(0, 1) == relation_set{relation::meets});
    CHECK(networks[0].network(2, 1) == relation_set{relation::contains});
    CHECK(networks[0].network(0, 2).is_universe());
    CHECK(networks[1].name.empty());
    CHECK(networks[1].network(0, 1).empty());
    CHECK(tempo::format_qualitative_network(networks[0].network, "first one") ==
          "2 #first one\n0 1 ( m )\n1 2 ( d )\n.\n");
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        const auto drawn = tempo::random_network<interval_algebra>({9, 4.0, 6.5}, seed);
        const auto read = tempo::parse_qualitative_networks<interval_algebra>(
            tempo::format_qualitative_network(drawn, "drawn"));
        REQUIRE(read.size() == 1);
        CHECK(read[0].network == drawn);
    }
    const auto points =
        tempo::parse_qualitative_networks<tempo::point_algebra>("1\n0 1 ( < = )\n.\n");
    CHECK(points[0].network(1, 0) == tempo::point::relation_set{tempo::point::relation::after,
                                                                tempo::point::relation::equals});
}

TEST_CASE("qualitative networks: a bad file is refused with its line and what is wrong") {
    const auto error_of = [](std::string_view text) {
        return tempo::testing::input_error_message([&] {
            (void)tempo::parse_qualitative_networks<tempo::interval_algebra>(text, "bad.csp");
        });
    };
    CHECK(error_of("x #name\n.\n") ==
          "bad.csp:1: expected a header with the largest variable index (0 to 9999) and an "
          "optional #comment, got \"x #name\"");
    CHECK(error_of("-1\n.\n").starts_with("bad.csp:1: expected a header"));
    CHECK(error_of("10000\n.\n").starts_with("bad.csp:1: expected a header"));
    CHECK(error_of("2\n0 3 ( < )\n.\n") ==
          "bad.csp:2: the second variable \"3\" is not an index from 0 to 2 (the header on "
          "line 1 declares 3 variables)");
    CHECK(error_of("2\n\n1 1 ( = )\n.\n") ==
          "bad.csp:3: the pair (1, 1) relates a variable to itself");
    CHECK(error_of("2\n0 1 < m\n.\n") ==
          "bad.csp:2: expected \"i j ( relation ... )\" or \".\", got \"0 1 < m\"");
    CHECK(error_of("2\n0 1 ( < m\n.\n").starts_with("bad.csp:2: expected \"i j ( relation"));
    CHECK(error_of("2\n0 1 ( < eq )\n.\n") ==
          "bad.csp:2: unknown relation \"eq\" (expected < m o fi di si = s d f oi mi >)");
    CHECK(error_of("2\n0 1 ( < )\n") ==
          "bad.csp:2: the network that starts on line 1 has no closing \".\"");
    CHECK(error_of(std::string_view("2\n0 1 ( <\0 )\n.\n", 15)) ==
          "bad.csp:2: a NUL byte inside the line");
    CHECK(tempo::parse_qualitative_networks<tempo::interval_algebra>("").empty());
    // Many small headers must not add up to gigabytes: the file's pairs are capped as well.
    std::string many;
    for (int copy = 0; copy < 5; ++copy) {
        many += "4\n.\n";
    }
    CHECK(tempo::parse_qualitative_networks<tempo::interval_algebra>(many, "many.csp", 12).size() ==
          5);
    many += "4\n.\n";
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::parse_qualitative_networks<tempo::interval_algebra>(many, "many.csp",
                                                                               12);
          }) == "many.csp:11: the networks up to this one hold more pairs than one network of 12 "
                "variables, the most a file may");
    CHECK(tempo::testing::input_error_message([] {
              (void)tempo::parse_qualitative_networks<tempo::interval_algebra>("12\n.\n", "big",
                                                                               12);
          }) == "big:1: expected a header with the largest variable index (0 to 11) and an "
                "optional #comment, got \"12\"");
    CHECK(tempo::testing::input_error_message([] {
              (void)tempo::format_qualitative_network(
                  tempo::constraint_network<tempo::interval_algebra>(2), "two\nlines");
          }) == "format_qualitative_network: the name \"two\nlines\" has a line break, which "
                "would end the header");
    CHECK(tempo::testing::input_error_message([] {
              (void)tempo::format_qualitative_network(
                  tempo::constraint_network<tempo::interval_algebra>(0));
          }) == "format_qualitative_network: a network of no variables has no largest index to "
                "write");
}

TEST_SUITE_END();

} // namespace tempo_tests::io
