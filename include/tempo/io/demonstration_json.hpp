// The JSON file format for demonstrations ("tempo.demonstrations", version 1), read and written
// with nlohmann-json. Reading checks every field and raises input_error naming the source (the
// file) and the JSON pointer of the bad field; writing refuses anything it could not read back.
// Nothing here may guess a repair, drop a field it does not know, or write a partial file.
//
// Format, version 1 (one UTF-8 JSON object):
//
//   {"format": "tempo.demonstrations", "version": 1, "task": "prepare cereals",
//    "demonstrations": [
//      {"name": "take 0",
//       "left":  [{"verb": "hold", "object": "bowl",    "start": 0.5, "end": 4.0}],
//       "right": [{"verb": "pour", "object": "cereals", "start": 1.0, "end": 2.5},
//                 {"verb": "place",                     "start": 2.5, "end": 3.0}]}]}
//
// - "format" (string) and "version" (integer): optional on reading; when present they must be
//   "tempo.demonstrations" and 1 (any other version is an error). Always written.
// - "task" (string, required): the task's name. "demonstrations" (array, required, may be
//   empty): each an object with "name" (string), "left" and "right" (arrays of actions), all
//   required.
// - An action: "verb" (non-empty string, required), "object" (string, optional, "" when absent
//   and omitted on writing when empty), "start" and "end" (numbers, seconds, required) with
//   0 <= start < end and both finite. Within one hand actions are in time order and do not
//   overlap (end of one <= start of the next), as validate() in task/demonstration.hpp checks.
// - A member not listed here is an error (a misspelt "object" must not vanish silently).
// - Numbers are written in their shortest form that reads back exactly, so write -> read
//   returns equal demonstrations.
//
// Error messages read "<source>: <JSON pointer>: <what is wrong>", e.g.
//   cereals.json: /demonstrations/2/left/0/end: expected a number, got string "4s"
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/io/json_support.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

inline constexpr std::string_view demonstrations_format_name = "tempo.demonstrations";
inline constexpr int demonstrations_format_version = 1;

namespace detail {

inline constexpr const char* empty_demonstrations_reason =
    "the array is empty: a task needs at least one demonstration to learn from";

/// Reads the fields of one JSON document, naming the source and pointer of every failure.
class demonstration_json_reader : public json_reader {
public:
    using json_reader::json_reader;

    double time_value(const nlohmann::json& value, const std::string& pointer) const {
        if (!value.is_number()) {
            fail(pointer, "expected a number, got " + describe_json_value(value));
        }
        const double seconds = value.get<double>();
        if (!std::isfinite(seconds)) {
            fail(pointer, "the time " + format_number(seconds) + " is not finite");
        }
        if (seconds < 0) {
            fail(pointer, "the time " + format_number(seconds) + " is negative (times are >= 0)");
        }
        if (seconds > max_demonstration_time) {
            fail(pointer, "the time " + format_number(seconds) +
                              " s is beyond 1e9 s (31 years): times are seconds of one recording "
                              "(tempo::max_demonstration_time)");
        }
        return seconds;
    }

    timed_action action_value(const nlohmann::json& value, const std::string& pointer) const {
        expect_object(value, pointer);
        expect_only_members(value, pointer, {"verb", "object", "start", "end"});
        timed_action result;
        result.what.verb = text(member(value, pointer, "verb"), pointer + "/verb");
        if (result.what.verb.empty()) {
            fail(pointer + "/verb", "the verb is empty");
        }
        if (const auto object = value.find("object"); object != value.end()) {
            result.what.object = text(*object, pointer + "/object");
        }
        result.time.start = time_value(member(value, pointer, "start"), pointer + "/start");
        result.time.end = time_value(member(value, pointer, "end"), pointer + "/end");
        if (!(result.time.end > result.time.start)) {
            fail(pointer + "/end", "the end " + format_number(result.time.end) +
                                       " is not after the start " +
                                       format_number(result.time.start));
        }
        return result;
    }

    demonstration demonstration_value(const nlohmann::json& value,
                                      const std::string& pointer) const {
        expect_object(value, pointer);
        expect_only_members(value, pointer, {"name", "left", "right"});
        demonstration result;
        result.name = text(member(value, pointer, "name"), pointer + "/name");
        for (const hand h : both_hands) {
            const std::string hand_pointer = pointer + "/" + std::string(to_string(h));
            const nlohmann::json& actions =
                array(member(value, pointer, h == hand::left ? "left" : "right"), hand_pointer);
            std::vector<timed_action>& sequence = result.of(h);
            sequence.reserve(actions.size());
            for (std::size_t index = 0; index < actions.size(); ++index) {
                sequence.push_back(
                    action_value(actions[index], hand_pointer + "/" + std::to_string(index)));
            }
        }
        try {
            validate(result);
        } catch (const input_error& failure) {
            fail(pointer, failure.what());
        }
        return result;
    }
};

/// The checks reading makes, applied before writing, so that nothing is written that cannot
/// be read back.
inline void check_writable(const task_demonstrations& task) {
    check_writable_string(task.name, "/task");
    if (task.demonstrations.empty()) {
        throw_json_error("", "/demonstrations", empty_demonstrations_reason);
    }
    for (std::size_t index = 0; index < task.demonstrations.size(); ++index) {
        const demonstration& demo = task.demonstrations[index];
        const std::string pointer = "/demonstrations/" + std::to_string(index);
        check_writable_string(demo.name, pointer + "/name");
        for (const hand h : both_hands) {
            const std::vector<timed_action>& actions = demo.of(h);
            for (std::size_t position = 0; position < actions.size(); ++position) {
                const std::string action_pointer =
                    pointer + "/" + std::string(to_string(h)) + "/" + std::to_string(position);
                check_writable_string(actions[position].what.verb, action_pointer + "/verb");
                check_writable_string(actions[position].what.object, action_pointer + "/object");
                if (actions[position].time.start < 0) {
                    throw_json_error("", action_pointer + "/start",
                                     "the time " + format_number(actions[position].time.start) +
                                         " is negative (times are >= 0)");
                }
            }
        }
        try {
            validate(demo);
        } catch (const input_error& failure) {
            throw_json_error("", pointer, failure.what());
        }
    }
}

inline nlohmann::json action_to_json(const timed_action& action) {
    nlohmann::json result = nlohmann::json::object();
    result["verb"] = action.what.verb;
    if (!action.what.object.empty()) {
        result["object"] = action.what.object;
    }
    result["start"] = action.time.start;
    result["end"] = action.time.end;
    return result;
}

/// One action on one line, members in the documented order (nlohmann sorts keys).
inline std::string action_line(const timed_action& action) {
    std::string line = "{\"verb\": " + nlohmann::json(action.what.verb).dump();
    if (!action.what.object.empty()) {
        line += ", \"object\": " + nlohmann::json(action.what.object).dump();
    }
    line += ", \"start\": " + nlohmann::json(action.time.start).dump();
    line += ", \"end\": " + nlohmann::json(action.time.end).dump() + "}";
    return line;
}

} // namespace detail

/// The document of `task` in the format above. Throws input_error (naming the JSON pointer)
/// for what reading would reject: invalid intervals, negative times, overlaps, bad UTF-8.
[[nodiscard]] inline nlohmann::json to_json(const task_demonstrations& task) {
    detail::check_writable(task);
    nlohmann::json demonstrations = nlohmann::json::array();
    for (const demonstration& demo : task.demonstrations) {
        nlohmann::json entry = nlohmann::json::object();
        entry["name"] = demo.name;
        for (const hand h : both_hands) {
            nlohmann::json actions = nlohmann::json::array();
            for (const timed_action& action : demo.of(h)) {
                actions.push_back(detail::action_to_json(action));
            }
            entry[std::string(to_string(h))] = std::move(actions);
        }
        demonstrations.push_back(std::move(entry));
    }
    nlohmann::json document = nlohmann::json::object();
    document["format"] = demonstrations_format_name;
    document["version"] = demonstrations_format_version;
    document["task"] = task.name;
    document["demonstrations"] = std::move(demonstrations);
    return document;
}

/// The demonstrations in `document`; every error names `source` and the JSON pointer.
[[nodiscard]] inline task_demonstrations demonstrations_from_json(const nlohmann::json& document,
                                                                  std::string_view source) {
    const detail::demonstration_json_reader reader(source);
    reader.expect_object(document, "");
    reader.expect_only_members(document, "", {"format", "version", "task", "demonstrations"});
    reader.check_header(document, demonstrations_format_name, demonstrations_format_version);
    task_demonstrations result;
    result.name = reader.text(reader.member(document, "", "task"), "/task");
    const nlohmann::json& entries =
        reader.array(reader.member(document, "", "demonstrations"), "/demonstrations");
    if (entries.empty()) {
        reader.fail("/demonstrations", detail::empty_demonstrations_reason);
    }
    result.demonstrations.reserve(entries.size());
    for (std::size_t index = 0; index < entries.size(); ++index) {
        result.demonstrations.push_back(
            reader.demonstration_value(entries[index], "/demonstrations/" + std::to_string(index)));
    }
    return result;
}

/// demonstrations_from_json of JSON text; a syntax error names `source` and the byte.
[[nodiscard]] inline task_demonstrations parse_demonstrations(std::string_view text,
                                                              std::string_view source) {
    return demonstrations_from_json(detail::parse_json_text(text, source), source);
}

/// The text write_demonstrations writes: the format above, one action per line.
[[nodiscard]] inline std::string dump_demonstrations(const task_demonstrations& task) {
    detail::check_writable(task);
    std::string text = "{\n  \"format\": " + nlohmann::json(demonstrations_format_name).dump() +
                       ",\n  \"version\": " + std::to_string(demonstrations_format_version) +
                       ",\n  \"task\": " + nlohmann::json(task.name).dump() +
                       ",\n  \"demonstrations\": [";
    for (std::size_t index = 0; index < task.demonstrations.size(); ++index) {
        const demonstration& demo = task.demonstrations[index];
        text += index == 0 ? "\n" : ",\n";
        text += "    {\"name\": " + nlohmann::json(demo.name).dump();
        for (const hand h : both_hands) {
            const std::vector<timed_action>& actions = demo.of(h);
            text += ",\n     \"" + std::string(to_string(h)) + "\": [";
            for (std::size_t position = 0; position < actions.size(); ++position) {
                text += position == 0 ? "\n       " : ",\n       ";
                text += detail::action_line(actions[position]);
            }
            text += actions.empty() ? "]" : "\n     ]";
        }
        text += "}";
    }
    text += task.demonstrations.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return text;
}

/// Reads a demonstrations file; every error names the path.
[[nodiscard]] inline task_demonstrations read_demonstrations(const std::filesystem::path& file) {
    return parse_demonstrations(read_text_file(file), file.string());
}

/// Writes `task` to `file` (replacing it). The text goes to a temporary file beside it that
/// is then renamed, so a failure never leaves a partial file; failures name the path.
inline void write_demonstrations(const std::filesystem::path& file,
                                 const task_demonstrations& task) {
    std::string text;
    try {
        text = dump_demonstrations(task);
    } catch (const input_error& failure) {
        throw input_error(file.string() + ": cannot write: " + failure.what());
    }
    write_text_file(file, text);
}

} // namespace tempo
