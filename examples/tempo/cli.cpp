#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>

#include "tempo/core/error.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/io/text_file.hpp"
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

/// A number that is finite and at least 0: CLI::NonNegativeNumber lets nan and inf through.
const CLI::Validator finite_non_negative(
    [](const std::string& text) {
        double value = 0.0;
        const auto [end, failure] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (failure != std::errc{} || end != text.data() + text.size() || !std::isfinite(value) ||
            value < 0.0) {
            return "Value " + text + " is not a finite number at least 0";
        }
        return std::string();
    },
    "FINITE >= 0");

} // namespace

void add_input_options(CLI::App& command, input_options& input) {
    command.add_option("demonstrations", input.demonstrations,
                       "demonstrations in tempo's JSON format "
                       "(tempo.demonstrations, see io/demonstration_json.hpp)");
    command.add_option(
        "--bimacs", input.bimacs,
        "the KIT Bimanual Actions Dataset: a folder subject_S/<task>/take_K.json or segments.csv");
    command.add_option("--task", input.task, "the KIT task number (1..9), with --bimacs")
        ->check(CLI::Range(1, 9));
    command
        .add_option(
            "--synthetic", input.synthetic,
            "without input: how many demonstrations of the built-in cereal task to generate")
        ->check(CLI::Range(std::size_t{1}, max_synthetic_demonstrations))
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
        .add_option("--node-limit", input.node_limit,
                    "decisions of assignment search per part; the best found by then is used "
                    "and reported as not proven")
        ->check(CLI::Range(std::size_t{1}, std::numeric_limits<std::size_t>::max() / 2))
        ->capture_default_str();
    command
        .add_option("--time-limit", input.time_limit,
                    "a wall-clock safety cap per part in seconds, 0 for none: a search that "
                    "reaches it is an error, since its result would depend on the machine's load")
        ->check(finite_non_negative)
        ->capture_default_str();
    command
        .add_option(
            "--min-degree", input.min_degree,
            "per pair, search only relations seen in a demonstration or of at least this degree "
            "(0: every relation)")
        ->check(CLI::Range(0.0, 1.0))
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
        .add_option("--duration-share", input.duration_share,
                    "consensus: how strongly each action's duration is kept in the interquartile "
                    "range of its demonstrated durations, as a share of all demonstrations' "
                    "weight (0: no duration terms)")
        ->check(finite_non_negative)
        ->capture_default_str();
    command
        .add_option("--mode", input.mode,
                    "learn from one task mode, numbered as tempo modes lists them (0: the one "
                    "with the most demonstrations), or from all demonstrations as given")
        ->capture_default_str();
    command
        .add_option("--identity", input.identity,
                    "which actions of different demonstrations are the same: aligned (each "
                    "hand's steps aligned across the demonstrations; an extra or missing step "
                    "renames no other) or occurrence (the n-th time a hand does a verb on an "
                    "object)")
        ->check(CLI::IsMember(names_of<identity_choice>()))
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
    return tempo::generate_demonstrations(input.builtin == "either_hand" ? tempo::either_hand_task()
                                                                         : tempo::cereal_task(),
                                          input.synthetic, input.seed);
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

bool stderr_is_terminal() { return isatty(fileno(stderr)) != 0; }

tempo::pipeline_options pipeline_options_of(const input_options& input) {
    tempo::pipeline_options options;
    options.modes.mode = chosen_mode(input);
    options.model.learning.seed = input.seed;
    options.min_degree = input.min_degree;
    options.search.node_limit = input.node_limit;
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

bool same_file(const std::string& a, const std::string& b) {
    std::error_code status;
    if (std::filesystem::equivalent(a, b, status)) {
        return true;
    }
    return std::filesystem::weakly_canonical(a, status) ==
           std::filesystem::weakly_canonical(b, status);
}

void check_outputs(const input_options& input, std::initializer_list<output_file> outputs) {
    for (auto output = outputs.begin(); output != outputs.end(); ++output) {
        if (output->path.empty()) {
            continue;
        }
        for (const std::string& read : {input.demonstrations, input.bimacs}) {
            if (!read.empty() && same_file(output->path, read)) {
                throw tempo::input_error(std::string(output->option) + " " + output->path +
                                         " is the input file: writing it would replace the "
                                         "demonstrations");
            }
        }
        for (auto other = outputs.begin(); other != output; ++other) {
            if (!other->path.empty() && same_file(output->path, other->path)) {
                throw tempo::input_error(std::string(other->option) + " and " +
                                         std::string(output->option) + " name one file, " +
                                         output->path + ": one output would replace the other");
            }
        }
    }
}

} // namespace tempo::cli
