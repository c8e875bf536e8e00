// The fuzz harnesses: one per entry point of tempo that reads bytes, and one that learns and
// plans from what it read. Each takes arbitrary bytes and may only return or raise tempo's
// own errors (input_error for bad input, error for a failed step); anything else (a crash, a
// sanitizer report, another exception) is a finding. The same functions serve libFuzzer
// (fuzz/fuzz_target.cpp, built by scripts/fuzz) and the replay of the stored corpora in the
// test suite (tests/unit-fuzz-corpus.cpp), so that a fixed finding stays fixed.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "tempo/core/error.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/io/json_support.hpp"
#include "tempo/io/model_json.hpp"
#include "tempo/io/plan_json.hpp"
#include "tempo/pipeline/pipeline.hpp"

namespace tempo::fuzz {

/// The source every harness names in its messages.
inline constexpr std::string_view fuzz_source = "fuzz input";

inline void demonstrations_json(std::string_view bytes) {
    static_cast<void>(parse_demonstrations(bytes, fuzz_source));
}

inline void timing_models_json(std::string_view bytes) {
    static_cast<void>(parse_timing_models(bytes, fuzz_source));
}

inline void degree_table_json(std::string_view bytes) {
    static_cast<void>(parse_degree_table(bytes, fuzz_source));
}

inline void plan_json(std::string_view bytes) { static_cast<void>(parse_plan(bytes, fuzz_source)); }

inline void assignments_json(std::string_view bytes) {
    static_cast<void>(parse_assignments(bytes, fuzz_source));
}

inline void bimacs_take_json(std::string_view bytes) {
    static_cast<void>(
        bimacs_take_from_json(detail::parse_json_text(bytes, fuzz_source), fuzz_source));
}

inline void segments_csv(std::string_view bytes) {
    static_cast<void>(parse_bimacs_segment_rows(bytes, fuzz_source));
}

inline void manifest_csv(std::string_view bytes) {
    static_cast<void>(parse_bimacs_manifest(bytes, fuzz_source));
}

/// Demonstrations as read from JSON, learned and planned under a small node budget; every
/// plan the pipeline returns must be executable (each action at least the minimum length
/// between finite ends, which run_pipeline checks) and inside the demonstrations' time range.
inline void pipeline_from_json(std::string_view bytes) {
    const task_demonstrations task = parse_demonstrations(bytes, fuzz_source);
    pipeline_options options;
    options.search.node_limit = 2'000;
    options.assignments = 2;
    const pipeline_result<> result = run_pipeline(task, options);
    for (const planned_action& step : result.plan.actions) {
        if (!(std::abs(step.time.start) <= 10.0 * max_demonstration_time) ||
            !(std::abs(step.time.end) <= 10.0 * max_demonstration_time)) {
            throw std::logic_error("pipeline_from_json: a plan time lies beyond any demonstration");
        }
    }
}

struct harness {
    std::string_view name;
    void (*run)(std::string_view bytes);
};

/// Every harness; its name is its corpus folder under fuzz/corpus/ and its libFuzzer target.
inline constexpr std::array<harness, 9> harnesses{{
    {"demonstrations_json", demonstrations_json},
    {"timing_models_json", timing_models_json},
    {"degree_table_json", degree_table_json},
    {"plan_json", plan_json},
    {"assignments_json", assignments_json},
    {"bimacs_take_json", bimacs_take_json},
    {"segments_csv", segments_csv},
    {"manifest_csv", manifest_csv},
    {"pipeline_from_json", pipeline_from_json},
}};

/// Runs one harness on one input: tempo's errors are the expected answers to bad bytes and
/// are swallowed; everything else propagates, to be reported as a finding.
inline void run_input(const harness& chosen, std::string_view bytes) {
    try {
        chosen.run(bytes);
    } catch (const error&) {
        // input_error derives from error: a clear refusal, which is what bad bytes deserve.
    }
}

} // namespace tempo::fuzz
