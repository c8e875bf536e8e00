// What the subcommands of the tempo command line share: the input options every one of them
// takes (and what they mean to the library), and the helpers that write their output. A
// subcommand is one file that defines `subcommand add_<name>(CLI::App&)`; main.cpp registers it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "tempo/pipeline/pipeline.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/task_model.hpp"

namespace CLI {
class App;
} // namespace CLI

namespace tempo::cli {

/// A registered subcommand: main runs `run` when `command` is the one the user chose. `run`
/// owns the values the options were bound to, so it must outlive the parse.
struct subcommand {
    CLI::App* command = nullptr;
    std::function<int()> run;
};

/// Where the demonstrations come from and how the task is learned and searched.
struct input_options {
    std::string demonstrations;
    std::string bimacs;
    int task = 0;
    std::size_t synthetic = 60;
    /// Which built-in task --synthetic generates: "cereal" or "either_hand".
    std::string builtin{"cereal"};
    std::uint64_t seed = 1;
    double time_limit = 0.5;
    double min_degree = 0.05;
    std::string score{tempo::degree_sum_score::name};
    std::string objective{tempo::consensus_objective::name};
    /// The task mode to learn from ("all": every demonstration as given).
    std::string mode{"all"};
};

/// The policies --score and --objective name, the one place where names become types.
using score_choice = std::variant<tempo::degree_sum_score, tempo::paper_score>;
using objective_choice = std::variant<tempo::consensus_objective, tempo::pair_models_objective>;

/// The alternative of `Choice` whose `name` is `name` (add_input_options lets through only
/// names of alternatives).
template <class Choice, std::size_t Index = 0>
[[nodiscard]] Choice choice_named(std::string_view name) {
    using alternative = std::variant_alternative_t<Index, Choice>;
    if constexpr (Index + 1 < std::variant_size_v<Choice>) {
        if (alternative::name != name) {
            return choice_named<Choice, Index + 1>(name);
        }
    }
    return alternative{};
}

/// Calls `run` with the pipeline_policies `input` names; what it returns.
template <class Run>
decltype(auto) with_policies(const input_options& input, Run&& run) {
    return std::visit(
        [&](const auto& score, const auto& objective) {
            return run(
                tempo::pipeline_policies<tempo::learning_policies<>, std::decay_t<decltype(score)>,
                                         std::decay_t<decltype(objective)>>{{}, score, objective});
        },
        choice_named<score_choice>(input.score), choice_named<objective_choice>(input.objective));
}

/// Registers `input`'s options (and the demonstrations file as the positional argument).
void add_input_options(CLI::App& command, input_options& input);

/// The demonstrations file, the KIT task, or the built-in task's generated demonstrations.
[[nodiscard]] tempo::task_demonstrations load_all_demonstrations(const input_options& input);

/// The mode --mode names, none for "all"; input_error for anything else.
[[nodiscard]] std::optional<std::size_t> chosen_mode(const input_options& input);

/// `all` narrowed to the demonstrations of --mode (oriented: those recorded with the hands
/// swapped exchanged; task/modes.hpp) unless it is "all".
[[nodiscard]] tempo::task_demonstrations select_demonstrations(
    const input_options& input, const tempo::task_demonstrations& all);

/// select_demonstrations of load_all_demonstrations.
[[nodiscard]] tempo::task_demonstrations load_demonstrations(const input_options& input);

/// What the model leaves out of `all` and why: the segments of demonstrations outside the
/// chosen mode, and the actions of the chosen demonstrations that are too rare or yield to an
/// alternative (one line each, with counts).
[[nodiscard]] std::string left_out_report(const tempo::task_demonstrations& all,
                                          const tempo::task_demonstrations& chosen,
                                          const tempo::task_model<>& model);

/// The library's settings for `input` (the policies are with_policies'); progress goes to
/// stderr when that is a terminal.
[[nodiscard]] tempo::pipeline_options pipeline_options_of(const input_options& input);

/// Whether progress lines (overwritten in place with \r) can be shown.
[[nodiscard]] bool stderr_is_terminal();

void write_text(const std::string& path, const std::string& text);

/// The assignment's relations other than < and > (precedence is the default between actions
/// that do not interact), one "label  relation  label" line each.
[[nodiscard]] std::string relation_list(
    const tempo::task_model<>& model, std::size_t position,
    const tempo::scored_assignment<tempo::interval_algebra>& assignment);

} // namespace tempo::cli
