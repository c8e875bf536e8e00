// Tests of plan evaluation: the timeline distance against a brute-force minimisation over the
// shift and its invariances, the medoid against a brute-force ranking, the learning curve
// against per-row oracles (plan and baseline distances recomputed, medoids recomputed,
// aggregates recomputed), its determinism across seeds and thread counts, a mean planner that
// must beat the medoid and a bad constant planner that must lose, CSV round trips,
// leave-one-group-out on a toy set computed by hand, and every bad-input message.
#include <doctest/doctest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tempo/eval/distance.hpp"
#include "tempo/eval/group_out.hpp"
#include "tempo/eval/learning_curve.hpp"
#include "tempo/eval/medoid.hpp"
#include "tempo/eval/realism.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/io/csv.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/stats/quantile.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/timing/interval.hpp"

#include "support/errors.hpp"
#include "support/text.hpp"

namespace tempo_tests::evaluation {

TEST_SUITE_BEGIN("evaluation");

namespace {

using tempo::interval;
using tempo::timeline;
using tempo::testing::contains;
using tempo::testing::input_error_message;

/// NaN-aware exact equality: results must be reproduced bit for bit.
bool same(double x, double y) { return (std::isnan(x) && std::isnan(y)) || x == y; }

timeline random_timeline(std::mt19937_64& random, std::size_t actions, double absent_share) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    timeline times(actions);
    for (std::optional<interval>& time : times) {
        if (unit(random) >= absent_share) {
            const double start = 20.0 * unit(random) - 10.0;
            time = interval{start, start + 0.1 + 5.0 * unit(random)};
        }
    }
    return times;
}

timeline shifted(const timeline& times, double by) {
    timeline moved = times;
    for (std::optional<interval>& time : moved) {
        if (time) {
            time = interval{time->start + by, time->end + by};
        }
    }
    return moved;
}

/// The stacked endpoint differences q − p over the common actions.
std::vector<double> differences(const timeline& p, const timeline& q) {
    std::vector<double> stacked;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p[a] && q[a]) {
            stacked.push_back(q[a]->start - p[a]->start);
            stacked.push_back(q[a]->end - p[a]->end);
        }
    }
    return stacked;
}

double residual(const std::vector<double>& stacked, double shift) {
    double squares = 0.0;
    for (const double x : stacked) {
        squares += (x - shift) * (x - shift);
    }
    return squares;
}

/// min over s of ‖q − (p + s·1)‖ by ternary search on the convex residual (no closed form).
std::pair<double, double> brute_force_distance(const timeline& p, const timeline& q) {
    const std::vector<double> stacked = differences(p, q);
    double low = *std::min_element(stacked.begin(), stacked.end());
    double high = *std::max_element(stacked.begin(), stacked.end());
    for (int step = 0; step < 300; ++step) {
        const double left = low + (high - low) / 3.0;
        const double right = high - (high - low) / 3.0;
        if (residual(stacked, left) < residual(stacked, right)) {
            high = right;
        } else {
            low = left;
        }
    }
    const double shift = 0.5 * (low + high);
    return {std::sqrt(residual(stacked, shift)), shift};
}

/// The medoid rule written out plainly: fewest incomparable others, then least total
/// distance, then lowest index.
std::size_t present_actions(const timeline& times) {
    std::size_t present = 0;
    for (const std::optional<interval>& span : times) {
        present += span ? 1 : 0;
    }
    return present;
}

/// DESIGN.md's medoid among the demonstrations performing the most actions.
std::size_t brute_force_medoid(const std::vector<timeline>& demonstrations,
                               const std::vector<std::size_t>& among) {
    std::vector<std::size_t> sorted = among;
    std::sort(sorted.begin(), sorted.end());
    std::size_t most_present = 0;
    for (const std::size_t candidate : sorted) {
        most_present = std::max(most_present, present_actions(demonstrations[candidate]));
    }
    std::size_t best = sorted.front();
    std::size_t best_incomparable = std::numeric_limits<std::size_t>::max();
    double best_total = std::numeric_limits<double>::infinity();
    for (const std::size_t candidate : sorted) {
        if (present_actions(demonstrations[candidate]) < most_present) {
            continue;
        }
        std::size_t incomparable = 0;
        double total = 0.0;
        for (const std::size_t other : among) {
            if (other == candidate) {
                continue;
            }
            const tempo::timeline_distance d =
                tempo::distance(demonstrations[candidate], demonstrations[other]);
            if (d.common_actions == 0) {
                ++incomparable;
            } else {
                total += d.distance;
            }
        }
        if (incomparable < best_incomparable ||
            (incomparable == best_incomparable && total < best_total)) {
            best = candidate;
            best_incomparable = incomparable;
            best_total = total;
        }
    }
    return best;
}

/// Noisy demonstrations of one ground truth: each shifted as a whole, each endpoint jittered,
/// some actions missing.
std::vector<timeline> noisy_demonstrations(std::uint64_t seed, std::size_t count,
                                           std::size_t actions, double noise, double absent_share) {
    std::mt19937_64 random(seed);
    std::normal_distribution<double> jitter(0.0, noise);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<timeline> all;
    for (std::size_t d = 0; d < count; ++d) {
        const double offset = 10.0 * unit(random) - 5.0;
        timeline times(actions);
        for (std::size_t a = 0; a < actions; ++a) {
            const double start = 1.5 * double(a) + offset + jitter(random);
            const double end = start + 2.0 + std::abs(jitter(random));
            if (unit(random) >= absent_share) {
                times[a] = interval{start, end};
            }
        }
        all.push_back(times);
    }
    return all;
}

/// The per-action mean of the training timelines: a pure planner.
struct mean_planner {
    const std::vector<timeline>* demonstrations;

    timeline operator()(std::span<const std::size_t> training) const {
        timeline plan(demonstrations->front().size());
        for (std::size_t a = 0; a < plan.size(); ++a) {
            double starts = 0.0;
            double ends = 0.0;
            std::size_t seen = 0;
            for (const std::size_t d : training) {
                if (const std::optional<interval>& time = (*demonstrations)[d][a]) {
                    starts += time->start;
                    ends += time->end;
                    ++seen;
                }
            }
            if (seen > 0) {
                plan[a] = interval{starts / double(seen), ends / double(seen)};
            }
        }
        return plan;
    }
};

/// The truth played backwards with stretched actions: far from every demonstration.
timeline reversed_plan(std::size_t actions) {
    timeline plan(actions);
    for (std::size_t a = 0; a < actions; ++a) {
        const double start = 6.0 * double(actions - 1 - a);
        plan[a] = interval{start, start + 5.0};
    }
    return plan;
}

double quartile_oracle(std::vector<double> values, double probability) {
    std::sort(values.begin(), values.end());
    const double position = probability * double(values.size() - 1);
    const double lower = values[static_cast<std::size_t>(std::floor(position))];
    const double upper = values[static_cast<std::size_t>(std::ceil(position))];
    return lower + (position - std::floor(position)) * (upper - lower);
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        std::vector<std::string> fields;
        std::string field;
        std::istringstream cells(line);
        while (std::getline(cells, field, ',')) {
            fields.push_back(field);
        }
        if (!line.empty() && line.back() == ',') {
            fields.emplace_back();
        }
        rows.push_back(fields);
    }
    return rows;
}

double parse_double(const std::string& text) {
    if (text == "nan") {
        return std::numeric_limits<double>::quiet_NaN();
    }
    double value = 0.0;
    const std::from_chars_result read =
        std::from_chars(text.data(), text.data() + text.size(), value);
    REQUIRE(read.ec == std::errc{});
    REQUIRE(read.ptr == text.data() + text.size());
    return value;
}

std::size_t parse_size(const std::string& text) {
    std::size_t value = 0;
    const std::from_chars_result read =
        std::from_chars(text.data(), text.data() + text.size(), value);
    REQUIRE(read.ec == std::errc{});
    REQUIRE(read.ptr == text.data() + text.size());
    return value;
}

bool same_rows(const tempo::learning_curve_result& x, const tempo::learning_curve_result& y) {
    if (x.rows.size() != y.rows.size() || x.orders != y.orders) {
        return false;
    }
    for (std::size_t i = 0; i < x.rows.size(); ++i) {
        const tempo::learning_curve_row& a = x.rows[i];
        const tempo::learning_curve_row& b = y.rows[i];
        if (a.repetition != b.repetition || a.k != b.k ||
            !same(a.plan_mean_distance, b.plan_mean_distance) ||
            !same(a.baseline_mean_distance, b.baseline_mean_distance) ||
            a.baseline_index != b.baseline_index || a.plan_incomparable != b.plan_incomparable ||
            a.baseline_incomparable != b.baseline_incomparable) {
            return false;
        }
    }
    return true;
}

} // namespace

TEST_CASE("evaluation: distance equals the brute-force minimisation over the shift") {
    std::mt19937_64 random(11);
    std::size_t compared = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const timeline p = random_timeline(random, 7, 0.3);
        const timeline q = random_timeline(random, 7, 0.3);
        const tempo::timeline_distance d = tempo::distance(p, q);
        const std::vector<double> stacked = differences(p, q);
        CHECK(d.common_actions == stacked.size() / 2);
        if (stacked.empty()) {
            CHECK(std::isnan(d.distance));
            CHECK(std::isnan(d.shift));
            CHECK(std::isnan(d.rms()));
            continue;
        }
        ++compared;
        const auto [brute_distance, brute_shift] = brute_force_distance(p, q);
        CHECK(d.distance == doctest::Approx(brute_distance).epsilon(1e-9));
        // The residual is flat at its minimum, so the search pins the shift down less tightly.
        CHECK(d.shift == doctest::Approx(brute_shift).epsilon(1e-6).scale(1.0));
        // The closed form is the minimum: no shift does better.
        CHECK(d.distance * d.distance <= residual(stacked, brute_shift) * (1.0 + 1e-12) + 1e-12);
        CHECK(d.rms() == doctest::Approx(d.distance / std::sqrt(2.0 * double(d.common_actions))));
    }
    CHECK(compared > 250);
}

TEST_CASE("evaluation: distance is symmetric and invariant under shifting either timeline") {
    std::mt19937_64 random(12);
    for (int trial = 0; trial < 100; ++trial) {
        const timeline p = random_timeline(random, 6, 0.0);
        const timeline q = random_timeline(random, 6, 0.0);
        const double by = std::uniform_real_distribution<double>(-100.0, 100.0)(random);
        const tempo::timeline_distance d = tempo::distance(p, q);
        const tempo::timeline_distance backwards = tempo::distance(q, p);
        CHECK(backwards.distance == d.distance);
        CHECK(backwards.shift == -d.shift);
        const tempo::timeline_distance moved_p = tempo::distance(shifted(p, by), q);
        const tempo::timeline_distance moved_q = tempo::distance(p, shifted(q, by));
        CHECK(moved_p.distance == doctest::Approx(d.distance).epsilon(1e-9).scale(1.0));
        CHECK(moved_q.distance == doctest::Approx(d.distance).epsilon(1e-9).scale(1.0));
        CHECK(moved_p.shift == doctest::Approx(d.shift - by).epsilon(1e-9).scale(1.0));
        CHECK(moved_q.shift == doctest::Approx(d.shift + by).epsilon(1e-9).scale(1.0));
        CHECK(tempo::distance(p, shifted(p, by)).distance ==
              doctest::Approx(0.0).epsilon(1e-9).scale(1.0));
    }
}

TEST_CASE("evaluation: only the common actions count") {
    // One common action: the shift takes out the midpoints, what is left is the lengths'
    // difference spread over both ends, |Δ length| / √2.
    const timeline p{interval{0.0, 1.0}, std::nullopt, interval{7.0, 9.0}};
    const timeline q{interval{5.0, 8.0}, interval{1.0, 2.0}, std::nullopt};
    const tempo::timeline_distance d = tempo::distance(p, q);
    CHECK(d.common_actions == 1);
    CHECK(d.distance == doctest::Approx(2.0 / std::sqrt(2.0)));
    CHECK(d.shift == doctest::Approx(6.0));

    timeline other_p = p;
    other_p[2] = interval{-50.0, 80.0};
    timeline other_q = q;
    other_q[1] = interval{30.0, 31.0};
    const tempo::timeline_distance unchanged = tempo::distance(other_p, other_q);
    CHECK(unchanged.distance == d.distance);
    CHECK(unchanged.shift == d.shift);
    CHECK(unchanged.common_actions == 1);

    const timeline disjoint{std::nullopt, interval{0.0, 1.0}, std::nullopt};
    const tempo::timeline_distance none = tempo::distance(p, disjoint);
    CHECK(none.common_actions == 0);
    CHECK(std::isnan(none.distance));
    CHECK(std::isnan(none.shift));

    const std::vector<timeline> set{q, disjoint, p};
    const tempo::mean_distance_result mean = tempo::mean_distance(p, set);
    CHECK(mean.compared == 2);
    CHECK(mean.incomparable == 1);
    CHECK(mean.mean == doctest::Approx(0.5 * d.distance));
    // The per-endpoint RMS: the distance to q over its 2 endpoints, to p itself 0.
    CHECK(mean.mean_rms == doctest::Approx(0.5 * d.distance / std::sqrt(2.0)));
    CHECK(d.rms() == doctest::Approx(d.distance / std::sqrt(2.0)));
    CHECK(std::isnan(none.rms()));
    const std::vector<std::size_t> only_disjoint{1};
    CHECK(std::isnan(tempo::mean_distance(p, set, only_disjoint).mean));
}

TEST_CASE("evaluation: timelines come from occurrence tables and plans") {
    tempo::occurrence_table table(2, 3);
    table.set(0, 0, {tempo::hand::left, 0, {0.0, 1.0}});
    table.set(0, 2, {tempo::hand::right, 0, {0.5, 2.0}});
    table.set(1, 1, {tempo::hand::right, 0, {3.0, 4.0}});
    const std::vector<timeline> all = tempo::timelines_of(table);
    REQUIRE(all.size() == 2);
    CHECK(all[0] == timeline{interval{0.0, 1.0}, std::nullopt, interval{0.5, 2.0}});
    CHECK(all[1] == timeline{std::nullopt, interval{3.0, 4.0}, std::nullopt});
    CHECK(tempo::timeline_of(table, 1) == all[1]);
    const std::string message = input_error_message([&] { (void)tempo::timeline_of(table, 2); });
    CHECK(contains(message, "demonstration 2"));
    CHECK(contains(message, "2 demonstrations"));

    tempo::plan planned;
    planned.actions.push_back(
        {0, "left: grasp bowl", {"grasp", "bowl"}, tempo::hand::left, 0, {0.0, 1.5}});
    planned.actions.push_back(
        {1, "right: pour milk", {"pour", "milk"}, tempo::hand::right, 0, {1.0, 3.0}});
    CHECK(tempo::timeline_of(planned) == timeline{interval{0.0, 1.5}, interval{1.0, 3.0}});
    planned.actions[1].action = 5;
    const std::string misindexed = input_error_message([&] { (void)tempo::timeline_of(planned); });
    CHECK(contains(misindexed, "plan action 1"));
    CHECK(contains(misindexed, "right: pour milk"));
    CHECK(contains(misindexed, "action 5"));
}

TEST_CASE("evaluation: most_characteristic is the brute-force medoid") {
    std::mt19937_64 random(13);
    for (int trial = 0; trial < 60; ++trial) {
        // Sparse timelines, so some pairs share no action and the incomparable rule matters.
        const double absent = trial % 2 == 0 ? 0.2 : 0.75;
        std::vector<timeline> demonstrations;
        for (int d = 0; d < 12; ++d) {
            demonstrations.push_back(random_timeline(random, 5, absent));
        }
        std::vector<std::size_t> among(demonstrations.size());
        std::iota(among.begin(), among.end(), std::size_t{0});
        for (std::size_t i = among.size(); i > 1; --i) {
            std::swap(among[i - 1], among[random() % i]);
        }
        among.resize(1 + random() % among.size());
        CHECK(tempo::most_characteristic(demonstrations, among) ==
              brute_force_medoid(demonstrations, among));
    }
    // Ties go to the lowest index, whatever the order of `among`.
    const timeline same_timeline{interval{0.0, 1.0}, interval{2.0, 4.0}};
    const std::vector<timeline> twins{same_timeline, same_timeline, same_timeline};
    const std::vector<std::size_t> backwards{2, 1};
    CHECK(tempo::most_characteristic(twins, backwards) == 1);
    // A demonstration sharing nothing with the others does not win by having total 0.
    const std::vector<timeline> with_loner{
        timeline{interval{0.0, 1.0}, std::nullopt}, timeline{std::nullopt, interval{0.0, 1.0}},
        timeline{interval{0.0, 2.0}, std::nullopt}, timeline{interval{0.0, 4.0}, std::nullopt}};
    const std::vector<std::size_t> everyone{0, 1, 2, 3};
    CHECK(tempo::most_characteristic(with_loner, everyone) == 2);
    // A demonstration leaving an action out is not the baseline while a complete one exists,
    // although, with fewer endpoints to be far on, its total is smaller.
    const std::vector<timeline> one_partial{timeline{interval{0.0, 1.0}, std::nullopt},
                                            timeline{interval{0.0, 1.0}, interval{5.0, 6.0}},
                                            timeline{interval{0.0, 1.5}, interval{7.0, 8.0}},
                                            timeline{interval{0.0, 1.0}, interval{9.0, 10.0}}};
    const std::vector<std::size_t> all_four{0, 1, 2, 3};
    CHECK(tempo::most_characteristic(one_partial, all_four) == 2);
}

TEST_CASE("evaluation: learning-curve rows agree with recomputed distances and medoids") {
    const std::vector<timeline> demonstrations = noisy_demonstrations(21, 9, 5, 0.4, 0.15);
    std::mutex guard;
    std::vector<std::vector<std::size_t>> calls;
    const mean_planner planner{&demonstrations};
    const auto recording = [&](std::span<const std::size_t> training) {
        {
            const std::lock_guard<std::mutex> lock(guard);
            calls.emplace_back(training.begin(), training.end());
        }
        return planner(training);
    };
    tempo::learning_curve_options options;
    options.repetitions = 6;
    options.seed = 5;
    options.threads = 1;
    options.min_demonstrations = 2;
    const tempo::learning_curve_result result =
        tempo::learning_curve(demonstrations, recording, options);
    const std::size_t sizes = demonstrations.size() - 1;
    REQUIRE(result.rows.size() == options.repetitions * sizes);
    REQUIRE(calls.size() == result.rows.size());
    REQUIRE(result.orders.size() == options.repetitions);
    for (std::size_t r = 0; r < options.repetitions; ++r) {
        std::vector<std::size_t> sorted = result.orders[r];
        std::sort(sorted.begin(), sorted.end());
        std::vector<std::size_t> identity(demonstrations.size());
        std::iota(identity.begin(), identity.end(), std::size_t{0});
        CHECK(sorted == identity);
    }
    CHECK(result.orders[0] != result.orders[1]);
    for (std::size_t i = 0; i < result.rows.size(); ++i) {
        const tempo::learning_curve_row& row = result.rows[i];
        CHECK(row.repetition == i / sizes);
        CHECK(row.k == 2 + i % sizes);
        const std::vector<std::size_t> training(result.orders[row.repetition].begin(),
                                                result.orders[row.repetition].begin() +
                                                    std::ptrdiff_t(row.k));
        CHECK(calls[i] == training);
        const tempo::mean_distance_result to_plan =
            tempo::mean_distance(planner(training), demonstrations);
        CHECK(same(row.plan_mean_distance, to_plan.mean));
        CHECK(same(row.plan_mean_rms, to_plan.mean_rms));
        CHECK(row.plan_incomparable == to_plan.incomparable);
        CHECK(row.baseline_index == brute_force_medoid(demonstrations, training));
        CHECK(row.baseline_index == tempo::most_characteristic(demonstrations, training));
        const tempo::mean_distance_result to_baseline =
            tempo::mean_distance(demonstrations[row.baseline_index], demonstrations);
        CHECK(same(row.baseline_mean_distance, to_baseline.mean));
        CHECK(row.baseline_incomparable == to_baseline.incomparable);
    }
    REQUIRE(result.points.size() == sizes);
    std::size_t better = 0;
    std::size_t better_from_3 = 0;
    for (std::size_t s = 0; s < sizes; ++s) {
        const tempo::learning_curve_point& point = result.points[s];
        CHECK(point.k == 2 + s);
        std::vector<double> plan_values;
        std::vector<double> baseline_values;
        for (std::size_t r = 0; r < options.repetitions; ++r) {
            plan_values.push_back(result.rows[r * sizes + s].plan_mean_distance);
            baseline_values.push_back(result.rows[r * sizes + s].baseline_mean_distance);
        }
        for (const auto& [summary, values] :
             {std::pair{point.plan, plan_values}, std::pair{point.baseline, baseline_values}}) {
            CHECK(summary.count == options.repetitions);
            CHECK(summary.undefined == 0);
            CHECK(summary.mean ==
                  doctest::Approx(std::accumulate(values.begin(), values.end(), 0.0) /
                                  double(values.size())));
            CHECK(summary.min == *std::min_element(values.begin(), values.end()));
            CHECK(summary.max == *std::max_element(values.begin(), values.end()));
            CHECK(summary.lower_quartile == doctest::Approx(quartile_oracle(values, 0.25)));
            CHECK(summary.median == doctest::Approx(quartile_oracle(values, 0.5)));
            CHECK(summary.upper_quartile == doctest::Approx(quartile_oracle(values, 0.75)));
        }
        if (point.plan.mean < point.baseline.mean) {
            ++better;
            better_from_3 += point.k >= 3 ? 1 : 0;
        }
    }
    CHECK(result.summary.points == sizes);
    CHECK(result.summary.plan_better == better);
    CHECK(result.summary.points_from_3 == sizes - 1);
    CHECK(result.summary.plan_better_from_3 == better_from_3);
    CHECK(result.summary.plan_better_share_from_3 ==
          doctest::Approx(double(better_from_3) / double(sizes - 1)));
}

TEST_CASE("evaluation: held out, every point is measured on the demonstrations not learned from") {
    const std::vector<timeline> demonstrations = noisy_demonstrations(12, 7, 4, 0.4, 0.2);
    const mean_planner planner{&demonstrations};
    tempo::learning_curve_options options;
    options.repetitions = 4;
    options.seed = 9;
    options.held_out = true;
    const tempo::learning_curve_result result =
        tempo::learning_curve(demonstrations, planner, options);
    // k = 1 .. N - 1: at N nothing would be left to measure on.
    const std::size_t sizes = demonstrations.size() - 1;
    REQUIRE(result.rows.size() == options.repetitions * sizes);
    for (const tempo::learning_curve_row& row : result.rows) {
        CAPTURE(row.repetition);
        CAPTURE(row.k);
        const std::vector<std::size_t>& order = result.orders[row.repetition];
        const std::vector<std::size_t> training(order.begin(),
                                                order.begin() + std::ptrdiff_t(row.k));
        const std::vector<std::size_t> held(order.begin() + std::ptrdiff_t(row.k), order.end());
        const tempo::mean_distance_result to_plan =
            tempo::mean_distance(planner(training), demonstrations, held);
        CHECK(same(row.plan_mean_distance, to_plan.mean));
        CHECK(same(row.plan_mean_rms, to_plan.mean_rms));
        CHECK(row.plan_incomparable == to_plan.incomparable);
        CHECK(row.baseline_index == tempo::most_characteristic(demonstrations, training));
        const tempo::mean_distance_result to_baseline =
            tempo::mean_distance(demonstrations[row.baseline_index], demonstrations, held);
        CHECK(same(row.baseline_mean_rms, to_baseline.mean_rms));
        CHECK(same(row.baseline_mean_distance, to_baseline.mean));
        CHECK(row.baseline_incomparable == to_baseline.incomparable);
    }
    options.max_demonstrations = demonstrations.size();
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::learning_curve(demonstrations, planner, options);
          }) == "learning_curve: max_demonstrations = " + std::to_string(demonstrations.size()) +
                    " is beyond the " + std::to_string(demonstrations.size()) +
                    " demonstrations less the one held out");
}

TEST_CASE("evaluation: the mean planner beats the medoid on noisy data, a bad plan loses") {
    const std::vector<timeline> demonstrations = noisy_demonstrations(22, 24, 8, 0.5, 0.0);
    tempo::learning_curve_options options;
    options.repetitions = 12;
    options.seed = 3;
    options.threads = 2;
    const tempo::learning_curve_result good =
        tempo::learning_curve(demonstrations, mean_planner{&demonstrations}, options);
    for (const tempo::learning_curve_point& point : good.points) {
        if (point.k >= 8) {
            CHECK(point.plan.mean < point.baseline.mean);
        }
    }
    CHECK(good.summary.plan_better_share_from_3 > 0.75);
    CHECK(good.summary.mean_ratio < 1.0);
    CHECK(good.summary.ratio_points == demonstrations.size());

    const timeline bad = reversed_plan(8);
    const tempo::learning_curve_result worse = tempo::learning_curve(
        demonstrations, [&](std::span<const std::size_t>) { return bad; }, options);
    CHECK(worse.summary.plan_better == 0);
    CHECK(worse.summary.plan_better_share == 0.0);
    CHECK(worse.summary.mean_ratio > 2.0);
    // The baseline does not depend on the planner.
    for (std::size_t i = 0; i < good.rows.size(); ++i) {
        CHECK(worse.rows[i].baseline_index == good.rows[i].baseline_index);
    }
}

TEST_CASE("evaluation: the learning curve depends on the seed, not on the thread count") {
    const std::vector<timeline> demonstrations = noisy_demonstrations(23, 10, 6, 0.3, 0.2);
    const mean_planner planner{&demonstrations};
    tempo::learning_curve_options options;
    options.repetitions = 7;
    options.seed = 99;
    options.threads = 1;
    const tempo::learning_curve_result one =
        tempo::learning_curve(demonstrations, planner, options);
    options.threads = 4;
    const tempo::learning_curve_result four =
        tempo::learning_curve(demonstrations, planner, options);
    options.threads = 0;
    const tempo::learning_curve_result hardware =
        tempo::learning_curve(demonstrations, planner, options);
    CHECK(same_rows(one, four));
    CHECK(same_rows(one, hardware));
    CHECK(to_csv(one) == to_csv(four));
    CHECK(to_aggregate_csv(one) == to_aggregate_csv(four));
    options.seed = 100;
    const tempo::learning_curve_result reseeded =
        tempo::learning_curve(demonstrations, planner, options);
    CHECK_FALSE(same_rows(one, reseeded));
    CHECK(same_rows(reseeded, tempo::learning_curve(demonstrations, planner, options)));
}

TEST_CASE("evaluation: the planner's exceptions reach the caller, the same for any thread count") {
    const std::vector<timeline> demonstrations = noisy_demonstrations(24, 8, 4, 0.3, 0.0);
    const auto failing = [&](std::span<const std::size_t> training) -> timeline {
        if (training.size() == 3 && training.front() < 4) {
            throw std::runtime_error("planner failed on " + std::to_string(training[0]) + "," +
                                     std::to_string(training[1]) + "," +
                                     std::to_string(training[2]));
        }
        return mean_planner{&demonstrations}(training);
    };
    tempo::learning_curve_options options;
    options.repetitions = 20;
    std::vector<std::string> messages;
    for (const std::size_t threads : {std::size_t{1}, std::size_t{2}, std::size_t{4}}) {
        options.threads = threads;
        try {
            (void)tempo::learning_curve(demonstrations, failing, options);
            messages.emplace_back("no exception");
        } catch (const std::runtime_error& failure) {
            messages.emplace_back(failure.what());
        }
    }
    CHECK(contains(messages[0], "planner failed on"));
    CHECK(messages[1] == messages[0]);
    CHECK(messages[2] == messages[0]);
}

TEST_CASE("evaluation: a learning curve with a step holds the full curve's rows at those k") {
    const std::vector<timeline> demonstrations = noisy_demonstrations(17, 11, 4, 0.3, 0.1);
    const mean_planner planner{&demonstrations};
    tempo::learning_curve_options options;
    options.repetitions = 4;
    options.seed = 3;
    options.min_demonstrations = 2;
    const tempo::learning_curve_result full =
        tempo::learning_curve(demonstrations, planner, options);
    const std::size_t full_sizes = demonstrations.size() - 1;
    REQUIRE(full.rows.size() == options.repetitions * full_sizes);
    for (const std::size_t step :
         {std::size_t{2}, std::size_t{3}, std::size_t{10}, std::size_t{20}}) {
        CAPTURE(step);
        options.demonstrations_step = step;
        const tempo::learning_curve_result coarse =
            tempo::learning_curve(demonstrations, planner, options);
        // k = 2, 2 + step, ... up to 11, inclusive.
        const std::size_t sizes = (demonstrations.size() - 2) / step + 1;
        REQUIRE(coarse.points.size() == sizes);
        REQUIRE(coarse.rows.size() == options.repetitions * sizes);
        CHECK(coarse.orders == full.orders);
        for (std::size_t r = 0; r < options.repetitions; ++r) {
            for (std::size_t s = 0; s < sizes; ++s) {
                const tempo::learning_curve_row& row = coarse.rows[r * sizes + s];
                const tempo::learning_curve_row& same_k = full.rows[r * full_sizes + s * step];
                CHECK(row.k == 2 + s * step);
                CHECK(row.k == same_k.k);
                CHECK(row.repetition == same_k.repetition);
                CHECK(same(row.plan_mean_distance, same_k.plan_mean_distance));
                CHECK(same(row.baseline_mean_distance, same_k.baseline_mean_distance));
                CHECK(row.baseline_index == same_k.baseline_index);
            }
        }
        for (std::size_t s = 0; s < sizes; ++s) {
            CHECK(coarse.points[s].k == full.points[s * step].k);
            CHECK(same(coarse.points[s].plan.mean, full.points[s * step].plan.mean));
            CHECK(same(coarse.points[s].baseline.median, full.points[s * step].baseline.median));
        }
    }
    options.demonstrations_step = 0;
    CHECK(contains(
        input_error_message([&] { (void)tempo::learning_curve(demonstrations, planner, options); }),
        "learning_curve: demonstrations_step = 0"));
}

TEST_CASE("evaluation: learning-curve CSVs read back exactly") {
    const std::vector<timeline> demonstrations = noisy_demonstrations(25, 6, 4, 0.3, 0.0);
    // At k = 2 the plan holds no action at all: its distance is undefined and must show as such.
    const auto planner = [&](std::span<const std::size_t> training) {
        return training.size() == 2 ? timeline(4) : mean_planner{&demonstrations}(training);
    };
    tempo::learning_curve_options options;
    options.repetitions = 3;
    options.seed = 8;
    options.max_demonstrations = 5;
    const tempo::learning_curve_result result =
        tempo::learning_curve(demonstrations, planner, options);
    REQUIRE(result.rows.size() == 15);
    const std::vector<std::vector<std::string>> table = parse_csv(to_csv(result));
    REQUIRE(table.size() == result.rows.size() + 1);
    CHECK(table[0] == std::vector<std::string>{"repetition", "k", "plan_mean_distance",
                                               "baseline_mean_distance", "baseline_index",
                                               "plan_incomparable", "baseline_incomparable",
                                               "plan_mean_rms", "baseline_mean_rms"});
    std::size_t undefined = 0;
    for (std::size_t i = 0; i < result.rows.size(); ++i) {
        const std::vector<std::string>& fields = table[i + 1];
        REQUIRE(fields.size() == 9);
        CHECK(same(parse_double(fields[7]), result.rows[i].plan_mean_rms));
        CHECK(same(parse_double(fields[8]), result.rows[i].baseline_mean_rms));
        const tempo::learning_curve_row& row = result.rows[i];
        CHECK(parse_size(fields[0]) == row.repetition);
        CHECK(parse_size(fields[1]) == row.k);
        CHECK(same(parse_double(fields[2]), row.plan_mean_distance));
        CHECK(same(parse_double(fields[3]), row.baseline_mean_distance));
        CHECK(parse_size(fields[4]) == row.baseline_index);
        CHECK(parse_size(fields[5]) == row.plan_incomparable);
        CHECK(parse_size(fields[6]) == row.baseline_incomparable);
        if (row.k == 2) {
            CHECK(std::isnan(row.plan_mean_distance));
            CHECK(row.plan_incomparable == demonstrations.size());
            ++undefined;
        }
    }
    CHECK(undefined == options.repetitions);

    const std::vector<std::vector<std::string>> aggregates = parse_csv(to_aggregate_csv(result));
    REQUIRE(aggregates.size() == result.points.size() + 1);
    REQUIRE(aggregates[0].size() == 17);
    CHECK(aggregates[0][1] == "plan_mean");
    CHECK(aggregates[0][16] == "baseline_undefined");
    for (std::size_t p = 0; p < result.points.size(); ++p) {
        const std::vector<std::string>& fields = aggregates[p + 1];
        REQUIRE(fields.size() == 17);
        const tempo::learning_curve_point& point = result.points[p];
        CHECK(parse_size(fields[0]) == point.k);
        CHECK(same(parse_double(fields[1]), point.plan.mean));
        CHECK(same(parse_double(fields[4]), point.plan.median));
        CHECK(same(parse_double(fields[6]), point.plan.max));
        CHECK(parse_size(fields[7]) == point.plan.count);
        CHECK(parse_size(fields[8]) == point.plan.undefined);
        CHECK(same(parse_double(fields[9]), point.baseline.mean));
        CHECK(same(parse_double(fields[11]), point.baseline.lower_quartile));
    }
    // The undefined plans are left out of k = 2's summary and counted.
    CHECK(result.points[1].k == 2);
    CHECK(result.points[1].plan.count == 0);
    CHECK(result.points[1].plan.undefined == options.repetitions);
    CHECK(std::isnan(result.points[1].plan.mean));
    CHECK(result.summary.ratio_points == result.points.size() - 1);
}

TEST_CASE("evaluation: leave-one-group-out on a toy set computed by hand") {
    // One action per demonstration, of lengths 1, 3 (group a), 2, 6 (group b): the distance of
    // two such timelines is |Δ length| / √2. The planner plans the mean length.
    const std::vector<double> lengths{1.0, 3.0, 2.0, 6.0};
    std::vector<timeline> demonstrations;
    for (const double length : lengths) {
        demonstrations.push_back(timeline{interval{10.0, 10.0 + length}});
    }
    const std::vector<std::string> groups{"a", "a", "b", "b"};
    const auto mean_length = [&](std::span<const std::size_t> training) {
        double total = 0.0;
        for (const std::size_t d : training) {
            total += lengths[d];
        }
        return timeline{interval{0.0, total / double(training.size())}};
    };
    const tempo::group_out_result result =
        tempo::leave_one_group_out(demonstrations, groups, mean_length);
    REQUIRE(result.rows.size() == 2);
    const double root2 = std::sqrt(2.0);
    // Without a: plan length 4 → (3 + 1)/2/√2 = √2; medoid of {2, 6} is index 2 (tie) →
    // (1 + 1)/2/√2 = 1/√2.
    CHECK(result.rows[0].group == "a");
    CHECK(result.rows[0].training == 2);
    CHECK(result.rows[0].tested == 2);
    CHECK(result.rows[0].plan_mean_distance == doctest::Approx(root2));
    CHECK(result.rows[0].baseline_index == 2);
    CHECK(result.rows[0].baseline_mean_distance == doctest::Approx(1.0 / root2));
    // Without b: plan length 2 → (0 + 4)/2/√2 = √2; medoid of {1, 3} is index 0 →
    // (1 + 5)/2/√2 = 3/√2.
    CHECK(result.rows[1].group == "b");
    CHECK(result.rows[1].plan_mean_distance == doctest::Approx(root2));
    CHECK(result.rows[1].baseline_index == 0);
    CHECK(result.rows[1].baseline_mean_distance == doctest::Approx(3.0 / root2));
    CHECK(result.summary.groups == 2);
    CHECK(result.summary.plan_closer == 1);
    CHECK(result.summary.plan_closer_share == 0.5);
    CHECK(result.summary.ratio_groups == 2);
    CHECK(result.summary.mean_ratio == doctest::Approx((2.0 + 2.0 / 3.0) / 2.0));
    // One action: the RMS is the distance over 2 endpoints, and orders the same.
    CHECK(result.rows[0].plan_mean_rms == doctest::Approx(root2 / root2));
    CHECK(result.rows[1].baseline_mean_rms == doctest::Approx(3.0 / root2 / root2));
    CHECK(result.summary.plan_closer_rms == 1);

    // Groups are kept in first-appearance order and named as given, quoted in CSV when needed.
    const std::vector<std::string> odd_names{"x, y", "b", "x, y", "b"};
    const std::string csv =
        tempo::to_csv(tempo::leave_one_group_out(demonstrations, odd_names, mean_length));
    CHECK(csv.starts_with("group,training,tested,plan_mean_distance,"));
    CHECK(contains(csv, "\n\"x, y\",2,2,"));
    CHECK(contains(csv, "\nb,2,2,"));
    CHECK(contains(csv, ",baseline_mean_rms,mirrored,other_mode\n"));
    // Nothing read against a learned mode here: no row mirrored or left out.
    CHECK(contains(csv, ",0,0\n"));
    CHECK(result.summary.compared_groups == 2);
}

TEST_CASE("evaluation: subject_of finds the subject component of a name") {
    CHECK(tempo::subject_of("subject_3/task_5/take_0") == "subject_3");
    CHECK(tempo::subject_of("data/subject_12/task_1/take_9") == "subject_12");
    CHECK(tempo::subject_of("subject_4") == "subject_4");
    for (const std::string_view bad :
         {"task_5/take_0", "subject_/take_0", "subject_3x/task_1", "my_subject_3/take_0", ""}) {
        const std::string message = input_error_message([&] { (void)tempo::subject_of(bad); });
        CHECK(contains(message, "subject_of"));
        CHECK(contains(message, "\"" + std::string(bad) + "\""));
    }
}

TEST_CASE("evaluation: bad inputs raise input_error naming what is wrong") {
    const std::vector<timeline> demonstrations = noisy_demonstrations(26, 4, 3, 0.2, 0.0);
    const mean_planner planner{&demonstrations};
    const std::vector<timeline> none;

    const timeline short_one(2);
    CHECK(
        contains(input_error_message([&] { (void)tempo::distance(demonstrations[0], short_one); }),
                 "second timeline has 2 actions, expected 3"));
    timeline broken = demonstrations[0];
    broken[1] = interval{2.0, 1.0};
    const std::string broken_message =
        input_error_message([&] { (void)tempo::distance(broken, demonstrations[1]); });
    CHECK(contains(broken_message, "first timeline, action 1"));
    CHECK(contains(broken_message, "[2, 1]"));

    const std::vector<std::size_t> empty_among;
    CHECK(contains(
        input_error_message([&] { (void)tempo::most_characteristic(demonstrations, empty_among); }),
        "most_characteristic: `among` is empty"));
    const std::vector<std::size_t> beyond{0, 7};
    CHECK(contains(
        input_error_message([&] { (void)tempo::most_characteristic(demonstrations, beyond); }),
        "entry 1 names demonstration 7, out of range (4 demonstrations)"));
    const std::vector<std::size_t> twice{1, 2, 1};
    CHECK(contains(
        input_error_message([&] { (void)tempo::most_characteristic(demonstrations, twice); }),
        "entry 2 repeats demonstration 1"));
    std::vector<timeline> mixed = demonstrations;
    mixed[2] = timeline(5);
    const std::vector<std::size_t> all{0, 1, 2, 3};
    CHECK(contains(input_error_message([&] { (void)tempo::most_characteristic(mixed, all); }),
                   "demonstration 2 has 5 actions, expected 3"));
    CHECK(contains(input_error_message([&] { (void)tempo::mean_distance(short_one, none); }),
                   "mean_distance: `among` is empty"));

    tempo::learning_curve_options options;
    options.repetitions = 2;
    CHECK(
        contains(input_error_message([&] { (void)tempo::learning_curve(none, planner, options); }),
                 "learning_curve: no demonstrations"));
    CHECK(
        contains(input_error_message([&] { (void)tempo::learning_curve(mixed, planner, options); }),
                 "learning_curve: demonstration 2 has 5 actions, expected 3"));
    std::vector<timeline> with_broken = demonstrations;
    with_broken[3] = broken;
    CHECK(contains(
        input_error_message([&] { (void)tempo::learning_curve(with_broken, planner, options); }),
        "learning_curve: demonstration 3, action 1"));
    tempo::learning_curve_options too_many = options;
    too_many.min_demonstrations = 5;
    CHECK(contains(input_error_message(
                       [&] { (void)tempo::learning_curve(demonstrations, planner, too_many); }),
                   "min_demonstrations = 5 is beyond the 4 demonstrations"));
    too_many.min_demonstrations = 1;
    too_many.max_demonstrations = 9;
    CHECK(contains(input_error_message(
                       [&] { (void)tempo::learning_curve(demonstrations, planner, too_many); }),
                   "max_demonstrations = 9 is beyond the 4 demonstrations"));
    too_many.min_demonstrations = 3;
    too_many.max_demonstrations = 2;
    CHECK(contains(input_error_message(
                       [&] { (void)tempo::learning_curve(demonstrations, planner, too_many); }),
                   "min_demonstrations = 3 is beyond max_demonstrations = 2"));
    tempo::learning_curve_options no_training = options;
    no_training.min_demonstrations = 0;
    CHECK(contains(input_error_message(
                       [&] { (void)tempo::learning_curve(demonstrations, planner, no_training); }),
                   "min_demonstrations = 0"));
    tempo::learning_curve_options no_repetitions = options;
    no_repetitions.repetitions = 0;
    CHECK(contains(input_error_message([&] {
                       (void)tempo::learning_curve(demonstrations, planner, no_repetitions);
                   }),
                   "repetitions = 0"));
    const auto wrong_size = [&](std::span<const std::size_t> training) {
        return training.size() == 3 ? timeline(2) : planner(training);
    };
    options.threads = 2;
    const std::string wrong_message = input_error_message(
        [&] { (void)tempo::learning_curve(demonstrations, wrong_size, options); });
    CHECK(contains(wrong_message, "the plan of repetition 0, k = 3 has 2 actions, expected 3"));
    const auto backwards_plan = [&](std::span<const std::size_t>) {
        return timeline{interval{0.0, 1.0}, interval{5.0, 4.0}, std::nullopt};
    };
    CHECK(contains(input_error_message([&] {
                       (void)tempo::learning_curve(demonstrations, backwards_plan, options);
                   }),
                   "the plan of repetition 0, k = 1, action 1 = [5, 4]"));

    const std::vector<std::string> three_groups{"a", "b", "a"};
    CHECK(contains(input_error_message([&] {
                       (void)tempo::leave_one_group_out(demonstrations, three_groups, planner);
                   }),
                   "3 groups were given for 4 demonstrations"));
    const std::vector<std::string> one_group{"s", "s", "s", "s"};
    CHECK(contains(input_error_message([&] {
                       (void)tempo::leave_one_group_out(demonstrations, one_group, planner);
                   }),
                   "every demonstration is in group \"s\""));
    const std::vector<std::string> no_groups;
    CHECK(contains(
        input_error_message([&] { (void)tempo::leave_one_group_out(none, no_groups, planner); }),
        "leave_one_group_out: no demonstrations"));
    const std::vector<std::string> two_groups{"a", "b", "a", "b"};
    const auto wrong_group_plan = [&](std::span<const std::size_t>) { return timeline(1); };
    CHECK(contains(input_error_message([&] {
                       (void)tempo::leave_one_group_out(demonstrations, two_groups,
                                                        wrong_group_plan);
                   }),
                   "the plan without group \"a\" has 1 actions, expected 3"));
}

TEST_SUITE_END();

} // namespace tempo_tests::evaluation

namespace tempo_tests::realism {

TEST_SUITE_BEGIN("evaluation");

namespace {

/// Five demonstrations of two actions of the left hand: "reach" lasts 1, 2, 3, 4, 5 s and
/// starts at 0; "grasp" follows it after a second and lasts 0.5 s, but the fifth
/// demonstration does not perform it.
tempo::occurrence_table five_demonstrations() {
    tempo::occurrence_table table(5, 2);
    for (std::size_t d = 0; d < 5; ++d) {
        const double reach = double(d + 1);
        table.set(d, 0, {tempo::hand::left, 0, {0.0, reach}});
        if (d < 4) {
            table.set(d, 1, {tempo::hand::left, 1, {reach + 1.0, reach + 1.5}});
        }
    }
    return table;
}

tempo::plan two_step_plan(double reach, double grasp) {
    tempo::plan planned;
    planned.actions = {{0, "left: reach cup", {"reach", "cup"}, tempo::hand::left, 0, {0.0, reach}},
                       {1,
                        "left: grasp cup",
                        {"grasp", "cup"},
                        tempo::hand::left,
                        0,
                        {reach + 1.0, reach + 1.0 + grasp}}};
    return planned;
}

} // namespace

TEST_CASE("realism: quantiles interpolate between order statistics (Hyndman and Fan 7)") {
    // R's quantile(c(1, 2, 3, 4), c(0, 0.1, 0.5, 0.9, 1)) is 1.0, 1.3, 2.5, 3.7, 4.0.
    const std::vector<double> sorted{1.0, 2.0, 3.0, 4.0};
    CHECK(tempo::quantile_of_sorted(sorted, 0.0) == 1.0);
    CHECK(tempo::quantile_of_sorted(sorted, 0.1) == doctest::Approx(1.3));
    CHECK(tempo::quantile_of_sorted(sorted, 0.5) == doctest::Approx(2.5));
    CHECK(tempo::quantile_of_sorted(sorted, 0.9) == doctest::Approx(3.7));
    CHECK(tempo::quantile_of_sorted(sorted, 1.0) == 4.0);
    const std::vector<double> single{2.5};
    CHECK(tempo::quantile_of_sorted(single, 0.1) == 2.5);
    CHECK(tempo::testing::input_error_message([] {
              (void)tempo::quantile_of_sorted(std::vector<double>{}, 0.5);
          }) == "quantile_of_sorted: no values");
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::quantile_of_sorted(sorted, 1.5);
          }) == "quantile_of_sorted: probability 1.5 is not in [0, 1]");
}

TEST_CASE("realism: each planned duration and the plan's length against the demonstrated range") {
    const tempo::occurrence_table table = five_demonstrations();
    // reach: p10 1.4, median 3, p90 4.6 over 5; grasp: 0.5 over 4; lengths 2.5, 3.5, 4.5, 5.5
    // and 5 (the fifth only reaches): p10 2.9, p90 5.3.
    const tempo::realism_report typical = tempo::assess_realism(two_step_plan(3.0, 0.5), table);
    REQUIRE(typical.actions.size() == 2);
    CHECK(typical.actions[0].shown.low == doctest::Approx(1.4));
    CHECK(typical.actions[0].shown.median == doctest::Approx(3.0));
    CHECK(typical.actions[0].shown.high == doctest::Approx(4.6));
    CHECK(typical.actions[0].shown.demonstrations == 5);
    CHECK(typical.actions[1].shown.demonstrations == 4);
    CHECK(typical.inside() == 2);
    CHECK(typical.planned_length == doctest::Approx(4.5));
    CHECK(typical.shown_length.low == doctest::Approx(2.9));
    CHECK(typical.shown_length.high == doctest::Approx(5.3));
    CHECK(typical.length_inside);
    CHECK(typical.summary() ==
          "2 of 2 durations inside their demonstrated p10–p90; length 4.5 s, demonstrated "
          "p10–p90 2.9–5.3 s (inside)");

    // A reach squeezed to the minimum length, a grasp twice as long as anyone's.
    const tempo::realism_report squeezed = tempo::assess_realism(two_step_plan(0.1, 1.0), table);
    CHECK_FALSE(squeezed.actions[0].inside);
    CHECK_FALSE(squeezed.actions[1].inside);
    CHECK(squeezed.inside() == 0);
    CHECK_FALSE(squeezed.length_inside);
    // The whole range counts with low 0 and high 1.
    const tempo::realism_report whole =
        tempo::assess_realism(two_step_plan(1.0, 0.5), table, {0.0, 1.0});
    CHECK(whole.actions[0].inside);
    CHECK(whole.summary().find("2 of 2 durations inside their demonstrated p0–p100") == 0);
}

TEST_CASE("realism: options, a plan of other actions and an action nobody performs are named") {
    const tempo::occurrence_table table = five_demonstrations();
    const tempo::plan planned = two_step_plan(3.0, 0.5);
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::assess_realism(planned, table, {0.9, 0.1});
          }) == "realism_options: low = 0.9 and high = 0.1 must satisfy 0 <= low <= high <= 1");
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::assess_realism(planned, tempo::occurrence_table(5, 3));
          }) == "shown_timing_of: the plan has 2 actions, the demonstrations' occurrence table 3");
    tempo::occurrence_table unperformed(2, 2);
    unperformed.set(0, 0, {tempo::hand::left, 0, {0.0, 1.0}});
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::assess_realism(planned, unperformed);
          }) == "shown_timing_of: action 1 (left: grasp cup) is performed by no demonstration");
    tempo::shown_timing one_range = tempo::shown_timing_of(planned, table);
    one_range.durations.pop_back();
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::assess_realism(planned, one_range);
          }) == "assess_realism: the plan has 2 actions, its shown timing 1 duration ranges");
}

TEST_SUITE_END();

} // namespace tempo_tests::realism
