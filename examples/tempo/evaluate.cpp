// tempo evaluate: the learning curve and (KIT data) leave-one-subject-out; --csv, --svg.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstddef>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "tempo/eval/learning_curve.hpp"
#include "tempo/io/csv.hpp"
#include "tempo/io/svg.hpp"
#include "tempo/io/text_file.hpp"
#include "tempo/pipeline/experiments.hpp"
#include "tempo/pipeline/pipeline.hpp"

// A namespace per subcommand file: the target compiles its files as one unity translation unit.
namespace tempo::cli::evaluate_command {

struct arguments {
    input_options input;
    std::size_t repetitions = 50;
    std::string csv;
    std::string svg;
    bool by_subject = false;
};

/// One experiment's report: the paper's curve, the demonstrations that drop out of its means,
/// the held-out curve and, when asked, leave-one-subject-out. Returns the paper's curve.
template <class Result, class Policies>
tempo::learning_curve_result report_experiment(const arguments& given,
                                               const tempo::pipeline_options& options,
                                               const Result& result, const Policies& policies,
                                               const tempo::evaluated_actions& evaluated,
                                               const std::string& name) {
    tempo::learning_curve_options curve;
    curve.repetitions = given.repetitions;
    curve.seed = given.input.seed;
    if (stderr_is_terminal()) {
        std::cerr << "  learning curve of " << name << " (" << given.repetitions
                  << " repetitions)...\n";
    }
    const tempo::learning_curve_result measured =
        tempo::learning_curve_of(result, evaluated, curve, options, policies.objective);
    const tempo::learning_curve_summary& summary = measured.summary;
    std::cout << name << " (" << evaluated.members.size()
              << " actions): plan closer than the most characteristic demonstration for "
              << summary.plan_better << " of " << summary.points << " k ("
              << summary.plan_better_from_3 << " of " << summary.points_from_3 << " for k >= 3, "
              << std::fixed << std::setprecision(1) << 100.0 * summary.plan_better_share_from_3
              << " %); mean distance ratio plan / baseline " << std::setprecision(3)
              << summary.mean_ratio << '\n'
              << "  by the per-endpoint RMS distance: plan closer for "
              << summary.plan_better_rms_from_3 << " of " << summary.points_from_3 << " k >= 3\n";
    std::size_t most_incomparable = 0;
    for (const tempo::learning_curve_row& row : measured.rows) {
        most_incomparable = std::max(most_incomparable, row.plan_incomparable);
    }
    std::cout << "  demonstrations sharing no action with the plan (left out of its mean): "
              << "at most " << most_incomparable << '\n';
    tempo::learning_curve_options held_out = curve;
    held_out.held_out = true;
    const tempo::learning_curve_summary out_of_sample =
        tempo::learning_curve_of(result, evaluated, held_out, options, policies.objective).summary;
    std::cout << "  measured only on the demonstrations not learned from: plan closer for "
              << out_of_sample.plan_better_from_3 << " of " << out_of_sample.points_from_3
              << " k >= 3 (" << std::setprecision(1)
              << 100.0 * out_of_sample.plan_better_share_from_3 << " %); mean ratio "
              << std::setprecision(3) << out_of_sample.mean_ratio << "; by RMS "
              << out_of_sample.plan_better_rms_from_3 << " of " << out_of_sample.points_from_3
              << '\n';
    if (given.by_subject) {
        std::vector<std::string> names;
        for (const tempo::demonstration& demo : result.selection.learned_from.demonstrations) {
            names.push_back(demo.name);
        }
        const tempo::group_out_result out =
            tempo::leave_one_subject_out_of(result, evaluated, names, options, policies.objective);
        std::cout << "  leave one subject out: plan closer for " << out.summary.plan_closer
                  << " of " << out.summary.groups << " subjects; mean distance ratio "
                  << std::setprecision(3) << out.summary.mean_ratio << "; by RMS "
                  << out.summary.plan_closer_rms << " of " << out.summary.groups << '\n';
    }
    return measured;
}

/// Appends the curve's rows to `all_rows` (one header) and its two series to `chart`.
void add_curve(const tempo::learning_curve_result& measured, const std::string& name,
               std::string& all_rows, tempo::line_chart& chart) {
    std::string rows = tempo::to_csv(measured);
    if (!all_rows.empty()) {
        rows = rows.substr(rows.find('\n') + 1);
    }
    all_rows += rows;
    tempo::line_series plan_series;
    plan_series.name = "plan, " + name;
    plan_series.band_label = "plan: quartiles over repetitions";
    tempo::line_series baseline;
    baseline.name = "most characteristic, " + name;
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
}

/// The experiments of every independent part of the search and, unless a part is one of them
/// already, of every subtask of the paper (the rows and the chart hold the parts' curves
/// only: the subtasks' points measure the same plans on fewer actions).
template <class Policies>
void evaluate(const arguments& given, const tempo::pipeline_options& options,
              const tempo::task_demonstrations& all, const Policies& policies) {
    const auto result = tempo::run_pipeline(all, options, policies);
    if (stderr_is_terminal()) {
        std::cerr << '\n';
    }
    // The paper's criterion counts the points with k >= 3: with fewer demonstrations every
    // share would be 0 of 0.
    const std::size_t learned = result.selection.learned_from.demonstrations.size();
    if (learned < 3) {
        throw tempo::input_error("tempo evaluate: the learning curve needs at least 3 "
                                 "demonstrations to learn from, and " +
                                 std::string(result.plan.mode ? "the chosen mode" : "the input") +
                                 " has " + std::to_string(learned));
    }
    std::string all_rows;
    tempo::line_chart chart;
    chart.title = result.model.name + ": mean distance to all demonstrations";
    chart.x_label = "demonstrations learned from";
    chart.y_label = "distance (s)";
    for (std::size_t s = 0; s < result.subtasks.size(); ++s) {
        const std::string name = "Part " + std::to_string(s);
        add_curve(report_experiment(given, options, result, policies,
                                    tempo::part_actions(result.model, s), name),
                  name, all_rows, chart);
    }
    if (given.by_subject) {
        const tempo::group_out_result relearned =
            tempo::relearned_leave_one_subject_out(all, options, policies);
        std::size_t mirrored = 0;
        std::size_t other_mode = 0;
        std::size_t tested = 0;
        for (const tempo::group_out_row& row : relearned.rows) {
            mirrored += row.mirrored;
            other_mode += row.other_mode;
            tested += row.tested;
        }
        const tempo::group_out_summary& summary = relearned.summary;
        std::cout << "Leave one subject out, everything re-learned from the other subjects (mode, "
                     "actions, subtasks, assignment, timing): plan closer for "
                  << summary.plan_closer << " of " << summary.compared_groups
                  << " subjects with takes of the learned mode (of " << summary.groups
                  << "); mean distance ratio " << std::setprecision(3) << summary.mean_ratio
                  << "; by RMS " << summary.plan_closer_rms << " of " << summary.compared_groups
                  << "\n  held-out takes: " << tested << ", " << other_mode
                  << " of other modes left out, " << mirrored << " read with the hands exchanged\n";
    }
    for (std::size_t s = 0; s < result.model.chains.subtasks.size(); ++s) {
        const tempo::evaluated_actions evaluated = tempo::chain_subtask_actions(result.model, s);
        if (evaluated.members.size() ==
            result.model.subtasks.subtasks[evaluated.part].actions.size()) {
            std::cout << "Subtask " << s << " is part " << evaluated.part << '\n';
            continue;
        }
        // The rows and the chart hold the parts' curves only: a subtask's points measure the
        // same plans on fewer actions.
        static_cast<void>(report_experiment(given, options, result, policies, evaluated,
                                            "Subtask " + std::to_string(s)));
    }
    if (!given.csv.empty()) {
        tempo::write_text_file(given.csv, all_rows);
        std::cout << "wrote " << given.csv << '\n';
    }
    if (!given.svg.empty()) {
        tempo::write_text_file(given.svg, tempo::line_chart_svg(chart));
        std::cout << "wrote " << given.svg << '\n';
    }
}

int run(const arguments& given) {
    check_outputs(given.input, {{"--csv", given.csv}, {"--svg", given.svg}});
    const tempo::pipeline_options options = pipeline_options_of(given.input);
    const tempo::task_demonstrations all = load_demonstrations(given.input);
    with_policies(given.input,
                  [&](const auto& policies) { evaluate(given, options, all, policies); });
    return 0;
}

} // namespace tempo::cli::evaluate_command

namespace tempo::cli {

subcommand add_evaluate(CLI::App& app) {
    const auto given = std::make_shared<evaluate_command::arguments>();
    CLI::App* command =
        app.add_subcommand("evaluate", "the learning curve (plan vs the most characteristic "
                                       "demonstration) and leave-one-subject-out");
    add_input_options(*command, given->input);
    command->add_option("--repetitions", given->repetitions, "shuffles of the demonstrations")
        ->capture_default_str()
        ->check(CLI::Range(std::size_t{1}, max_repetitions));
    command->add_option("--csv", given->csv, "write every (repetition, k) row to this CSV file");
    command->add_option("--svg", given->svg, "write the learning curves to this SVG file");
    command->add_flag(
        "--leave-subject-out", given->by_subject,
        "also learn from all subjects but one and test on that one (names subject_S/...)");
    return {command, [given] { return evaluate_command::run(*given); }};
}

} // namespace tempo::cli
