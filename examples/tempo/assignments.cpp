// tempo assignments: the ranked assignments of one subtask with their scores; --json.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "tempo/core/error.hpp"
#include "tempo/io/plan_json.hpp"
#include "tempo/pipeline/pipeline.hpp"
#include "tempo/task/task_model.hpp"

// A namespace per subcommand file: the target compiles its files as one unity translation unit.
namespace tempo::cli::assignments_command {

struct arguments {
    input_options input;
    std::size_t subtask = 0;
    std::size_t top = 5;
    std::string json;
};

template <class Policies>
void rank(const arguments& given, const tempo::pipeline_options& options,
          const tempo::task_demonstrations& all, const Policies& policies) {
    const auto model =
        tempo::learn_task_model(tempo::select_demonstrations(all, options.modes).learned_from,
                                options.model, policies.learning);
    const tempo::subtask_decomposition& order = model.ordered_subtasks();
    if (given.subtask >= order.subtasks.size()) {
        throw tempo::input_error("--subtask " + std::to_string(given.subtask) + ": the task has " +
                                 std::to_string(order.subtasks.size()) + " subtask(s)");
    }
    const tempo::ranked_subtask ranked =
        tempo::rank_subtask(model, given.subtask, options, policies.score);
    if (stderr_is_terminal()) {
        std::cerr << '\n';
    }
    std::cout << "Subtask " << given.subtask << " " << order.describe_subtask(given.subtask) << ": "
              << (ranked.report.complete()
                      ? "exact ranking"
                      : "best found before the search stopped (" +
                            std::string(tempo::to_string(ranked.report.stop)) + ")")
              << ", " << ranked.report.nodes << " nodes\n";
    for (std::size_t rank = 0; rank < ranked.assignments.size(); ++rank) {
        std::cout << "\n  #" << rank + 1 << "  score " << std::fixed << std::setprecision(3)
                  << ranked.assignments[rank].score << '\n'
                  << relation_list(model, given.subtask, ranked.assignments[rank]);
    }
    if (!given.json.empty()) {
        std::vector<std::string> labels;
        for (const std::size_t a : order.subtasks[given.subtask].actions) {
            labels.push_back(model.statistics.actions[a].label());
        }
        tempo::write_assignments(given.json, ranked.assignments, labels);
        std::cout << "wrote " << given.json << '\n';
    }
}

int run(const arguments& given) {
    check_outputs(given.input, {{"--json", given.json}});
    tempo::pipeline_options options = pipeline_options_of(given.input);
    options.assignments = given.top;
    const tempo::task_demonstrations all = load_demonstrations(given.input);
    with_policies(given.input, [&](const auto& policies) { rank(given, options, all, policies); });
    return 0;
}

} // namespace tempo::cli::assignments_command

namespace tempo::cli {

subcommand add_assignments(CLI::App& app) {
    const auto given = std::make_shared<assignments_command::arguments>();
    CLI::App* command =
        app.add_subcommand("assignments", "the ranked assignments of one subtask, with scores");
    add_input_options(*command, given->input);
    command->add_option("--subtask", given->subtask, "the subtask, in execution order")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    command->add_option("--top", given->top, "how many assignments")
        ->capture_default_str()
        ->check(CLI::Range(std::size_t{1}, max_ranked_assignments));
    command->add_option("--json", given->json,
                        "write the ranked assignments as JSON (tempo.assignments) to this file");
    return {command, [given] { return assignments_command::run(*given); }};
}

} // namespace tempo::cli
