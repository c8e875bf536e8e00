// Runtime tests of the learning stage: action identity and occurrences, the kept share and
// its report, pair statistics against hand computations, crisp relations on exact
// constructions, fuzzy degrees against closed forms and clear or split data, the t-norms'
// laws, crisp shares, timing models on degenerate data, determinism under a seed, JSON round
// trips and every input_error path, and (when present) the KIT Bimanual Actions tasks 1-6.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "support/errors.hpp"
#include "support/kit_data.hpp"
#include "support/repetitions.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/io/bimacs.hpp"
#include "tempo/io/model_json.hpp"
#include "tempo/stats/gaussian.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/learning.hpp"
#include "tempo/task/pair_statistics.hpp"
#include "tempo/task/relation_assessment.hpp"
#include "tempo/task/timing_models.hpp"
#include "tempo/timing/relation_of.hpp"
#include "tempo/timing/timing_space.hpp"

namespace tempo_tests::learning {

TEST_SUITE_BEGIN("learning");

namespace {

using tempo::allen::relation;
using tempo::testing::input_error_message;

static_assert(tempo::action_identity<tempo::per_hand_identity>);
static_assert(tempo::action_identity<tempo::either_hand_identity>);
struct not_callable_identity {};
static_assert(!tempo::action_identity<not_callable_identity>);
struct unordered_key {
    int value;
};
struct unordered_identity {
    unordered_key operator()(tempo::hand, const tempo::action&, std::size_t) const { return {0}; }
};
static_assert(!tempo::action_identity<unordered_identity>);
static_assert(tempo::t_norm<tempo::minimum_t_norm>);
static_assert(tempo::t_norm<tempo::product_t_norm>);
static_assert(!tempo::t_norm<not_callable_identity>);

tempo::timed_action act(const std::string& verb, const std::string& object, double start,
                        double end) {
    return {{verb, object}, {start, end}};
}

tempo::demonstration demo(std::string name, std::vector<tempo::timed_action> left,
                          std::vector<tempo::timed_action> right) {
    return {std::move(name), std::move(left), std::move(right)};
}

/// Uniform in [0, 1) from the top 53 bits: the same draws under every standard library.
double uniform(std::mt19937_64& generator) { return double(generator() >> 11) * 0x1.0p-53; }

/// A task of `demos` demonstrations, each hand doing `per_hand` actions one after the other
/// with jittered lengths and gaps (some gaps 0: meets), and a per-demonstration tempo.
tempo::task_demonstrations synthetic_task(std::size_t demos, std::size_t per_hand,
                                          std::uint64_t seed) {
    std::mt19937_64 generator(seed);
    tempo::task_demonstrations task{"synthetic", {}};
    for (std::size_t d = 0; d < demos; ++d) {
        tempo::demonstration one;
        one.name = "demo " + std::to_string(d);
        const double tempo_scale = 0.8 + 0.4 * uniform(generator);
        for (const tempo::hand h : tempo::both_hands) {
            double now = h == tempo::hand::left ? 0.3 * uniform(generator) : 0.0;
            for (std::size_t k = 0; k < per_hand; ++k) {
                const double length =
                    tempo_scale * (1.0 + 0.5 * double(k % 3)) * (0.9 + 0.2 * uniform(generator));
                now += k % 4 == 0 ? 0.0 : tempo_scale * 0.3 * uniform(generator);
                one.of(h).push_back(act("verb" + std::to_string(k % 5),
                                        "object" + std::to_string(k), now, now + length));
                now += length;
            }
        }
        task.demonstrations.push_back(std::move(one));
    }
    return task;
}

/// a = [2, 4] and a b with relation r to it, every strict difference at least 0.5 s.
tempo::interval_pair construction(relation r) {
    constexpr std::array<tempo::interval, tempo::allen::relation_count> partners = {{
        {5, 7},
        {4, 6},
        {3, 5},
        {3, 4},
        {2.5, 3.5},
        {2, 3},
        {2, 4},
        {2, 5},
        {1, 5},
        {1, 4},
        {1, 3},
        {0, 2},
        {0, 1},
    }};
    return {{2, 4}, partners[tempo::allen::index(r)]};
}

/// The construction of r with every distinct endpoint value moved by the same random amount
/// in [−0.1, 0.1]: strict orders keep their sign, equal endpoints stay exactly equal.
tempo::interval_pair jittered(relation r, std::mt19937_64& generator) {
    const tempo::interval_pair exact = construction(r);
    const std::array<double, 4> ends = {exact.a.start, exact.a.end, exact.b.start, exact.b.end};
    std::array<double, 4> moved = ends;
    for (std::size_t i = 0; i < 4; ++i) {
        bool first_of_its_value = true;
        for (std::size_t j = 0; j < i; ++j) {
            if (ends[j] == ends[i]) {
                moved[i] = moved[j];
                first_of_its_value = false;
            }
        }
        if (first_of_its_value) {
            moved[i] = ends[i] + 0.2 * uniform(generator) - 0.1;
        }
    }
    return {{moved[0], moved[1]}, {moved[2], moved[3]}};
}

/// One demonstration per relation in `relations`: "a" by the left hand, "b" by the right.
tempo::task_demonstrations pair_task(const std::vector<relation>& relations, std::uint64_t seed,
                                     bool jitter) {
    std::mt19937_64 generator(seed);
    tempo::task_demonstrations task{"pair", {}};
    for (std::size_t d = 0; d < relations.size(); ++d) {
        const tempo::interval_pair ends =
            jitter ? jittered(relations[d], generator) : construction(relations[d]);
        task.demonstrations.push_back(
            demo("demo " + std::to_string(d), {{{"a", ""}, ends.a}}, {{{"b", ""}, ends.b}}));
    }
    return task;
}

/// The indices of "a" and "b" of a pair_task: kept actions are numbered by first appearance,
/// so b comes first when it starts earlier.
template <class Learned>
std::pair<std::size_t, std::size_t> pair_indices(const Learned& learned) {
    const std::optional<std::size_t> a = learned.actions.find({tempo::hand::left, "a", "", 0});
    const std::optional<std::size_t> b = learned.actions.find({tempo::hand::right, "b", "", 0});
    REQUIRE(a.has_value());
    REQUIRE(b.has_value());
    return {*a, *b};
}

/// Φ(x) by composite Simpson integration of the standard normal density from −12: an oracle
/// that shares nothing with the erfc closed form.
double normal_cdf_by_integration(double x) {
    const double from = -12.0;
    if (x <= from) {
        return 0.0;
    }
    const int steps = 20000;
    const double h = (x - from) / steps;
    const auto density = [](double t) {
        return std::exp(-0.5 * t * t) / std::sqrt(2.0 * std::numbers::pi);
    };
    double sum = density(from) + density(x);
    for (int i = 1; i < steps; ++i) {
        sum += (i % 2 == 1 ? 4.0 : 2.0) * density(from + i * h);
    }
    return sum * h / 3.0;
}

template <int D>
void require_same_mixture(const tempo::gaussian_mixture<D>& x,
                          const tempo::gaussian_mixture<D>& y) {
    REQUIRE(x.size() == y.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
        CHECK(x.weights()[k] == y.weights()[k]);
        CHECK(x.components()[k].mean() == y.components()[k].mean());
        CHECK(x.components()[k].covariance() == y.components()[k].covariance());
    }
}

void require_same_degrees(const tempo::degree_table<tempo::interval_algebra>& x,
                          const tempo::degree_table<tempo::interval_algebra>& y) {
    REQUIRE(x.variables() == y.variables());
    for (std::size_t pair = 0; pair < x.pairs().size(); ++pair) {
        for (const relation r : tempo::allen::all_relations) {
            CHECK(x.of_pair(pair, r) == y.of_pair(pair, r));
        }
    }
}

template <class Identity>
void require_same_learning(const tempo::task_statistics<Identity>& x,
                           const tempo::task_statistics<Identity>& y) {
    require_same_degrees(x.fuzzy.degrees, y.fuzzy.degrees);
    require_same_degrees(x.crisp, y.crisp);
    REQUIRE(x.timings.pairs().size() == y.timings.pairs().size());
    for (std::size_t at = 0; at < x.timings.pairs().size(); ++at) {
        require_same_mixture(x.timings.pairs()[at].mixture, y.timings.pairs()[at].mixture);
    }
    REQUIRE(x.timings.durations().size() == y.timings.durations().size());
    for (std::size_t at = 0; at < x.timings.durations().size(); ++at) {
        require_same_mixture(x.timings.durations()[at], y.timings.durations()[at]);
    }
}

/// Degrees in [0, 1] everywhere, and crisp shares summing to 1 over every observed pair.
template <class Identity>
void check_degree_invariants(const tempo::task_statistics<Identity>& learned) {
    for (std::size_t pair = 0; pair < learned.pairs.pairs().size(); ++pair) {
        double crisp_sum = 0.0;
        for (const relation r : tempo::allen::all_relations) {
            const double fuzzy = learned.fuzzy.degrees.of_pair(pair, r);
            const double crisp = learned.crisp.of_pair(pair, r);
            REQUIRE(fuzzy >= 0.0);
            REQUIRE(fuzzy <= 1.0);
            REQUIRE(crisp >= 0.0);
            REQUIRE(crisp <= 1.0);
            crisp_sum += crisp;
        }
        const bool observed =
            learned.pairs.observed_position(pair) != tempo::pair_statistics::unobserved_position;
        CHECK(crisp_sum == doctest::Approx(observed ? 1.0 : 0.0).epsilon(1e-12));
    }
}

} // namespace

TEST_CASE("learning: identity counts occurrences per hand in time order") {
    const tempo::task_demonstrations task{
        "cups",
        {demo("first",
              {act("grasp", "cup", 0, 1), act("pour", "cup", 1, 2), act("grasp", "cup", 3, 4)},
              {act("grasp", "cup", 0.5, 1.5)}),
         demo("second", {act("grasp", "cup", 1, 2)}, {act("grasp", "cup", 0, 0.5)})}};

    const tempo::action_set<> per_hand(task, 0.5);
    REQUIRE(per_hand.size() == 4);
    CHECK(per_hand[0].key == tempo::hand_action_key{tempo::hand::left, "grasp", "cup", 0});
    CHECK(per_hand[1].key == tempo::hand_action_key{tempo::hand::right, "grasp", "cup", 0});
    CHECK(per_hand[2].key == tempo::hand_action_key{tempo::hand::left, "pour", "cup", 0});
    CHECK(per_hand[3].key == tempo::hand_action_key{tempo::hand::left, "grasp", "cup", 1});
    CHECK(per_hand[3].label() == "left: grasp cup #1");
    CHECK(per_hand[0].demonstrations == 2);
    CHECK(per_hand[2].demonstrations == 1);
    const tempo::occurrence_table& seen = per_hand.occurrences();
    REQUIRE(seen(0, 3).has_value());
    CHECK(seen(0, 3)->position == 2);
    CHECK(seen(0, 3)->time == tempo::interval{3, 4});
    CHECK_FALSE(seen(1, 3).has_value());
    CHECK(seen(1, 1)->time == tempo::interval{0, 0.5});
    CHECK(per_hand[0].one_hand);
    CHECK(per_hand.find({tempo::hand::left, "pour", "cup", 0}) == std::optional<std::size_t>(2));
    CHECK_FALSE(per_hand.find({tempo::hand::left, "pour", "cup", 1}).has_value());

    // Ignoring the hand, occurrences count over both hands by start time.
    const tempo::action_set<tempo::either_hand_identity> either(task, 0.5);
    REQUIRE(either.size() == 4);
    CHECK(either[0].key == tempo::action_key{"grasp", "cup", 0});
    CHECK(either[1].key == tempo::action_key{"grasp", "cup", 1});
    CHECK(either[1].performer == tempo::hand::right);
    CHECK(either[2].key == tempo::action_key{"pour", "cup", 0});
    CHECK(either[3].key == tempo::action_key{"grasp", "cup", 2});
    // In "second" the right hand grasps first: the hands of grasps #0 and #1 swap.
    CHECK(either.occurrences()(1, 0)->performer == tempo::hand::right);
    CHECK(either.occurrences()(1, 1)->performer == tempo::hand::left);
    CHECK_FALSE(either[0].one_hand);
    CHECK_FALSE(either[1].one_hand);
    CHECK(either[2].one_hand);
    CHECK(either[3].demonstrations == 1);
}

TEST_CASE("learning: an identity that drops the occurrence is rejected by name") {
    struct verb_only {
        std::string operator()(tempo::hand, const tempo::action& what, std::size_t) const {
            return what.verb;
        }
    };
    static_assert(tempo::action_identity<verb_only>);
    const tempo::task_demonstrations task{
        "twice", {demo("take 3", {act("cut", "", 0, 1), act("cut", "", 1, 2)}, {})}};
    const std::string message =
        input_error_message([&] { static_cast<void>(tempo::action_set<verb_only>(task, 0.5)); });
    CHECK(message.find("demonstration \"take 3\", left hand, action 1") != std::string::npos);
    CHECK(message.find("same identity key") != std::string::npos);
}

TEST_CASE("learning: kept share keeps frequent actions and reports the rest") {
    const tempo::task_demonstrations task{"share",
                                          {demo("0", {act("x", "", 0, 1), act("y", "", 1, 2)}, {}),
                                           demo("1", {act("x", "", 0, 1)}, {act("z", "", 0, 1)}),
                                           demo("2", {act("x", "", 0, 1), act("y", "", 2, 3)}, {}),
                                           demo("3", {act("x", "", 0, 1)}, {})}};

    const tempo::action_set<> half(task);
    CHECK(half.required_demonstrations() == 2);
    REQUIRE(half.size() == 2);
    CHECK(half[0].what.verb == "x");
    CHECK(half[1].what.verb == "y");
    CHECK(half[1].demonstrations == 2);
    REQUIRE(half.left_out().size() == 1);
    CHECK(half.left_out()[0].what.verb == "z");
    CHECK(half.left_out()[0].performer == tempo::hand::right);
    CHECK(half.left_out()[0].demonstrations == 1);
    CHECK(half.occurrences().demonstrations() == 4);
    CHECK(half.occurrences().actions() == 2);
    CHECK(half.occurrences()(2, 1)->time == tempo::interval{2, 3});
    CHECK_FALSE(half.occurrences()(1, 1).has_value());

    const tempo::action_set<> most(task, 0.75);
    CHECK(most.required_demonstrations() == 3);
    REQUIRE(most.size() == 1);
    REQUIRE(most.left_out().size() == 2);
    CHECK(most.left_out()[0].what.verb == "y"); // first-appearance order
    CHECK(most.left_out()[1].what.verb == "z");

    const tempo::action_set<> all(task, 1.0);
    CHECK(all.size() == 1);
    const tempo::action_set<> any(task, 0.25, {}, tempo::alternatives::keep_all);
    CHECK(any.size() == 3);
    CHECK(any.left_out().empty());
    // By default, of two actions no demonstration performs together only the better supported
    // one stays.
    const tempo::action_set<> exclusive(task, 0.25);
    CHECK(exclusive.size() + exclusive.left_out().size() == 3);
    for (const auto& entry : exclusive.left_out()) {
        CHECK(entry.never_together_with.has_value());
    }

    // A share that is a rounded product keeps its intended count: 0.1 of 30 is 3.
    tempo::task_demonstrations thirty{"thirty", {}};
    for (int d = 0; d < 30; ++d) {
        thirty.demonstrations.push_back(
            demo(std::to_string(d), {act(d < 3 ? "rare" : "common", "", 0, 1)}, {}));
    }
    CHECK(tempo::action_set<>(thirty, 0.1).required_demonstrations() == 3);
    CHECK(tempo::action_set<>(thirty, 0.1, {}, tempo::alternatives::keep_all).size() == 2);
    CHECK(tempo::action_set<>(thirty, 0.1).size() == 1);
}

TEST_CASE("learning: keypoint differences and timings match a hand computation") {
    const tempo::task_demonstrations task{
        "hand computed",
        {demo("0", {act("a", "", 1.0, 3.5)}, {act("b", "", 2.0, 6.0)}),
         demo("1", {act("a", "", 0.0, 1.0), act("c", "", 4.0, 5.0)}, {}),
         demo("2", {act("a", "", 0.5, 2.0), act("c", "", 2.0, 2.5)}, {act("b", "", 0.25, 1.0)})}};
    const tempo::action_set<> actions(task, 0.5);
    REQUIRE(actions.size() == 3); // a (3), b (2), c (2)
    const tempo::pair_statistics statistics(actions.occurrences());
    CHECK(statistics.unobserved().empty());
    REQUIRE(statistics.observed().size() == 3);

    const tempo::observed_pair* ab = statistics.find(1, 0);
    REQUIRE(ab != nullptr);
    CHECK(ab->first == 0);
    CHECK(ab->second == 1);
    CHECK(ab->demonstrations == std::vector<std::size_t>{0, 2});
    const std::array<std::array<double, 4>, 2> expected = {{
        {1.0 - 2.0, 1.0 - 6.0, 3.5 - 2.0, 3.5 - 6.0},
        {0.5 - 0.25, 0.5 - 1.0, 2.0 - 0.25, 2.0 - 1.0},
    }};
    for (std::size_t n = 0; n < 2; ++n) {
        for (std::size_t k = 0; k < 4; ++k) {
            CHECK(ab->differences[k](Eigen::Index(n)) == expected[n][k]);
        }
    }
    const double root_half = std::sqrt(0.5);
    CHECK(ab->timings(0, 0) == doctest::Approx(2.5 * root_half).epsilon(1e-15));
    CHECK(ab->timings(1, 0) == doctest::Approx(4.0 * root_half).epsilon(1e-15));
    CHECK(ab->timings(2, 0) == doctest::Approx(4.0 - 2.25).epsilon(1e-15));
    CHECK(ab->relations == std::vector<relation>{relation::overlaps, relation::overlapped_by});
    CHECK(ab->same_hand == 0);

    const tempo::observed_pair* ac = statistics.find(0, 2);
    REQUIRE(ac != nullptr);
    CHECK(ac->demonstrations == std::vector<std::size_t>{1, 2});
    CHECK(ac->relations == std::vector<relation>{relation::before, relation::meets});
    CHECK(ac->same_hand == 2);
    const tempo::observed_pair* bc = statistics.find(1, 2);
    REQUIRE(bc != nullptr);
    CHECK(bc->demonstrations == std::vector<std::size_t>{2});
    CHECK(bc->differences[2](0) == 1.0 - 2.0);
}

TEST_CASE("learning: crisp relations of exact constructions") {
    std::vector<relation> relations(tempo::allen::all_relations.begin(),
                                    tempo::allen::all_relations.end());
    const tempo::task_demonstrations task = pair_task(relations, 1, false);
    const tempo::action_set<> actions(task);
    const tempo::pair_statistics statistics(actions.occurrences(), 0.0);
    const tempo::observed_pair* ab = statistics.find(0, 1);
    REQUIRE(ab != nullptr);
    CHECK(ab->relations == relations);
    const tempo::degree_table<tempo::interval_algebra> crisp =
        tempo::assess_relations_crisp(statistics);
    for (const relation r : tempo::allen::all_relations) {
        CHECK(crisp(0, 1, r) == doctest::Approx(1.0 / 13.0));
    }

    // Within the tolerance an endpoint measured one frame apart is the same endpoint.
    const tempo::task_demonstrations nearly{
        "nearly", {demo("0", {act("a", "", 0.0, 2.0)}, {act("b", "", 2.02, 3.0)})}};
    const tempo::action_set<> nearly_actions(nearly);
    CHECK(tempo::pair_statistics(nearly_actions.occurrences()).find(0, 1)->relations[0] ==
          relation::meets);
    CHECK(tempo::pair_statistics(nearly_actions.occurrences(), 0.01).find(0, 1)->relations[0] ==
          relation::before);
}

TEST_CASE("learning: fuzzy degrees single out a relation all demonstrations agree on") {
    for (const relation agreed : tempo::allen::all_relations) {
        CAPTURE(agreed);
        const tempo::task_demonstrations task =
            pair_task(std::vector<relation>(20, agreed), 7 + tempo::allen::index(agreed), true);
        const auto learned = tempo::learn(task);
        check_degree_invariants(learned);
        const auto [a, b] = pair_indices(learned);
        const double degree = learned.fuzzy.degrees(a, b, agreed);
        // An equality of exactly repeated endpoints is certain up to the variance floor.
        CHECK(degree > 0.9);
        for (const relation other : tempo::allen::all_relations) {
            if (other != agreed) {
                CAPTURE(other);
                CHECK(learned.fuzzy.degrees(a, b, other) < 0.1);
            }
        }
        CHECK(learned.crisp(a, b, agreed) == 1.0);
        // The converse orientation reads the converse relation.
        CHECK(learned.fuzzy.degrees(b, a, tempo::allen::converse(agreed)) == degree);
    }
}

TEST_CASE("learning: a 50/50 split between overlaps and during shows in both degrees") {
    std::vector<relation> relations(10, relation::overlaps);
    relations.insert(relations.end(), 10, relation::during);
    const auto learned = tempo::learn(pair_task(relations, 3, true));
    check_degree_invariants(learned);
    const auto [a, b] = pair_indices(learned);
    const double overlaps = learned.fuzzy.degrees(a, b, relation::overlaps);
    const double during = learned.fuzzy.degrees(a, b, relation::during);
    CHECK(overlaps == doctest::Approx(0.5).epsilon(0.2));
    CHECK(during == doctest::Approx(0.5).epsilon(0.2));
    for (const relation other : tempo::allen::all_relations) {
        if (other != relation::overlaps && other != relation::during) {
            CAPTURE(other);
            CHECK(learned.fuzzy.degrees(a, b, other) < std::min(overlaps, during));
        }
    }
    CHECK(learned.crisp(a, b, relation::overlaps) == 0.5);
    CHECK(learned.crisp(a, b, relation::during) == 0.5);
}

TEST_CASE("learning: sign degrees of a Gaussian match the normal CDF") {
    const double tolerance = 1.0 / 30.0;
    for (const double mean : {-0.1, -0.02, 0.0, 0.015, 0.3}) {
        for (const double deviation : {0.005, 0.02, 0.2}) {
            CAPTURE(mean);
            CAPTURE(deviation);
            const tempo::gaussian_mixture<1> single(
                {1.0}, {tempo::gaussian<1>(Eigen::Matrix<double, 1, 1>(mean),
                                           Eigen::Matrix<double, 1, 1>(deviation * deviation))});
            const tempo::sign_degrees signs = tempo::sign_degrees_of(single, tolerance);
            const double below = normal_cdf_by_integration((-tolerance - mean) / deviation);
            const double not_above = normal_cdf_by_integration((tolerance - mean) / deviation);
            CHECK(signs.less == doctest::Approx(below).epsilon(1e-9));
            CHECK(signs.equal == doctest::Approx(not_above - below).epsilon(1e-9));
            CHECK(signs.greater == doctest::Approx(1.0 - not_above).epsilon(1e-9));
            CHECK(signs.less + signs.equal + signs.greater == doctest::Approx(1.0).epsilon(1e-14));
        }
    }

    // A mixture's degrees are the weighted sums of its components'.
    const tempo::gaussian<1> left(Eigen::Matrix<double, 1, 1>(-0.05),
                                  Eigen::Matrix<double, 1, 1>(1e-4));
    const tempo::gaussian<1> right(Eigen::Matrix<double, 1, 1>(0.5),
                                   Eigen::Matrix<double, 1, 1>(0.01));
    const tempo::sign_degrees mixed =
        tempo::sign_degrees_of(tempo::gaussian_mixture<1>({0.3, 0.7}, {left, right}), tolerance);
    const tempo::sign_degrees only_left =
        tempo::sign_degrees_of(tempo::gaussian_mixture<1>({1.0}, {left}), tolerance);
    const tempo::sign_degrees only_right =
        tempo::sign_degrees_of(tempo::gaussian_mixture<1>({1.0}, {right}), tolerance);
    CHECK(mixed.less == doctest::Approx(0.3 * only_left.less + 0.7 * only_right.less));
    CHECK(mixed.equal == doctest::Approx(0.3 * only_left.equal + 0.7 * only_right.equal));
    CHECK(mixed.greater == doctest::Approx(0.3 * only_left.greater + 0.7 * only_right.greater));

    // A relation's degree is the t-norm over its sign pattern.
    const std::array<tempo::sign_degrees, 4> keypoints = {
        {{0.7, 0.2, 0.1}, {0.9, 0.05, 0.05}, {0.1, 0.3, 0.6}, {0.8, 0.15, 0.05}}};
    const std::array<double, 13> minimum = tempo::relation_degrees(keypoints);
    const std::array<double, 13> product =
        tempo::relation_degrees(keypoints, tempo::product_t_norm{});
    CHECK(minimum[tempo::allen::index(relation::overlaps)] == 0.6);
    CHECK(product[tempo::allen::index(relation::overlaps)] ==
          doctest::Approx(0.7 * 0.9 * 0.6 * 0.8));
    CHECK(minimum[tempo::allen::index(relation::meets)] == 0.3);
    CHECK(minimum[tempo::allen::index(relation::equals)] == 0.15);
    CHECK(product[tempo::allen::index(relation::after)] ==
          doctest::Approx(0.1 * 0.05 * 0.6 * 0.05));
}

TEST_CASE("learning: one demonstration gives the closed form with the variance floor") {
    const tempo::task_demonstrations task{
        "once", {demo("0", {act("a", "", 1.0, 2.0)}, {act("b", "", 2.02, 4.0)})}};
    const auto learned = tempo::learn(task);
    const std::array<double, 4> differences = {1.0 - 2.02, 1.0 - 4.0, 2.0 - 2.02, 2.0 - 4.0};
    const double deviation = std::sqrt(tempo::default_variance_floor);
    const double tolerance = tempo::default_tolerance;
    for (std::size_t k = 0; k < 4; ++k) {
        CAPTURE(k);
        const tempo::keypoint_model& model = learned.fuzzy.keypoint(0, k);
        REQUIRE(model.mixture.size() == 1);
        CHECK(model.mixture.components()[0].mean()(0) ==
              doctest::Approx(differences[k]).epsilon(1e-12));
        CHECK(model.mixture.components()[0].covariance()(0, 0) ==
              doctest::Approx(tempo::default_variance_floor).epsilon(1e-9));
        const double below = normal_cdf_by_integration((-tolerance - differences[k]) / deviation);
        const double not_above =
            normal_cdf_by_integration((tolerance - differences[k]) / deviation);
        CHECK(model.signs.less == doctest::Approx(below).epsilon(1e-7));
        CHECK(model.signs.greater == doctest::Approx(1.0 - not_above).epsilon(1e-7));
    }
    // 0.02 s apart is within one frame: meets, to the degree the floor allows.
    const double meets = learned.fuzzy.degrees(0, 1, relation::meets);
    CHECK(meets == learned.fuzzy.keypoint(0, 2).signs.equal);
    CHECK(meets > 0.75);
}

TEST_CASE("learning: the t-norms obey their laws and product never exceeds minimum") {
    const tempo::minimum_t_norm minimum;
    const tempo::product_t_norm product;
    const std::array<double, 6> grid = {0.0, 0.1, 0.25, 0.5, 0.9, 1.0};
    for (const double x : grid) {
        CHECK(minimum(x, 1.0) == x);
        CHECK(product(x, 1.0) == x);
        for (const double y : grid) {
            CHECK(minimum(x, y) == minimum(y, x));
            CHECK(product(x, y) == product(y, x));
            CHECK(product(x, y) <= minimum(x, y));
            for (const double z : grid) {
                CHECK(minimum(minimum(x, y), z) == minimum(x, minimum(y, z)));
                CHECK(product(product(x, y), z) == doctest::Approx(product(x, product(y, z))));
                if (y <= z) {
                    CHECK(minimum(x, y) <= minimum(x, z));
                    CHECK(product(x, y) <= product(x, z));
                }
            }
        }
    }

    const tempo::task_demonstrations task = synthetic_task(12, 4, 5);
    tempo::learning_options options;
    const auto with_minimum = tempo::learn(task, options);
    const auto with_product =
        tempo::learn(task, options,
                     tempo::learning_policies<tempo::per_hand_identity, tempo::fuzzy_assessor,
                                              tempo::product_t_norm>{});
    check_degree_invariants(with_product);
    for (std::size_t pair = 0; pair < with_minimum.pairs.pairs().size(); ++pair) {
        for (const relation r : tempo::allen::all_relations) {
            CHECK(with_product.fuzzy.degrees.of_pair(pair, r) <=
                  with_minimum.fuzzy.degrees.of_pair(pair, r));
        }
    }
}

TEST_CASE("learning: crisp shares count relation_of over the demonstrations") {
    const tempo::task_demonstrations task = synthetic_task(15, 5, 11);
    const auto learned = tempo::learn(task);
    check_degree_invariants(learned);
    const tempo::occurrence_table& seen = learned.actions.occurrences();
    std::size_t in_all = 0;
    for (const tempo::observed_pair& samples : learned.pairs.observed()) {
        std::array<std::size_t, 13> counts{};
        std::size_t together = 0;
        for (std::size_t d = 0; d < seen.demonstrations(); ++d) {
            if (seen(d, samples.first) && seen(d, samples.second)) {
                ++together;
                ++counts[tempo::allen::index(tempo::allen::relation_of(
                    seen(d, samples.first)->time, seen(d, samples.second)->time,
                    tempo::default_tolerance))];
            }
        }
        REQUIRE(together == samples.size());
        in_all += together == seen.demonstrations() ? 1 : 0;
        double sum = 0.0;
        for (const relation r : tempo::allen::all_relations) {
            const double share = learned.crisp(samples.first, samples.second, r);
            CHECK(share == double(counts[tempo::allen::index(r)]) / double(together));
            sum += share;
        }
        CHECK(sum == doctest::Approx(1.0).epsilon(1e-12));
    }
    CHECK(in_all == learned.pairs.observed().size());
    require_same_degrees(learned.degrees(), learned.fuzzy.degrees);
    const auto crisp_learned = tempo::learn(
        task, {},
        tempo::learning_policies<tempo::per_hand_identity, tempo::crisp_share_assessor>{});
    require_same_degrees(crisp_learned.degrees(), crisp_learned.crisp);
    // Gated: the fuzzy degree where some demonstration shows the relation, 0 elsewhere.
    const auto gated = tempo::learn(
        task, {},
        tempo::learning_policies<tempo::per_hand_identity, tempo::shown_fuzzy_assessor>{});
    std::size_t zeroed = 0;
    for (std::size_t i = 0; i < gated.actions.size(); ++i) {
        for (std::size_t j = i + 1; j < gated.actions.size(); ++j) {
            for (const relation r : tempo::allen::all_relations) {
                const bool shown = gated.crisp(i, j, r) > 0.0;
                CHECK(gated.degrees()(i, j, r) == (shown ? gated.fuzzy.degrees(i, j, r) : 0.0));
                CHECK(gated.degrees()(j, i, tempo::allen::converse(r)) == gated.degrees()(i, j, r));
                zeroed += !shown && gated.fuzzy.degrees(i, j, r) > 0.0 ? 1 : 0;
            }
        }
    }
    // The synthetic task's mixtures do give relations nobody shows a degree: the gate works.
    CHECK(zeroed > 0);
}

TEST_CASE("learning: pairs never observed together have zero degrees and no timing model") {
    const tempo::task_demonstrations task{
        "apart",
        {demo("0", {act("a", "", 0, 1)}, {}), demo("1", {act("a", "", 0, 1.5)}, {}),
         demo("2", {}, {act("b", "", 0, 2)}), demo("3", {}, {act("b", "", 0.5, 2)})}};
    // Alternatives kept on purpose: by default only one of the two would be.
    const auto learned = tempo::learn(task, {.alternatives = tempo::alternatives::keep_all});
    REQUIRE(learned.actions.size() == 2);
    CHECK(tempo::learn(task).actions.size() == 1);
    CHECK(learned.pairs.observed().empty());
    REQUIRE(learned.pairs.unobserved().size() == 1);
    CHECK(learned.pairs.unobserved()[0] == std::pair<std::size_t, std::size_t>{0, 1});
    CHECK(learned.pairs.find(0, 1) == nullptr);
    CHECK(learned.timings.find(0, 1) == nullptr);
    for (const relation r : tempo::allen::all_relations) {
        CHECK(learned.fuzzy.degrees(0, 1, r) == 0.0);
        CHECK(learned.crisp(0, 1, r) == 0.0);
    }
    CHECK(learned.timings.durations().size() == 2);
}

TEST_CASE("learning: timing models of one sample and of identical samples") {
    tempo::task_demonstrations task{
        "degenerate",
        {demo("0", {act("a", "", 1, 2), act("c", "", 3, 4)}, {act("b", "", 1.5, 3)})}};
    for (int d = 1; d < 5; ++d) {
        task.demonstrations.push_back(
            demo(std::to_string(d), {act("a", "", 1, 2)}, {act("b", "", 1.5, 3)}));
    }
    const auto learned = tempo::learn(task, {.kept_share = 0.2});
    REQUIRE(learned.actions.size() == 3);
    const double regularization = tempo::learning_options{}.timing_regularization;

    const tempo::pair_timing_model* identical = learned.timings.find(1, 0);
    REQUIRE(identical != nullptr);
    CHECK(identical->first == 0);
    REQUIRE(identical->mixture.size() == 1);
    const tempo::timing3 expected =
        tempo::to_timing3(tempo::interval{1, 2}, tempo::interval{1.5, 3});
    CHECK((identical->mixture.components()[0].mean() - expected).norm() < 1e-12);
    const Eigen::Matrix3d covariance = identical->mixture.components()[0].covariance();
    CHECK((covariance - regularization * Eigen::Matrix3d::Identity()).norm() < 1e-12);

    const tempo::pair_timing_model* once = learned.timings.find(0, 2);
    REQUIRE(once != nullptr);
    REQUIRE(once->mixture.size() == 1);
    CHECK(std::isfinite(once->mixture.log_density(once->mixture.components()[0].mean())));
    CHECK(learned.timings.duration(2).size() == 1);
    CHECK(learned.timings.duration(0).components()[0].mean()(0) == doctest::Approx(1.0));
    check_degree_invariants(learned);
}

TEST_CASE("learning: results are deterministic under a seed") {
    const tempo::task_demonstrations task = synthetic_task(20, 6, 21);
    tempo::learning_options options;
    options.seed = 42;
    const auto first = tempo::learn(task, options);
    const auto second = tempo::learn(task, options);
    require_same_learning(first, second);
    options.seed = 43;
    const auto other_seed = tempo::learn(task, options);
    check_degree_invariants(other_seed);

    // The same fits whether the assessment runs inside learn or on its own.
    const tempo::fuzzy_relation_assessment alone =
        tempo::assess_relations_fuzzy(first.pairs, {.restarts = options.restarts, .seed = 42});
    require_same_degrees(alone.degrees, first.fuzzy.degrees);
}

// How long this takes is benchmarks/learning.cpp's learn_synthetic_task, not a test's business.
TEST_CASE("learning: a task of KIT task 5's size learns every pair of its 30 actions") {
    const tempo::task_demonstrations task = synthetic_task(60, 15, 7);
    const auto learned = tempo::learn(task);
    CHECK(learned.actions.size() == 30);
    CHECK(learned.pairs.observed().size() == 435);
    CHECK(learned.timings.pairs().size() == 435);
    check_degree_invariants(learned);
}

TEST_CASE("learning: bad options and inputs name what is wrong") {
    const tempo::task_demonstrations task = synthetic_task(3, 2, 1);
    const auto learn_message = [&](tempo::learning_options options) {
        return input_error_message([&] { static_cast<void>(tempo::learn(task, options)); });
    };
    const auto names = [](const std::string& message, const std::string& what) {
        CAPTURE(message);
        CHECK(message.find(what) != std::string::npos);
    };
    names(input_error_message(
              [] { static_cast<void>(tempo::learn(tempo::task_demonstrations{"empty", {}})); }),
          "task \"empty\" has no demonstrations");
    for (const double share : {0.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
        names(learn_message({.kept_share = share}), "learning_options.kept_share = ");
    }
    names(learn_message({.tolerance = -1.0}), "learning_options.tolerance = -1");
    names(learn_message({.tolerance = std::numeric_limits<double>::infinity()}),
          "learning_options.tolerance = inf");
    names(learn_message({.max_components = 0}), "learning_options.max_components = 0");
    names(learn_message({.variance_floor = 0.0}), "learning_options.variance_floor = 0");
    names(learn_message({.timing_regularization = -1e-4}),
          "learning_options.timing_regularization = -");
    names(learn_message({.restarts = 0}), "learning_options.restarts = 0");
    names(learn_message({.convergence = -1.0}), "learning_options.convergence = -1");

    tempo::task_demonstrations overlapping = task;
    overlapping.demonstrations[1].left[1].time.start = 0.0;
    names(input_error_message([&] { static_cast<void>(tempo::learn(overlapping)); }),
          "demonstration \"demo 1\", left hand, action 1");

    names(input_error_message([&] { static_cast<void>(tempo::action_set<>(task, 2.0)); }),
          "action_set: kept_share = 2");
    const tempo::action_set<> actions(task);
    names(input_error_message([&] { static_cast<void>(actions[actions.size()]); }),
          "action_set: action 4 is out of range");
    names(input_error_message([&] { static_cast<void>(actions.occurrences().at(3, 0)); }),
          "(demonstration 3, action 0) is out of range");
    names(input_error_message(
              [&] { static_cast<void>(tempo::pair_statistics(actions.occurrences(), -0.5)); }),
          "pair_statistics: tolerance = -0.5");
    const tempo::pair_statistics statistics(actions.occurrences());
    names(input_error_message([&] { static_cast<void>(statistics.find(1, 1)); }),
          "pair (1, 1) is not a pair");
    names(input_error_message([&] {
              static_cast<void>(tempo::assess_relations_fuzzy(statistics, {.max_components = 0}));
          }),
          "fuzzy_assessment_options.max_components = 0");
    names(input_error_message([&] {
              static_cast<void>(
                  tempo::assess_relations_fuzzy(statistics, {.variance_floor = -1.0}));
          }),
          "fuzzy_assessment_options.variance_floor = -1");
    names(input_error_message([&] {
              static_cast<void>(tempo::fit_timing_models(actions.occurrences(), statistics,
                                                         {.max_components = 0}));
          }),
          "timing_model_options.max_components = 0");
    names(input_error_message([&] {
              static_cast<void>(tempo::fit_timing_models(actions.occurrences(), statistics,
                                                         {.regularization = 0.0}));
          }),
          "timing_model_options.regularization = 0");
    names(input_error_message([&] {
              static_cast<void>(
                  tempo::fit_timing_models(tempo::occurrence_table(3, 2), statistics));
          }),
          "occurrence table has 2 actions but the pair statistics have 4");
    names(input_error_message([&] {
              static_cast<void>(
                  tempo::fit_timing_models(tempo::occurrence_table(3, 4),
                                           tempo::pair_statistics(tempo::occurrence_table(3, 4))));
          }),
          "action 0 appears in no demonstration");

    const auto learned = tempo::learn(task);
    names(input_error_message([&] { static_cast<void>(learned.fuzzy.keypoint(0, 4)); }),
          "keypoint 4 of observed pair 0 is out of range");
    names(input_error_message([&] { static_cast<void>(learned.timings.duration(9)); }),
          "timing_models: action 9 is out of range");
    const tempo::gaussian_mixture<1> duration = learned.timings.duration(0);
    const tempo::gaussian_mixture<3> timing = learned.timings.pairs()[0].mixture;
    names(input_error_message([&] { static_cast<void>(tempo::timing_models(2, {}, {duration})); }),
          "1 duration models for 2 actions");
    names(input_error_message([&] {
              static_cast<void>(tempo::timing_models(2, {{1, 0, timing}}, {duration, duration}));
          }),
          "pair model 0 is for actions (1, 0)");
    names(input_error_message([&] {
              static_cast<void>(
                  tempo::timing_models(2, {{0, 1, timing}, {0, 1, timing}}, {duration, duration}));
          }),
          "pair model 1 repeats the pair (0, 1) of pair model 0");
}

TEST_CASE("learning: JSON of models and degree tables reads back exactly") {
    const auto learned = tempo::learn(synthetic_task(10, 4, 3));
    const std::string timing_text = tempo::to_json(learned.timings).dump();
    const tempo::timing_models timings = tempo::parse_timing_models(timing_text, "timings.json");
    REQUIRE(timings.actions() == learned.timings.actions());
    REQUIRE(timings.pairs().size() == learned.timings.pairs().size());
    for (std::size_t at = 0; at < timings.pairs().size(); ++at) {
        CHECK(timings.pairs()[at].first == learned.timings.pairs()[at].first);
        CHECK(timings.pairs()[at].second == learned.timings.pairs()[at].second);
        require_same_mixture(timings.pairs()[at].mixture, learned.timings.pairs()[at].mixture);
    }
    for (std::size_t action = 0; action < timings.actions(); ++action) {
        require_same_mixture(timings.duration(action), learned.timings.duration(action));
    }
    CHECK(tempo::to_json(timings).dump() == timing_text);

    for (const auto* table : {&learned.fuzzy.degrees, &learned.crisp}) {
        const std::string text = tempo::to_json(*table).dump(2);
        require_same_degrees(tempo::parse_degree_table(text, "degrees.json"), *table);
    }

    // Doubles whose shortest decimal form is long read back bit for bit.
    std::mt19937_64 generator(9);
    std::vector<double> weights;
    std::vector<tempo::gaussian<2>> components;
    for (int k = 0; k < 3; ++k) {
        const double a = uniform(generator) + 0.1;
        const double b = uniform(generator) * 1e-3;
        Eigen::Matrix2d covariance;
        covariance << a, b, b, a * (1.0 + uniform(generator)) + 1e-17;
        components.emplace_back(Eigen::Vector2d(uniform(generator) * 1e-7, 1.0 / 3.0 + k),
                                covariance);
        weights.push_back(k == 2 ? 1.0 - weights[0] - weights[1] : 0.1 + 0.2 * uniform(generator));
    }
    const tempo::gaussian_mixture<2> mixture(weights, components);
    const nlohmann::json document = nlohmann::json::parse(tempo::to_json(mixture).dump());
    require_same_mixture(tempo::mixture_from_json<2>(document), mixture);
}

TEST_CASE("learning: malformed model JSON names the source and the pointer") {
    const auto learned = tempo::learn(synthetic_task(4, 2, 3));
    const nlohmann::json timings = tempo::to_json(learned.timings);
    const nlohmann::json degrees = tempo::to_json(learned.crisp);
    const auto timing_error = [](const nlohmann::json& document) {
        return input_error_message(
            [&] { static_cast<void>(tempo::timing_models_from_json(document, "model.json")); });
    };
    const auto degree_error = [](const nlohmann::json& document) {
        return input_error_message(
            [&] { static_cast<void>(tempo::degree_table_from_json(document, "degrees.json")); });
    };
    const auto edited = [](nlohmann::json document, const std::string& pointer,
                           const nlohmann::json& value) {
        document[nlohmann::json::json_pointer(pointer)] = value;
        return document;
    };
    const auto names = [](const std::string& message, const std::string& what) {
        CAPTURE(message);
        CHECK(message.find(what) != std::string::npos);
    };

    names(timing_error(edited(timings, "/pairs/0/mixture/covariances/0/1/2", "x")),
          "model.json: /pairs/0/mixture/covariances/0/1/2: expected a number, got string");
    names(timing_error(edited(timings, "/pairs/0/mixture/dimension", 2)),
          "/pairs/0/mixture/dimension: expected 3, got 2");
    names(timing_error(edited(timings, "/pairs/0/mixture/weights/0", 2.0)),
          "/pairs/0/mixture/weights: gaussian_mixture: weights");
    names(timing_error(edited(timings, "/durations/1/covariances/0/0/0", -1.0)),
          "/durations/1/covariances/0: gaussian: covariance");
    // Subnormal: positive, factorisable, but its inverse is inf.
    names(timing_error(edited(timings, "/durations/1/covariances/0/0/0", 1e-310)),
          "/durations/1/covariances/0: gaussian: covariance [[1e-310]] is too close to singular");
    names(timing_error(edited(timings, "/pairs/0/mixture/means/0", nlohmann::json::array({1, 2}))),
          "/pairs/0/mixture/means/0: expected 3 entries, got 2");
    names(timing_error(edited(timings, "/pairs/1/second", 1)),
          "repeats the pair (0, 1) of /pairs/0");
    names(timing_error(edited(timings, "/pairs/0/second", 7)),
          "/pairs/0/second: 7 is out of range (4 actions)");
    names(timing_error(edited(timings, "/pairs/0/first", -1)),
          "/pairs/0/first: expected a non-negative integer");
    names(timing_error(edited(timings, "/actions", 5)), "/durations: expected 5 entries, got 4");
    names(timing_error(edited(timings, "/version", 2)), "/version: unsupported version 2");
    names(timing_error(edited(timings, "/format", "tempo.degree_table")), "/format: expected");
    names(timing_error(edited(timings, "/colour", "red")), "top level: unknown member \"colour\"");
    nlohmann::json no_pairs = timings;
    no_pairs.erase("pairs");
    names(timing_error(no_pairs), "top level: missing member \"pairs\"");
    names(timing_error(nlohmann::json::array()), "top level: expected an object, got array");
    names(input_error_message(
              [] { static_cast<void>(tempo::parse_timing_models("{\"actions\": ", "cut.json")); }),
          "cut.json: invalid JSON at byte");

    names(degree_error(edited(degrees, "/pairs/2/degrees/4", 1.5)),
          "degrees.json: /pairs/2/degrees/4: the degree 1.5 of \"di\" is not in [0, 1]");
    names(degree_error(edited(degrees, "/relations/1", "o")), "/relations/1: expected \"m\"");
    names(degree_error(edited(degrees, "/pairs/1/second", 1)), "/pairs/1: repeats the pair (0, 1)");
    names(degree_error(edited(degrees, "/pairs/0/degrees", nlohmann::json::array({0.5}))),
          "/pairs/0/degrees: expected 13 entries, got 1");
    nlohmann::json short_table = degrees;
    short_table["pairs"].erase(0);
    names(degree_error(short_table), "/pairs: 5 pairs listed, but 4 variables need every pair");
    names(degree_error(edited(degrees, "/variables", 1000000000)), "/pairs: 6 pairs listed");
}

namespace {

/// Every KIT task from one source learns degrees in [0, 1], the same twice under a seed. The
/// second learning repeats the determinism property (tested on its own above), so a build with
/// fewer repetitions checks it on the last tasks only.
void check_kit_learning(bool from_segments) {
    const std::optional<std::filesystem::path> root = tempo::testing::kit_data();
    if (!root) {
        return;
    }
    const std::filesystem::path ground_truth = *root / "reconstructed_ground_truth";
    const std::filesystem::path segments = *root / "segments.csv";
    const std::string source = from_segments ? "segments.csv" : "ground truth";
    for (int task_number = 1; task_number <= 6; ++task_number) {
        CAPTURE(task_number);
        const tempo::task_demonstrations task =
            from_segments ? tempo::load_bimacs_segments(segments, task_number)
                          : tempo::load_bimacs_ground_truth(ground_truth, task_number);
        tempo::learning_options options;
        options.seed = 5;
        const auto learned = tempo::learn(task, options);
        CHECK(learned.actions.size() > 1);
        check_degree_invariants(learned);
        if (task_number > 6 - static_cast<int>(tempo::testing::repetitions(6))) {
            require_same_learning(learned, tempo::learn(task, options));
        }
        MESSAGE("KIT task " << task_number << " (" << source << "): " << task.demonstrations.size()
                            << " demonstrations, " << learned.actions.size() << " kept actions ("
                            << learned.actions.left_out().size() << " left out), "
                            << learned.pairs.observed().size() << " observed pairs, "
                            << learned.pairs.unobserved().size() << " never together");
    }
}

} // namespace

// One test case per source, so that a parallel test run spreads them over its cores. The
// official ground truth names no objects; segments.csv adds the curated ones.
TEST_CASE("learning: KIT Bimanual Actions tasks 1-6 (ground truth) give degrees in [0, 1] "
          "deterministically") {
    check_kit_learning(false);
}

TEST_CASE("learning: KIT Bimanual Actions tasks 1-6 (segments.csv) give degrees in [0, 1] "
          "deterministically") {
    check_kit_learning(true);
}

TEST_SUITE_END();

} // namespace tempo_tests::learning
