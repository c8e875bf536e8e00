// What the subcommands of the tempo command line share: the input options every one of them
// takes (and what they mean to the library), and the helpers that write their output. A
// subcommand is one file that defines `subcommand add_<name>(CLI::App&)`; main.cpp registers it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "tempo/pipeline/pipeline.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/correspondence.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/task_model.hpp"

namespace CLI {
class App;
} // namespace CLI

namespace tempo::cli {

/// The ranges of the count options: large enough for any real use, small enough that a typo
/// (or a negative number, which would wrap) is refused before it allocates without bound.
inline constexpr std::size_t max_synthetic_demonstrations = 100'000;
inline constexpr std::size_t max_ranked_assignments = 100'000;
inline constexpr std::size_t max_repetitions = 100'000;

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
    /// The search's budget in decisions per part (results depend on it, never on the clock).
    std::size_t node_limit = tempo::default_search_nodes;
    /// A wall-clock safety cap per part in seconds (0: none); reaching it is an error.
    double time_limit = 0.0;
    double min_degree = 0.05;
    std::string score{tempo::degree_sum_score::name};
    std::string objective{tempo::consensus_objective::name};
    /// consensus_objective::duration_share (the consensus objective only).
    double duration_share = tempo::consensus_objective{}.duration_share;
    std::string identity{tempo::aligned_identity::name};
    /// The task mode to learn from ("all": every demonstration as given).
    std::string mode{"0"};
};

/// The policies --identity, --score and --objective name, the one place where names become
/// types.
using identity_choice = std::variant<tempo::aligned_identity, tempo::per_hand_identity>;
using score_choice = std::variant<tempo::degree_sum_score, tempo::paper_score>;
using objective_choice = std::variant<tempo::consensus_objective, tempo::pair_models_objective>;

/// The identity --identity names, as one sequence identity that holds either policy: both key
/// actions as hand_action_key, and this way the pipeline is compiled once per score and
/// objective instead of once more per identity (which doubled the command line's build time).
struct chosen_identity {
    using key_type = tempo::hand_action_key;
    identity_choice policy;

    [[nodiscard]] std::vector<tempo::demonstration_keys<key_type>> keys(
        const tempo::task_demonstrations& task) const {
        return std::visit(
            [&](const auto& identity) { return tempo::identity_keys(identity, task); }, policy);
    }
};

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

/// Calls `run` with the pipeline_policies `input` names; what it returns (the same type for
/// every policy).
template <class Run>
decltype(auto) with_policies(const input_options& input, Run&& run) {
    using learning = tempo::learning_policies<chosen_identity>;
    const learning chosen{{choice_named<identity_choice>(input.identity)}, {}, {}};
    return std::visit(
        [&](const auto& score, auto objective) {
            if constexpr (std::is_same_v<decltype(objective), tempo::consensus_objective>) {
                objective.duration_share = input.duration_share;
            }
            return run(tempo::pipeline_policies<learning, std::decay_t<decltype(score)>,
                                                decltype(objective)>{chosen, score, objective});
        },
        choice_named<score_choice>(input.score), choice_named<objective_choice>(input.objective));
}

/// Registers `input`'s options (and the demonstrations file as the positional argument).
void add_input_options(CLI::App& command, input_options& input);

/// The demonstrations file, the KIT task, or the built-in task's generated demonstrations.
[[nodiscard]] tempo::task_demonstrations load_demonstrations(const input_options& input);

/// The mode --mode names, none for "all"; input_error for anything else.
[[nodiscard]] std::optional<std::size_t> chosen_mode(const input_options& input);

/// What the model leaves out of `all` and why: the segments of demonstrations outside the
/// chosen mode, and the actions of the chosen demonstrations that are too rare or yield to an
/// alternative (one line each, with counts).
template <tempo::action_identity Identity>
[[nodiscard]] std::string left_out_report(const tempo::task_demonstrations& all,
                                          const tempo::task_demonstrations& chosen,
                                          const tempo::task_model<Identity>& model) {
    const auto segments = [](const tempo::task_demonstrations& task) {
        std::size_t count = 0;
        for (const tempo::demonstration& demo : task.demonstrations) {
            count += demo.size();
        }
        return count;
    };
    const tempo::action_set<Identity>& actions = model.statistics.actions;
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

/// The library's settings for `input` (the policies are with_policies'); progress goes to
/// stderr when that is a terminal.
[[nodiscard]] tempo::pipeline_options pipeline_options_of(const input_options& input);

/// Whether progress lines (overwritten in place with \r) can be shown.
[[nodiscard]] bool stderr_is_terminal();

/// One output file of a subcommand: the option that names it and its path (empty: none).
struct output_file {
    std::string_view option;
    const std::string& path;
};

/// Whether two paths name one file: the same file where both exist, else the same path once
/// made absolute and normal.
[[nodiscard]] bool same_file(const std::string& a, const std::string& b);

/// input_error when an output would replace an input (the demonstrations file or a
/// segments.csv) or two outputs name one file: checked before anything is learned or written.
void check_outputs(const input_options& input, std::initializer_list<output_file> outputs);

/// The assignment's relations other than < and > (precedence is the default between actions
/// that do not interact), one "label  relation  label" line each.
template <tempo::action_identity Identity>
[[nodiscard]] std::string relation_list(
    const tempo::task_model<Identity>& model, std::size_t position,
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
