// The task model: everything the search and the planner need, learned from demonstrations in
// one call. It joins the learning steps (action identity, pair statistics, relation degrees,
// timing models) with pre-assignment and the split into subtasks, and keeps every step's
// result so each can be inspected. It must never hide what a step reported: a task whose
// data contradicts itself is returned with the report, and ordered_subtasks() is the place
// that refuses it.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tempo/task/action_set.hpp"
#include "tempo/task/chains.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/learning.hpp"
#include "tempo/task/subtasks.hpp"
#include "tempo/task/timing_models.hpp"

namespace tempo {

struct task_model_options {
    learning_options learning;
    pre_assignment_options pre_assignment;
    /// The paper's subtasks (chains.hpp); empty verb lists give the literal chains of meets.
    chain_options chains;
    episode_verbs episodes;
};

template <action_identity Identity = per_hand_identity>
struct task_model {
    std::string name;
    task_statistics<Identity> statistics;
    pre_assignment_result pre_assignment;
    /// The independent parts of the search: components of the pairs not in strict
    /// precedence, each searched and parametrized on its own.
    subtask_decomposition subtasks;
    /// The paper's subtasks, from chains of meets, with the actions that span them.
    chain_decomposition chains;

    [[nodiscard]] std::size_t actions() const noexcept { return statistics.actions.size(); }
    /// "left: hold bowl", in action index order.
    [[nodiscard]] std::vector<std::string> action_labels() const {
        std::vector<std::string> labels;
        for (const auto& entry : statistics.actions.actions()) {
            labels.push_back(entry.label());
        }
        return labels;
    }
    /// The subtasks in execution order; input_error naming the actions involved when the
    /// data showed a same-hand overlap, contradictory pre-assignments or a precedence cycle.
    [[nodiscard]] const subtask_decomposition& ordered_subtasks() const {
        pre_assignment.require_ok();
        subtasks.require_ordered();
        return subtasks;
    }
};

/// The crisp relations of every observed pair, in the form pre-assignment reads.
template <action_identity Identity>
[[nodiscard]] pair_observations observations_of(const task_statistics<Identity>& statistics) {
    std::vector<hand> hands;
    std::vector<std::string> labels;
    for (const auto& entry : statistics.actions.actions()) {
        hands.push_back(entry.performer);
        // pair_observations names the hand itself.
        labels.push_back(entry.occurrence == 0
                             ? entry.what.label()
                             : entry.what.label() + " #" + std::to_string(entry.occurrence));
    }
    pair_observations observations(std::move(hands), std::move(labels));
    for (const observed_pair& pair : statistics.pairs.observed()) {
        for (const allen::relation r : pair.relations) {
            observations.observe(pair.first, pair.second, r);
        }
    }
    return observations;
}

/// Learns the task model of `task` under the learning policies (see learn(), pre_assign() and
/// find_subtasks()).
template <action_identity Identity = per_hand_identity, relation_assessor Assessor = fuzzy_assessor,
          t_norm Norm = minimum_t_norm>
[[nodiscard]] task_model<Identity> learn_task_model(
    const task_demonstrations& task, const task_model_options& options = {},
    const learning_policies<Identity, Assessor, Norm>& policies = {}) {
    task_model<Identity> model;
    model.name = task.name;
    model.statistics = learn(task, options.learning, policies);
    model.pre_assignment = pre_assign(observations_of(model.statistics), options.pre_assignment);
    model.subtasks = find_subtasks(model.pre_assignment);
    model.chains = find_chain_subtasks(model.statistics.actions, options.learning.tolerance,
                                       options.chains, options.episodes);
    return model;
}

} // namespace tempo
