// The data a task is learned from: actions (verb, object), the hands that perform them, and
// demonstrations, each two sequences of timed actions (left and right hand). Values are
// plain; validate() checks a demonstration and raises input_error naming the demonstration,
// the hand, the action index and the values. Nothing here may read files or guess repairs.
#pragma once

#include <algorithm>
#include <cmath>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

enum class hand : std::uint8_t { left, right };

inline constexpr hand both_hands[] = {hand::left, hand::right};

[[nodiscard]] constexpr std::string_view to_string(hand h) noexcept {
    return h == hand::left ? "left" : "right";
}

/// "left" or "right"; anything else raises input_error naming `where` and the text.
[[nodiscard]] inline hand parse_hand(std::string_view text, std::string_view where = "hand") {
    if (text == "left") {
        return hand::left;
    }
    if (text == "right") {
        return hand::right;
    }
    throw input_error(std::string(where) + ": unknown hand \"" + std::string(text) +
                      "\" (expected \"left\" or \"right\")");
}

/// What is done, to what: ("cut", "banana"). An empty object means none is named.
struct action {
    std::string verb;
    std::string object;

    [[nodiscard]] std::string label() const { return object.empty() ? verb : verb + " " + object; }
    friend auto operator<=>(const action&, const action&) = default;
};

struct timed_action {
    action what;
    interval time;

    friend bool operator==(const timed_action&, const timed_action&) = default;
};

/// One recording of the task: what each hand did, in time order, in seconds.
struct demonstration {
    std::string name; ///< where it came from, e.g. a file or "subject_1/task_5/take_0"
    std::vector<timed_action> left;
    std::vector<timed_action> right;

    [[nodiscard]] const std::vector<timed_action>& of(hand h) const noexcept {
        return h == hand::left ? left : right;
    }
    [[nodiscard]] std::vector<timed_action>& of(hand h) noexcept {
        return h == hand::left ? left : right;
    }
    [[nodiscard]] std::size_t size() const noexcept { return left.size() + right.size(); }

    friend bool operator==(const demonstration&, const demonstration&) = default;
};

/// A named set of demonstrations of one task.
struct task_demonstrations {
    std::string name;
    std::vector<demonstration> demonstrations;
};

/// The canonical order of demonstrations: by name, then by what each hand does (left, then
/// right; steps by action, start, end). Demonstrations equal in all of it are interchangeable.
[[nodiscard]] inline bool canonically_before(const demonstration& a, const demonstration& b) {
    if (a.name != b.name) {
        return a.name < b.name;
    }
    const auto step_before = [](const timed_action& x, const timed_action& y) {
        if (x.what != y.what) {
            return x.what < y.what;
        }
        return x.time.start != y.time.start ? x.time.start < y.time.start : x.time.end < y.time.end;
    };
    for (const hand h : both_hands) {
        const std::vector<timed_action>& x = a.of(h);
        const std::vector<timed_action>& y = b.of(h);
        if (std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(), step_before)) {
            return true;
        }
        if (std::lexicographical_compare(y.begin(), y.end(), x.begin(), x.end(), step_before)) {
            return false;
        }
    }
    return false;
}

/// `task` with its demonstrations in canonical order (canonically_before): what is learned
/// from it is summed and fitted in this order, so that it does not depend on the order the
/// demonstrations were given in.
[[nodiscard]] inline task_demonstrations in_canonical_order(task_demonstrations task) {
    std::stable_sort(task.demonstrations.begin(), task.demonstrations.end(), canonically_before);
    return task;
}

namespace detail {

inline std::string action_location(const demonstration& demo, hand h, std::size_t index) {
    return "demonstration \"" + demo.name + "\", " + std::string(to_string(h)) + " hand, action " +
           std::to_string(index);
}

} // namespace detail

/// The largest time (seconds, either sign) a demonstration may hold: 31 years, far beyond any
/// recording, and small enough that squares and sums of times stay exact to well below a
/// millisecond. A larger time is a unit or parsing error, refused where it is read.
inline constexpr double max_demonstration_time = 1e9;

/// Throws input_error unless every action has a verb and a valid interval within
/// ±max_demonstration_time and the actions of each hand are in time order without overlapping
/// (end of one ≤ start of the next).
inline void validate(const demonstration& demo) {
    for (const hand h : both_hands) {
        const std::vector<timed_action>& actions = demo.of(h);
        for (std::size_t index = 0; index < actions.size(); ++index) {
            const std::string where = detail::action_location(demo, h, index);
            if (actions[index].what.verb.empty()) {
                throw input_error(where + ": the verb is empty");
            }
            check_interval(actions[index].time, where + " (" + actions[index].what.label() + ")");
            if (std::abs(actions[index].time.start) > max_demonstration_time ||
                std::abs(actions[index].time.end) > max_demonstration_time) {
                throw input_error(where + " (" + actions[index].what.label() + ") = [" +
                                  format_number(actions[index].time.start) + ", " +
                                  format_number(actions[index].time.end) +
                                  "] s lies beyond 1e9 s (31 years) of the recording's start: "
                                  "times are seconds (tempo::max_demonstration_time)");
            }
            if (index > 0 && actions[index].time.start < actions[index - 1].time.end) {
                throw input_error(where + " (" + actions[index].what.label() + ") starts at " +
                                  format_number(actions[index].time.start) +
                                  " before the previous action of the same hand ends at " +
                                  format_number(actions[index - 1].time.end));
            }
        }
    }
}

/// validate() for each demonstration; an empty set is an error too (nothing to learn from).
inline void validate(const task_demonstrations& task) {
    if (task.demonstrations.empty()) {
        throw input_error("task \"" + task.name + "\" has no demonstrations");
    }
    for (const demonstration& demo : task.demonstrations) {
        validate(demo);
    }
}

} // namespace tempo
