// The experiments' results as CSV (RFC 4180 quoting where a field needs it; numbers in
// shortest round-trip form, "nan" when undefined), for plotting and for comparing runs.
#pragma once

#include <string>
#include <string_view>

#include "tempo/core/format.hpp"
#include "tempo/eval/group_out.hpp"
#include "tempo/eval/learning_curve.hpp"

namespace tempo {

namespace detail {

inline std::string csv_field(std::string_view text) {
    if (text.find_first_of(",\"\n\r") == std::string_view::npos) {
        return std::string(text);
    }
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"') {
            quoted += '"';
        }
        quoted += c;
    }
    return quoted + "\"";
}

inline void append_summary_fields(std::string& line, const distance_summary& summary) {
    for (const double value : {summary.mean, summary.min, summary.lower_quartile, summary.median,
                               summary.upper_quartile, summary.max}) {
        line += ',' + format_number(value);
    }
    line += ',' + std::to_string(summary.count) + ',' + std::to_string(summary.undefined);
}

} // namespace detail

/// One row per (repetition, k), after the header
/// repetition,k,plan_mean_distance,baseline_mean_distance,baseline_index,plan_incomparable,
/// baseline_incomparable,plan_mean_rms,baseline_mean_rms; numbers in shortest round-trip form
/// ("nan" when undefined).
[[nodiscard]] inline std::string to_csv(const learning_curve_result& result) {
    std::string text = "repetition,k,plan_mean_distance,baseline_mean_distance,baseline_index,"
                       "plan_incomparable,baseline_incomparable,plan_mean_rms,baseline_mean_rms\n";
    for (const learning_curve_row& row : result.rows) {
        text += std::to_string(row.repetition) + ',' + std::to_string(row.k) + ',' +
                format_number(row.plan_mean_distance) + ',' +
                format_number(row.baseline_mean_distance) + ',' +
                std::to_string(row.baseline_index) + ',' + std::to_string(row.plan_incomparable) +
                ',' + std::to_string(row.baseline_incomparable) + ',' +
                format_number(row.plan_mean_rms) + ',' + format_number(row.baseline_mean_rms) +
                '\n';
    }
    return text;
}

/// One row per k: k, then for plan_ and baseline_ each of mean, min, q1, median, q3, max,
/// count, undefined.
[[nodiscard]] inline std::string to_aggregate_csv(const learning_curve_result& result) {
    std::string text = "k";
    for (const std::string_view who : {"plan", "baseline"}) {
        for (const std::string_view field :
             {"mean", "min", "q1", "median", "q3", "max", "count", "undefined"}) {
            text += ',' + std::string(who) + '_' + std::string(field);
        }
    }
    text += '\n';
    for (const learning_curve_point& point : result.points) {
        std::string line = std::to_string(point.k);
        detail::append_summary_fields(line, point.plan);
        detail::append_summary_fields(line, point.baseline);
        text += line + '\n';
    }
    return text;
}

/// One row per group after the header group,training,tested,plan_mean_distance,
/// baseline_mean_distance,baseline_index,plan_incomparable,baseline_incomparable,plan_mean_rms,
/// baseline_mean_rms,mirrored,other_mode (group names quoted as RFC 4180 asks when they hold
/// commas, quotes or line breaks).
[[nodiscard]] inline std::string to_csv(const group_out_result& result) {
    std::string text = "group,training,tested,plan_mean_distance,baseline_mean_distance,"
                       "baseline_index,plan_incomparable,baseline_incomparable,plan_mean_rms,"
                       "baseline_mean_rms,mirrored,other_mode\n";
    for (const group_out_row& row : result.rows) {
        text += detail::csv_field(row.group) + ',' + std::to_string(row.training) + ',' +
                std::to_string(row.tested) + ',' + format_number(row.plan_mean_distance) + ',' +
                format_number(row.baseline_mean_distance) + ',' +
                std::to_string(row.baseline_index) + ',' + std::to_string(row.plan_incomparable) +
                ',' + std::to_string(row.baseline_incomparable) + ',' +
                format_number(row.plan_mean_rms) + ',' + format_number(row.baseline_mean_rms) +
                ',' + std::to_string(row.mirrored) + ',' + std::to_string(row.other_mode) + '\n';
    }
    return text;
}

} // namespace tempo
