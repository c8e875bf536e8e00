// Tests of pre-assignment and subtasks: the share threshold against an exact integer oracle,
// same-hand restrictions and their violations, contradictions found by path consistency
// (checked minimal), precedence cycles, and find_subtasks against a union-find and a
// brute-force cycle test on random problems, with the subtask problems' scenario counts
// multiplying to the whole problem's.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/task/subtasks.hpp"

#include "support/errors.hpp"
#include "support/union_find.hpp"

namespace tempo_tests::subtasks {

TEST_SUITE_BEGIN("subtasks");

namespace {

using tempo::hand;
using tempo::interval_algebra;
using tempo::allen::relation;
using tempo::allen::relation_set;
using tempo::testing::union_find;
using problem = tempo::assignment_problem<interval_algebra>;

const relation_set before_only{relation::before};
const relation_set after_only{relation::after};

void observe_times(tempo::pair_observations& observations, std::size_t i, std::size_t j, relation r,
                   std::size_t times) {
    for (std::size_t k = 0; k < times; ++k) {
        observations.observe(i, j, r);
    }
}

bool is_strict(relation_set domain) { return domain == before_only || domain == after_only; }

bool path_consistent(const problem& domains) {
    tempo::constraint_network<interval_algebra> network(domains.variables());
    for (std::size_t pair = 0; pair < domains.pairs().size(); ++pair) {
        const auto [i, j] = domains.pairs().endpoints(pair);
        network.set(i, j, domains.pair_domain(pair));
    }
    return tempo::enforce_path_consistency(network).consistent;
}

/// The same-hand restrictions of `hands` plus the given pre-assignments.
problem with_pre_assignments(const std::vector<hand>& hands,
                             const std::vector<tempo::pre_assigned_pair>& chosen) {
    problem domains(hands.size());
    for (std::size_t i = 0; i < hands.size(); ++i) {
        for (std::size_t j = i + 1; j < hands.size(); ++j) {
            if (hands[i] == hands[j]) {
                domains.restrict(i, j, tempo::non_overlapping_relations);
            }
        }
    }
    for (const tempo::pre_assigned_pair& pair : chosen) {
        domains.assign(pair.first, pair.second, pair.relation);
    }
    return domains;
}

/// Checks a decomposition of `domains` against a union-find over the non-strict pairs, a
/// brute-force reachability test for cycles, the order and the subtask domains.
void check_decomposition(const problem& domains, const tempo::subtask_decomposition& result) {
    const std::size_t n = domains.variables();
    union_find components(n);
    for (std::size_t pair = 0; pair < domains.pairs().size(); ++pair) {
        const auto [i, j] = domains.pairs().endpoints(pair);
        if (!is_strict(domains.pair_domain(pair))) {
            components.join(i, j);
        }
    }
    REQUIRE(result.subtask_of.size() == n);
    std::size_t listed = 0;
    for (std::size_t position = 0; position < result.subtasks.size(); ++position) {
        const tempo::subtask& part = result.subtasks[position];
        REQUIRE_FALSE(part.actions.empty());
        CHECK(std::is_sorted(part.actions.begin(), part.actions.end()));
        listed += part.actions.size();
        for (std::size_t local = 0; local < part.actions.size(); ++local) {
            CHECK(result.subtask_of[part.actions[local]] == position);
            CHECK(part.local_action(part.actions[local]) == local);
        }
        REQUIRE(part.problem.variables() == part.actions.size());
        for (std::size_t a = 0; a < part.actions.size(); ++a) {
            for (std::size_t b = 0; b < part.actions.size(); ++b) {
                if (a != b) {
                    CHECK(part.problem.domain(a, b) ==
                          domains.domain(part.actions[a], part.actions[b]));
                }
            }
        }
    }
    CHECK(listed == n);
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = 0; b < n; ++b) {
            CHECK((components.find(a) == components.find(b)) ==
                  (result.subtask_of[a] == result.subtask_of[b]));
        }
    }

    const std::size_t count = result.subtasks.size();
    std::vector<std::vector<bool>> reaches(count, std::vector<bool>(count, false));
    std::size_t cross_pairs = 0;
    for (std::size_t pair = 0; pair < domains.pairs().size(); ++pair) {
        const auto [i, j] = domains.pairs().endpoints(pair);
        if (result.subtask_of[i] != result.subtask_of[j]) {
            ++cross_pairs;
            const bool i_first = domains.pair_domain(pair) == before_only;
            reaches[result.subtask_of[i_first ? i : j]][result.subtask_of[i_first ? j : i]] = true;
        }
    }
    std::size_t precedence_pairs = 0;
    for (const tempo::subtask_precedence& precedence : result.precedences) {
        CHECK(reaches[precedence.earlier][precedence.later]);
        precedence_pairs += precedence.action_pairs.size();
        for (const auto& [earlier, later] : precedence.action_pairs) {
            CHECK(result.subtask_of[earlier] == precedence.earlier);
            CHECK(result.subtask_of[later] == precedence.later);
            CHECK(domains.domain(earlier, later) == before_only);
        }
    }
    CHECK(precedence_pairs == cross_pairs);
    std::vector<std::vector<bool>> closure = reaches;
    for (std::size_t via = 0; via < count; ++via) {
        for (std::size_t from = 0; from < count; ++from) {
            for (std::size_t to = 0; to < count; ++to) {
                if (closure[from][via] && closure[via][to]) {
                    closure[from][to] = true;
                }
            }
        }
    }
    bool has_cycle = false;
    for (std::size_t position = 0; position < count; ++position) {
        has_cycle = has_cycle || closure[position][position];
    }
    CHECK(has_cycle == !result.ordered());

    if (result.ordered()) {
        for (std::size_t from = 0; from < count; ++from) {
            for (std::size_t to = 0; to < count; ++to) {
                if (reaches[from][to]) {
                    CHECK(from < to);
                }
            }
        }
        // Any two subtasks are ordered by some pair, so the order is the only one possible.
        for (std::size_t from = 0; from < count; ++from) {
            for (std::size_t to = from + 1; to < count; ++to) {
                CHECK(reaches[from][to]);
            }
        }
    } else {
        const tempo::precedence_cycle& cycle = *result.cycle;
        REQUIRE(cycle.subtasks.size() >= 2);
        REQUIRE(cycle.witnesses.size() == cycle.subtasks.size());
        std::vector<std::size_t> distinct = cycle.subtasks;
        std::sort(distinct.begin(), distinct.end());
        CHECK(std::adjacent_find(distinct.begin(), distinct.end()) == distinct.end());
        for (std::size_t step = 0; step < cycle.subtasks.size(); ++step) {
            const auto [earlier, later] = cycle.witnesses[step];
            CHECK(domains.domain(earlier, later) == before_only);
            CHECK(result.subtask_of[earlier] == cycle.subtasks[step]);
            CHECK(result.subtask_of[later] == cycle.subtasks[(step + 1) % cycle.subtasks.size()]);
        }
        CHECK(tempo::testing::input_error_message([&] {
                  result.require_ordered();
              }).find("form a cycle") != std::string::npos);
    }
}

/// Scenarios of the whole problem = the product over subtasks, when all of one subtask
/// precedes all of the next.
void check_counts_multiply(const problem& domains, const tempo::subtask_decomposition& result) {
    REQUIRE(result.ordered());
    std::size_t product = 1;
    for (const tempo::subtask& part : result.subtasks) {
        product *= tempo::count_assignments(part.problem).solutions;
    }
    CHECK(tempo::count_assignments(domains).solutions == product);
}

relation_set random_domain(std::mt19937_64& random, double strict_share) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    if (unit(random) < strict_share) {
        return unit(random) < 0.5 ? before_only : after_only;
    }
    relation_set domain;
    while (domain.empty() || is_strict(domain)) {
        domain = relation_set::from_bits(static_cast<relation_set::bits_type>(random()));
        domain &= relation_set::from_bits(static_cast<relation_set::bits_type>(random()));
    }
    return domain;
}

} // namespace

TEST_CASE("subtasks: the share threshold is inclusive, against an exact integer oracle") {
    struct threshold {
        double share;
        std::size_t numerator;
        std::size_t denominator;
    };
    const threshold thresholds[] = {
        {0.95, 19, 20}, {0.75, 3, 4}, {1.0, 1, 1}, {0.51, 51, 100}, {0.6, 3, 5}};
    const relation pre_assignable[] = {relation::before, relation::meets, relation::met_by,
                                       relation::after};
    for (const threshold& theta : thresholds) {
        for (std::size_t total = 1; total <= 40; ++total) {
            for (std::size_t holding = 0; holding <= total; ++holding) {
                const relation r = pre_assignable[(total + holding) % 4];
                tempo::pair_observations observations({hand::left, hand::right});
                observe_times(observations, 0, 1, r, holding);
                observe_times(observations, 0, 1, relation::overlaps, total - holding);
                const tempo::pre_assignment_result result =
                    tempo::pre_assign(observations, {.share = theta.share});
                const bool expected = holding * theta.denominator >= theta.numerator * total;
                CAPTURE(theta.share);
                CAPTURE(total);
                CAPTURE(holding);
                REQUIRE(result.pre_assigned.size() == (expected ? 1U : 0U));
                CHECK(result.problem.domain(0, 1) ==
                      (expected ? relation_set{r} : interval_algebra::universe()));
                if (expected) {
                    CHECK(result.pre_assigned[0].holding == holding);
                    CHECK(result.pre_assigned[0].observed == total);
                    CHECK(result.pre_assigned[0].relation == r);
                }
            }
        }
    }

    tempo::pair_observations exactly({hand::left, hand::right}, {"reach", "grasp"});
    observe_times(exactly, 1, 0, relation::met_by, 19); // 0 meets 1, seen from 1
    observe_times(exactly, 0, 1, relation::starts, 1);
    const tempo::pre_assignment_result at_boundary = tempo::pre_assign(exactly);
    REQUIRE(at_boundary.pre_assigned.size() == 1);
    CHECK(at_boundary.problem.domain(0, 1) == relation_set{relation::meets});
    CHECK(at_boundary.pre_assigned[0].share() == 0.95);
    CHECK(at_boundary.summary().find("action 0 \"reach\" (left hand) m action 1 \"grasp\" "
                                     "(right hand) in 19 of 20 demonstrations (share 0.95)") !=
          std::string::npos);
    CHECK(tempo::pre_assign(exactly, {.share = std::nextafter(0.95, 1.0)}).pre_assigned.empty());
}

TEST_CASE("subtasks: same-hand pairs are restricted and same-hand overlaps are reported") {
    const std::vector<hand> hands = {hand::left, hand::left, hand::right};
    const std::vector<std::string> labels = {"grasp cup", "pour cup", "hold bowl"};
    tempo::pair_observations clean(hands, labels);
    observe_times(clean, 0, 1, relation::before, 10);
    observe_times(clean, 0, 1, relation::meets, 10);
    observe_times(clean, 0, 2, relation::overlaps, 20);
    const tempo::pre_assignment_result open = tempo::pre_assign(clean, {.propagate = false});
    CHECK(open.ok());
    CHECK(open.pre_assigned.empty());
    CHECK(open.problem.domain(0, 1) == tempo::non_overlapping_relations);
    CHECK(open.problem.domain(0, 2) == interval_algebra::universe());
    CHECK(open.problem.domain(1, 2) == interval_algebra::universe());
    REQUIRE(open.unobserved.size() == 1);
    CHECK(open.unobserved[0] == std::pair<std::size_t, std::size_t>{1, 2});
    CHECK(open.summary().find("never observed together (domain left open): action 1 \"pour "
                              "cup\" (left hand) and action 2 \"hold bowl\" (right hand)") !=
          std::string::npos);

    tempo::pair_observations noisy(hands, labels);
    observe_times(noisy, 1, 0, relation::after, 19);
    observe_times(noisy, 1, 0, relation::overlapped_by, 1);
    observe_times(noisy, 0, 2, relation::during, 3);
    const tempo::pre_assignment_result reported = tempo::pre_assign(noisy);
    CHECK_FALSE(reported.ok());
    REQUIRE(reported.pre_assigned.size() == 1);
    CHECK(reported.problem.domain(0, 1) == before_only);
    REQUIRE(reported.same_hand_violations.size() == 1);
    const tempo::same_hand_violation& violation = reported.same_hand_violations[0];
    CHECK(violation.first == 0);
    CHECK(violation.second == 1);
    CHECK(violation.relation == relation::overlaps);
    CHECK(violation.count == 1);
    CHECK(violation.observed == 20);
    const std::string message = tempo::testing::input_error_message([&] { reported.require_ok(); });
    CHECK(message.find("action 0 \"grasp cup\" (left hand) o action 1 \"pour cup\" (left hand) "
                       "(overlaps) in 1 of 20 demonstrations, impossible for two actions of "
                       "one hand") != std::string::npos);
    CHECK(message == tempo::testing::input_error_message(
                         [&] { (void)tempo::find_ordered_subtasks(reported); }));

    tempo::pair_observations only_overlaps(hands, labels);
    observe_times(only_overlaps, 0, 1, relation::during, 20);
    const tempo::pre_assignment_result kept =
        tempo::pre_assign(only_overlaps, {.propagate = false});
    CHECK(kept.pre_assigned.empty());
    CHECK(kept.problem.domain(0, 1) == tempo::non_overlapping_relations);
    REQUIRE(kept.same_hand_violations.size() == 1);
    CHECK(kept.same_hand_violations[0].count == 20);
}

TEST_CASE("subtasks: two chains joined by precedence become two subtasks in order") {
    // Chain A = {1, 2} overlaps, chain B = {0, 3} meets; all of A precedes all of B, so the
    // subtask with the larger smallest action comes first.
    const std::vector<hand> hands = {hand::left, hand::left, hand::right, hand::right};
    for (const bool propagate : {false, true}) {
        tempo::pair_observations observations(hands, {"B1", "A1", "A2", "B2"});
        observe_times(observations, 1, 2, relation::overlaps, 10);
        observe_times(observations, 0, 3, relation::meets, 10);
        for (const std::size_t a : {1, 2}) {
            for (const std::size_t b : {0, 3}) {
                observe_times(observations, a, b, relation::before, 10);
            }
        }
        const tempo::pre_assignment_result pre =
            tempo::pre_assign(observations, {.propagate = propagate});
        REQUIRE(pre.ok());
        CHECK(pre.pre_assigned.size() == 5);
        const tempo::subtask_decomposition result = tempo::find_ordered_subtasks(pre);
        check_decomposition(pre.problem, result);
        REQUIRE(result.subtasks.size() == 2);
        CHECK(result.subtasks[0].actions == std::vector<std::size_t>{1, 2});
        CHECK(result.subtasks[1].actions == std::vector<std::size_t>{0, 3});
        CHECK(result.subtask_of == std::vector<std::size_t>{1, 0, 0, 1});
        REQUIRE(result.precedences.size() == 1);
        CHECK(result.precedences[0].earlier == 0);
        CHECK(result.precedences[0].later == 1);
        CHECK(result.precedences[0].action_pairs.size() == 4);
        CHECK(result.subtasks[0].problem.domain(0, 1) == interval_algebra::universe());
        CHECK(result.subtasks[1].problem.domain(0, 1) == relation_set{relation::meets});
        CHECK(result.subtasks[1].global_action(1) == 3);
        CHECK(result.subtasks[1].local_action(1) == std::nullopt);
        CHECK(result.summary().find("0: {action 1 \"A1\" (left hand), action 2 \"A2\" (right "
                                    "hand)}") != std::string::npos);
        check_counts_multiply(pre.problem, result);
    }
}

TEST_CASE("subtasks: a precedence cycle is reported naming the actions and pairs") {
    problem domains(3);
    domains.assign(0, 1, relation::before);
    domains.assign(1, 2, relation::before);
    const tempo::subtask_decomposition result = tempo::find_subtasks(domains, {"a", "b", "c"});
    check_decomposition(domains, result);
    REQUIRE_FALSE(result.ordered());
    const std::string message =
        tempo::testing::input_error_message([&] { result.require_ordered(); });
    CHECK(message.find("{a, c} precedes {b} because a < b") != std::string::npos);
    CHECK(message.find("{b} precedes {a, c} because b < c") != std::string::npos);
    CHECK(message == tempo::testing::input_error_message(
                         [&] { (void)tempo::find_ordered_subtasks(domains, {"a", "b", "c"}); }));

    // The literal DESIGN rule yields that cycle when a < c fell short of θ; propagation
    // turns the implied a < c into a precedence and orders a, b, c.
    tempo::pair_observations observations({hand::left, hand::right, hand::left}, {"a", "b", "c"});
    observe_times(observations, 0, 1, relation::before, 20);
    observe_times(observations, 1, 2, relation::before, 20);
    observe_times(observations, 0, 2, relation::before, 18);
    observe_times(observations, 0, 2, relation::meets, 2);
    const tempo::pre_assignment_result literal =
        tempo::pre_assign(observations, {.propagate = false});
    REQUIRE(literal.ok());
    const tempo::subtask_decomposition cyclic = tempo::find_subtasks(literal);
    CHECK_FALSE(cyclic.ordered());
    CHECK(tempo::testing::input_error_message([&] {
              cyclic.require_ordered();
          }).find("action 1 \"b\" (right hand) < action 2 \"c\" (left hand)") != std::string::npos);

    const tempo::pre_assignment_result propagated = tempo::pre_assign(observations);
    REQUIRE(propagated.propagated);
    REQUIRE(propagated.implied.size() == 1);
    CHECK(propagated.implied[0] == tempo::action_pair_relation{0, 2, relation::before});
    const tempo::subtask_decomposition ordered = tempo::find_ordered_subtasks(propagated);
    REQUIRE(ordered.subtasks.size() == 3);
    CHECK(ordered.subtask_of == std::vector<std::size_t>{0, 1, 2});
}

TEST_CASE("subtasks: contradictory pre-assignments are found by path consistency") {
    const std::vector<hand> hands = {hand::left, hand::right, hand::left,  hand::right,
                                     hand::left, hand::left,  hand::right, hand::left};
    tempo::pair_observations observations(hands);
    observe_times(observations, 0, 1, relation::before, 20);
    observe_times(observations, 1, 2, relation::before, 20);
    observe_times(observations, 2, 0, relation::before, 20);
    observe_times(observations, 3, 4, relation::meets, 20);
    observe_times(observations, 5, 6, relation::meets, 20);
    observe_times(observations, 6, 7, relation::meets, 20);
    observe_times(observations, 5, 7, relation::after, 20);
    const tempo::pre_assignment_result result = tempo::pre_assign(observations);
    CHECK_FALSE(result.ok());
    CHECK_FALSE(result.propagated);
    REQUIRE(result.contradictions.size() == 2);
    const auto relations_of = [](const tempo::pre_assignment_contradiction& contradiction) {
        std::vector<tempo::action_pair_relation> relations;
        for (const tempo::pre_assigned_pair& pair : contradiction.pre_assignments) {
            relations.push_back({pair.first, pair.second, pair.relation});
        }
        return relations;
    };
    CHECK(relations_of(result.contradictions[0]) ==
          std::vector<tempo::action_pair_relation>{
              {0, 1, relation::before}, {0, 2, relation::after}, {1, 2, relation::before}});
    CHECK(relations_of(result.contradictions[1]) ==
          std::vector<tempo::action_pair_relation>{
              {5, 6, relation::meets}, {5, 7, relation::after}, {6, 7, relation::meets}});
    CHECK(result.problem.domain(0, 2) == after_only);
    CHECK(result.problem.domain(3, 4) == relation_set{relation::meets});
    const std::string message = tempo::testing::input_error_message([&] { result.require_ok(); });
    CHECK(message.find("contradictory pre-assignments: action 0 (left hand) < action 1 (right "
                       "hand) in 20 of 20 demonstrations (share 1); action 0 (left hand) > "
                       "action 2 (left hand)") != std::string::npos);
    CHECK(message.find("action 5 (left hand) > action 7 (left hand)") != std::string::npos);
    CHECK(message.find("action 3") == std::string::npos);
}

TEST_CASE("subtasks: components and order agree with a union-find and brute force") {
    std::mt19937_64 random(20260311);
    std::size_t cyclic = 0;
    std::size_t split = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::uniform_int_distribution<std::size_t> size(1, 7);
        const std::size_t n = size(random);
        const double strict_share = std::uniform_real_distribution<double>(0.3, 0.95)(random);
        problem domains(n);
        for (std::size_t pair = 0; pair < domains.pairs().size(); ++pair) {
            const auto [i, j] = domains.pairs().endpoints(pair);
            domains.restrict(i, j, random_domain(random, strict_share));
        }
        CAPTURE(trial);
        const tempo::subtask_decomposition result = tempo::find_subtasks(domains);
        check_decomposition(domains, result);
        cyclic += result.ordered() ? 0 : 1;
        split += result.subtasks.size() > 1 && result.ordered() ? 1 : 0;
        if (result.ordered() && n <= 5) {
            check_counts_multiply(domains, result);
        }
    }
    CHECK(cyclic > 100);
    CHECK(split > 100);
}

TEST_CASE("subtasks: random pre-assignments match a recount, and propagation never cycles") {
    std::mt19937_64 random(7);
    const relation common[] = {relation::before, relation::meets, relation::met_by,
                               relation::after};
    std::size_t contradicted = 0;
    std::size_t ordered_splits = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const std::size_t n = std::uniform_int_distribution<std::size_t>(2, 7)(random);
        std::vector<hand> hands;
        for (std::size_t action = 0; action < n; ++action) {
            hands.push_back(random() % 2 == 0 ? hand::left : hand::right);
        }
        tempo::pair_observations observations(hands);
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = i + 1; j < n; ++j) {
                const std::size_t times = random() % 6;
                const relation usual = common[random() % 4];
                for (std::size_t k = 0; k < times; ++k) {
                    const bool noise = random() % 8 == 0;
                    observations.observe(
                        i, j, noise ? tempo::allen::all_relations[random() % 13] : usual);
                }
            }
        }
        const bool strict_share = trial % 2 == 0;
        const double share = strict_share ? 0.95 : 0.75;
        const std::size_t numerator = strict_share ? 19 : 3;
        const std::size_t denominator = strict_share ? 20 : 4;
        const tempo::pre_assignment_result result =
            tempo::pre_assign(observations, {.share = share});
        CAPTURE(trial);

        std::vector<tempo::pre_assigned_pair> expected;
        std::size_t violations = 0;
        std::size_t unobserved = 0;
        for (std::size_t pair = 0; pair < observations.pairs().size(); ++pair) {
            const auto [i, j] = observations.pairs().endpoints(pair);
            const std::vector<relation>& seen = observations.observed(pair);
            unobserved += seen.empty() ? 1 : 0;
            for (const relation r : tempo::allen::all_relations) {
                const auto count =
                    static_cast<std::size_t>(std::count(seen.begin(), seen.end(), r));
                if (count > 0 && hands[i] == hands[j] &&
                    !tempo::non_overlapping_relations.contains(r)) {
                    ++violations;
                }
                if (tempo::non_overlapping_relations.contains(r) && count > 0 &&
                    count * denominator >= numerator * seen.size()) {
                    expected.push_back({i, j, r, count, seen.size()});
                }
            }
        }
        CHECK(result.pre_assigned == expected);
        CHECK(result.same_hand_violations.size() == violations);
        CHECK(result.unobserved.size() == unobserved);

        const problem unpropagated = with_pre_assignments(hands, result.pre_assigned);
        if (!result.contradictions.empty()) {
            ++contradicted;
            CHECK_FALSE(result.propagated);
            CHECK(result.problem.pair_domains() == unpropagated.pair_domains());
            std::vector<tempo::pre_assigned_pair> rest = result.pre_assigned;
            for (const tempo::pre_assignment_contradiction& contradiction : result.contradictions) {
                CHECK_FALSE(
                    path_consistent(with_pre_assignments(hands, contradiction.pre_assignments)));
                for (std::size_t drop = 0; drop < contradiction.pre_assignments.size(); ++drop) {
                    std::vector<tempo::pre_assigned_pair> fewer = contradiction.pre_assignments;
                    fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(drop));
                    CHECK(path_consistent(with_pre_assignments(hands, fewer)));
                }
                std::erase_if(rest, [&](const tempo::pre_assigned_pair& pair) {
                    return std::find(contradiction.pre_assignments.begin(),
                                     contradiction.pre_assignments.end(),
                                     pair) != contradiction.pre_assignments.end();
                });
            }
            CHECK(path_consistent(with_pre_assignments(hands, rest)));
            continue;
        }
        REQUIRE(result.propagated);
        CHECK(path_consistent(result.problem));
        for (std::size_t pair = 0; pair < result.problem.pairs().size(); ++pair) {
            CHECK(result.problem.pair_domain(pair).is_subset_of(unpropagated.pair_domain(pair)));
        }
        const tempo::subtask_decomposition subtasks = tempo::find_subtasks(result);
        check_decomposition(result.problem, subtasks);
        REQUIRE(subtasks.ordered());
        ordered_splits += subtasks.subtasks.size() > 1 ? 1 : 0;
        if (n <= 4) {
            check_counts_multiply(result.problem, subtasks);
        }
    }
    CHECK(contradicted > 20);
    CHECK(ordered_splits > 100);
}

TEST_CASE("subtasks: subtask degree tables are the global degrees renumbered") {
    std::mt19937_64 random(11);
    problem domains(6);
    domains.assign(0, 3, relation::before);
    domains.assign(2, 3, relation::before);
    domains.assign(3, 5, relation::after);
    for (const std::size_t early : {0, 2, 5}) {
        for (const std::size_t late : {1, 4}) {
            domains.assign(early, late, relation::before);
        }
    }
    domains.assign(3, 1, relation::before);
    domains.assign(3, 4, relation::before);
    tempo::degree_table<interval_algebra> degrees(6);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t i = 0; i < 6; ++i) {
        for (std::size_t j = i + 1; j < 6; ++j) {
            for (const relation r : tempo::allen::all_relations) {
                degrees.set(i, j, r, unit(random));
            }
        }
    }
    const tempo::subtask_decomposition result = tempo::find_ordered_subtasks(domains);
    check_decomposition(domains, result);
    REQUIRE(result.subtasks.size() == 3);
    CHECK(result.subtasks[0].actions == std::vector<std::size_t>{0, 2, 5});
    CHECK(result.subtasks[1].actions == std::vector<std::size_t>{3});
    CHECK(result.subtasks[2].actions == std::vector<std::size_t>{1, 4});
    for (const tempo::subtask& part : result.subtasks) {
        const tempo::degree_table<interval_algebra> local = part.local_degrees(degrees);
        REQUIRE(local.variables() == part.actions.size());
        for (std::size_t a = 0; a < part.actions.size(); ++a) {
            for (std::size_t b = 0; b < part.actions.size(); ++b) {
                for (const relation r : tempo::allen::all_relations) {
                    if (a != b) {
                        CHECK(local(a, b, r) == degrees(part.actions[a], part.actions[b], r));
                    }
                }
            }
        }
    }
}

TEST_CASE("subtasks: bad options and inputs raise input_error naming them") {
    tempo::pair_observations observations({hand::left, hand::right});
    for (const double share :
         {0.5, 0.0, -1.0, 1.0000001, 2.0, std::numeric_limits<double>::quiet_NaN()}) {
        CHECK(tempo::testing::input_error_message([&] {
                  (void)tempo::pre_assign(observations, {.share = share});
              }) == "pre_assignment_options::share = " + tempo::format_number(share) +
                        " is not in (0.5, 1]");
    }
    CHECK_NOTHROW((void)tempo::pre_assign(observations, {.share = 1.0}));
    CHECK(tempo::testing::input_error_message([] {
              tempo::pair_observations wrong({hand::left, hand::right}, {"only one"});
          }) == "pair_observations: 1 labels for 2 actions (give one per action, or none)");
    CHECK(tempo::testing::input_error_message([&] {
              observations.observe(0, 2, relation::before);
          }).find("pair (0, 2)") != std::string::npos);
    CHECK(tempo::testing::input_error_message([&] {
              (void)observations.describe(2);
          }).find("action 2 is out of range") != std::string::npos);
    CHECK(tempo::testing::input_error_message([] {
              (void)tempo::find_subtasks(problem(3), {"a", "b"});
          }) == "find_subtasks: 2 action names for 3 actions (give one per action, or none)");
    problem emptied(3);
    emptied.restrict(2, 1, relation_set{});
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::find_subtasks(emptied, {"a", "b", "c"});
          }) == "find_subtasks: the pair b and c has no possible relation");
    const tempo::subtask_decomposition single = tempo::find_subtasks(problem(2));
    CHECK(tempo::testing::input_error_message([&] {
              (void)single.subtasks[0].global_action(2);
          }).find("local action 2 is out of range") != std::string::npos);
    CHECK(tempo::find_subtasks(problem(0)).subtasks.empty());
}

TEST_SUITE_END();

} // namespace tempo_tests::subtasks
