// Tests of the assignment search against published counts (OEIS A055203 for intervals, the
// ordered Bell numbers for points), against the paper's literal algorithm on random
// problems, and of its front ends (best k, ranked), budgets and events.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <random>
#include <stop_token>
#include <string>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/point_algebra.hpp"
#include "tempo/search/assignment_list.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/ranked_assignments.hpp"
#include "tempo/search/reference_dpll.hpp"
#include "tempo/search/scorers.hpp"
#include "tempo/timing/relation_of.hpp"

#include "support/errors.hpp"
#include "support/repetitions.hpp"

// doctest names a type through a specialisation in namespace doctest, written at global scope.
TYPE_TO_STRING_AS("intervals", tempo::interval_algebra);
TYPE_TO_STRING_AS("points", tempo::point_algebra);

namespace tempo_tests::search {

TEST_SUITE_BEGIN("search");

namespace {

using tempo::interval_algebra;
using tempo::allen::relation;
using tempo::allen::relation_set;
using problem = tempo::assignment_problem<interval_algebra>;
using degrees = tempo::degree_table<interval_algebra>;

template <class Algebra = interval_algebra>
struct collecting_visitor : tempo::null_search_visitor<Algebra> {
    using state = tempo::search_state_view<Algebra>;
    std::vector<tempo::scored_assignment<Algebra>> found;
    std::size_t decisions = 0;
    std::size_t conflicts = 0;
    std::size_t backtracks = 0;
    std::size_t propagations = 0;
    void decide(std::size_t, typename Algebra::relation, const state&) { ++decisions; }
    void conflict(std::size_t, const state&) { ++conflicts; }
    void backtrack(std::size_t, const state&) { ++backtracks; }
    void propagate(std::size_t, typename Algebra::relation_set, const state&) { ++propagations; }
    void solution(const tempo::assignment_view<Algebra>& view) {
        found.push_back(view.to_result());
    }
};

template <class Algebra>
bool ranks_before(const tempo::scored_assignment<Algebra>& left,
                  const tempo::scored_assignment<Algebra>& right) {
    if (left.score != right.score) {
        return left.score > right.score;
    }
    const std::size_t n = left.network.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            if (left.relation(i, j) != right.relation(i, j)) {
                return left.relation(i, j) < right.relation(i, j);
            }
        }
    }
    return false;
}

/// A random problem: random degrees, each pair's domain a random subset (sometimes fixed to
/// one relation, sometimes the universe), like a subtask after pre-assignment.
template <class Algebra>
tempo::assignment_problem<Algebra> random_problem(std::mt19937_64& random, std::size_t n,
                                                  tempo::degree_table<Algebra>& table) {
    using set = typename Algebra::relation_set;
    tempo::assignment_problem<Algebra> result(n);
    table = tempo::degree_table<Algebra>(n);
    std::uniform_real_distribution<double> degree(0.0, 1.0);
    std::uniform_int_distribution<unsigned> bits(1, set::all_bits);
    std::uniform_int_distribution<int> kind(0, 5);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            for (const auto r : Algebra::basic_relations()) {
                // Coarse degrees make equal scores common, which exercises the tie order.
                table.set(i, j, r, std::round(degree(random) * 4.0) / 4.0);
            }
            const int what = kind(random);
            if (what == 0) {
                result.assign(
                    i, j,
                    static_cast<typename Algebra::relation>(random() % Algebra::relation_count));
            } else if (what <= 3) {
                result.restrict(i, j,
                                set::from_bits(static_cast<typename set::bits_type>(bits(random))));
            }
        }
    }
    return result;
}

using forward_checking = tempo::propagation::forward_checking;
using path_consistency = tempo::propagation::path_consistency;
using backward_checking = tempo::propagation::backward_checking;

/// Runs check.template operator()<P>() for each propagation policy P, named in the context.
template <class... Propagations, class Check>
void for_each_propagation(Check&& check) {
    (..., [&] {
        INFO(Propagations::name);
        check.template operator()<Propagations>();
    }());
}

template <class Check>
void for_every_propagation(Check&& check) {
    for_each_propagation<forward_checking, path_consistency, backward_checking>(check);
}

template <class Algebra>
bool all_triangles_agree(const tempo::constraint_network<Algebra>& network) {
    for (std::size_t i = 0; i < network.size(); ++i) {
        for (std::size_t j = 0; j < network.size(); ++j) {
            for (std::size_t k = 0; k < network.size(); ++k) {
                if (i != j && j != k && i != k &&
                    !Algebra::compose(network(i, j).front(), network(j, k).front())
                         .contains(network(i, k).front())) {
                    return false;
                }
            }
        }
    }
    return true;
}

/// The published counts the conformance suite checks an algebra's search against: the
/// scenarios (consistent atomic networks) of n unconstrained variables, n = 1, 2, ..., and how
/// far each propagation level is asked to count in a test's time.
template <class Algebra>
struct published_counts;

/// OEIS A055203: the scenarios of n intervals.
template <>
struct published_counts<interval_algebra> {
    static constexpr std::array<std::size_t, 5> scenarios = {1, 13, 409, 23917, 2244361};
    /// Path consistency after every decision is too slow for n = 5 under the sanitizers.
    static constexpr std::size_t path_consistency_largest = 4;
    /// Random problems of 2 to this many variables; 5 reaches 2.2 million networks in the
    /// paper's algorithm.
    static constexpr std::size_t random_largest = 5;
};

/// OEIS A000670, the ordered Bell numbers: the weak orders of n time points.
template <>
struct published_counts<tempo::point_algebra> {
    static constexpr std::array<std::size_t, 7> scenarios = {1, 3, 13, 75, 541, 4683, 47293};
    static constexpr std::size_t path_consistency_largest = 7;
    static constexpr std::size_t random_largest = 5;
};

} // namespace

// The conformance suite: the search's properties for every algebra, at every propagation
// level. An algebra joins it with its published_counts.

TEST_CASE_TEMPLATE("search conformance: counting unconstrained networks gives the published "
                   "scenario counts, at every propagation level",
                   Algebra, interval_algebra, tempo::point_algebra) {
    using counts = published_counts<Algebra>;
    for_every_propagation([&]<class Propagation>() {
        const std::size_t largest = std::same_as<Propagation, path_consistency>
                                        ? counts::path_consistency_largest
                                        : counts::scenarios.size();
        for (std::size_t n = 1; n <= largest; ++n) {
            CAPTURE(n);
            const tempo::search_report report =
                tempo::count_assignments<Propagation>(tempo::assignment_problem<Algebra>(n));
            CHECK(report.complete());
            CHECK(report.solutions == counts::scenarios[n - 1]);
        }
    });
}

TEST_CASE("backward checking reports decisions, conflicts and backtracks, and only consistent "
          "solutions") {
    // Restricted so that some partial assignments cannot be extended: without look-ahead
    // the search only finds that out when it reaches (2, 3).
    problem task(4);
    task.restrict(2, 3, relation_set{relation::equals, relation::during});
    degrees table(4);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    collecting_visitor<> visitor;
    const tempo::search_report report =
        tempo::enumerate_assignments<backward_checking>(task, scorer, visitor);
    CHECK(report.solutions == tempo::count_assignments(task).solutions);
    CHECK(visitor.found.size() == report.solutions);
    CHECK(visitor.decisions == report.nodes);
    CHECK(visitor.conflicts == report.conflicts);
    CHECK(report.conflicts > 0);
    CHECK(visitor.backtracks > 0);
    for (const auto& found : visitor.found) {
        CHECK(all_triangles_agree(found.network));
    }
}

TEST_CASE_TEMPLATE("search conformance: every enumerated assignment is consistent and found once, "
                   "and the visitor sees every event",
                   Algebra, interval_algebra, tempo::point_algebra) {
    const std::size_t n = 4;
    const tempo::degree_table<Algebra> table(n);
    const tempo::paper_scorer<Algebra> scorer(table);
    for_every_propagation([&]<class Propagation>() {
        collecting_visitor<Algebra> visitor;
        const tempo::search_report report = tempo::enumerate_assignments<Propagation>(
            tempo::assignment_problem<Algebra>(n), scorer, visitor);
        CHECK(report.complete());
        CHECK(visitor.found.size() == published_counts<Algebra>::scenarios[n - 1]);
        CHECK(report.solutions == visitor.found.size());
        CHECK(visitor.decisions == report.nodes);
        CHECK(visitor.backtracks > 0);
        if constexpr (!std::same_as<Propagation, backward_checking>) {
            CHECK(visitor.propagations > 0);
        }
        for (const auto& found : visitor.found) {
            CHECK(found.network.is_atomic());
            CHECK(all_triangles_agree(found.network));
        }
        std::vector<tempo::constraint_network<Algebra>> networks;
        for (const auto& found : visitor.found) {
            networks.push_back(found.network);
        }
        const auto by_cells = [](const auto& left, const auto& right) {
            for (std::size_t i = 0; i < left.size(); ++i) {
                for (std::size_t j = 0; j < left.size(); ++j) {
                    if (left(i, j) != right(i, j)) {
                        return left(i, j).bits() < right(i, j).bits();
                    }
                }
            }
            return false;
        };
        std::sort(networks.begin(), networks.end(), by_cells);
        CHECK(std::adjacent_find(networks.begin(), networks.end()) == networks.end());
    });
}

TEST_CASE_TEMPLATE("search conformance: counting equals enumerating on random problems, at every "
                   "propagation level",
                   Algebra, interval_algebra, tempo::point_algebra) {
    // Counting takes shortcuts at the last pairs (each engine counts the last ones without
    // deciding them); enumeration visits every assignment.
    std::mt19937_64 random(17);
    const std::size_t trials = tempo::testing::repetitions(40, 8);
    for (std::size_t trial = 0; trial < trials; ++trial) {
        const std::size_t n = 3 + trial % 3;
        tempo::degree_table<Algebra> table(n);
        const tempo::assignment_problem<Algebra> task = random_problem(random, n, table);
        const tempo::paper_scorer<Algebra> scorer(table);
        CAPTURE(trial);
        for_every_propagation([&]<class Propagation>() {
            collecting_visitor<Algebra> visitor;
            const tempo::search_report enumerated =
                tempo::enumerate_assignments<Propagation>(task, scorer, visitor);
            const tempo::search_report counted = tempo::count_assignments<Propagation>(task);
            CHECK(counted.solutions == enumerated.solutions);
            CHECK(counted.solutions == visitor.found.size());
        });
    }
}

/// Checks at every event what the state view shows: a decision is taken within the pair's
/// domain, with every pair decided above it down to one relation, at the depth of the path;
/// a propagation's domain is the pair's domain in the state.
template <class Algebra>
struct state_checking_visitor : tempo::null_search_visitor<Algebra> {
    using state = tempo::search_state_view<Algebra>;
    std::vector<std::size_t> path; ///< the pair decided at each depth above
    std::size_t decisions = 0;
    std::size_t propagations = 0;
    bool agrees = true;
    void decide(std::size_t pair, typename Algebra::relation r, const state& at) {
        agrees = agrees && at.depth() <= path.size() && at.domain(pair).contains(r);
        path.resize(at.depth()); // a backtrack shortened the path
        for (const std::size_t above : path) {
            agrees = agrees && at.domain(above).size() == 1;
        }
        agrees = agrees && at.pairs().size() > pair;
        path.push_back(pair);
        ++decisions;
    }
    void propagate(std::size_t pair, typename Algebra::relation_set domain, const state& at) {
        agrees = agrees && at.domain(pair) == domain && at.depth() == path.size();
        ++propagations;
    }
};

TEST_CASE_TEMPLATE("search conformance: visitors see the search state at every event, at every "
                   "propagation level",
                   Algebra, interval_algebra, tempo::point_algebra) {
    std::mt19937_64 random(23);
    std::size_t propagations = 0;
    const std::size_t trials = tempo::testing::repetitions(20, 5);
    for (std::size_t trial = 0; trial < trials; ++trial) {
        const std::size_t n = 3 + trial % 3;
        tempo::degree_table<Algebra> table(n);
        const tempo::assignment_problem<Algebra> task = random_problem(random, n, table);
        const tempo::paper_scorer<Algebra> scorer(table);
        CAPTURE(trial);
        for_every_propagation([&]<class Propagation>() {
            state_checking_visitor<Algebra> visitor;
            const tempo::search_report report =
                tempo::enumerate_assignments<Propagation>(task, scorer, visitor);
            CHECK(visitor.agrees);
            CHECK(visitor.decisions == report.nodes);
            propagations += visitor.propagations;
        });
    }
    CHECK(propagations > 0); // the propagation events were checked too
}

TEST_CASE_TEMPLATE("search conformance: the fast search and the paper's algorithm find the same "
                   "assignments in the same order",
                   Algebra, interval_algebra, tempo::point_algebra) {
    std::mt19937_64 random(61);
    std::size_t with_solutions = 0;
    // Sizes 2 to random_largest in turn.
    const std::size_t sizes = published_counts<Algebra>::random_largest - 1;
    const std::size_t trials = tempo::testing::repetitions(15 * sizes, 2 * sizes);
    for (std::size_t trial = 0; trial < trials; ++trial) {
        const std::size_t n = 2 + trial % sizes;
        tempo::degree_table<Algebra> table;
        const tempo::assignment_problem<Algebra> task = random_problem(random, n, table);
        const tempo::paper_scorer<Algebra> scorer(table);
        const auto expected = tempo::reference::find_assignments(task, scorer);
        for_every_propagation([&]<class Propagation>() {
            collecting_visitor<Algebra> visitor;
            CHECK(tempo::enumerate_assignments<Propagation>(task, scorer, visitor).complete());
            std::sort(visitor.found.begin(), visitor.found.end(), ranks_before<Algebra>);
            REQUIRE(visitor.found.size() == expected.size());
            for (std::size_t at = 0; at < expected.size(); ++at) {
                CHECK(visitor.found[at] == expected[at]);
            }
            const tempo::assignment_list<Algebra> ranked =
                tempo::rank_all_assignments<Propagation>(task, scorer);
            CHECK(ranked.report().complete());
            REQUIRE(ranked.size() == expected.size());
            for (std::size_t at = 0; at < expected.size(); ++at) {
                CHECK(ranked[at].to_result() == expected[at]);
            }
        });
        with_solutions += expected.empty() ? 0 : 1;
    }
    CHECK(with_solutions > trials / 3);
}

TEST_CASE_TEMPLATE("search conformance: best k is the first k of the sorted enumeration, and "
                   "ranked enumeration is the whole of it",
                   Algebra, interval_algebra, tempo::point_algebra) {
    std::mt19937_64 random(67);
    const std::size_t trials = tempo::testing::repetitions(40, 6);
    for (std::size_t trial = 0; trial < trials; ++trial) {
        const std::size_t n = 3 + trial % 3;
        tempo::degree_table<Algebra> table;
        const tempo::assignment_problem<Algebra> task = random_problem(random, n, table);
        const tempo::degree_sum_scorer<Algebra> scorer(table);
        const auto expected = tempo::reference::find_assignments(task, scorer);
        for_every_propagation([&]<class Propagation>() {
            for (const std::size_t k : {std::size_t{1}, std::size_t{5}, std::size_t{40}}) {
                const auto best = tempo::best_assignments<Propagation>(task, scorer, k);
                CHECK(best.report.complete());
                REQUIRE(best.assignments.size() == std::min(k, expected.size()));
                for (std::size_t at = 0; at < best.assignments.size(); ++at) {
                    CHECK(best.assignments[at] == expected[at]);
                }
            }
        });
        // Ranked enumeration is for the best few: its batches double, so the whole of a
        // problem with 600,000 assignments would take batches of a million. Up to 5,000 it
        // is the whole; beyond, the first 5,000.
        const std::size_t ranked_most = 5'000;
        tempo::ranked_assignments<Algebra, tempo::degree_sum_scorer<Algebra>> ranked(task, scorer);
        std::size_t at = 0;
        double previous = std::numeric_limits<double>::infinity();
        while (at < ranked_most) {
            const auto next = ranked.next();
            if (!next) {
                break;
            }
            REQUIRE(at < expected.size());
            CHECK(next->score <= previous);
            previous = next->score;
            CHECK(*next == expected[at]);
            ++at;
        }
        CHECK(at == std::min(expected.size(), ranked_most));
        if (expected.size() < ranked_most) {
            CHECK_FALSE(ranked.next().has_value());
            CHECK(ranked.report().complete());
        }
    }
}

TEST_CASE("best 0 assignments is none, found without searching") {
    // Review of 2026-12-24: best k read the k-th kept assignment with none kept when k = 0.
    const degrees table(4);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    for_every_propagation([&]<class Propagation>() {
        const auto none = tempo::best_assignments<Propagation>(problem(4), scorer, 0);
        CHECK(none.assignments.empty());
        CHECK(none.report.complete());
        CHECK(none.report.nodes == 0);
    });
}

TEST_CASE("best k among assignments that all tie is the first k in ranking order, found at once") {
    const degrees table(5);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    const problem task(5);
    const auto best = tempo::best_assignments(task, scorer, 7);
    CHECK(best.report.complete());
    CHECK(best.report.nodes < 100);
    const auto all = tempo::rank_all_assignments(task, scorer);
    REQUIRE(best.assignments.size() == 7);
    for (std::size_t at = 0; at < 7; ++at) {
        CHECK(best.assignments[at] == all[at].to_result());
    }
}

TEST_CASE("ranked enumeration with a small largest batch stays exact as far as it goes, then "
          "says so") {
    std::mt19937_64 random(71);
    degrees table(5);
    std::uniform_real_distribution<double> degree(0.0, 1.0);
    for (std::size_t i = 0; i < 5; ++i) {
        for (std::size_t j = i + 1; j < 5; ++j) {
            for (const relation r : tempo::allen::all_relations) {
                table.set(i, j, r, degree(random));
            }
        }
    }
    const problem task(5);
    const tempo::degree_sum_scorer<interval_algebra> scorer(table);
    const auto expected = tempo::best_assignments(task, scorer, 200).assignments;
    tempo::ranked_options options;
    options.first_batch = 8;
    options.max_batch = 100; // batches of 8, 16, 32 and 64; 128 would be too many
    tempo::ranked_assignments<interval_algebra, tempo::degree_sum_scorer<interval_algebra>> ranked(
        task, scorer, options);
    std::size_t at = 0;
    while (const auto next = ranked.next()) {
        REQUIRE(at < expected.size());
        CHECK(*next == expected[at]);
        ++at;
    }
    CHECK(at == 64);
    CHECK(ranked.report().stop == tempo::search_stop::memory_limit);
    CHECK(ranked.report().solutions == 64);
    CHECK_FALSE(ranked.next().has_value());

    // A budget too small for a batch ends the enumeration with the budget's reason.
    tempo::ranked_options starved;
    starved.search.node_limit = 3;
    tempo::ranked_assignments<interval_algebra, tempo::degree_sum_scorer<interval_algebra>> stopped(
        task, scorer, starved);
    CHECK_FALSE(stopped.next().has_value());
    CHECK(stopped.report().stop == tempo::search_stop::node_limit);
    CHECK(stopped.report().solutions == 0);
}

TEST_CASE_TEMPLATE("search conformance: inconsistent problems have no assignments, and say so",
                   Algebra, interval_algebra, tempo::point_algebra) {
    using relation_of_algebra = typename Algebra::relation;
    tempo::assignment_problem<Algebra> cycle(3);
    cycle.assign(0, 1, relation_of_algebra::before);
    cycle.assign(1, 2, relation_of_algebra::before);
    cycle.assign(2, 0, relation_of_algebra::before);
    tempo::assignment_problem<Algebra> empty(4);
    empty.restrict(1, 3, typename Algebra::relation_set{});
    const tempo::degree_table<Algebra> cycle_degrees(3);
    const tempo::degree_table<Algebra> empty_degrees(4);
    const tempo::paper_scorer<Algebra> cycle_scorer(cycle_degrees);
    const tempo::paper_scorer<Algebra> empty_scorer(empty_degrees);
    for_every_propagation([&]<class Propagation>() {
        const tempo::search_report report = tempo::count_assignments<Propagation>(cycle);
        CHECK(report.complete());
        CHECK(report.solutions == 0);
        CHECK(report.conflicts > 0);
        CHECK(tempo::count_assignments<Propagation>(empty).solutions == 0);
        CHECK(tempo::best_assignments<Propagation>(cycle, cycle_scorer, 3).assignments.empty());
        CHECK(tempo::rank_all_assignments<Propagation>(empty, empty_scorer).size() == 0);
    });
    CHECK(tempo::reference::find_assignments(cycle, cycle_scorer).empty());
    tempo::ranked_assignments<Algebra, tempo::paper_scorer<Algebra>> ranked(empty, empty_scorer);
    CHECK_FALSE(ranked.next().has_value());
}

TEST_CASE("budgets stop the search and mark the result partial") {
    for_each_propagation<forward_checking, backward_checking>([&]<class Propagation>() {
        tempo::search_options limited;
        limited.node_limit = 1000;
        const tempo::search_report by_nodes =
            tempo::count_assignments<Propagation>(problem(6), limited);
        CHECK(by_nodes.stop == tempo::search_stop::node_limit);
        CHECK_FALSE(by_nodes.complete());
        CHECK(by_nodes.solutions < 308682013);

        std::stop_source source;
        tempo::search_options stoppable;
        stoppable.stop = source.get_token();
        std::size_t reports = 0;
        stoppable.progress_interval = std::chrono::duration<double>(0.0);
        stoppable.progress = [&](const tempo::search_progress& progress) {
            ++reports;
            CHECK(progress.nodes > 0);
            if (reports == 3) {
                source.request_stop();
            }
        };
        const tempo::search_report by_request =
            tempo::count_assignments<Propagation>(problem(6), stoppable);
        CHECK(by_request.stop == tempo::search_stop::stop_request);
        CHECK(reports == 3);

        tempo::search_options timed;
        timed.time_limit = std::chrono::duration<double>(1e-4);
        CHECK(tempo::count_assignments<Propagation>(problem(6), timed).stop ==
              tempo::search_stop::time_limit);

        // Fewer nodes than pairs: not even one assignment can be completed.
        tempo::search_options tiny;
        tiny.node_limit = 10;
        degrees table(6);
        const tempo::paper_scorer<interval_algebra> scorer(table);
        const auto best = tempo::best_assignments<Propagation>(problem(6), scorer, 5, tiny);
        CHECK_FALSE(best.report.complete());
        CHECK(best.assignments.empty());
    });
}

TEST_CASE("scorers: the paper's ignores before and after, the plain sum does not") {
    degrees table(2);
    table.set(0, 1, relation::before, 0.9);
    table.set(1, 0, relation::during, 0.4); // 0 contains 1
    const tempo::paper_scorer<interval_algebra> paper(table);
    const tempo::degree_sum_scorer<interval_algebra> plain(table);
    CHECK(paper.contribution(0, relation::before) == 0.0);
    CHECK(plain.contribution(0, relation::before) == 0.9);
    CHECK(paper.contribution(0, relation::contains) == 0.4);
    CHECK(table(1, 0, relation::during) == 0.4);
    const auto best = tempo::best_assignments(problem(2), paper, 1);
    REQUIRE(best.assignments.size() == 1);
    CHECK(best.assignments[0].relation(0, 1) == relation::contains);
    CHECK(tempo::best_assignments(problem(2), plain, 1).assignments[0].relation(0, 1) ==
          relation::before);
}

TEST_CASE("an assignment list refuses relations that do not fill its assignments") {
    const std::string message = tempo::testing::input_error_message([] {
        const tempo::assignment_list<interval_algebra> list(
            tempo::pair_index(3), std::vector<relation>(5), std::vector<double>(2), {});
    });
    CHECK(message == "assignment_list: 5 relations do not make 2 assignments of 3 pairs");
}

TEST_CASE("bad pairs and degrees are reported") {
    problem task(3);
    CHECK(tempo::testing::input_error_message([&] {
              task.assign(1, 1, relation::meets);
          }).find("(1, 1)") != std::string::npos);
    CHECK(tempo::testing::input_error_message([&] {
              task.restrict(0, 3, relation_set{});
          }).find("among 3") != std::string::npos);
    degrees table(3);
    CHECK(tempo::testing::input_error_message([&] {
              table.set(0, 2, relation::meets, 1.5);
          }).find("= 1.5 is not in [0, 1]") != std::string::npos);
}

namespace {

/// A problem like a bimanual subtask of n actions: a random scenario (each hand's actions
/// in sequence, the hands interleaved) whose relations are always allowed, same-hand pairs
/// (same parity) only <, m, mi, >, a share `narrowed` of the other pairs narrowed to a
/// random handful, the rest free. Degrees are either coarse (many ties) or like a relation
/// assessment (the scenario's relation high, a few others confused low), the case the triangle
/// bound is made for.
problem bimanual_like_problem(std::mt19937_64& random, std::size_t n, double narrowed, bool coarse,
                              degrees& table) {
    const relation_set sequential{relation::before, relation::meets, relation::met_by,
                                  relation::after};
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<tempo::interval> spans(n);
    double clock[2] = {0.0, 0.0};
    for (std::size_t a = 0; a < n; ++a) {
        double& hand = clock[a % 2];
        hand += unit(random) < 0.5 ? 0.0 : std::round(unit(random) * 4.0);
        const double length = 1.0 + std::round(unit(random) * 4.0);
        spans[a] = {hand, hand + length};
        hand += length;
    }
    problem result(n);
    table = degrees(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const relation truth = tempo::allen::relation_of(spans[i], spans[j], 1e-9);
            for (const relation r : tempo::allen::all_relations) {
                if (coarse) {
                    table.set(i, j, r, std::round(unit(random) * 2.0) / 2.0);
                } else if (r == truth) {
                    table.set(i, j, r, 0.5 + 0.5 * unit(random));
                } else if (unit(random) < 0.25) {
                    table.set(i, j, r, 0.5 * unit(random));
                }
            }
            if (i % 2 == j % 2) {
                result.restrict(i, j, sequential);
            } else if (unit(random) < narrowed) {
                relation_set few{truth};
                for (const relation r : tempo::allen::all_relations) {
                    if (unit(random) < 0.2) {
                        few.insert(r);
                    }
                }
                result.restrict(i, j, few);
            }
        }
    }
    return result;
}

} // namespace

TEST_CASE(
    "search: best k is the head of the full ranking on bimanual-like problems of 6 and 7 actions") {
    std::mt19937_64 random(73);
    std::size_t compared = 0;
    // Sizes 6 and 7, coarse and fine degrees: four kinds of problem in turn.
    const std::size_t trials = tempo::testing::repetitions(24, 8);
    for (std::size_t trial = 0; trial < trials; ++trial) {
        CAPTURE(trial);
        const std::size_t n = 6 + trial % 2;
        degrees table;
        const problem task = bimanual_like_problem(random, n, 0.5, trial % 4 < 2, table);
        const tempo::paper_scorer<interval_algebra> scorer(table);
        const tempo::assignment_list<interval_algebra> all =
            tempo::rank_all_assignments<backward_checking>(task, scorer);
        REQUIRE(all.report().complete());
        for_each_propagation<forward_checking, path_consistency>([&]<class Propagation>() {
            for (const std::size_t k : {std::size_t{1}, std::size_t{4}, std::size_t{25}}) {
                CAPTURE(k);
                const auto best = tempo::best_assignments<Propagation>(task, scorer, k);
                CHECK(best.report.complete());
                REQUIRE(best.assignments.size() == std::min(k, all.size()));
                for (std::size_t at = 0; at < best.assignments.size(); ++at) {
                    CHECK(best.assignments[at] == all[at].to_result());
                }
            }
        });
        compared += all.size() > 25 ? 1 : 0;
    }
    CHECK(compared > trials / 2);
}

TEST_CASE("search: the triangle bound prunes most of a bimanual-like search") {
    // With only the per-pair bound this search took 16498 nodes; the triangle bound, 134.
    std::mt19937_64 random(79);
    degrees table;
    const problem task = bimanual_like_problem(random, 8, 0.0, false, table);
    const tempo::paper_scorer<interval_algebra> scorer(table);
    const auto best = tempo::best_assignments(task, scorer, 10);
    CHECK(best.report.complete());
    CHECK(best.report.nodes < 1000);
}

TEST_SUITE_END();

} // namespace tempo_tests::search
