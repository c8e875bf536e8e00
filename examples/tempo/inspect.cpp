// tempo inspect: what is learned: kept and left-out actions, pre-assignments, subtasks, and for
// chosen pairs (--pair I J) the degrees and timing components.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "tempo/core/error.hpp"
#include "tempo/task/task_model.hpp"

// A namespace per subcommand file: the target compiles its files as one unity translation unit.
namespace tempo::cli::inspect_command {

struct arguments {
    input_options input;
    /// The --pair values, two per pair.
    std::vector<std::size_t> pair_indices;
};

/// The pairs whose two highest degrees are closest: where the demonstrations disagree.
template <tempo::action_identity Identity>
std::vector<std::pair<std::size_t, std::size_t>> most_ambiguous(
    const tempo::task_model<Identity>& model, std::size_t count) {
    std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> ranked;
    for (const tempo::observed_pair& pair : model.statistics.pairs.observed()) {
        std::vector<double> degrees;
        for (const tempo::allen::relation r : tempo::allen::all_relations) {
            degrees.push_back(model.statistics.degrees()(pair.first, pair.second, r));
        }
        std::sort(degrees.rbegin(), degrees.rend());
        ranked.push_back({degrees[0] - degrees[1], {pair.first, pair.second}});
    }
    std::sort(ranked.begin(), ranked.end());
    std::vector<std::pair<std::size_t, std::size_t>> chosen;
    for (std::size_t at = 0; at < std::min(count, ranked.size()); ++at) {
        chosen.push_back(ranked[at].second);
    }
    return chosen;
}

template <tempo::action_identity Identity>
void show_pair(const tempo::task_model<Identity>& model, const std::vector<std::string>& labels,
               std::size_t i, std::size_t j) {
    std::cout << "\n(" << i << ") " << labels.at(i) << "  vs  (" << j << ") " << labels.at(j)
              << '\n';
    const tempo::observed_pair* samples = model.statistics.pairs.find(i, j);
    if (samples == nullptr) {
        std::cout << "  never observed together\n";
        return;
    }
    std::cout << "  observed together in " << samples->size() << " demonstrations\n  degrees:";
    for (const tempo::allen::relation r : tempo::allen::all_relations) {
        const double degree = model.statistics.degrees()(i, j, r);
        if (degree >= 0.005) {
            std::cout << "  " << r << ' ' << std::fixed << std::setprecision(2) << degree;
        }
    }
    std::cout << '\n';
    const tempo::pair_timing_model* timing = model.statistics.timings.find(i, j);
    if (timing == nullptr) {
        return;
    }
    std::cout << "  timing model over (|a|/√2, |b|/√2, offset), " << timing->mixture.size()
              << " component(s):\n";
    for (std::size_t c = 0; c < timing->mixture.size(); ++c) {
        const auto& component = timing->mixture.component(c);
        std::cout << "    weight " << std::setprecision(2) << timing->mixture.weights()[c]
                  << "  mean (" << std::setprecision(3) << component.mean()(0) << ", "
                  << component.mean()(1) << ", " << component.mean()(2) << ")  sd ("
                  << std::sqrt(component.covariance()(0, 0)) << ", "
                  << std::sqrt(component.covariance()(1, 1)) << ", "
                  << std::sqrt(component.covariance()(2, 2)) << ")\n";
    }
}

/// Without any --pair, the three most ambiguous pairs are shown.
template <class Policies>
void inspect(const arguments& given, const tempo::task_demonstrations& all,
             const Policies& policies) {
    const tempo::pipeline_options options = pipeline_options_of(given.input);
    const tempo::task_demonstrations demonstrations =
        tempo::select_demonstrations(all, options.modes).learned_from;
    const auto model = tempo::learn_task_model(demonstrations, options.model, policies.learning);
    const std::vector<std::string> labels = model.action_labels();
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t at = 0; at + 1 < given.pair_indices.size(); at += 2) {
        const std::size_t i = given.pair_indices[at];
        const std::size_t j = given.pair_indices[at + 1];
        if (i >= model.actions() || j >= model.actions() || i == j) {
            throw tempo::input_error("--pair " + std::to_string(i) + " " + std::to_string(j) +
                                     ": give two different actions below " +
                                     std::to_string(model.actions()));
        }
        pairs.emplace_back(i, j);
    }
    if (pairs.empty()) {
        pairs = most_ambiguous(model, 3);
    }

    std::cout << "Task \"" << model.name << "\": " << demonstrations.demonstrations.size()
              << " demonstrations, " << model.actions() << " actions kept (in at least "
              << model.statistics.actions.required_demonstrations() << " demonstrations):\n";
    for (std::size_t a = 0; a < model.actions(); ++a) {
        std::cout << "  (" << a << ") " << labels[a] << "  in "
                  << model.statistics.actions[a].demonstrations << '\n';
    }
    std::cout << left_out_report(all, demonstrations, model);
    std::cout << "\nPre-assigned pairs: " << model.pre_assignment.pre_assigned.size() << " of "
              << model.statistics.pairs.pairs().size() << '\n';
    if (!model.pre_assignment.ok()) {
        std::cout << model.pre_assignment.problems();
    }
    std::cout << '\n' << model.subtasks.summary();
    for (const auto& [i, j] : pairs) {
        show_pair(model, labels, i, j);
    }
}

int run(const arguments& given) {
    const tempo::task_demonstrations all = load_demonstrations(given.input);
    with_policies(given.input, [&](const auto& policies) { inspect(given, all, policies); });
    return 0;
}

} // namespace tempo::cli::inspect_command

namespace tempo::cli {

subcommand add_inspect(CLI::App& app) {
    const auto given = std::make_shared<inspect_command::arguments>();
    CLI::App* command =
        app.add_subcommand("inspect", "what is learned: kept actions, pre-assignments, subtasks, "
                                      "and chosen pairs' degrees and timing");
    add_input_options(*command, given->input);
    command
        ->add_option("--pair", given->pair_indices,
                     "I J: show this pair of actions (repeatable; default: the three "
                     "pairs whose demonstrations disagree most)")
        ->check(CLI::NonNegativeNumber)
        ->expected(2);
    return {command, [given] { return inspect_command::run(*given); }};
}

} // namespace tempo::cli
