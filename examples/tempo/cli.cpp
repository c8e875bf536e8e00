#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <vector>

#include <unistd.h>

#include "tempo/core/error.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/generator.hpp"

namespace tempo::cli {
namespace {

// The names --score and --objective accept are the library's own (to_string), and the options'
// check and their meaning both read these tables, so the three cannot disagree.
template <typename Choice>
[[nodiscard]] CLI::TransformPairs<Choice> named_choices(std::initializer_list<Choice> choices) {
    CLI::TransformPairs<Choice> named;
    for (const Choice choice : choices) {
        named.emplace_back(tempo::to_string(choice), choice);
    }
    return named;
}

const CLI::TransformPairs<tempo::assignment_score> score_choices =
    named_choices({tempo::assignment_score::degree_sum, tempo::assignment_score::paper});
const CLI::TransformPairs<tempo::timing_objective> objective_choices =
    named_choices({tempo::timing_objective::consensus, tempo::timing_objective::pair_models});

/// The value of a name the option's IsMember check (over the same table) let through.
template <typename Choice>
[[nodiscard]] Choice choice_named(const CLI::TransformPairs<Choice>& choices, const std::string& name) {
    return std::find_if(choices.begin(), choices.end(), [&](const auto& choice) { return choice.first == name; })
        ->second;
}

} // namespace

void add_input_options(CLI::App& command, input_options& input) {
    command.add_option("demonstrations", input.demonstrations,
                       "demonstrations in tempo's JSON format (tempo.demonstrations, see io/demonstration_json.hpp)");
    command.add_option("--bimacs", input.bimacs,
                       "the KIT Bimanual Actions Dataset: a folder subject_S/<task>/take_K.json or segments.csv");
    command.add_option("--task", input.task, "the KIT task number (1..9), with --bimacs");
    command.add_option("--synthetic", input.synthetic,
                       "without input: how many demonstrations of the built-in cereal task to generate")
        ->capture_default_str();
    command.add_option("--seed", input.seed, "seed of every random choice (generation, EM, shuffles)")
        ->capture_default_str();
    command.add_option("--time-limit", input.time_limit,
                       "seconds of assignment search per subtask; the best found by then is used")
        ->capture_default_str();
    command.add_option("--min-degree", input.min_degree,
                       "per pair, search only relations seen in a demonstration or of at least this degree "
                       "(0: every relation)")
        ->capture_default_str();
    command
        .add_option("--score", input.score,
                    "how assignments are ranked: degree_sum (every assigned relation's degree) or paper (the "
                    "paper's score: < and > count nothing)")
        ->check(CLI::IsMember(score_choices))
        ->capture_default_str();
    command
        .add_option("--objective", input.objective,
                    "what the plan's timing stays close to: consensus (the demonstrations, least mean distance) "
                    "or pair_models (the paper's: each pair's most likely timing and each action's most likely "
                    "duration)")
        ->check(CLI::IsMember(objective_choices))
        ->capture_default_str();
}

tempo::task_demonstrations load_demonstrations(const input_options& input) {
    if (!input.demonstrations.empty() && !input.bimacs.empty()) {
        throw tempo::input_error("give either a demonstrations file or --bimacs, not both");
    }
    if (!input.demonstrations.empty()) {
        return tempo::read_demonstrations(input.demonstrations);
    }
    if (!input.bimacs.empty()) {
        if (input.task == 0) {
            throw tempo::input_error("--bimacs needs --task N (1..9)");
        }
        const std::filesystem::path path(input.bimacs);
        return path.extension() == ".csv" ? tempo::load_bimacs_segments(path, input.task)
                                          : tempo::load_bimacs_ground_truth(path, input.task);
    }
    return tempo::generate_demonstrations(tempo::cereal_task(), input.synthetic, input.seed);
}

bool stderr_is_terminal() { return isatty(fileno(stderr)) != 0; }

tempo::pipeline_options pipeline_options_of(const input_options& input) {
    tempo::pipeline_options options;
    options.model.learning.seed = input.seed;
    options.min_degree = input.min_degree;
    options.score = choice_named(score_choices, input.score);
    options.objective = choice_named(objective_choices, input.objective);
    options.search.time_limit = std::chrono::duration<double>(input.time_limit);
    if (stderr_is_terminal()) {
        options.search.progress = [](const tempo::search_progress& progress) {
            std::cerr << "\r  searching: " << progress.nodes << " nodes, best " << std::fixed << std::setprecision(3)
                      << progress.best_score << ", " << std::setprecision(1) << progress.elapsed_seconds << " s   "
                      << std::flush;
        };
    }
    return options;
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) {
        throw tempo::input_error(path + ": cannot be written");
    }
}

std::string relation_list(const tempo::task_model<>& model, std::size_t position,
                          const tempo::scored_assignment<tempo::interval_algebra>& assignment) {
    const std::vector<std::size_t>& members = model.subtasks.subtasks[position].actions;
    const std::vector<std::string> labels = model.action_labels();
    std::ostringstream text;
    for (std::size_t a = 0; a < members.size(); ++a) {
        for (std::size_t b = a + 1; b < members.size(); ++b) {
            const tempo::allen::relation r = assignment.relation(a, b);
            if (r != tempo::allen::relation::before && r != tempo::allen::relation::after) {
                text << "      " << labels[members[a]] << "  " << r << "  " << labels[members[b]] << '\n';
            }
        }
    }
    return text.str();
}

} // namespace tempo::cli
