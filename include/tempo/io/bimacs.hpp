// Loaders for the KIT Bimanual Actions Dataset (Bimacs; Dreher, Wächter, Asfour, RA-L 2020):
// the official per-take action ground truth (and its object-extended Elaine9010 variant), the
// segments.csv and manifest.csv tables derived from it, and the id tables of actions, object
// classes and tasks. Frames become seconds with the recording's frame rate (end frames are
// exclusive). Idle (action 0) and unlabelled (null) segments are not actions: they are left
// out of demonstrations by definition, and the raw segment functions still return them.
// Nothing here may repair data: every malformed value is an input_error naming the file and
// where in it (JSON pointer, or line and column).
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/task/demonstration.hpp"

namespace tempo {

/// Action names by id (the 14 Bimacs action classes).
inline constexpr std::array<std::string_view, 14> bimacs_action_names{
    "idle", "approach", "retreat", "lift", "place", "hold",  "pour",
    "cut",  "hammer",   "saw",     "stir", "screw", "drink", "wipe"};

inline constexpr int bimacs_idle_action = 0;

/// Object class names by id, spelt as the dataset's class_name strings (also the spelling of
/// segments.csv), e.g. "cuttingboard" for the manual's "cutting board".
inline constexpr std::array<std::string_view, 16> bimacs_object_class_names{
    "bowl",   "knife",     "screwdriver", "cuttingboard", "whisk",  "hammer",
    "bottle", "cup",       "banana",      "cereals",      "sponge", "woodenwedge",
    "saw",    "harddrive", "LeftHand",    "RightHand"};

/// Task names; task number t (1..9) is at index t - 1. They are also the folder names.
inline constexpr std::array<std::string_view, 9> bimacs_task_names{
    "task_1_k_cooking",         "task_2_k_cooking_with_bowls",
    "task_3_k_pouring",         "task_4_k_wiping",
    "task_5_k_cereals",         "task_6_w_hard_drive",
    "task_7_w_free_hard_drive", "task_8_w_hammering",
    "task_9_w_sawing"};

[[nodiscard]] inline std::string_view bimacs_action_name(int id) {
    if (id < 0 || id >= static_cast<int>(bimacs_action_names.size())) {
        throw input_error("unknown Bimacs action id " + std::to_string(id) + " (expected 0..13)");
    }
    return bimacs_action_names[static_cast<std::size_t>(id)];
}

[[nodiscard]] inline std::string_view bimacs_object_class_name(int id) {
    if (id < 0 || id >= static_cast<int>(bimacs_object_class_names.size())) {
        throw input_error("unknown Bimacs object class id " + std::to_string(id) +
                          " (expected 0..15)");
    }
    return bimacs_object_class_names[static_cast<std::size_t>(id)];
}

[[nodiscard]] inline std::string_view bimacs_task_name(int task) {
    if (task < 1 || task > static_cast<int>(bimacs_task_names.size())) {
        throw input_error("unknown Bimacs task number " + std::to_string(task) +
                          " (expected 1..9)");
    }
    return bimacs_task_names[static_cast<std::size_t>(task - 1)];
}

/// One labelled stretch of one hand, frames [start_frame, end_frame).
struct bimacs_segment {
    int start_frame{};
    int end_frame{};
    std::optional<int> action_id;       ///< none: unlabelled (null in the ground truth)
    std::optional<int> object_class_id; ///< Elaine9010 variant only
    std::string instance;               ///< Elaine9010 variant only, e.g. "whisk_1"

    /// Idle and unlabelled segments are not actions.
    [[nodiscard]] bool is_action() const noexcept {
        return action_id.has_value() && *action_id != bimacs_idle_action;
    }
    friend bool operator==(const bimacs_segment&, const bimacs_segment&) = default;
};

/// The raw segments of one take, idle and null ones included.
struct bimacs_take_segments {
    std::vector<bimacs_segment> left;
    std::vector<bimacs_segment> right;

    [[nodiscard]] const std::vector<bimacs_segment>& of(hand h) const noexcept {
        return h == hand::left ? left : right;
    }
    [[nodiscard]] std::vector<bimacs_segment>& of(hand h) noexcept {
        return h == hand::left ? left : right;
    }
};

namespace detail {

inline constexpr const char* bimacs_hand_key(hand h) noexcept {
    return h == hand::left ? "left_hand" : "right_hand";
}

inline void check_frames_per_second(double frames_per_second, std::string_view source) {
    if (!std::isfinite(frames_per_second) || !(frames_per_second > 0)) {
        throw input_error(source_prefix(source) + "frames_per_second = " +
                          format_number(frames_per_second) + " is not a positive finite number");
    }
}

/// An integer JSON value in [low, high], or an input_error at `pointer` describing `what`.
inline int bimacs_json_integer(const nlohmann::json& value, std::string_view source,
                               const std::string& pointer, const char* what, long long low,
                               long long high) {
    bool in_range = false;
    if (value.is_number_unsigned()) {
        const unsigned long long number = value.get<unsigned long long>();
        in_range = number <= static_cast<unsigned long long>(high) &&
                   (low <= 0 || number >= static_cast<unsigned long long>(low));
    } else if (value.is_number_integer()) {
        const long long number = value.get<long long>();
        in_range = number >= low && number <= high;
    }
    if (!in_range) {
        throw_json_error(source, pointer,
                         std::string("expected ") + what + ", got " + describe_json_value(value));
    }
    return static_cast<int>(value.get<long long>());
}

inline constexpr long long bimacs_largest_frame = std::numeric_limits<int>::max();

/// Fills the label of `segment` from an official label (id or null) or an Elaine9010 one
/// ([action_id, object_class_id, "instance"]).
inline void read_bimacs_label(const nlohmann::json& label, std::string_view source,
                              const std::string& pointer, bimacs_segment& segment) {
    constexpr long long last_action = static_cast<long long>(bimacs_action_names.size()) - 1;
    constexpr long long last_object = static_cast<long long>(bimacs_object_class_names.size()) - 1;
    const char* const action_expected = "an action id (0..13) or null";
    if (label.is_null()) {
        return;
    }
    if (!label.is_array()) {
        segment.action_id =
            bimacs_json_integer(label, source, pointer, action_expected, 0, last_action);
        return;
    }
    if (label.size() != 3) {
        throw_json_error(source, pointer,
                         "expected a label [action_id, object_class_id, instance], got " +
                             std::to_string(label.size()) + " elements");
    }
    if (!label[0].is_null()) {
        segment.action_id =
            bimacs_json_integer(label[0], source, pointer + "/0", action_expected, 0, last_action);
    }
    if (!label[1].is_null()) {
        segment.object_class_id = bimacs_json_integer(
            label[1], source, pointer + "/1", "an object class id (0..15) or null", 0, last_object);
    }
    if (!label[2].is_null()) {
        if (!label[2].is_string()) {
            throw_json_error(source, pointer + "/2",
                             "expected an instance name or null, got " +
                                 describe_json_value(label[2]));
        }
        segment.instance = label[2].get<std::string>();
    }
}

inline std::vector<bimacs_segment> bimacs_hand_segments(const nlohmann::json& take,
                                                        std::string_view source, hand h) {
    const std::string pointer = std::string("/") + bimacs_hand_key(h);
    const nlohmann::json::const_iterator found = take.find(bimacs_hand_key(h));
    if (found == take.end()) {
        throw_json_error(source, "", std::string("missing member \"") + bimacs_hand_key(h) + "\"");
    }
    const nlohmann::json& list = *found;
    if (!list.is_array()) {
        throw_json_error(source, pointer, "expected an array, got " + describe_json_value(list));
    }
    if (list.size() % 2 == 0 && !list.empty()) {
        throw_json_error(source, pointer,
                         "has even length " + std::to_string(list.size()) +
                             " (expected key frames alternating with labels, ending with a "
                             "key frame)");
    }
    std::vector<bimacs_segment> segments;
    segments.reserve(list.size() / 2);
    const char* const frame_expected = "a key frame (an integer >= 0)";
    int previous = list.empty() ? 0
                                : bimacs_json_integer(list[0], source, pointer + "/0",
                                                      frame_expected, 0, bimacs_largest_frame);
    for (std::size_t index = 1; index + 1 < list.size(); index += 2) {
        bimacs_segment segment;
        segment.start_frame = previous;
        read_bimacs_label(list[index], source, pointer + "/" + std::to_string(index), segment);
        const std::string frame_pointer = pointer + "/" + std::to_string(index + 1);
        segment.end_frame = bimacs_json_integer(list[index + 1], source, frame_pointer,
                                                frame_expected, 0, bimacs_largest_frame);
        if (segment.end_frame <= segment.start_frame) {
            throw_json_error(source, frame_pointer,
                             "key frame " + std::to_string(segment.end_frame) +
                                 " is not greater than the previous key frame " +
                                 std::to_string(segment.start_frame));
        }
        previous = segment.end_frame;
        segments.push_back(std::move(segment));
    }
    return segments;
}

inline timed_action bimacs_timed_action(int action_id, std::string object, int start_frame,
                                        int end_frame, double frames_per_second) {
    return {
        {std::string(bimacs_action_names[static_cast<std::size_t>(action_id)]), std::move(object)},
        {start_frame / frames_per_second, end_frame / frames_per_second}};
}

inline void validate_loaded(const demonstration& demo, std::string_view source) {
    try {
        validate(demo);
    } catch (const input_error& failure) {
        throw input_error(source_prefix(source) + failure.what());
    }
}

inline demonstration bimacs_demonstration(const bimacs_take_segments& take, std::string name,
                                          std::string_view source, double frames_per_second) {
    check_frames_per_second(frames_per_second, source);
    demonstration result;
    result.name = std::move(name);
    for (const hand h : both_hands) {
        for (const bimacs_segment& segment : take.of(h)) {
            if (segment.is_action()) {
                result.of(h).push_back(bimacs_timed_action(
                    *segment.action_id,
                    segment.object_class_id
                        ? std::string(bimacs_object_class_names[static_cast<std::size_t>(
                              *segment.object_class_id)])
                        : std::string(),
                    segment.start_frame, segment.end_frame, frames_per_second));
            }
        }
    }
    validate_loaded(result, source);
    return result;
}

/// The number in "<prefix><digits><suffix>", or none when `name` is not of that shape.
inline std::optional<int> numbered_name(std::string_view name, std::string_view prefix,
                                        std::string_view suffix) {
    if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
        !name.ends_with(suffix)) {
        return std::nullopt;
    }
    const std::string_view digits =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    int number = 0;
    const std::from_chars_result parsed =
        std::from_chars(digits.data(), digits.data() + digits.size(), number);
    if (parsed.ec != std::errc{} || parsed.ptr != digits.data() + digits.size() ||
        digits.front() == '-' || digits.front() == '+') {
        return std::nullopt;
    }
    return number;
}

inline void require_directory(const std::filesystem::path& folder, std::string_view role) {
    std::error_code status;
    if (!std::filesystem::is_directory(folder, status)) {
        throw input_error(
            folder.string() + ": " + std::string(role) +
            (std::filesystem::exists(folder, status) ? " is not a folder" : " does not exist"));
    }
}

struct numbered_listing {
    std::vector<std::pair<int, std::filesystem::path>> numbered; ///< sorted by number
    std::vector<std::filesystem::path> others;
};

/// The entries of `folder` named prefix<n>suffix (folders or regular files, as asked), and the
/// others; two entries with the same number are an error.
inline numbered_listing numbered_entries(const std::filesystem::path& folder,
                                         std::string_view prefix, std::string_view suffix,
                                         bool directories) {
    numbered_listing listing;
    std::vector<std::pair<int, std::filesystem::path>>& entries = listing.numbered;
    std::error_code status;
    std::filesystem::directory_iterator iterator(folder, status);
    if (status) {
        throw input_error(folder.string() + ": cannot list the folder: " + status.message());
    }
    for (; iterator != std::filesystem::directory_iterator(); iterator.increment(status)) {
        const std::filesystem::path& entry = iterator->path();
        const std::string name = entry.filename().string();
        const std::optional<int> number = numbered_name(name, prefix, suffix);
        const bool right_kind =
            directories ? iterator->is_directory(status) : iterator->is_regular_file(status);
        if (number && right_kind) {
            entries.emplace_back(*number, entry);
        } else {
            listing.others.push_back(entry);
        }
    }
    if (status) {
        throw input_error(folder.string() + ": cannot list the folder: " + status.message());
    }
    std::sort(entries.begin(), entries.end());
    for (std::size_t index = 1; index < entries.size(); ++index) {
        if (entries[index].first == entries[index - 1].first) {
            throw input_error(entries[index].second.string() + ": has the same number as " +
                              entries[index - 1].second.string());
        }
    }
    return listing;
}

inline std::string bimacs_take_name(int subject, int task, int take) {
    return "subject_" + std::to_string(subject) + "/task_" + std::to_string(task) + "/take_" +
           std::to_string(take);
}

} // namespace detail

/// The raw segments of a per-take ground-truth document ({"right_hand": [...],
/// "left_hand": [...]}, official or Elaine9010 labels). An empty or truncated hand is taken as
/// it is. Errors name `source` and the JSON pointer (hand and index in its array).
[[nodiscard]] inline bimacs_take_segments bimacs_segments_of(const nlohmann::json& take,
                                                             std::string_view source = {}) {
    if (!take.is_object()) {
        detail::throw_json_error(source, "",
                                 "expected an object, got " + detail::describe_json_value(take));
    }
    for (const auto& [key, value] : take.items()) {
        if (key != "right_hand" && key != "left_hand") {
            detail::throw_json_error(source, "", "unknown member \"" + key + "\"");
        }
    }
    bimacs_take_segments result;
    result.right = detail::bimacs_hand_segments(take, source, hand::right);
    result.left = detail::bimacs_hand_segments(take, source, hand::left);
    return result;
}

/// The demonstration of one take: its actions (idle and null left out), verb = action name,
/// object = object class name in the Elaine9010 variant and empty in the official one.
/// Errors name `name` as the source.
[[nodiscard]] inline demonstration bimacs_take_from_json(const nlohmann::json& take,
                                                         std::string_view name,
                                                         double frames_per_second = 30.0) {
    return detail::bimacs_demonstration(bimacs_segments_of(take, name), std::string(name), name,
                                        frames_per_second);
}

/// bimacs_take_from_json of a file; errors name the file.
[[nodiscard]] inline demonstration read_bimacs_take(const std::filesystem::path& file,
                                                    std::string_view name,
                                                    double frames_per_second = 30.0) {
    const std::string source = file.string();
    const nlohmann::json document = detail::parse_json_text(read_text_file(file), source);
    return detail::bimacs_demonstration(bimacs_segments_of(document, source), std::string(name),
                                        source, frames_per_second);
}

/// Every take of `task` under `root`, the folder holding subject_S/<task name>/take_K.json
/// (e.g. .../reconstructed_ground_truth), ordered by subject then take (numerically) and named
/// "subject_S/task_T/take_K". Every subject_S folder must hold the task's folder, which may
/// hold only take_K.json files (hidden files aside); entries of the root not named subject_S
/// are not subjects and are passed over. One frame rate is used for all takes.
[[nodiscard]] inline task_demonstrations load_bimacs_ground_truth(const std::filesystem::path& root,
                                                                  int task,
                                                                  double frames_per_second = 30.0) {
    const std::string_view task_name = bimacs_task_name(task);
    detail::check_frames_per_second(frames_per_second, root.string());
    detail::require_directory(root, "the Bimacs ground-truth folder");
    const std::vector<std::pair<int, std::filesystem::path>> subjects =
        detail::numbered_entries(root, "subject_", "", true).numbered;
    if (subjects.empty()) {
        throw input_error(root.string() + ": holds no subject_<number> folders");
    }
    task_demonstrations result;
    result.name = std::string(task_name);
    for (const auto& [subject, subject_folder] : subjects) {
        const std::filesystem::path task_folder = subject_folder / task_name;
        detail::require_directory(task_folder, "the task folder");
        const detail::numbered_listing takes =
            detail::numbered_entries(task_folder, "take_", ".json", false);
        for (const std::filesystem::path& entry : takes.others) {
            if (!entry.filename().string().starts_with(".")) {
                throw input_error(entry.string() + ": unexpected entry (a task folder holds "
                                                   "only take_<number>.json files)");
            }
        }
        if (takes.numbered.empty()) {
            throw input_error(task_folder.string() + ": holds no take_<number>.json files");
        }
        for (const auto& [take, file] : takes.numbered) {
            result.demonstrations.push_back(read_bimacs_take(
                file, detail::bimacs_take_name(subject, task, take), frames_per_second));
        }
    }
    return result;
}

/// Which object column of segments.csv names a segment's object.
enum class bimacs_object_source { curated, heuristic };

/// One row of segments.csv, checked: ids in range and agreeing with the names beside them.
struct bimacs_segment_row {
    std::size_t line{}; ///< 1-based line in the file
    int subject{};
    int task{};
    int take{};
    std::string task_name;
    hand which{};
    int start_frame{};
    int end_frame{};              ///< exclusive
    std::optional<int> action_id; ///< none: unlabelled (-1, "null")
    std::string object_heuristic; ///< "" none; several joined with '+'
    int object_heuristic_id{};    ///< -1 none, -2 several, otherwise the class id
    std::string object_curated;
    int object_curated_id{};
    std::string source;

    [[nodiscard]] bool is_action() const noexcept {
        return action_id.has_value() && *action_id != bimacs_idle_action;
    }
};

/// One row of manifest.csv: what is known about one take.
struct bimacs_manifest_row {
    std::size_t line{};
    int subject{};
    int task{};
    int take{};
    std::string task_name;
    int n_frames{};
    int right_segments{};
    bool right_complete{};
    int left_segments_known{};
    bool left_complete{};
    int left_known_until_frame{};
};

namespace detail {

/// A comma-separated table without quoting (the Bimacs tables have none; a quote is refused
/// rather than misread). Columns are found by header name, so their order may differ.
class bimacs_csv_table {
public:
    /// The table in `text`, read from `source` (what messages name).
    bimacs_csv_table(std::string source, std::string text, std::vector<std::string_view> columns)
        : source_(std::move(source)), text_(std::move(text)), columns_(std::move(columns)) {
        if (std::string_view(text_).starts_with("\xEF\xBB\xBF")) {
            position_ = 3;
        }
        std::vector<std::string_view> header;
        if (!next_line(header)) {
            throw input_error(source_ + ": the file is empty (expected a header line)");
        }
        header_size_ = header.size();
        // A repeated name would make the column read depend on which copy is found first.
        for (std::size_t column = 0; column < header.size(); ++column) {
            const auto earlier =
                std::find(header.begin(), header.begin() + std::ptrdiff_t(column), header[column]);
            if (earlier != header.begin() + std::ptrdiff_t(column)) {
                throw input_error(source_ + ":1: column \"" + std::string(header[column]) +
                                  "\" appears twice in the header (columns " +
                                  std::to_string(earlier - header.begin() + 1) + " and " +
                                  std::to_string(column + 1) + ")");
            }
        }
        for (const std::string_view column : columns_) {
            const auto found = std::find(header.begin(), header.end(), column);
            if (found == header.end()) {
                throw input_error(source_ + ":1: missing column \"" + std::string(column) + "\"");
            }
            indices_.push_back(static_cast<std::size_t>(found - header.begin()));
        }
    }

    // Not copyable: the current row's fields are views into text_.
    bimacs_csv_table(const bimacs_csv_table&) = delete;
    bimacs_csv_table& operator=(const bimacs_csv_table&) = delete;

    /// Moves to the next non-empty row; false at the end of the file.
    bool next_row() {
        while (next_line(fields_)) {
            if (fields_.size() == 1 && fields_[0].empty()) {
                continue;
            }
            if (fields_.size() != header_size_) {
                throw input_error(location() + ": has " + std::to_string(fields_.size()) +
                                  " fields, the header has " + std::to_string(header_size_));
            }
            return true;
        }
        return false;
    }

    [[nodiscard]] std::size_t line() const noexcept { return line_; }

    [[nodiscard]] std::string_view field(std::size_t column) const {
        return fields_[indices_[column]];
    }

    [[noreturn]] void fail(std::size_t column, const std::string& what) const {
        throw input_error(location() + ": column " + std::string(columns_[column]) + ": " + what);
    }

    [[nodiscard]] int integer(std::size_t column, int low, int high) const {
        const std::string_view text = field(column);
        int value = 0;
        const std::from_chars_result parsed =
            std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || parsed.ec != std::errc{} || parsed.ptr != text.data() + text.size()) {
            fail(column, "expected an integer, got \"" + std::string(text) + "\"");
        }
        if (value < low || value > high) {
            fail(column, std::to_string(value) + " is out of range (expected " +
                             std::to_string(low) + ".." + std::to_string(high) + ")");
        }
        return value;
    }

    [[nodiscard]] bool flag(std::size_t column) const {
        const std::string_view text = field(column);
        if (text != "0" && text != "1") {
            fail(column, "expected 0 or 1, got \"" + std::string(text) + "\"");
        }
        return text == "1";
    }

private:
    std::string location() const { return source_ + ":" + std::to_string(line_); }

    bool next_line(std::vector<std::string_view>& fields) {
        if (position_ >= text_.size()) {
            return false;
        }
        ++line_;
        const std::string_view text(text_);
        std::size_t end = text.find('\n', position_);
        if (end == std::string_view::npos) {
            end = text.size();
        }
        std::string_view line = text.substr(position_, end - position_);
        position_ = end + 1;
        if (line.ends_with('\r')) {
            line.remove_suffix(1);
        }
        if (line.find('"') != std::string_view::npos) {
            throw input_error(location() + ": quoted fields are not supported");
        }
        fields.clear();
        std::size_t start = 0;
        while (true) {
            const std::size_t comma = line.find(',', start);
            if (comma == std::string_view::npos) {
                fields.push_back(line.substr(start));
                return true;
            }
            fields.push_back(line.substr(start, comma - start));
            start = comma + 1;
        }
    }

    std::string source_;
    std::string text_;
    std::vector<std::string_view> columns_;
    std::vector<std::size_t> indices_;
    std::size_t header_size_{};
    std::vector<std::string_view> fields_;
    std::size_t position_{};
    std::size_t line_{};
};

/// The task number of a row, checked against its task_name column.
inline int bimacs_row_task(const bimacs_csv_table& table, std::size_t task_column,
                           std::size_t name_column) {
    const int task = table.integer(task_column, 1, static_cast<int>(bimacs_task_names.size()));
    const std::string_view expected = bimacs_task_name(task);
    if (table.field(name_column) != expected) {
        table.fail(name_column, "\"" + std::string(table.field(name_column)) +
                                    "\" does not match task " + std::to_string(task) + " (" +
                                    std::string(expected) + ")");
    }
    return task;
}

/// An object column and its id column must agree: -1 no object, -2 several joined with '+',
/// otherwise the class id of the named object.
inline int bimacs_row_object_id(const bimacs_csv_table& table, std::size_t name_column,
                                std::size_t id_column) {
    const int id =
        table.integer(id_column, -2, static_cast<int>(bimacs_object_class_names.size()) - 1);
    const std::string_view name = table.field(name_column);
    bool agrees = false;
    if (id == -1) {
        agrees = name.empty();
    } else if (id == -2) {
        agrees = name.find('+') != std::string_view::npos;
    } else {
        agrees = name == bimacs_object_class_names[static_cast<std::size_t>(id)];
    }
    if (!agrees) {
        table.fail(id_column, std::to_string(id) + " does not agree with the object \"" +
                                  std::string(name) +
                                  "\" (-1: no object, -2: several joined with '+', otherwise "
                                  "its class id)");
    }
    return id;
}

/// Calls `visit(row)` for every row of segments.csv, reusing one row object so that loading
/// one task does not hold the rows of all tasks.
template <class Visitor>
void for_each_bimacs_segment_row(std::string source_name, std::string text, Visitor&& visit) {
    enum column : std::size_t {
        subject,
        task,
        take,
        task_name,
        hand_column,
        start_frame,
        end_frame,
        action_id,
        action_name,
        object_heuristic,
        object_heuristic_id,
        object_curated,
        object_curated_id,
        source
    };
    bimacs_csv_table table(std::move(source_name), std::move(text),
                           {"subject", "task", "take", "task_name", "hand", "start_frame",
                            "end_frame", "action_id", "action", "object_heuristic",
                            "object_heuristic_id", "object_curated", "object_curated_id",
                            "source"});
    constexpr int largest = std::numeric_limits<int>::max();
    bimacs_segment_row row;
    while (table.next_row()) {
        row.line = table.line();
        row.subject = table.integer(subject, 0, largest);
        row.task = bimacs_row_task(table, task, task_name);
        row.task_name = table.field(task_name);
        row.take = table.integer(take, 0, largest);
        const std::string_view hand_text = table.field(hand_column);
        if (hand_text != "right_hand" && hand_text != "left_hand") {
            table.fail(hand_column, "unknown hand \"" + std::string(hand_text) +
                                        "\" (expected right_hand or left_hand)");
        }
        row.which = hand_text == "left_hand" ? hand::left : hand::right;
        row.start_frame = table.integer(start_frame, 0, largest);
        row.end_frame = table.integer(end_frame, 0, largest);
        if (row.end_frame <= row.start_frame) {
            table.fail(end_frame, std::to_string(row.end_frame) +
                                      " is not greater than start_frame " +
                                      std::to_string(row.start_frame));
        }
        const int id =
            table.integer(action_id, -1, static_cast<int>(bimacs_action_names.size()) - 1);
        const std::string_view expected_name = id < 0 ? "null" : bimacs_action_name(id);
        if (table.field(action_name) != expected_name) {
            table.fail(action_name, "\"" + std::string(table.field(action_name)) +
                                        "\" does not match action_id " + std::to_string(id) + " (" +
                                        std::string(expected_name) + ")");
        }
        row.action_id = id >= 0 ? std::optional<int>(id) : std::nullopt;
        row.object_heuristic_id =
            bimacs_row_object_id(table, object_heuristic, object_heuristic_id);
        row.object_heuristic = table.field(object_heuristic);
        row.object_curated_id = bimacs_row_object_id(table, object_curated, object_curated_id);
        row.object_curated = table.field(object_curated);
        row.source = table.field(source);
        visit(std::as_const(row));
    }
}

} // namespace detail

/// Every row of the segments.csv text `text` (columns subject, task, take, task_name, hand,
/// start_frame, end_frame, action_id, action, object_heuristic, object_heuristic_id,
/// object_curated, object_curated_id, source), in order. Bad rows raise input_error
/// "source:line: column name: ...".
[[nodiscard]] inline std::vector<bimacs_segment_row> parse_bimacs_segment_rows(
    std::string_view text, std::string_view source) {
    std::vector<bimacs_segment_row> rows;
    detail::for_each_bimacs_segment_row(
        std::string(source), std::string(text),
        [&rows](const bimacs_segment_row& row) { rows.push_back(row); });
    return rows;
}

/// parse_bimacs_segment_rows of the file segments_csv; errors name the file.
[[nodiscard]] inline std::vector<bimacs_segment_row> read_bimacs_segment_rows(
    const std::filesystem::path& segments_csv) {
    return parse_bimacs_segment_rows(read_text_file(segments_csv), segments_csv.string());
}

/// The demonstrations of `task` in segments.csv, ordered by subject then take and named
/// "subject_S/task_T/take_K" (as load_bimacs_ground_truth names them). The object is the text
/// of the chosen object column ("" none, several joined with '+'). Within one take and hand,
/// rows must come in time order without overlapping; a row that breaks this, and a task with
/// no rows, raise input_error naming the file (and line and column).
[[nodiscard]] inline task_demonstrations load_bimacs_segments(
    const std::filesystem::path& segments_csv, int task, double frames_per_second = 30.0,
    bimacs_object_source objects = bimacs_object_source::curated) {
    const std::string_view task_name = bimacs_task_name(task);
    const std::string source = segments_csv.string();
    detail::check_frames_per_second(frames_per_second, source);
    struct take_in_progress {
        demonstration demo;
        std::array<std::optional<int>, 2> last_end_frame; ///< per hand, of its latest row
    };
    std::map<std::pair<int, int>, take_in_progress> takes;
    detail::for_each_bimacs_segment_row(
        source, read_text_file(segments_csv), [&](const bimacs_segment_row& row) {
            if (row.task != task) {
                return;
            }
            take_in_progress& take = takes[{row.subject, row.take}];
            const std::size_t side = row.which == hand::left ? 0 : 1;
            const std::optional<int> previous_end = take.last_end_frame[side];
            if (previous_end && row.start_frame < *previous_end) {
                throw input_error(source + ":" + std::to_string(row.line) +
                                  ": column start_frame: " + std::to_string(row.start_frame) +
                                  " is before the end frame " + std::to_string(*previous_end) +
                                  " of the previous " + std::string(to_string(row.which)) +
                                  "-hand segment of " +
                                  detail::bimacs_take_name(row.subject, row.task, row.take));
            }
            take.last_end_frame[side] = row.end_frame;
            if (row.is_action()) {
                take.demo.of(row.which).push_back(detail::bimacs_timed_action(
                    *row.action_id,
                    objects == bimacs_object_source::curated ? row.object_curated
                                                             : row.object_heuristic,
                    row.start_frame, row.end_frame, frames_per_second));
            }
        });
    if (takes.empty()) {
        throw input_error(source + ": holds no segments of task " + std::to_string(task) + " (" +
                          std::string(task_name) + ")");
    }
    task_demonstrations result;
    result.name = std::string(task_name);
    result.demonstrations.reserve(takes.size());
    for (auto& [key, take] : takes) {
        take.demo.name = detail::bimacs_take_name(key.first, task, key.second);
        detail::validate_loaded(take.demo, source);
        result.demonstrations.push_back(std::move(take.demo));
    }
    return result;
}

/// Every row of the manifest.csv text `text` (columns subject, task, take, task_name,
/// n_frames, right_segments, right_complete, left_segments_known, left_complete,
/// left_known_until_frame), in order; bad rows raise input_error "source:line: column ...".
[[nodiscard]] inline std::vector<bimacs_manifest_row> parse_bimacs_manifest(
    std::string_view text, std::string_view source) {
    enum column : std::size_t {
        subject,
        task,
        take,
        task_name,
        n_frames,
        right_segments,
        right_complete,
        left_segments_known,
        left_complete,
        left_known_until_frame
    };
    detail::bimacs_csv_table table(std::string(source), std::string(text),
                                   {"subject", "task", "take", "task_name", "n_frames",
                                    "right_segments", "right_complete", "left_segments_known",
                                    "left_complete", "left_known_until_frame"});
    constexpr int largest = std::numeric_limits<int>::max();
    std::vector<bimacs_manifest_row> rows;
    while (table.next_row()) {
        bimacs_manifest_row row;
        row.line = table.line();
        row.subject = table.integer(subject, 0, largest);
        row.task = detail::bimacs_row_task(table, task, task_name);
        row.task_name = std::string(table.field(task_name));
        row.take = table.integer(take, 0, largest);
        row.n_frames = table.integer(n_frames, 1, largest);
        row.right_segments = table.integer(right_segments, 0, largest);
        row.right_complete = table.flag(right_complete);
        row.left_segments_known = table.integer(left_segments_known, 0, largest);
        row.left_complete = table.flag(left_complete);
        row.left_known_until_frame = table.integer(left_known_until_frame, 0, row.n_frames);
        rows.push_back(std::move(row));
    }
    return rows;
}

/// parse_bimacs_manifest of the file manifest_csv; errors name the file.
[[nodiscard]] inline std::vector<bimacs_manifest_row> read_bimacs_manifest(
    const std::filesystem::path& manifest_csv) {
    return parse_bimacs_manifest(read_text_file(manifest_csv), manifest_csv.string());
}

} // namespace tempo
