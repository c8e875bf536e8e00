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

/// What the demonstrations show of one planned quantity (seconds): the median and two
/// quantiles of its values (which ones, shown_timing says), over `demonstrations` of them.
struct demonstrated_range {
    double low = 0.0;
    double median = 0.0;
    double high = 0.0;
    std::size_t demonstrations = 0;

    /// Whether `value` is in [low, high], up to a nanosecond (the QP's rounding).
    [[nodiscard]] bool contains(double value) const noexcept {
        return value >= low - 1e-9 && value <= high + 1e-9;
    }
    friend bool operator==(const demonstrated_range&, const demonstrated_range&) = default;
};

/// What the demonstrations a plan was learned from show of its timing (eval/realism.hpp
/// computes it): per action the spread of its durations, and the spread of the
/// demonstrations' lengths, each between the quantiles low_quantile and high_quantile.
struct shown_timing {
    double low_quantile = 0.1;
    double high_quantile = 0.9;
    /// By action index.
    std::vector<demonstrated_range> durations;
    /// Each demonstration's length, from the first start to the last end of the planned
    /// actions it performs (demonstrations that perform none are not counted).
    demonstrated_range length;

    friend bool operator==(const shown_timing&, const shown_timing&) = default;
};

/// Where a plan's actions stand in the paper's subtasks (task/chains.hpp), by action index:
/// each action's home subtask and the subtasks it spans (ascending, its home among them; more
/// than one for an action that spans subtasks, such as a hand holding the bowl through two
/// pours of the other hand). The subtasks are numbered 0..count-1 in execution order.
struct chain_membership {
    std::size_t count = 0;
    std::vector<std::size_t> home;
    std::vector<std::vector<std::size_t>> spans;

    [[nodiscard]] bool spanning(std::size_t action) const { return spans.at(action).size() > 1; }
    friend bool operator==(const chain_membership&, const chain_membership&) = default;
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
    /// What its demonstrations show of its timing, when known (run_pipeline records it).
    std::optional<shown_timing> shown;
    /// Its actions in the paper's subtasks, when known (run_pipeline records them). The
    /// actions' `subtask` is the independent part of the search they were planned in, a
    /// coarser split: a part holds every subtask that shares a non-precedence pair with it.
    std::optional<chain_membership> chains;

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
