// Runtime tests of the symbolic planner and the QP plan parametrizer: symbolic timings against
// random integer scenarios and every enumerated assignment of small problems, layers against
// an independent longest-path count; parametrized plans against their assignment, the KKT
// conditions, plans they must reproduce, hand-derived optima, an exhaustive active-set
// enumeration and feasible perturbations; a second qp_solver model; failure reports; and
// every bad-input path.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "support/errors.hpp"
#include "support/text.hpp"
#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/eval/distance.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/plan/parametrizer.hpp"
#include "tempo/plan/symbolic_planner.hpp"
#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/kkt.hpp"
#include "tempo/qp/qp_concepts.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/scorers.hpp"
#include "tempo/synth/task_model.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/relation_of.hpp"
#include "tempo/timing/timing_space.hpp"

namespace tempo_tests::plan {

TEST_SUITE_BEGIN("plan");

namespace {

using tempo::hand;
using tempo::interval;
using tempo::interval_algebra;
using tempo::allen::relation;
using tempo::allen::relation_set;
using tempo::testing::contains;
using tempo::testing::input_error_message;
using network = tempo::constraint_network<interval_algebra>;

std::vector<hand> random_hands(std::size_t count, std::mt19937_64& random) {
    std::vector<hand> hands(count);
    for (hand& h : hands) {
        h = std::bernoulli_distribution(0.5)(random) ? hand::left : hand::right;
    }
    return hands;
}

/// Integer intervals: each hand's actions one after another (gaps of 0 make meets), the two
/// hands independent, so cross-hand pairs take every kind of relation.
std::vector<interval> random_scenario(const std::vector<hand>& hands, std::mt19937_64& random) {
    std::vector<interval> timeline(hands.size());
    std::uniform_int_distribution<int> gap(0, 2);
    std::uniform_int_distribution<int> length(1, 3);
    for (const hand h : tempo::both_hands) {
        int time = std::uniform_int_distribution<int>(0, 3)(random);
        for (std::size_t i = 0; i < hands.size(); ++i) {
            if (hands[i] == h) {
                const int begin = time + gap(random);
                time = begin + length(random);
                timeline[i] = {double(begin), double(time)};
            }
        }
    }
    return timeline;
}

/// The same endpoint order with real times: the k-th distinct time of `timeline` moved to
/// `first` plus random gaps in [smallest_gap, smallest_gap + 1.2].
std::vector<interval> stretched(const std::vector<interval>& timeline, double first,
                                double smallest_gap, std::mt19937_64& random) {
    std::vector<double> values;
    for (const interval& span : timeline) {
        values.push_back(span.start);
        values.push_back(span.end);
    }
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    std::vector<double> moved(values.size(), first);
    std::uniform_real_distribution<double> gap(smallest_gap, smallest_gap + 1.2);
    for (std::size_t k = 1; k < values.size(); ++k) {
        moved[k] = moved[k - 1] + gap(random);
    }
    const auto place = [&](double value) {
        return moved[static_cast<std::size_t>(
            std::lower_bound(values.begin(), values.end(), value) - values.begin())];
    };
    std::vector<interval> result;
    for (const interval& span : timeline) {
        result.push_back({place(span.start), place(span.end)});
    }
    return result;
}

/// How endpoint p (2 i start, 2 i + 1 end of action i) compares with endpoint q, read off
/// the network's sign patterns.
tempo::allen::sign compare(const network& relations, std::size_t p, std::size_t q) {
    if (p / 2 == q / 2) {
        return tempo::allen::sign_of_difference(p % 2, q % 2);
    }
    return tempo::allen::pattern_of(relations(p / 2, q / 2).front())[2 * (p % 2) + (q % 2)];
}

void check_realises(const network& relations, const std::vector<interval>& times,
                    double tolerance) {
    REQUIRE(times.size() == relations.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        for (std::size_t j = 0; j < times.size(); ++j) {
            if (i != j) {
                CAPTURE(i);
                CAPTURE(j);
                CHECK(tempo::allen::relation_of(times[i], times[j], tolerance) ==
                      relations(i, j).front());
            }
        }
    }
}

/// Every checked property of order_endpoint_classes, against the network directly.
void check_classes(const network& relations, const tempo::endpoint_classes& classes) {
    const std::size_t endpoints = 2 * relations.size();
    const auto class_of = [&](std::size_t p) {
        return p % 2 == 0 ? classes.start_class[p / 2] : classes.end_class[p / 2];
    };
    // Longest chain of strict orderings ending at each endpoint, by repeated relaxation
    // (endpoints many rounds suffice for a DAG on that many nodes).
    std::vector<std::size_t> longest(endpoints, 0);
    for (std::size_t round = 0; round < endpoints; ++round) {
        for (std::size_t p = 0; p < endpoints; ++p) {
            for (std::size_t q = 0; q < endpoints; ++q) {
                if (compare(relations, q, p) == tempo::allen::sign::less) {
                    longest[p] = std::max(longest[p], longest[q] + 1);
                }
            }
        }
    }
    std::size_t deepest = 0;
    for (std::size_t p = 0; p < endpoints; ++p) {
        CHECK(classes.layer[class_of(p)] == longest[p]);
        deepest = std::max(deepest, longest[p]);
        for (std::size_t q = 0; q < endpoints; ++q) {
            CHECK((compare(relations, p, q) == tempo::allen::sign::equal) ==
                  (class_of(p) == class_of(q)));
        }
    }
    const std::size_t count = classes.count;
    REQUIRE(classes.layer.size() == count);
    if (count > 0) {
        CHECK(*std::max_element(classes.layer.begin(), classes.layer.end()) == deepest);
        CHECK(classes.layer.front() == 0);
    }
    CHECK(std::is_sorted(classes.layer.begin(), classes.layer.end()));

    // The closure of the reduced orders is exactly the strict order, and no edge is implied
    // by the others.
    const auto closure = [&](std::size_t skipped) {
        std::vector<unsigned char> reach(count * count, 0);
        for (std::size_t edge = 0; edge < classes.strict_order.size(); ++edge) {
            if (edge != skipped) {
                reach[classes.strict_order[edge].first * count +
                      classes.strict_order[edge].second] = 1;
            }
        }
        for (std::size_t k = 0; k < count; ++k) {
            for (std::size_t i = 0; i < count; ++i) {
                for (std::size_t j = 0; j < count; ++j) {
                    if (reach[i * count + k] != 0 && reach[k * count + j] != 0) {
                        reach[i * count + j] = 1;
                    }
                }
            }
        }
        return reach;
    };
    const std::vector<unsigned char> reach = closure(classes.strict_order.size());
    for (std::size_t p = 0; p < endpoints; ++p) {
        for (std::size_t q = 0; q < endpoints; ++q) {
            CHECK((compare(relations, p, q) == tempo::allen::sign::less) ==
                  (reach[class_of(p) * count + class_of(q)] != 0));
        }
    }
    for (std::size_t edge = 0; edge < classes.strict_order.size(); ++edge) {
        const auto [from, to] = classes.strict_order[edge];
        CHECK(closure(edge)[from * count + to] == 0);
    }
}

struct collecting_visitor : tempo::null_search_visitor<interval_algebra> {
    std::vector<network> found;
    void solution(const tempo::assignment_view<interval_algebra>& view) {
        found.push_back(view.to_network());
    }
};

tempo::parametrization_targets targets_for(const std::vector<hand>& hands) {
    tempo::parametrization_targets targets;
    targets.hands = hands;
    return targets;
}

/// Exact timings of `plan` for every pair and every action.
tempo::parametrization_targets targets_from(const std::vector<interval>& plan,
                                            const std::vector<hand>& hands) {
    tempo::parametrization_targets targets = targets_for(hands);
    const tempo::pair_index pairs(plan.size());
    for (std::size_t pair = 0; pair < pairs.size(); ++pair) {
        const auto [i, j] = pairs.endpoints(pair);
        targets.pair_timings.emplace_back(tempo::to_timing3(plan[i], plan[j]));
    }
    for (const interval& span : plan) {
        targets.durations.emplace_back(span.length());
    }
    return targets;
}

/// Random targets: each pair's with probability 0.7 (jittered from a random plan so that
/// they are plausible), each duration with probability 0.7, random weights.
tempo::parametrization_targets random_targets(const std::vector<interval>& scenario,
                                              const std::vector<hand>& hands,
                                              std::mt19937_64& random) {
    const std::vector<interval> plan = stretched(scenario, 0.0, 0.05, random);
    tempo::parametrization_targets targets = targets_for(hands);
    std::normal_distribution<double> jitter(0.0, 0.4);
    std::uniform_real_distribution<double> weight(0.2, 3.0);
    std::bernoulli_distribution given(0.7);
    const tempo::pair_index pairs(plan.size());
    for (std::size_t pair = 0; pair < pairs.size(); ++pair) {
        const auto [i, j] = pairs.endpoints(pair);
        if (given(random)) {
            tempo::timing3 tau = tempo::to_timing3(plan[i], plan[j]);
            tau(0) = std::max(0.05, tau(0) + jitter(random));
            tau(1) = std::max(0.05, tau(1) + jitter(random));
            tau(2) += jitter(random);
            targets.pair_timings.emplace_back(tau);
        } else {
            targets.pair_timings.emplace_back();
        }
        targets.pair_weights.push_back(weight(random));
    }
    for (const interval& span : plan) {
        targets.durations.push_back(
            given(random) ? std::optional<double>(std::max(0.05, span.length() + jitter(random)))
                          : std::nullopt);
        targets.duration_weights.push_back(weight(random));
    }
    // Up to three whole demonstrations, each performing a random part of the actions.
    const std::size_t shown = std::uniform_int_distribution<std::size_t>(0, 3)(random);
    for (std::size_t d = 0; d < shown; ++d) {
        const std::vector<interval> other = stretched(scenario, 2.0, 0.05, random);
        tempo::demonstration_target demonstration;
        for (const interval& span : other) {
            demonstration.times.push_back(given(random) ? std::optional<interval>(span)
                                                        : std::nullopt);
        }
        demonstration.weight = weight(random);
        targets.demonstrations.push_back(std::move(demonstration));
    }
    return targets;
}

/// Class times of a plan, read through the QP's class mapping.
Eigen::VectorXd class_times(const tempo::parametrization_qp& qp,
                            const std::vector<interval>& plan) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(qp.classes.count));
    for (std::size_t a = 0; a < plan.size(); ++a) {
        x(static_cast<Eigen::Index>(qp.classes.start_class[a])) = plan[a].start;
        x(static_cast<Eigen::Index>(qp.classes.end_class[a])) = plan[a].end;
    }
    return x;
}

/// The parametrization objective evaluated term by term from the plan's intervals.
double objective_of(const std::vector<interval>& times,
                    const tempo::parametrization_targets& targets,
                    const tempo::parametrization_options& options,
                    const tempo::parametrization_qp& qp) {
    double total = 0.0;
    const tempo::pair_index pairs(times.size());
    for (std::size_t pair = 0; pair < targets.pair_timings.size(); ++pair) {
        if (const auto& target = targets.pair_timings[pair]) {
            const auto [i, j] = pairs.endpoints(pair);
            const double weight = options.timing_weight *
                                  (targets.pair_weights.empty() ? 1.0 : targets.pair_weights[pair]);
            total += weight * (tempo::to_timing3(times[i], times[j]) - *target).squaredNorm();
        }
    }
    for (std::size_t a = 0; a < targets.durations.size(); ++a) {
        if (const auto& duration = targets.durations[a]) {
            const double weight =
                options.duration_weight *
                (targets.duration_weights.empty() ? 1.0 : targets.duration_weights[a]);
            total += weight * std::pow(times[a].length() - *duration, 2);
        }
    }
    for (const tempo::demonstration_target& shown : targets.demonstrations) {
        const tempo::timeline_distance between =
            tempo::distance(tempo::timeline(times.begin(), times.end()), shown.times);
        if (between.common_actions > 0) {
            total +=
                options.demonstration_weight * shown.weight * between.distance * between.distance;
        }
    }
    if (qp.prior_used) {
        const Eigen::VectorXd x = class_times(qp, times);
        for (std::size_t c = 0; c < qp.classes.count; ++c) {
            const double anchor = qp.prior_scale * double(qp.classes.layer[c]);
            total += options.prior_weight * std::pow(x(Eigen::Index(c)) - anchor, 2);
        }
    }
    return total;
}

double max_shifted_difference(const std::vector<interval>& first,
                              const std::vector<interval>& second,
                              const std::vector<std::size_t>& actions) {
    double mean = 0.0;
    for (const std::size_t a : actions) {
        mean += (first[a].start - second[a].start) + (first[a].end - second[a].end);
    }
    mean /= 2.0 * double(actions.size());
    double worst = 0.0;
    for (const std::size_t a : actions) {
        worst = std::max({worst, std::abs(first[a].start - second[a].start - mean),
                          std::abs(first[a].end - second[a].end - mean)});
    }
    return worst;
}

/// A second qp_solver model: wraps the dual active-set solver and counts its calls.
struct counting_solver {
    tempo::dual_active_set_solver<double> inner;
    std::size_t calls = 0;
    tempo::qp_result<double> solve(const tempo::qp_problem<double>& problem) {
        ++calls;
        return inner.solve(problem);
    }
};
static_assert(tempo::qp_solver<counting_solver>);

/// A qp_solver that gives up at once, claiming the constraints contradict each other, with
/// the first inequality active.
struct refusing_solver {
    tempo::qp_result<double> solve(const tempo::qp_problem<double>& problem) {
        tempo::qp_result<double> result;
        result.status = tempo::qp_status::infeasible;
        result.x = Eigen::VectorXd::Zero(problem.variables());
        result.equality_multipliers = Eigen::VectorXd::Zero(problem.equality_rhs.rows());
        result.inequality_multipliers = Eigen::VectorXd::Zero(problem.inequality_rhs.rows());
        result.active_set = {0};
        return result;
    }
};
static_assert(tempo::qp_solver<refusing_solver>);

/// The optimum of a tiny strictly convex QP by trying every subset of the inequalities as the
/// active set (independent rows only), solving each KKT system and keeping the best point that
/// is feasible with nonnegative multipliers.
Eigen::VectorXd enumerate_optimum(const tempo::qp_problem<double>& qp) {
    const Eigen::Index n = qp.variables();
    const Eigen::Index equalities = qp.equality_rhs.rows();
    const Eigen::Index inequalities = qp.inequality_rhs.rows();
    REQUIRE(inequalities <= 12);
    Eigen::VectorXd best_x = Eigen::VectorXd::Zero(n);
    double best = std::numeric_limits<double>::infinity();
    for (unsigned mask = 0; mask < (1U << inequalities); ++mask) {
        std::vector<Eigen::Index> chosen;
        for (Eigen::Index row = 0; row < inequalities; ++row) {
            if (((mask >> row) & 1U) != 0) {
                chosen.push_back(row);
            }
        }
        const Eigen::Index k = equalities + static_cast<Eigen::Index>(chosen.size());
        if (k > n) {
            continue;
        }
        Eigen::MatrixXd rows(k, n);
        Eigen::VectorXd rhs(k);
        for (Eigen::Index row = 0; row < equalities; ++row) {
            rows.row(row) = qp.equality_matrix.row(row);
            rhs(row) = qp.equality_rhs(row);
        }
        for (std::size_t at = 0; at < chosen.size(); ++at) {
            rows.row(equalities + Eigen::Index(at)) = qp.inequality_matrix.row(chosen[at]);
            rhs(equalities + Eigen::Index(at)) = qp.inequality_rhs(chosen[at]);
        }
        if (k > 0 && Eigen::FullPivLU<Eigen::MatrixXd>(rows).rank() < k) {
            continue;
        }
        Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + k, n + k);
        kkt.topLeftCorner(n, n) = qp.hessian;
        kkt.topRightCorner(n, k) = rows.transpose();
        kkt.bottomLeftCorner(k, n) = rows;
        Eigen::VectorXd right(n + k);
        right << -qp.gradient, rhs;
        const Eigen::VectorXd solution = Eigen::FullPivLU<Eigen::MatrixXd>(kkt).solve(right);
        const Eigen::VectorXd x = solution.head(n);
        const Eigen::VectorXd slack = qp.inequality_matrix * x - qp.inequality_rhs;
        if ((slack.array() > 1e-9).any() ||
            (solution.tail(k).tail(Eigen::Index(chosen.size())).array() < -1e-9).any()) {
            continue;
        }
        const Eigen::VectorXd curvature = qp.hessian * x;
        const double value = 0.5 * x.dot(curvature) + qp.gradient.dot(x);
        if (value < best) {
            best = value;
            best_x = x;
        }
    }
    REQUIRE(std::isfinite(best));
    return best_x;
}

} // namespace

TEST_CASE("plan: symbolic timings realise random integer scenarios with minimal layers") {
    std::mt19937_64 random(2026);
    for (int round = 0; round < 300; ++round) {
        const std::size_t count = std::uniform_int_distribution<std::size_t>(1, 8)(random);
        const std::vector<interval> scenario = random_scenario(random_hands(count, random), random);
        const network relations = tempo::relations_of(scenario);
        CAPTURE(relations);
        const tempo::endpoint_classes classes = tempo::order_endpoint_classes(relations);
        check_classes(relations, classes);
        const std::vector<interval> timings = tempo::symbolic_timings(relations);
        check_realises(relations, timings, 0.0);
        for (const interval& span : timings) {
            CHECK(span.start == std::round(span.start));
            CHECK(span.end == std::round(span.end));
        }
        // A total order: the reduced orders are the chain of consecutive classes.
        REQUIRE(classes.strict_order.size() + 1 == classes.count);
        for (std::size_t c = 0; c + 1 < classes.count; ++c) {
            CHECK(classes.strict_order[c] == std::pair{c, c + 1});
        }
    }
}

TEST_CASE("plan: symbolic timings realise every consistent assignment of 3 and 4 actions") {
    for (const std::size_t count : {std::size_t{3}, std::size_t{4}}) {
        const tempo::degree_table<interval_algebra> table(count);
        const tempo::paper_scorer<interval_algebra> scorer(table);
        collecting_visitor visitor;
        const tempo::assignment_problem<interval_algebra> problem(count);
        REQUIRE(tempo::enumerate_assignments(problem, scorer, visitor).complete());
        CHECK(visitor.found.size() == (count == 3 ? 409U : 23917U));
        std::size_t failures = 0;
        for (const network& relations : visitor.found) {
            const std::vector<interval> timings = tempo::symbolic_timings(relations);
            for (std::size_t i = 0; i < count; ++i) {
                for (std::size_t j = 0; j < count; ++j) {
                    if (i != j && tempo::allen::relation_of(timings[i], timings[j]) !=
                                      relations(i, j).front()) {
                        ++failures;
                    }
                }
            }
        }
        CHECK(failures == 0);
        for (std::size_t at = 0; at < visitor.found.size(); at += 97) {
            check_classes(visitor.found[at], tempo::order_endpoint_classes(visitor.found[at]));
        }
    }
}

TEST_CASE("plan: the symbolic planner rejects non-atomic and contradictory networks naming pairs") {
    CHECK(
        input_error_message([] { static_cast<void>(tempo::order_endpoint_classes(network(3))); }) ==
        "order_endpoint_classes: pair (0, 1) holds 13 relations {<, m, o, fi, di, si, =, s, d, "
        "f, oi, mi, >}; a complete assignment has exactly one relation per pair");
    network partial(3);
    partial.set(0, 1, {relation::before});
    partial.set(0, 2, {relation::before});
    partial.set(1, 2, {relation::before, relation::meets});
    CHECK(input_error_message([&] { static_cast<void>(tempo::symbolic_timings(partial)); }) ==
          "symbolic_timings: pair (1, 2) holds 2 relations {<, m}; a complete assignment has "
          "exactly one relation per pair");
    partial.set(1, 2, relation_set{});
    CHECK(input_error_message([&] { static_cast<void>(tempo::symbolic_timings(partial)); }) ==
          "symbolic_timings: pair (1, 2) holds no relation; a complete assignment has exactly "
          "one relation per pair");

    network cycle(3);
    cycle.set(0, 1, {relation::before});
    cycle.set(1, 2, {relation::before});
    cycle.set(0, 2, {relation::after});
    const std::string cyclic =
        input_error_message([&] { static_cast<void>(tempo::order_endpoint_classes(cycle)); });
    CHECK(contains(cyclic, "order_endpoint_classes: the relations cannot all hold at once: "));
    CHECK(contains(cyclic, "action 0 < action 1"));
    CHECK(contains(cyclic, "action 1 < action 2"));
    CHECK(contains(cyclic, "action 0 > action 2"));
    CHECK(contains(cyclic, "(pairs "));
    for (const char* pair : {"(0, 1)", "(1, 2)", "(0, 2)"}) {
        CHECK(contains(cyclic.substr(cyclic.find("(pairs ")), pair));
    }

    // Through merged endpoints: 0 = 1 = 2 but 0 < 2 puts an endpoint class before itself.
    network merged(3);
    merged.set(0, 1, {relation::equals});
    merged.set(1, 2, {relation::equals});
    merged.set(0, 2, {relation::before});
    const std::string through_equalities =
        input_error_message([&] { static_cast<void>(tempo::order_endpoint_classes(merged)); });
    CHECK(contains(through_equalities, "the relations cannot all hold at once"));
    CHECK(contains(through_equalities, "action 0 < action 2"));
    CHECK((contains(through_equalities, "action 0 = action 1") ||
           contains(through_equalities, "action 1 = action 2")));

    // Equal endpoints ordered directly: 0 m 1 (end 0 = start 1) but 1 < 0.
    network direct(2);
    direct.set(0, 1, {relation::meets});
    CHECK(tempo::symbolic_timings(direct) == std::vector<interval>{{0, 1}, {1, 2}});
    network empty_network(0);
    CHECK(tempo::symbolic_timings(empty_network).empty());
    CHECK(tempo::order_endpoint_classes(empty_network).count == 0);

    // Every contradictory atomic triangle is rejected, every consistent one accepted.
    std::size_t accepted = 0;
    for (const relation first : tempo::allen::all_relations) {
        for (const relation second : tempo::allen::all_relations) {
            for (const relation third : tempo::allen::all_relations) {
                network triangle(3);
                triangle.set(0, 1, {first});
                triangle.set(1, 2, {second});
                triangle.set(0, 2, {third});
                const bool consistent = tempo::allen::compose(first, second).contains(third);
                const std::string message = input_error_message(
                    [&] { static_cast<void>(tempo::symbolic_timings(triangle)); });
                CHECK((message == "no input_error") == consistent);
                accepted += consistent ? 1 : 0;
            }
        }
    }
    CHECK(accepted == 409);
}

TEST_CASE("plan: parametrized random scenarios realise their assignment and satisfy KKT") {
    std::mt19937_64 random(77);
    const tempo::parametrization_options options;
    std::size_t with_prior = 0;
    for (int round = 0; round < 250; ++round) {
        const std::size_t count = std::uniform_int_distribution<std::size_t>(1, 9)(random);
        const std::vector<hand> hands = random_hands(count, random);
        const std::vector<interval> scenario = random_scenario(hands, random);
        const network relations = tempo::relations_of(scenario);
        const tempo::parametrization_targets targets = random_targets(scenario, hands, random);
        CAPTURE(relations);
        const tempo::parametrization_result result =
            tempo::parametrize(relations, targets, options);
        REQUIRE(result.ok());
        CHECK(result.diagnosis.empty());
        CHECK(result.kkt.max() < 1e-9);
        check_realises(relations, result.times, options.margin / 2);
        double first = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < count; ++i) {
            CHECK(result.times[i].length() >= options.min_length - 1e-9);
            first = std::min(first, result.times[i].start);
            for (std::size_t j = i + 1; j < count; ++j) {
                if (hands[i] == hands[j]) {
                    CHECK((result.times[i].end <= result.times[j].start ||
                           result.times[j].end <= result.times[i].start));
                }
            }
        }
        CHECK(std::abs(first) < 1e-12);
        const tempo::parametrization_qp qp =
            tempo::build_parametrization_qp(relations, targets, options);
        CHECK(qp.prior_used == result.prior_used);
        with_prior += result.prior_used ? 1 : 0;
        CHECK(result.objective ==
              doctest::Approx(objective_of(result.times, targets, options, qp)).epsilon(1e-9));
    }
    // Both kinds of problem occurred.
    CHECK(with_prior > 5);
    CHECK(with_prior < 230);
}

TEST_CASE("plan: targets taken from a feasible plan give that plan back up to the shift") {
    std::mt19937_64 random(5);
    const tempo::parametrization_options options;
    std::size_t with_prior = 0;
    for (int round = 0; round < 150; ++round) {
        const std::size_t count = std::uniform_int_distribution<std::size_t>(1, 10)(random);
        const std::vector<hand> hands = random_hands(count, random);
        const std::vector<interval> scenario = random_scenario(hands, random);
        const network relations = tempo::relations_of(scenario);
        const std::vector<interval> plan = stretched(scenario, 3.25, options.min_length, random);
        tempo::parametrization_targets targets = targets_from(plan, hands);
        std::vector<std::size_t> everyone(count);
        std::iota(everyone.begin(), everyone.end(), std::size_t{0});

        const tempo::parametrization_result exact = tempo::parametrize(relations, targets, options);
        REQUIRE(exact.ok());
        CHECK_FALSE(exact.prior_used);
        // The plan's earliest endpoint is at 3.25; the parametrized one's at 0.
        for (std::size_t a = 0; a < count; ++a) {
            CHECK(std::abs(exact.times[a].start - (plan[a].start - 3.25)) < 1e-9);
            CHECK(std::abs(exact.times[a].end - (plan[a].end - 3.25)) < 1e-9);
        }
        // Accurate to the rounding of 1/2 x'Gx + g'x + offset, which cancel here.
        CHECK(exact.objective < 1e-9);
        const tempo::parametrization_qp qp =
            tempo::build_parametrization_qp(relations, targets, options);
        CHECK(objective_of(exact.times, targets, options, qp) < 1e-15);
        if (count == 1) {
            continue;
        }

        // The pair timings alone fix the lengths too.
        targets.durations.clear();
        const tempo::parametrization_result pairs_only =
            tempo::parametrize(relations, targets, options);
        REQUIRE(pairs_only.ok());
        CHECK_FALSE(pairs_only.prior_used);
        CHECK(max_shifted_difference(pairs_only.times, plan, everyone) < 1e-9);

        if (count < 3) {
            continue;
        }
        // An action without any target needs the prior; it must barely move the others.
        const std::size_t loose = std::uniform_int_distribution<std::size_t>(0, count - 1)(random);
        tempo::parametrization_targets partial = targets_from(plan, hands);
        const tempo::pair_index pairs(count);
        for (std::size_t other = 0; other < count; ++other) {
            if (other != loose) {
                partial.pair_timings[pairs(loose, other)].reset();
            }
        }
        partial.durations[loose].reset();
        const tempo::parametrization_result loosened =
            tempo::parametrize(relations, partial, options);
        REQUIRE(loosened.ok());
        check_realises(relations, loosened.times, options.margin / 2);
        std::vector<std::size_t> pinned;
        for (std::size_t a = 0; a < count; ++a) {
            if (a != loose) {
                pinned.push_back(a);
            }
        }
        if (loosened.prior_used) {
            ++with_prior;
            CHECK(max_shifted_difference(loosened.times, plan, pinned) < 1e-5);
        } else {
            // Merged endpoints can pin the loose action through its neighbours.
            CHECK(max_shifted_difference(loosened.times, plan, everyone) < 1e-9);
        }
    }
    CHECK(with_prior > 50);
}

TEST_CASE("plan: demonstration targets alone give the weighted mean of aligned demonstrations") {
    // Feasible plans of one assignment form a convex set closed under shifts, so the weighted
    // mean of the demonstrations, each centred, is feasible, and it minimises
    // Σ w_D d(x, D)²: the QP must return it, starting at 0.
    std::mt19937_64 random(21);
    std::uniform_real_distribution<double> weight(0.2, 3.0);
    const tempo::parametrization_options options;
    for (int round = 0; round < 100; ++round) {
        const std::size_t count = std::uniform_int_distribution<std::size_t>(1, 9)(random);
        const std::vector<hand> hands = random_hands(count, random);
        const std::vector<interval> scenario = random_scenario(hands, random);
        const network relations = tempo::relations_of(scenario);
        tempo::parametrization_targets targets = targets_for(hands);
        std::vector<double> starts(count, 0.0);
        std::vector<double> ends(count, 0.0);
        double weights = 0.0;
        const std::size_t shown = std::uniform_int_distribution<std::size_t>(1, 4)(random);
        for (std::size_t d = 0; d < shown; ++d) {
            const std::vector<interval> plan =
                stretched(scenario, 10.0 * double(d), options.min_length, random);
            tempo::demonstration_target demonstration{{plan.begin(), plan.end()}, weight(random)};
            double centre = 0.0;
            for (const interval& span : plan) {
                centre += (span.start + span.end) / (2.0 * double(count));
            }
            for (std::size_t a = 0; a < count; ++a) {
                starts[a] += demonstration.weight * (plan[a].start - centre);
                ends[a] += demonstration.weight * (plan[a].end - centre);
            }
            weights += demonstration.weight;
            targets.demonstrations.push_back(std::move(demonstration));
        }
        std::vector<interval> expected;
        double first = std::numeric_limits<double>::infinity();
        for (std::size_t a = 0; a < count; ++a) {
            expected.push_back({starts[a] / weights, ends[a] / weights});
            first = std::min(first, expected.back().start);
        }
        const tempo::parametrization_result result =
            tempo::parametrize(relations, targets, options);
        REQUIRE(result.ok());
        CHECK_FALSE(result.prior_used);
        CHECK(result.kkt.max() < 1e-9);
        for (std::size_t a = 0; a < count; ++a) {
            CHECK(std::abs(result.times[a].start - (expected[a].start - first)) < 1e-8);
            CHECK(std::abs(result.times[a].end - (expected[a].end - first)) < 1e-8);
        }
    }
}

TEST_CASE("plan: parametrization optima match hand-derived closed forms") {
    const double root_half = std::numbers::sqrt2 / 2;
    const std::vector<hand> two_hands = {hand::left, hand::right};
    SUBCASE("a meets b with an offset it cannot have") {
        // x = (s_a, e_a = s_b, e_b) = (0, u, v): cost (u - 1)²/2 + (v - u - 1)²/2 + (v/2 - 2)²;
        // its gradient vanishes at u = 1.5, v = 3 with cost 0.5.
        network relations(2);
        relations.set(0, 1, {relation::meets});
        tempo::parametrization_targets targets = targets_for(two_hands);
        targets.pair_timings = {tempo::timing3(root_half, root_half, 2.0)};
        const tempo::parametrization_result result = tempo::parametrize(relations, targets);
        REQUIRE(result.ok());
        CHECK_FALSE(result.prior_used);
        CHECK(result.times[0].start == doctest::Approx(0.0).scale(1.0));
        CHECK(result.times[0].end == doctest::Approx(1.5));
        CHECK(result.times[1].start == doctest::Approx(1.5));
        CHECK(result.times[1].end == doctest::Approx(3.0));
        CHECK(result.objective == doctest::Approx(0.5));
    }
    SUBCASE("a before b with a target that overlaps them") {
        // With s_b = e_a + δ active and |a| = |b| = L by symmetry, the cost
        // (L - 1)² + (L + δ - 0.5)² is least at L = (1.5 - δ)/2 = 0.725 (δ = 0.05), cost
        // 2 · 0.275² = 0.15125.
        network relations(2);
        relations.set(0, 1, {relation::before});
        tempo::parametrization_targets targets = targets_for(two_hands);
        targets.pair_timings = {tempo::timing3(root_half, root_half, 0.5)};
        const tempo::parametrization_result result = tempo::parametrize(relations, targets);
        REQUIRE(result.ok());
        CHECK(result.times[0].end == doctest::Approx(0.725));
        CHECK(result.times[1].start == doctest::Approx(0.775));
        CHECK(result.times[1].end == doctest::Approx(1.5));
        CHECK(result.objective == doctest::Approx(0.15125));
        const tempo::parametrization_qp qp = tempo::build_parametrization_qp(relations, targets);
        const tempo::qp_result<double> solved =
            tempo::dual_active_set_solver<double>().solve(qp.problem);
        REQUIRE(solved.active_set.size() == 1);
        const auto& active =
            qp.inequality_rows[static_cast<std::size_t>(solved.active_set.front())];
        CHECK(active.what == tempo::parametrization_constraint::kind::order);
        CHECK(qp.classes.end_class[0] == active.first);
        CHECK(qp.classes.start_class[1] == active.second);
        CHECK(solved.inequality_multipliers(solved.active_set.front()) > 0.1);
    }
    SUBCASE("a single action shorter than the minimum length") {
        network relations(1);
        tempo::parametrization_targets targets = targets_for({hand::left});
        targets.durations = {0.04};
        const tempo::parametrization_result result = tempo::parametrize(relations, targets);
        REQUIRE(result.ok());
        CHECK(result.times == std::vector<interval>{{0.0, 0.1}});
        CHECK(result.objective == doctest::Approx(0.06 * 0.06));
        targets.durations = {2.5};
        CHECK(tempo::parametrize(relations, targets).times == std::vector<interval>{{0.0, 2.5}});
    }
    SUBCASE("no targets at all give the symbolic timings, scaled") {
        std::mt19937_64 random(9);
        for (int round = 0; round < 30; ++round) {
            const std::vector<hand> hands = random_hands(6, random);
            const network relations = tempo::relations_of(random_scenario(hands, random));
            const tempo::parametrization_targets targets = targets_for(hands);
            const tempo::parametrization_result result = tempo::parametrize(relations, targets);
            REQUIRE(result.ok());
            CHECK(result.prior_used);
            const tempo::parametrization_qp qp =
                tempo::build_parametrization_qp(relations, targets);
            const std::vector<interval> symbolic = tempo::symbolic_timings(relations);
            double span_sum = 0.0;
            double smallest = std::numeric_limits<double>::infinity();
            for (const interval& span : symbolic) {
                span_sum += span.length();
                smallest = std::min(smallest, span.length());
            }
            CHECK(qp.prior_scale ==
                  doctest::Approx(std::max({6.0 / span_sum, 0.05, 0.1 / smallest})));
            for (std::size_t a = 0; a < 6; ++a) {
                CHECK(result.times[a].start ==
                      doctest::Approx(qp.prior_scale * symbolic[a].start).scale(1.0));
                CHECK(result.times[a].end == doctest::Approx(qp.prior_scale * symbolic[a].end));
            }
        }
    }
    SUBCASE("no actions") {
        const tempo::parametrization_result result =
            tempo::parametrize(network(0), targets_for({}));
        CHECK(result.ok());
        CHECK(result.times.empty());
    }
}

TEST_CASE(
    "plan: the parametrizer agrees with exhaustive active-set enumeration and perturbations") {
    std::mt19937_64 random(31);
    const tempo::parametrization_options options;
    for (int round = 0; round < 120; ++round) {
        const std::size_t count = std::uniform_int_distribution<std::size_t>(1, 3)(random);
        const std::vector<hand> hands = random_hands(count, random);
        const std::vector<interval> scenario = random_scenario(hands, random);
        const network relations = tempo::relations_of(scenario);
        const tempo::parametrization_targets targets = random_targets(scenario, hands, random);
        const tempo::parametrization_qp qp =
            tempo::build_parametrization_qp(relations, targets, options);
        const tempo::parametrization_result result =
            tempo::parametrize(relations, targets, options);
        REQUIRE(result.ok());
        const Eigen::VectorXd expected = enumerate_optimum(qp.problem);
        CHECK((class_times(qp, result.times) - expected).lpNorm<Eigen::Infinity>() < 1e-8);
    }
    // Along the segment to any feasible plan the objective never falls below the optimum.
    for (int round = 0; round < 100; ++round) {
        const std::size_t count = std::uniform_int_distribution<std::size_t>(2, 9)(random);
        const std::vector<hand> hands = random_hands(count, random);
        const std::vector<interval> scenario = random_scenario(hands, random);
        const network relations = tempo::relations_of(scenario);
        const tempo::parametrization_targets targets = random_targets(scenario, hands, random);
        const tempo::parametrization_qp qp =
            tempo::build_parametrization_qp(relations, targets, options);
        const tempo::parametrization_result result =
            tempo::parametrize(relations, targets, options);
        REQUIRE(result.ok());
        const Eigen::VectorXd optimum = class_times(qp, result.times);
        const double best = qp.objective(optimum);
        CHECK(best == doctest::Approx(result.objective));
        for (int trial = 0; trial < 10; ++trial) {
            const Eigen::VectorXd other =
                class_times(qp, stretched(scenario, 0.0, options.min_length, random));
            for (const double step : {1e-4, 1e-2, 0.3, 1.0}) {
                const Eigen::VectorXd moved = optimum + step * (other - optimum);
                CHECK(qp.objective(moved) >= best - 1e-10 * (1.0 + best));
            }
        }
    }
}

TEST_CASE("plan: the parametrizer works with any qp_solver and reuses an lvalue solver") {
    std::mt19937_64 random(12);
    counting_solver counter;
    for (int round = 0; round < 20; ++round) {
        const std::vector<hand> hands = random_hands(5, random);
        const std::vector<interval> scenario = random_scenario(hands, random);
        const network relations = tempo::relations_of(scenario);
        const tempo::parametrization_targets targets = random_targets(scenario, hands, random);
        const tempo::parametrization_result counted =
            tempo::parametrize(relations, targets, {}, counter);
        const tempo::parametrization_result plain = tempo::parametrize(relations, targets);
        REQUIRE(counted.ok());
        CHECK(counted.times == plain.times);
        CHECK(counted.objective == plain.objective);
    }
    CHECK(counter.calls == 20);
    network relations(2);
    relations.set(0, 1, {relation::overlaps});
    CHECK(
        tempo::parametrize(relations, targets_for({hand::left, hand::right}), {}, counting_solver{})
            .ok());
}

TEST_CASE("plan: failed parametrizations are reported with the constraints involved") {
    network relations(2);
    relations.set(0, 1, {relation::before});
    tempo::parametrization_targets targets = targets_for({hand::left, hand::right});
    targets.labels = {"left: grasp cup", "right: pour"};
    targets.pair_timings = {tempo::timing3(0.7, 0.7, 0.2)};

    const tempo::parametrization_result refused =
        tempo::parametrize(relations, targets, {}, refusing_solver{});
    CHECK_FALSE(refused.ok());
    CHECK(refused.status == tempo::qp_status::infeasible);
    CHECK(contains(refused.diagnosis, "the QP solver stopped with status infeasible"));
    CHECK(contains(refused.diagnosis, "shift: start of action 0 (left: grasp cup) at time 0"));
    CHECK(contains(refused.diagnosis,
                   "order: start of action 0 (left: grasp cup) at least 0.05 s before end of "
                   "action 0 (left: grasp cup)"));
    CHECK(contains(refused.diagnosis, "violated by 0.05 s"));
    CHECK(contains(refused.diagnosis,
                   "length: action 1 (right: pour) at least 0.1 s long (violated by 0.1 s)"));
    CHECK(refused.kkt.primal > 0.0);

    tempo::dual_active_set_options<double> budget;
    budget.max_iterations = 1;
    const tempo::parametrization_result stopped =
        tempo::parametrize(relations, targets, {}, tempo::dual_active_set_solver<double>(budget));
    CHECK(stopped.status == tempo::qp_status::iteration_limit);
    CHECK_FALSE(stopped.ok());
    CHECK(contains(stopped.diagnosis, "status iteration_limit after 1 active-set changes"));
    CHECK(contains(stopped.diagnosis, "constraints violated there:\n  order: end of action 0"));

    // Without the prior a target-free action leaves the Hessian singular: nothing is solved.
    network three(3);
    three.set(0, 1, {relation::before});
    three.set(0, 2, {relation::before});
    three.set(1, 2, {relation::overlaps});
    tempo::parametrization_targets loose = targets_for({hand::left, hand::left, hand::right});
    loose.pair_timings = {tempo::timing3(0.7, 0.7, 2.0), std::nullopt, std::nullopt};
    tempo::parametrization_options no_prior;
    no_prior.prior_weight = 0.0;
    counting_solver counter;
    const tempo::parametrization_result singular =
        tempo::parametrize(three, loose, no_prior, counter);
    CHECK(singular.status == tempo::qp_status::not_convex);
    CHECK(singular.times.empty());
    CHECK(counter.calls == 0);
    CHECK(singular.diagnosis ==
          "the QP is not strictly convex: no target (of positive weight) involves action 2; pair "
          "targets link the actions only within the groups {0, 1}, {2}; give those targets, or a "
          "positive options.prior_weight");
    loose.durations = {std::nullopt, std::nullopt, 1.0};
    CHECK(tempo::parametrize(three, loose, no_prior).diagnosis ==
          "the QP is not strictly convex: pair targets link the actions only within the groups "
          "{0, 1}, {2}; give those targets, or a positive options.prior_weight");
    loose.pair_timings[2] = tempo::timing3(0.7, 0.7, 0.3);
    CHECK(tempo::parametrize(three, loose, no_prior).ok());
}

TEST_CASE("plan: bad parametrization input raises input_error naming the field") {
    network relations(2);
    relations.set(0, 1, {relation::overlaps});
    const tempo::parametrization_targets good = targets_for({hand::left, hand::right});
    const auto message = [&](const tempo::parametrization_targets& targets,
                             const tempo::parametrization_options& options = {}) {
        return input_error_message([&] {
            static_cast<void>(tempo::build_parametrization_qp(relations, targets, options));
        });
    };
    CHECK(message(good) == "no input_error");

    const auto with_option = [&](double tempo::parametrization_options::* field, double value) {
        tempo::parametrization_options options;
        options.*field = value;
        return message(good, options);
    };
    CHECK(with_option(&tempo::parametrization_options::margin, -0.1) ==
          "plan parametrization: options.margin = -0.1 must be finite and non-negative");
    CHECK(with_option(&tempo::parametrization_options::min_length, 0.0) ==
          "plan parametrization: options.min_length = 0 must be positive and finite");
    CHECK(with_option(&tempo::parametrization_options::timing_weight,
                      std::numeric_limits<double>::quiet_NaN()) ==
          "plan parametrization: options.timing_weight = nan must be finite and non-negative");
    CHECK(with_option(&tempo::parametrization_options::duration_weight,
                      std::numeric_limits<double>::infinity()) ==
          "plan parametrization: options.duration_weight = inf must be finite and non-negative");
    CHECK(with_option(&tempo::parametrization_options::prior_weight, -1e-6) ==
          "plan parametrization: options.prior_weight = -1e-06 must be finite and non-negative");

    tempo::parametrization_targets bad = good;
    bad.hands.pop_back();
    CHECK(message(bad) ==
          "plan parametrization: targets.hands has 1 entries, the network has 2 actions");
    bad = good;
    bad.labels = {"only one"};
    CHECK(message(bad) == "plan parametrization: targets.labels has 1 entries, the network has 2 "
                          "actions (or leave it empty)");
    bad = good;
    bad.pair_timings.resize(2);
    CHECK(message(bad) == "plan parametrization: targets.pair_timings has 2 entries, the "
                          "network's 2 actions have 1 pairs (or leave it empty)");
    bad = good;
    bad.pair_weights = {1.0, 1.0};
    CHECK(contains(message(bad), "targets.pair_weights has 2 entries"));
    bad = good;
    bad.durations = {1.0};
    CHECK(contains(message(bad), "targets.durations has 1 entries, the network has 2 actions"));
    bad = good;
    bad.duration_weights = {1.0, 1.0, 1.0};
    CHECK(contains(message(bad), "targets.duration_weights has 3 entries"));

    bad = good;
    bad.labels = {"left: hold", "right: cut"};
    bad.pair_weights = {-2.0};
    CHECK(message(bad) == "plan parametrization: targets.pair_weights[0] (action 0 (left: hold) "
                          "to action 1 (right: cut)) = -2 must be finite and non-negative");
    bad.pair_weights.clear();
    bad.pair_timings = {tempo::timing3(1.0, 0.0, 0.5)};
    CHECK(message(bad) ==
          "plan parametrization: targets.pair_timings[0] (action 0 (left: hold) to action 1 "
          "(right: cut)) = (1, 0, 0.5) is invalid: every entry must be finite and the lengths "
          "|a|/√2, |b|/√2 positive");
    bad.pair_timings = {tempo::timing3(1.0, 1.0, std::numeric_limits<double>::quiet_NaN())};
    CHECK(contains(message(bad), "targets.pair_timings[0] (action 0 (left: hold) to action 1 "
                                 "(right: cut)) = (1, 1, nan) is invalid"));
    bad.pair_timings.clear();
    bad.durations = {std::nullopt, -1.0};
    CHECK(message(bad) == "plan parametrization: targets.durations[1] (action 1 (right: cut)) = -1 "
                          "must be positive and finite");
    bad.durations = {std::numeric_limits<double>::infinity(), std::nullopt};
    CHECK(contains(message(bad), "targets.durations[0] (action 0 (left: hold)) = inf"));
    bad.durations.clear();
    bad.duration_weights = {1.0, std::numeric_limits<double>::quiet_NaN()};
    CHECK(message(bad) == "plan parametrization: targets.duration_weights[1] (action 1 (right: "
                          "cut)) = nan must be finite and non-negative");
    bad = good;
    bad.labels = {"left: hold", "right: cut"};
    bad.demonstrations = {{{interval{0.0, 1.0}}, 1.0}};
    CHECK(message(bad) ==
          "plan parametrization: targets.demonstrations[0].times has 1 entries, the "
          "network has 2 actions");
    bad.demonstrations = {{{interval{0.0, 1.0}, interval{2.0, 1.5}}, 1.0}};
    CHECK(message(bad) ==
          "plan parametrization: targets.demonstrations[0].times[1] (action 1 (right: "
          "cut)) = [2, 1.5] is invalid: its ends must be finite and its end after its start");
    bad.demonstrations = {{{interval{0.0, 1.0}, std::nullopt}, -0.5}};
    CHECK(message(bad) == "plan parametrization: targets.demonstrations[0].weight = -0.5 must be "
                          "finite and non-negative");
    CHECK(
        with_option(&tempo::parametrization_options::demonstration_weight, -1.0) ==
        "plan parametrization: options.demonstration_weight = -1 must be finite and non-negative");
    bad = good;
    bad.hands[1] = static_cast<hand>(7);
    CHECK(message(bad) ==
          "plan parametrization: targets.hands[1] (action 1) is not a hand (value 7)");

    // Two actions of one hand that overlap.
    bad = good;
    bad.hands = {hand::right, hand::right};
    bad.labels = {"right: hold", "right: cut"};
    CHECK(message(bad) == "plan parametrization: action 0 (right: hold) and action 1 (right: cut) "
                          "are both right-hand actions but 0 o 1 makes them overlap; one hand's "
                          "actions must be related by <, m, mi or >");
    relations.set(0, 1, {relation::met_by});
    CHECK(message(bad) == "no input_error");

    // Networks the planner cannot order.
    relations.set(0, 1, {relation::overlaps, relation::during});
    CHECK(message(good) == "plan parametrization: pair (0, 1) holds 2 relations {o, d}; a "
                           "complete assignment has exactly one relation per pair");
    network cycle(3);
    cycle.set(0, 1, {relation::meets});
    cycle.set(1, 2, {relation::meets});
    cycle.set(0, 2, {relation::after});
    CHECK(contains(input_error_message([&] {
                       static_cast<void>(tempo::parametrize(
                           cycle, targets_for({hand::left, hand::left, hand::left})));
                   }),
                   "plan parametrization: the relations cannot all hold at once: "));
}

TEST_SUITE_END();

} // namespace tempo_tests::plan
