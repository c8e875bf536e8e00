// The JSON output of the task modes ("tempo.modes", version 1): what find_modes found, for a
// reader outside tempo (a script choosing which mode to plan, a report). It is an output only:
// tempo never reads it back, since the modes are a function of the demonstrations. Names, not
// indices, identify demonstrations, so the file stays meaningful beside its input.
//
//   {"format": "tempo.modes", "version": 1, "task": "task_5_k_cereals",
//    "demonstrations": 60, "similarity": 0.44,
//    "mirrored": ["subject_3/task_5/take_0", ...],
//    "modes": [
//      {"mode": 0, "demonstrations": ["subject_1/task_5/take_5", ...], "support": 0.3167,
//       "similarity": 0.66,
//       "sequence": {"left": [{"verb": "approach", "object": "bowl"}, ...],
//                    "right": [{"verb": "approach", "object": "cereals"}, ...]}}, ...]}
//
// - "demonstrations" (integer): how many the task has; "similarity": the mean Jaccard
//   similarity of the step sets of all pairs of them (task/modes.hpp).
// - "mirrored": the names of the demonstrations recorded with the hands swapped, in input
//   order; every later member names hands as oriented (mirrored ones exchanged).
// - "modes": largest first, "mode" is the position (the number --mode takes). "demonstrations":
//   the members' names in input order; "support": their share of all; "similarity": the mean
//   Jaccard similarity within; "sequence": per hand, the steps at least half of the members
//   perform, in order ("object" omitted when empty).
// Numbers are written in their shortest form that reads back exactly.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tempo/core/error.hpp"
#include "tempo/io/json_support.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/modes.hpp"

namespace tempo {

inline constexpr const char* modes_format_name = "tempo.modes";
inline constexpr int modes_format_version = 1;

/// The document of `found`, the modes of `task` (the demonstrations find_modes was given).
/// Raises input_error when the two do not belong together or a name cannot be written.
[[nodiscard]] inline nlohmann::json modes_to_json(const task_demonstrations& task,
                                                  const task_modes& found) {
    const std::size_t count = task.demonstrations.size();
    if (found.oriented.demonstrations.size() != count || found.alignment.mirrored.size() != count) {
        throw input_error("modes_to_json: the modes are of " +
                          std::to_string(found.oriented.demonstrations.size()) +
                          " demonstrations, the task \"" + task.name + "\" has " +
                          std::to_string(count));
    }
    const auto name_of = [&](std::size_t d, const std::string& pointer) {
        const std::string& name = task.demonstrations[d].name;
        detail::check_writable_string(name, pointer);
        return name;
    };
    detail::check_writable_string(task.name, "/task");
    nlohmann::json mirrored = nlohmann::json::array();
    for (const std::size_t d : found.mirrored()) {
        mirrored.push_back(name_of(d, "/mirrored/" + std::to_string(mirrored.size())));
    }
    nlohmann::json modes = nlohmann::json::array();
    for (std::size_t m = 0; m < found.modes.size(); ++m) {
        const demonstrated_mode& mode = found.modes[m];
        const std::string pointer = "/modes/" + std::to_string(m);
        nlohmann::json members = nlohmann::json::array();
        for (const std::size_t d : mode.demonstrations) {
            members.push_back(
                name_of(d, pointer + "/demonstrations/" + std::to_string(members.size())));
        }
        nlohmann::json sequence = nlohmann::json::object();
        for (const hand h : both_hands) {
            nlohmann::json steps = nlohmann::json::array();
            for (const action& step : mode.sequence_of(h)) {
                const std::string at = pointer + "/sequence/" + std::string(to_string(h)) + "/" +
                                       std::to_string(steps.size());
                detail::check_writable_string(step.verb, at + "/verb");
                detail::check_writable_string(step.object, at + "/object");
                nlohmann::json entry = nlohmann::json::object();
                entry["verb"] = step.verb;
                if (!step.object.empty()) {
                    entry["object"] = step.object;
                }
                steps.push_back(std::move(entry));
            }
            sequence[std::string(to_string(h))] = std::move(steps);
        }
        nlohmann::json entry = nlohmann::json::object();
        entry["mode"] = m;
        entry["demonstrations"] = std::move(members);
        entry["support"] = mode.support;
        entry["similarity"] = mode.similarity;
        entry["sequence"] = std::move(sequence);
        modes.push_back(std::move(entry));
    }
    nlohmann::json document = nlohmann::json::object();
    document["format"] = modes_format_name;
    document["version"] = modes_format_version;
    document["task"] = task.name;
    document["demonstrations"] = count;
    document["similarity"] = found.similarity;
    document["mirrored"] = std::move(mirrored);
    document["modes"] = std::move(modes);
    return document;
}

/// Writes modes_to_json to `file` (replacing it) without ever leaving a partial file; failures
/// name the path.
inline void write_modes(const std::filesystem::path& file, const task_demonstrations& task,
                        const task_modes& found) {
    std::string text;
    try {
        text = modes_to_json(task, found).dump(2) + "\n";
    } catch (const input_error& failure) {
        throw input_error(file.string() + ": cannot write: " + failure.what());
    }
    write_text_file(file, text);
}

} // namespace tempo
