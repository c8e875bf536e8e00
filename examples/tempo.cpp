// tempo, the command line: learn a bimanual task from demonstrations and plan it.
//
//   tempo plan         subtasks, chosen assignments and the plan as a table; --json, --svg
//   tempo assignments  the ranked assignments of a subtask with their scores
//   tempo evaluate     the learning curve and (KIT data) leave-one-subject-out, CSV + SVG
//   tempo inspect      what is learned: kept and left-out actions, pre-assignments, subtasks,
//                      and for chosen pairs (--pair I J) the degrees and timing components
//
// Input: a demonstrations file in tempo's JSON format, or --bimacs DIR|segments.csv --task N
// for the KIT Bimanual Actions Dataset; with neither, the built-in synthetic cereal task.
// Exit status: 0 done, 1 a step failed, 2 bad input or usage.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "tempo/eval/distance.hpp"
#include "tempo/eval/learning_curve.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/io/csv.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/io/plan_json.hpp"
#include "tempo/io/svg.hpp"
#include "tempo/pipeline/experiments.hpp"
#include "tempo/pipeline/pipeline.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/task/task_model.hpp"

namespace {

struct input_options {
    std::string demonstrations;
    std::string bimacs;
    int task = 0;
    std::size_t synthetic = 60;
    std::uint64_t seed = 1;
    double time_limit = 0.5;
    double min_degree = 0.05;
    std::string score = "degree_sum";
    std::string objective = "consensus";
};

tempo::task_demonstrations load(const input_options& input) {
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
    options.score = input.score == "paper" ? tempo::assignment_score::paper : tempo::assignment_score::degree_sum;
    options.objective = input.objective == "pair_models" ? tempo::timing_objective::pair_models
                                                         : tempo::timing_objective::consensus;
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
            // Precedence is the default between actions that do not interact; list the rest.
            if (r != tempo::allen::relation::before && r != tempo::allen::relation::after) {
                text << "      " << labels[members[a]] << "  " << r << "  " << labels[members[b]] << '\n';
            }
        }
    }
    return text.str();
}

void print_plan(const tempo::pipeline_result<>& result) {
    const tempo::task_model<>& model = result.model;
    std::cout << "Task \"" << model.name << "\": " << model.actions() << " actions in "
              << model.subtasks.subtasks.size() << " subtask(s)\n";
    for (std::size_t s = 0; s < result.ranked.size(); ++s) {
        const tempo::ranked_subtask& ranked = result.ranked[s];
        std::cout << "\nSubtask " << s << " " << model.subtasks.describe_subtask(s) << "\n  assignment score "
                  << std::fixed << std::setprecision(3) << result.plan.scores[s]
                  << (ranked.report.complete() ? " (proven best)" : " (best found; search stopped: " +
                                                                        std::string(tempo::to_string(ranked.report.stop)) + ")")
                  << (ranked.widened ? ", domains widened" : "") << "; relations other than < and >:\n"
                  << relation_list(model, s, ranked.assignments.front());
    }
    std::cout << "\nPlan (seconds):\n  " << std::left << std::setw(6) << "hand" << std::right << std::setw(8) << "start"
              << std::setw(8) << "end" << "  action (subtask)\n";
    for (const tempo::hand h : tempo::both_hands) {
        for (const std::size_t a : result.plan.sequence(h)) {
            const tempo::planned_action& step = result.plan.actions[a];
            std::cout << "  " << std::left << std::setw(6) << tempo::to_string(h) << std::right << std::fixed
                      << std::setprecision(2) << std::setw(8) << step.time.start << std::setw(8) << step.time.end
                      << "  " << step.what.label() << " (" << step.subtask << ")\n";
        }
    }
}

/// Each demonstration's timeline shifted onto the plan, for drawing beneath it.
std::vector<tempo::timeline> aligned_demonstrations(const tempo::pipeline_result<>& result) {
    const tempo::timeline planned = tempo::timeline_of(result.plan);
    std::vector<tempo::timeline> aligned;
    for (tempo::timeline times : tempo::timelines_of(result.model.statistics.actions.occurrences())) {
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

int plan_command(const input_options& input, const std::string& json, const std::string& svg,
                 const std::vector<std::size_t>& choice) {
    tempo::pipeline_options options = pipeline_options_of(input);
    options.choice = choice;
    const tempo::task_demonstrations demonstrations = load(input);
    const tempo::pipeline_result<> result = tempo::run_pipeline(demonstrations, options);
    if (stderr_is_terminal()) {
        std::cerr << '\n';
    }
    print_plan(result);
    if (!json.empty()) {
        tempo::write_plan(json, result.plan, result.model.name);
        std::cout << "\nwrote " << json << '\n';
    }
    if (!svg.empty()) {
        tempo::gantt_options picture;
        picture.title = result.model.name;
        picture.demonstrations = aligned_demonstrations(result);
        for (std::size_t s = 0; s < result.subtasks.size(); ++s) {
            picture.subtask_names.push_back("subtask " + std::to_string(s));
        }
        write_text(svg, tempo::gantt_svg(result.plan, picture));
        std::cout << "wrote " << svg << '\n';
    }
    return 0;
}

int assignments_command(const input_options& input, std::size_t subtask, std::size_t top, const std::string& json) {
    tempo::pipeline_options options = pipeline_options_of(input);
    options.assignments = top;
    const tempo::task_demonstrations demonstrations = load(input);
    const tempo::task_model<> model = tempo::learn_task_model(demonstrations, options.model);
    const tempo::subtask_decomposition& order = model.ordered_subtasks();
    if (subtask >= order.subtasks.size()) {
        throw tempo::input_error("--subtask " + std::to_string(subtask) + ": the task has " +
                                 std::to_string(order.subtasks.size()) + " subtask(s)");
    }
    const tempo::ranked_subtask ranked = tempo::rank_subtask(model, subtask, options);
    if (stderr_is_terminal()) {
        std::cerr << '\n';
    }
    std::cout << "Subtask " << subtask << " " << order.describe_subtask(subtask) << ": "
              << (ranked.report.complete() ? "exact ranking" : "best found before the search stopped (" +
                                                                   std::string(tempo::to_string(ranked.report.stop)) + ")")
              << ", " << ranked.report.nodes << " nodes\n";
    for (std::size_t rank = 0; rank < ranked.assignments.size(); ++rank) {
        std::cout << "\n  #" << rank + 1 << "  score " << std::fixed << std::setprecision(3)
                  << ranked.assignments[rank].score << '\n'
                  << relation_list(model, subtask, ranked.assignments[rank]);
    }
    if (!json.empty()) {
        std::vector<std::string> labels;
        for (const std::size_t a : order.subtasks[subtask].actions) {
            labels.push_back(model.statistics.actions[a].label());
        }
        tempo::write_assignments(json, ranked.assignments, labels);
        std::cout << "wrote " << json << '\n';
    }
    return 0;
}

int evaluate_command(const input_options& input, std::size_t repetitions, const std::string& csv,
                     const std::string& svg, bool by_subject) {
    const tempo::pipeline_options options = pipeline_options_of(input);
    const tempo::task_demonstrations demonstrations = load(input);
    const tempo::pipeline_result<> result = tempo::run_pipeline(demonstrations, options);
    if (stderr_is_terminal()) {
        std::cerr << '\n';
    }
    tempo::learning_curve_options curve;
    curve.repetitions = repetitions;
    curve.seed = input.seed;
    std::string all_rows;
    tempo::line_chart chart;
    chart.title = result.model.name + ": mean distance to all demonstrations";
    chart.x_label = "demonstrations learned from";
    chart.y_label = "distance (s)";
    for (std::size_t s = 0; s < result.subtasks.size(); ++s) {
        if (stderr_is_terminal()) {
            std::cerr << "  learning curve of subtask " << s << " (" << repetitions << " repetitions)...\n";
        }
        const tempo::learning_curve_result measured = tempo::subtask_learning_curve(result, s, curve, options);
        const tempo::learning_curve_summary& summary = measured.summary;
        std::cout << "Subtask " << s << ": plan closer than the most characteristic demonstration for "
                  << summary.plan_better << " of " << summary.points << " k (" << summary.plan_better_from_3
                  << " of " << summary.points_from_3 << " for k >= 3, " << std::fixed << std::setprecision(1)
                  << 100.0 * summary.plan_better_share_from_3 << " %); mean distance ratio plan / baseline "
                  << std::setprecision(3) << summary.mean_ratio << '\n';
        std::string rows = tempo::to_csv(measured);
        if (!all_rows.empty()) {
            rows = rows.substr(rows.find('\n') + 1);
        }
        all_rows += rows;
        tempo::line_series plan_series;
        plan_series.name = "plan, subtask " + std::to_string(s);
        plan_series.band_label = "plan: quartiles over repetitions";
        tempo::line_series baseline;
        baseline.name = "most characteristic, subtask " + std::to_string(s);
        baseline.band_label = "most characteristic: quartiles";
        for (const tempo::learning_curve_point& point : measured.points) {
            plan_series.x.push_back(static_cast<double>(point.k));
            plan_series.y.push_back(point.plan.mean);
            plan_series.low.push_back(point.plan.lower_quartile);
            plan_series.high.push_back(point.plan.upper_quartile);
            baseline.x.push_back(static_cast<double>(point.k));
            baseline.y.push_back(point.baseline.mean);
            baseline.low.push_back(point.baseline.lower_quartile);
            baseline.high.push_back(point.baseline.upper_quartile);
        }
        chart.series.push_back(std::move(plan_series));
        chart.series.push_back(std::move(baseline));
        if (by_subject) {
            std::vector<std::string> names;
            for (const tempo::demonstration& demo : demonstrations.demonstrations) {
                names.push_back(demo.name);
            }
            const tempo::group_out_result out = tempo::subtask_leave_one_subject_out(result, s, names, options);
            std::cout << "Subtask " << s << ", leave one subject out: plan closer for " << out.summary.plan_closer
                      << " of " << out.summary.groups << " subjects; mean distance ratio " << std::setprecision(3)
                      << out.summary.mean_ratio << '\n';
        }
    }
    if (!csv.empty()) {
        write_text(csv, all_rows);
        std::cout << "wrote " << csv << '\n';
    }
    if (!svg.empty()) {
        write_text(svg, tempo::line_chart_svg(chart));
        std::cout << "wrote " << svg << '\n';
    }
    return 0;
}

/// The pairs whose two highest degrees are closest: where the demonstrations disagree.
std::vector<std::pair<std::size_t, std::size_t>> most_ambiguous(const tempo::task_model<>& model, std::size_t count) {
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

void show_pair(const tempo::task_model<>& model, const std::vector<std::string>& labels, std::size_t i,
               std::size_t j) {
    std::cout << "\n(" << i << ") " << labels.at(i) << "  vs  (" << j << ") " << labels.at(j) << '\n';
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
    std::cout << "  timing model over (|a|/√2, |b|/√2, offset), " << timing->mixture.size() << " component(s):\n";
    for (std::size_t c = 0; c < timing->mixture.size(); ++c) {
        const auto& component = timing->mixture.component(c);
        std::cout << "    weight " << std::setprecision(2) << timing->mixture.weights()[c] << "  mean ("
                  << std::setprecision(3) << component.mean()(0) << ", " << component.mean()(1) << ", "
                  << component.mean()(2) << ")  sd (" << std::sqrt(component.covariance()(0, 0)) << ", "
                  << std::sqrt(component.covariance()(1, 1)) << ", " << std::sqrt(component.covariance()(2, 2))
                  << ")\n";
    }
}

/// `pair_indices` holds the --pair values, two per pair; without any, the three most
/// ambiguous pairs are shown.
int inspect_command(const input_options& input, const std::vector<std::size_t>& pair_indices) {
    const tempo::task_demonstrations demonstrations = load(input);
    const tempo::task_model<> model = tempo::learn_task_model(demonstrations, pipeline_options_of(input).model);
    const std::vector<std::string> labels = model.action_labels();
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t at = 0; at + 1 < pair_indices.size(); at += 2) {
        const std::size_t i = pair_indices[at];
        const std::size_t j = pair_indices[at + 1];
        if (i >= model.actions() || j >= model.actions() || i == j) {
            throw tempo::input_error("--pair " + std::to_string(i) + " " + std::to_string(j) +
                                     ": give two different actions below " + std::to_string(model.actions()));
        }
        pairs.emplace_back(i, j);
    }
    if (pairs.empty()) {
        pairs = most_ambiguous(model, 3);
    }

    std::cout << "Task \"" << model.name << "\": " << demonstrations.demonstrations.size() << " demonstrations, "
              << model.actions() << " actions kept (in at least "
              << model.statistics.actions.required_demonstrations() << " demonstrations):\n";
    for (std::size_t a = 0; a < model.actions(); ++a) {
        std::cout << "  (" << a << ") " << labels[a] << "  in " << model.statistics.actions[a].demonstrations << '\n';
    }
    if (!model.statistics.actions.left_out().empty()) {
        std::cout << "Left out (too rare):";
        for (const auto& rare : model.statistics.actions.left_out()) {
            std::cout << "  " << rare.label() << " (" << rare.demonstrations << ")";
        }
        std::cout << '\n';
    }
    std::cout << "\nPre-assigned pairs: " << model.pre_assignment.pre_assigned.size() << " of "
              << model.statistics.pairs.pairs().size() << '\n';
    if (!model.pre_assignment.ok()) {
        std::cout << model.pre_assignment.problems();
    }
    std::cout << '\n' << model.subtasks.summary();
    for (const auto& [i, j] : pairs) {
        show_pair(model, labels, i, j);
    }
    return 0;
}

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
        ->check(CLI::IsMember({"degree_sum", "paper"}))
        ->capture_default_str();
    command
        .add_option("--objective", input.objective,
                    "what the plan's timing stays close to: consensus (the demonstrations, least mean distance) "
                    "or pair_models (the paper's: each pair's most likely timing and each action's most likely "
                    "duration)")
        ->check(CLI::IsMember({"consensus", "pair_models"}))
        ->capture_default_str();
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"tempo: learn the temporal structure of a bimanual task from demonstrations and plan it"};
    app.require_subcommand(1);
    input_options input;

    std::string json;
    std::string svg;
    std::vector<std::size_t> choice;
    CLI::App* plan = app.add_subcommand("plan", "learn the task and print (and write) a temporally parametrized plan");
    add_input_options(*plan, input);
    plan->add_option("--json", json, "write the plan as JSON (tempo.plan) to this file");
    plan->add_option("--svg", svg, "write a Gantt chart of the plan, demonstrations faintly beneath, to this file");
    plan->add_option("--choice", choice, "per subtask, the rank of the assignment to plan with (default: 0, the best)");

    std::size_t subtask = 0;
    std::size_t top = 5;
    CLI::App* assignments = app.add_subcommand("assignments", "the ranked assignments of one subtask, with scores");
    add_input_options(*assignments, input);
    assignments->add_option("--subtask", subtask, "the subtask, in execution order")->capture_default_str();
    assignments->add_option("--top", top, "how many assignments")->capture_default_str()->check(CLI::PositiveNumber);
    std::string assignments_json;
    assignments->add_option("--json", assignments_json,
                            "write the ranked assignments as JSON (tempo.assignments) to this file");

    std::size_t repetitions = 50;
    std::string csv;
    std::string curve_svg;
    bool by_subject = false;
    CLI::App* evaluate = app.add_subcommand(
        "evaluate", "the learning curve (plan vs the most characteristic demonstration) and leave-one-subject-out");
    add_input_options(*evaluate, input);
    evaluate->add_option("--repetitions", repetitions, "shuffles of the demonstrations")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    evaluate->add_option("--csv", csv, "write every (repetition, k) row to this CSV file");
    evaluate->add_option("--svg", curve_svg, "write the learning curves to this SVG file");
    evaluate->add_flag("--leave-subject-out", by_subject,
                       "also learn from all subjects but one and test on that one (names subject_S/...)");

    std::vector<std::size_t> pair_indices;
    CLI::App* inspect = app.add_subcommand(
        "inspect", "what is learned: kept actions, pre-assignments, subtasks, and chosen pairs' degrees and timing");
    add_input_options(*inspect, input);
    inspect->add_option("--pair", pair_indices, "I J: show this pair of actions (repeatable; default: the three "
                                                "pairs whose demonstrations disagree most)")
        ->expected(2);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& failure) {
        const int status = app.exit(failure);
        return status == 0 ? 0 : 2;
    }
    try {
        if (plan->parsed()) {
            return plan_command(input, json, svg, choice);
        }
        if (assignments->parsed()) {
            return assignments_command(input, subtask, top, assignments_json);
        }
        if (inspect->parsed()) {
            return inspect_command(input, pair_indices);
        }
        return evaluate_command(input, repetitions, csv, curve_svg, by_subject);
    } catch (const tempo::input_error& failure) {
        std::cerr << "tempo: " << failure.what() << '\n';
        return 2;
    } catch (const tempo::error& failure) {
        std::cerr << "tempo: " << failure.what() << '\n';
        return 1;
    }
}
