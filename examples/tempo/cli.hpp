// What the subcommands of the tempo command line share: the input options every one of them
// takes (and what they mean to the library), and the helpers that write their output. A
// subcommand is one file that defines `subcommand add_<name>(CLI::App&)`; main.cpp registers it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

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
    std::uint64_t seed = 1;
    double time_limit = 0.5;
    double min_degree = 0.05;
    std::string score{tempo::to_string(tempo::assignment_score::degree_sum)};
    std::string objective{tempo::to_string(tempo::timing_objective::consensus)};
};

/// Registers `input`'s options (and the demonstrations file as the positional argument).
void add_input_options(CLI::App& command, input_options& input);

/// The demonstrations file, the KIT task, or the built-in task's generated demonstrations.
[[nodiscard]] tempo::task_demonstrations load_demonstrations(const input_options& input);

/// The library's options for `input`; progress goes to stderr when that is a terminal.
[[nodiscard]] tempo::pipeline_options pipeline_options_of(const input_options& input);

/// Whether progress lines (overwritten in place with \r) can be shown.
[[nodiscard]] bool stderr_is_terminal();

void write_text(const std::string& path, const std::string& text);

/// The assignment's relations other than < and > (precedence is the default between actions
/// that do not interact), one "label  relation  label" line each.
[[nodiscard]] std::string relation_list(const tempo::task_model<>& model, std::size_t position,
                                        const tempo::scored_assignment<tempo::interval_algebra>& assignment);

} // namespace tempo::cli
