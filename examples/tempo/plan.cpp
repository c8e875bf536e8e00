// tempo plan: subtasks, chosen assignments and the plan as a table; --json, --svg.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "tempo/eval/distance.hpp"
#include "tempo/eval/realism.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/io/plan_json.hpp"
#include "tempo/io/svg.hpp"
#include "tempo/io/text_file.hpp"
#include "tempo/pipeline/pipeline.hpp"

// A namespace per subcommand file: the target compiles its files as one unity translation unit.
namespace tempo::cli::plan_command {

struct arguments {
    input_options input;
    std::string json;
    std::string svg;
    std::vector<std::size_t> choice;
};

/// "2" for one subtask, "1–3" for a run, "0, 2" otherwise.
inline std::string span_text(const std::vector<std::size_t>& spans) {
    const bool run = spans.size() > 2 && spans.back() - spans.front() + 1 == spans.size();
    if (run) {
        return std::to_string(spans.front()) + "–" + std::to_string(spans.back());
    }
    std::string text;
    for (const std::size_t s : spans) {
        text += (text.empty() ? "" : ", ") + std::to_string(s);
    }
    return text;
}

template <tempo::action_identity Identity>
void print_plan(const tempo::pipeline_result<Identity>& result) {
    const tempo::task_model<Identity>& model = result.model;
    std::cout << "Task \"" << model.name << "\"";
    if (result.plan.mode) {
        std::cout << ", mode " << result.plan.mode->mode << " (" << result.plan.mode->demonstrations
                  << " of " << result.plan.mode->of << " demonstrations)";
    }
    const tempo::chain_membership& chains = *result.plan.chains;
    std::cout << ": " << model.actions() << " actions in " << chains.count
              << " subtask(s) from chains of meets (largest " << model.chains.largest()
              << " actions), searched as " << model.subtasks.subtasks.size()
              << " independent part(s)\n";
    for (std::size_t s = 0; s < chains.count; ++s) {
        std::cout << "  subtask " << s << ":";
        const char* separator = " ";
        for (const std::size_t a : model.chains.subtasks[s].actions) {
            std::cout << separator << result.plan.actions[a].label;
            separator = ", ";
        }
        std::cout << '\n';
    }
    for (std::size_t a = 0; a < model.actions(); ++a) {
        if (chains.spanning(a)) {
            std::cout << "  " << result.plan.actions[a].label << " spans subtasks "
                      << span_text(chains.spans[a]) << '\n';
        }
    }
    for (std::size_t s = 0; s < result.ranked.size(); ++s) {
        const tempo::ranked_subtask& ranked = result.ranked[s];
        std::cout << "\nPart " << s << " " << model.subtasks.describe_subtask(s)
                  << "\n  assignment score " << std::fixed << std::setprecision(3)
                  << result.plan.scores[s]
                  << (ranked.report.complete()
                          ? " (proven best)"
                          : " (best found; search stopped: " +
                                std::string(tempo::to_string(ranked.report.stop)) + ")")
                  << (ranked.widened ? ", domains widened" : "")
                  << "; relations other than < and >:\n"
                  << relation_list(model, s, ranked.assignments.front());
    }
    const tempo::realism_report realism = tempo::assess_realism(result.plan, *result.plan.shown);
    std::cout << "\nPlan (seconds; shown: the demonstrated p10–p90 of the duration, * outside):\n  "
              << std::left << std::setw(6) << "hand" << std::right << std::setw(8) << "start"
              << std::setw(8) << "end" << std::setw(8) << "length" << std::setw(14) << "shown"
              << "  action (subtask)\n";
    for (const tempo::hand h : tempo::both_hands) {
        for (const std::size_t a : result.plan.sequence(h)) {
            const tempo::planned_action& step = result.plan.actions[a];
            const tempo::action_realism& typical = realism.actions[a];
            std::ostringstream shown;
            shown << std::fixed << std::setprecision(2) << typical.shown.low << "–"
                  << typical.shown.high << (typical.inside ? " " : "*");
            std::cout << "  " << std::left << std::setw(6) << tempo::to_string(h) << std::right
                      << std::fixed << std::setprecision(2) << std::setw(8) << step.time.start
                      << std::setw(8) << step.time.end << std::setw(8) << typical.planned
                      << std::setw(16) << shown.str() << "  " << step.what.label() << " ("
                      << span_text(chains.spans[a]) << ")\n";
        }
    }
    std::cout << "Realism: " << realism.summary() << '\n';
}

/// Each demonstration's timeline shifted onto the plan, for drawing beneath it.
template <tempo::action_identity Identity>
std::vector<tempo::timeline> aligned_demonstrations(
    const tempo::pipeline_result<Identity>& result) {
    const tempo::timeline planned = tempo::timeline_of(result.plan);
    std::vector<tempo::timeline> aligned;
    for (tempo::timeline times :
         tempo::timelines_of(result.model.statistics.actions.occurrences())) {
        const tempo::timeline_distance fit = tempo::distance(planned, times);
        if (fit.common_actions == 0) {
            continue;
        }
        for (std::optional<tempo::interval>& span : times) {
            if (span) {
                *span = {span->start - fit.shift, span->end - fit.shift};
            }
        }
        aligned.push_back(std::move(times));
    }
    return aligned;
}

template <tempo::action_identity Identity>
void report(const arguments& given, const tempo::task_demonstrations& all,
            const tempo::pipeline_result<Identity>& result) {
    if (stderr_is_terminal()) {
        std::cerr << '\n';
    }
    print_plan(result);
    std::cout << '\n' << left_out_report(all, result.selection.learned_from, result.model);
    if (!given.json.empty()) {
        tempo::write_plan(given.json, result.plan, result.model.name);
        std::cout << "\nwrote " << given.json << '\n';
    }
    if (!given.svg.empty()) {
        tempo::gantt_options picture;
        picture.title = result.model.name;
        if (result.plan.mode) {
            picture.title += ", mode " + std::to_string(result.plan.mode->mode) + " (" +
                             std::to_string(result.plan.mode->demonstrations) + " of " +
                             std::to_string(result.plan.mode->of) + " demonstrations)";
        }
        picture.demonstrations = aligned_demonstrations(result);
        for (std::size_t s = 0; s < result.plan.chains->count; ++s) {
            picture.subtask_names.push_back("subtask " + std::to_string(s));
        }
        tempo::write_text_file(given.svg, tempo::gantt_svg(result.plan, picture));
        std::cout << "wrote " << given.svg << '\n';
    }
}

int run(const arguments& given) {
    check_outputs(given.input, {{"--json", given.json}, {"--svg", given.svg}});
    tempo::pipeline_options options = pipeline_options_of(given.input);
    options.choice = given.choice;
    const tempo::task_demonstrations all = load_demonstrations(given.input);
    with_policies(given.input, [&](const auto& policies) {
        report(given, all, tempo::run_pipeline(all, options, policies));
    });
    return 0;
}

} // namespace tempo::cli::plan_command

namespace tempo::cli {

subcommand add_plan(CLI::App& app) {
    const auto given = std::make_shared<plan_command::arguments>();
    CLI::App* command = app.add_subcommand(
        "plan", "learn the task and print (and write) a temporally parametrized plan");
    add_input_options(*command, given->input);
    command->add_option("--json", given->json, "write the plan as JSON (tempo.plan) to this file");
    command->add_option(
        "--svg", given->svg,
        "write a Gantt chart of the plan, demonstrations faintly beneath, to this file");
    command->add_option(
        "--choice", given->choice,
        "per subtask, the rank of the assignment to plan with (default: 0, the best)");
    return {command, [given] { return plan_command::run(*given); }};
}

} // namespace tempo::cli
