// The ground truth a synthetic task is generated from: its actions (who does what, and how
// long it takes), its task modes (alternative ways to do the task, each a weight and one
// Allen relation for every pair of actions), and the distributions of the idle time between
// events. A synthetic_task is validated when it is built, so a generator can rely on it;
// this header only describes and checks a model and must never draw a random number.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/endpoint_classes.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// A normal distribution in seconds whose samples below `minimum` are redrawn.
struct truncated_normal {
    double mean = 1.0;
    double standard_deviation = 0.0;
    double minimum = 0.0;

    friend bool operator==(const truncated_normal&, const truncated_normal&) = default;
};

/// One action of the ground truth: what is done, by which hand, and how long it lasts.
struct synthetic_action {
    action what;
    hand performer = hand::left;
    truncated_normal duration;

    [[nodiscard]] std::string label() const {
        return std::string(to_string(performer)) + " hand: " + what.label();
    }
};

/// One way of doing the task: how often it is chosen (relative to the other modes' weights)
/// and the one basic relation each action has to every other (indices as in the task's
/// action list).
struct task_mode {
    task_mode() = default;
    /// A constructor rather than an aggregate, so that a mode performing every action always is
    /// written {name, weight, relations} without a fourth member.
    task_mode(std::string mode_name, double mode_weight,
              constraint_network<interval_algebra> mode_relations,
              std::vector<double> performed_share = {})
        : name(std::move(mode_name)), weight(mode_weight), relations(std::move(mode_relations)),
          performed(std::move(performed_share)) {}

    std::string name;
    double weight = 1.0;
    constraint_network<interval_algebra> relations;
    /// Per action, the probability that a demonstration of this mode performs it; empty means
    /// every action always. 0 leaves an action out of the mode (modes that give one step to
    /// different hands list both actions and perform one each), a value in (0, 1) makes it
    /// optional. The relations of the performed actions hold as stated either way.
    std::vector<double> performed;

    /// The probability that a demonstration of this mode performs action `i`.
    [[nodiscard]] double performs(std::size_t i) const noexcept {
        return performed.empty() ? 1.0 : performed[i];
    }
};

/// The time between consecutive distinct event times that no action's length fixes (idle
/// time of both hands, the margin of strict orderings), and the time of the first event.
struct synthetic_timing {
    truncated_normal slack{0.4, 0.2, 0.1};
    truncated_normal start_offset{0.5, 0.2, 0.0};
};

/// The order an atomic, consistent network fixes on the 2n endpoints: equal endpoints share a
/// rank, and rank r's time is before rank r + 1's. Ranks run 0 .. distinct_times - 1.
struct endpoint_order {
    std::vector<std::size_t> start_rank; ///< per action
    std::vector<std::size_t> end_rank;   ///< per action, always above its start_rank
    std::size_t distinct_times = 0;
};

/// The endpoint order of an atomic network: the symbolic planner's endpoint classes, whose
/// layers are ranks because an atomic network orders every two classes. Raises input_error
/// when some pair does not hold exactly one relation, or when the relations cannot all hold
/// at once (then no order fits; the message names the pairs).
[[nodiscard]] inline endpoint_order order_endpoints(
    const constraint_network<interval_algebra>& network) {
    const std::size_t size = network.size();
    for (std::size_t i = 0; i < size; ++i) {
        for (std::size_t j = i + 1; j < size; ++j) {
            if (!network(i, j).is_singleton()) {
                throw input_error("order_endpoints: pair (" + std::to_string(i) + ", " +
                                  std::to_string(j) + ") does not hold exactly one relation");
            }
        }
    }
    const endpoint_classes classes = order_endpoint_classes(network, "order_endpoints");
    endpoint_order order;
    order.distinct_times = classes.count;
    for (std::size_t i = 0; i < size; ++i) {
        order.start_rank.push_back(classes.layer[classes.start_class[i]]);
        order.end_rank.push_back(classes.layer[classes.end_class[i]]);
    }
    return order;
}

/// The network of exact relations among the intervals of a prototype timeline: the easy way
/// to write a task mode down (sketch one demonstration, read its relations off).
[[nodiscard]] inline constraint_network<interval_algebra> relations_of(
    std::span<const interval> timeline) {
    for (std::size_t i = 0; i < timeline.size(); ++i) {
        check_interval(timeline[i], "relations_of: interval " + std::to_string(i));
    }
    constraint_network<interval_algebra> network(timeline.size());
    for (std::size_t i = 0; i < timeline.size(); ++i) {
        for (std::size_t j = i + 1; j < timeline.size(); ++j) {
            network.set(
                i, j,
                allen::relation_set{allen::exact_relation(timeline[i].start, timeline[i].end,
                                                          timeline[j].start, timeline[j].end)});
        }
    }
    return network;
}

/// A validated ground-truth task. Construction raises input_error naming the task, the mode,
/// the action or the pair and the value at fault when: there are no actions or no modes; an
/// action has no verb or repeats another's (hand, verb, object) (identity across
/// demonstrations would then depend on order); a distribution is not finite, a duration or
/// slack mean or minimum is not positive, a minimum exceeds its mean, a deviation is negative;
/// a mode has no name or another mode's name, a weight that is not positive and finite, a
/// network of the wrong size, a pair without exactly one relation, two actions of one hand
/// that overlap (anything but <, m, mi, >), or a triangle of relations that cannot hold
/// together (not path-consistent, which for one relation per pair means not realisable).
class synthetic_task {
public:
    synthetic_task(std::string name, std::vector<synthetic_action> actions,
                   std::vector<task_mode> modes, synthetic_timing timing = {})
        : name_(std::move(name)), actions_(std::move(actions)), modes_(std::move(modes)),
          timing_(timing) {
        check_actions();
        check_distribution(timing_.slack, "slack", true);
        check_distribution(timing_.start_offset, "start_offset", false);
        if (modes_.empty()) {
            throw input_error(task_text() + " has no task modes");
        }
        for (std::size_t mode = 0; mode < modes_.size(); ++mode) {
            check_mode(mode);
            orders_.push_back(order_endpoints(modes_[mode].relations));
        }
    }

    [[nodiscard]] const std::string& name() const noexcept { return name_; }
    [[nodiscard]] const std::vector<synthetic_action>& actions() const noexcept { return actions_; }
    [[nodiscard]] const std::vector<task_mode>& modes() const noexcept { return modes_; }
    [[nodiscard]] const synthetic_timing& timing() const noexcept { return timing_; }
    /// The endpoint order of mode `mode` (unchecked index).
    [[nodiscard]] const endpoint_order& order(std::size_t mode) const noexcept {
        return orders_[mode];
    }
    /// The relation of action i to action j in mode `mode` (unchecked indices).
    [[nodiscard]] allen::relation relation(std::size_t mode, std::size_t i,
                                           std::size_t j) const noexcept {
        return modes_[mode].relations(i, j).front();
    }

private:
    [[nodiscard]] std::string task_text() const { return "synthetic task \"" + name_ + "\""; }

    [[nodiscard]] std::string action_text(std::size_t i) const {
        return "action " + std::to_string(i) + " (" + actions_[i].label() + ")";
    }

    [[nodiscard]] std::string mode_text(std::size_t mode) const {
        return task_text() + ", mode " + std::to_string(mode) + " \"" + modes_[mode].name + "\"";
    }

    [[nodiscard]] std::string pair_text(std::size_t i, std::size_t j) const {
        return "pair (" + action_text(i) + ", " + action_text(j) + ")";
    }

    void check_actions() const {
        if (actions_.empty()) {
            throw input_error(task_text() + " has no actions");
        }
        for (std::size_t i = 0; i < actions_.size(); ++i) {
            const synthetic_action& current = actions_[i];
            if (current.what.verb.empty()) {
                throw input_error(task_text() + ", " + action_text(i) + ": the verb is empty");
            }
            for (std::size_t earlier = 0; earlier < i; ++earlier) {
                if (actions_[earlier].performer == current.performer &&
                    actions_[earlier].what == current.what) {
                    throw input_error(task_text() + ": " + action_text(i) + " repeats " +
                                      action_text(earlier) +
                                      "; give repeated actions distinct objects or verbs");
                }
            }
            check_distribution(current.duration, action_text(i) + " duration", true);
        }
    }

    /// Every field finite, deviation >= 0, minimum <= mean; `positive`: mean and minimum > 0
    /// (lengths and strict gaps), otherwise minimum >= 0 (a start time).
    void check_distribution(const truncated_normal& distribution, const std::string& field,
                            bool positive) const {
        const std::string where = task_text() + ", " + field;
        const auto complain = [&](const char* member, double value, const char* requirement) {
            throw input_error(where + ": " + member + " = " + format_number(value) + " " +
                              requirement);
        };
        if (!std::isfinite(distribution.mean)) {
            complain("mean", distribution.mean, "must be finite");
        }
        if (!std::isfinite(distribution.standard_deviation) ||
            distribution.standard_deviation < 0.0) {
            complain("standard_deviation", distribution.standard_deviation,
                     "must be finite and non-negative");
        }
        if (!std::isfinite(distribution.minimum)) {
            complain("minimum", distribution.minimum, "must be finite");
        }
        if (positive && !(distribution.mean > 0.0)) {
            complain("mean", distribution.mean, "must be positive");
        }
        if (positive && !(distribution.minimum > 0.0)) {
            complain("minimum", distribution.minimum, "must be positive");
        }
        if (!positive && distribution.minimum < 0.0) {
            complain("minimum", distribution.minimum, "must be non-negative");
        }
        if (distribution.minimum > distribution.mean) {
            throw input_error(where + ": minimum = " + format_number(distribution.minimum) +
                              " exceeds mean = " + format_number(distribution.mean) +
                              " (samples below the minimum are redrawn, so it must not "
                              "exceed the mean)");
        }
    }

    void check_performed(std::size_t mode) const {
        const std::vector<double>& performed = modes_[mode].performed;
        if (performed.empty()) {
            return;
        }
        if (performed.size() != actions_.size()) {
            throw input_error(mode_text(mode) + ": performed has " +
                              std::to_string(performed.size()) + " probabilities, the task has " +
                              std::to_string(actions_.size()) + " actions");
        }
        bool any = false;
        for (std::size_t i = 0; i < performed.size(); ++i) {
            if (!(performed[i] >= 0.0 && performed[i] <= 1.0)) {
                throw input_error(mode_text(mode) + ", " + action_text(i) + ": performed = " +
                                  format_number(performed[i]) + " is not a probability in [0, 1]");
            }
            any = any || performed[i] > 0.0;
        }
        if (!any) {
            throw input_error(mode_text(mode) + ": performs no action (every probability is 0)");
        }
    }

    void check_mode(std::size_t mode) const {
        const task_mode& current = modes_[mode];
        if (current.name.empty()) {
            throw input_error(mode_text(mode) + ": the mode has no name");
        }
        for (std::size_t earlier = 0; earlier < mode; ++earlier) {
            if (modes_[earlier].name == current.name) {
                throw input_error(mode_text(mode) + ": mode " + std::to_string(earlier) +
                                  " has the same name");
            }
        }
        if (!std::isfinite(current.weight) || !(current.weight > 0.0)) {
            throw input_error(mode_text(mode) + ": weight = " + format_number(current.weight) +
                              " must be positive and finite");
        }
        const constraint_network<interval_algebra>& network = current.relations;
        const std::size_t size = actions_.size();
        if (network.size() != size) {
            throw input_error(mode_text(mode) + ": its network has " +
                              std::to_string(network.size()) + " variables, the task has " +
                              std::to_string(size) + " actions");
        }
        check_performed(mode);
        for (std::size_t i = 0; i < size; ++i) {
            for (std::size_t j = i + 1; j < size; ++j) {
                if (!network(i, j).is_singleton()) {
                    std::ostringstream relations;
                    relations << network(i, j);
                    throw input_error(mode_text(mode) + ": " + pair_text(i, j) + " has relations " +
                                      relations.str() +
                                      "; a task mode needs exactly one relation per pair");
                }
            }
        }
        constexpr allen::relation_set hand_relations{
            allen::relation::before, allen::relation::meets, allen::relation::met_by,
            allen::relation::after};
        for (std::size_t i = 0; i < size; ++i) {
            for (std::size_t j = i + 1; j < size; ++j) {
                const allen::relation r = network(i, j).front();
                if (actions_[i].performer == actions_[j].performer && !hand_relations.contains(r)) {
                    throw input_error(mode_text(mode) + ": " + pair_text(i, j) + " has relation " +
                                      std::string(allen::short_name(r)) + ", but both are " +
                                      std::string(to_string(actions_[i].performer)) +
                                      "-hand actions, which cannot overlap (allowed: <, m, mi, >)");
                }
            }
        }
        for (std::size_t i = 0; i < size; ++i) {
            for (std::size_t k = i + 1; k < size; ++k) {
                for (std::size_t j = 0; j < size; ++j) {
                    if (j == i || j == k) {
                        continue;
                    }
                    const allen::relation first = network(i, j).front();
                    const allen::relation second = network(j, k).front();
                    const allen::relation_set possible = allen::compose(first, second);
                    const allen::relation r = network(i, k).front();
                    if (!possible.contains(r)) {
                        std::ostringstream allowed;
                        allowed << possible;
                        throw input_error(
                            mode_text(mode) + ": " + pair_text(i, k) + " has relation " +
                            std::string(allen::short_name(r)) +
                            ", which is not path-consistent: action " + std::to_string(i) + " " +
                            std::string(allen::short_name(first)) + " action " + std::to_string(j) +
                            " and action " + std::to_string(j) + " " +
                            std::string(allen::short_name(second)) + " action " +
                            std::to_string(k) + " allow only " + allowed.str());
                    }
                }
            }
        }
    }

    std::string name_;
    std::vector<synthetic_action> actions_;
    std::vector<task_mode> modes_;
    synthetic_timing timing_;
    std::vector<endpoint_order> orders_;
};

} // namespace tempo
