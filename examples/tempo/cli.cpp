#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>

#include "tempo/core/error.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/either_hand_task.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/modes.hpp"

namespace tempo::cli {
namespace {

/// The names of `Choice`'s alternatives, for the option's check and its help.
template <class Choice, std::size_t... Index>
[[nodiscard]] std::vector<std::string> names_of(std::index_sequence<Index...>) {
    return {std::string(std::variant_alternative_t<Index, Choice>::name)...};
}

template <class Choice>
[[nodiscard]] std::vector<std::string> names_of() {
    return names_of<Choice>(std::make_index_sequence<std::variant_size_v<Choice>>{});
}

} // namespace

void add_input_options(CLI::App& command, input_options& input) {
    command.add_option("demonstrations", input.demonstrations,
                       "demonstrations in tempo's JSON format "
                       "(tempo.demonstrations, see io/demonstration_json.hpp)");
    command.add_option(
        "--bimacs", input.bimacs,
        "the KIT Bimanual Actions Dataset: a folder subject_S/<task>/take_K.json or segments.csv");
    command.add_option("--task", input.task, "the KIT task number (1..9), with --bimacs");
    command
        .add_option(
            "--synthetic", input.synthetic,
            "without input: how many demonstrations of the built-in cereal task to generate")
        ->capture_default_str();
    command
        .add_option("--builtin", input.builtin,
                    "without input: the built-in task to generate, cereal (prepare cereals, one "
                    "mode) or either_hand (pour with either hand, two modes)")
        ->check(CLI::IsMember({"cereal", "either_hand"}))
        ->capture_default_str();
    command
        .add_option("--seed", input.seed, "seed of every random choice (generation, EM, shuffles)")
        ->capture_default_str();
    command
        .add_option("--time-limit", input.time_limit,
                    "seconds of assignment search per subtask; the best found by then is used")
        ->capture_default_str();
    command
        .add_option(
            "--min-degree", input.min_degree,
            "per pair, search only relations seen in a demonstration or of at least this degree "
            "(0: every relation)")
        ->capture_default_str();
    command
        .add_option("--score", input.score,
                    "how assignments are ranked: degree_sum (every assigned relation's degree) or "
                    "paper (the paper's score: < and > count nothing)")
        ->check(CLI::IsMember(names_of<score_choice>()))
        ->capture_default_str();
    command
        .add_option("--objective", input.objective,
                    "what the plan's timing stays close to: consensus (the demonstrations, least "
                    "mean distance) or pair_models (the paper's: each pair's most likely timing "
                    "and each action's most likely duration)")
        ->check(CLI::IsMember(names_of<objective_choice>()))
        ->capture_default_str();
    command
        .add_option("--mode", input.mode,
                    "learn from one task mode, numbered as tempo modes lists them (largest "
                    "first), or from all demonstrations as given")
        ->capture_default_str();
}

tempo::task_demonstrations load_all_demonstrations(const input_options& input) {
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
    return tempo::generate_demonstrations(input.builtin == "either_hand" ? tempo::either_hand_task()
                                                                         : tempo::cereal_task(),
                                          input.synthetic, input.seed);
}

tempo::task_demonstrations load_demonstrations(const input_options& input) {
    return select_demonstrations(input, load_all_demonstrations(input));
}

std::string left_out_report(const tempo::task_demonstrations& all,
                            const tempo::task_demonstrations& chosen,
                            const tempo::task_model<>& model) {
    const auto segments = [](const tempo::task_demonstrations& task) {
        std::size_t count = 0;
        for (const tempo::demonstration& demo : task.demonstrations) {
            count += demo.size();
        }
        return count;
    };
    const tempo::action_set<>& actions = model.statistics.actions;
    std::size_t rare_segments = 0;
    std::size_t alternative_segments = 0;
    std::ostringstream rare;
    std::ostringstream alternatives;
    for (const auto& entry : actions.left_out()) {
        if (entry.never_together_with) {
            alternative_segments += entry.demonstrations;
            alternatives << "\n    " << entry.label() << " (" << entry.demonstrations
                         << "), never performed together with "
                         << actions[*entry.never_together_with].label();
        } else {
            rare_segments += entry.demonstrations;
            rare << (rare_segments == entry.demonstrations ? "\n    " : ", ") << entry.label()
                 << " (" << entry.demonstrations << ")";
        }
    }
    const std::size_t total = segments(all);
    const std::size_t other_modes = total - segments(chosen);
    std::ostringstream text;
    text << "Left out: " << other_modes + rare_segments + alternative_segments << " of " << total
         << " labelled segments\n";
    if (other_modes > 0) {
        text << "  " << other_modes << " in the "
             << all.demonstrations.size() - chosen.demonstrations.size()
             << " demonstrations of other modes\n";
    }
    if (rare_segments > 0) {
        text << "  " << rare_segments << " of actions in fewer than "
             << actions.required_demonstrations() << " of the " << chosen.demonstrations.size()
             << " demonstrations:" << rare.str() << '\n';
    }
    if (alternative_segments > 0) {
        text << "  " << alternative_segments
             << " of alternatives to a kept action:" << alternatives.str() << '\n';
    }
    return text.str();
}

std::optional<std::size_t> chosen_mode(const input_options& input) {
    if (input.mode == "all") {
        return std::nullopt;
    }
    std::size_t mode = 0;
    const auto [end, failure] =
        std::from_chars(input.mode.data(), input.mode.data() + input.mode.size(), mode);
    if (failure != std::errc{} || end != input.mode.data() + input.mode.size()) {
        throw tempo::input_error("--mode " + input.mode +
                                 ": give a mode number (see tempo modes) or all");
    }
    return mode;
}

tempo::task_demonstrations select_demonstrations(const input_options& input,
                                                 const tempo::task_demonstrations& all) {
    const std::optional<std::size_t> mode = chosen_mode(input);
    return mode ? tempo::find_modes(all).demonstrations_of(*mode) : all;
}

bool stderr_is_terminal() { return isatty(fileno(stderr)) != 0; }

tempo::pipeline_options pipeline_options_of(const input_options& input) {
    tempo::pipeline_options options;
    options.model.learning.seed = input.seed;
    options.min_degree = input.min_degree;
    options.search.time_limit = std::chrono::duration<double>(input.time_limit);
    if (stderr_is_terminal()) {
        options.search.progress = [](const tempo::search_progress& progress) {
            std::cerr << "\r  searching: " << progress.nodes << " nodes, best " << std::fixed
                      << std::setprecision(3) << progress.best_score << ", " << std::setprecision(1)
                      << progress.elapsed_seconds << " s   " << std::flush;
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
                text << "      " << labels[members[a]] << "  " << r << "  " << labels[members[b]]
                     << '\n';
            }
        }
    }
    return text.str();
}

} // namespace tempo::cli
