// A temporally parametrized plan: what each hand does and when (start and end in seconds),
// which subtask each action belongs to, and the assignment of Allen relations it realises.
// It is the value the planner produces and the evaluation, JSON and SVG consume; it must
// never compute anything beyond reading itself.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

struct planned_action {
    std::size_t action = 0; ///< index in the task model's action set
    std::string label;      ///< e.g. "left: hold bowl"
    tempo::action what;
    hand performer = hand::left;
    std::size_t subtask = 0; ///< position of its subtask in execution order
    interval time;
};

/// Which task mode a plan was learned from (task/modes.hpp): its number, and how many of the
/// task's demonstrations it holds.
struct plan_mode {
    std::size_t mode = 0;
    std::size_t demonstrations = 0;
    std::size_t of = 0;

    friend bool operator==(const plan_mode&, const plan_mode&) = default;
};

struct plan {
    /// Indexed by action: actions[a].action == a.
    std::vector<planned_action> actions;
    /// The relation of every pair of actions the plan realises (atomic; pairs in different
    /// subtasks are related by the subtask order).
    constraint_network<interval_algebra> relations;
    /// The score of each subtask's assignment, in subtask order.
    std::vector<double> scores;
    /// The mode it was learned from; none when from all demonstrations as given.
    std::optional<plan_mode> mode;

    /// The actions of one hand, in time order (indices into `actions`).
    [[nodiscard]] std::vector<std::size_t> sequence(hand h) const {
        std::vector<std::size_t> chosen;
        for (const planned_action& a : actions) {
            if (a.performer == h) {
                chosen.push_back(a.action);
            }
        }
        std::sort(chosen.begin(), chosen.end(), [&](std::size_t left, std::size_t right) {
            return actions[left].time.start < actions[right].time.start;
        });
        return chosen;
    }
    /// The times of every action, by action index.
    [[nodiscard]] std::vector<interval> intervals() const {
        std::vector<interval> times;
        for (const planned_action& a : actions) {
            times.push_back(a.time);
        }
        return times;
    }
    [[nodiscard]] double start() const noexcept {
        double first = actions.empty() ? 0.0 : actions.front().time.start;
        for (const planned_action& a : actions) {
            first = std::min(first, a.time.start);
        }
        return first;
    }
    [[nodiscard]] double end() const noexcept {
        double last = actions.empty() ? 0.0 : actions.front().time.end;
        for (const planned_action& a : actions) {
            last = std::max(last, a.time.end);
        }
        return last;
    }
};

} // namespace tempo
