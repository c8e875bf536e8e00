// Runtime tests of task/correspondence.hpp, stats/clustering.hpp and task/modes.hpp.
// Correspondence: aligning the demonstrations keys the same step alike in every demonstration
// whatever others insert or skip; a demonstration recorded with the hands swapped is found and
// mirrored (and the majority keeps its hands); the result does not depend on the order of the
// demonstrations; action_set applies a sequence identity and refuses one that does not key
// every action. Clustering: average linkage agrees with a from-scratch recomputation of every
// cluster distance; the adjusted Rand index has its published values. Modes: two ways of doing
// a task are recovered exactly, also with noise and in any input order; the KIT tasks' modes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tempo/io/bimacs.hpp"
#include "tempo/io/modes_json.hpp"
#include "tempo/stats/clustering.hpp"
#include "tempo/synth/either_hand_task.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/synth/task_model.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/correspondence.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/modes.hpp"

#include "support/kit_data.hpp"

namespace tempo_tests::correspondence {

TEST_SUITE_BEGIN("correspondence");

namespace {

using tempo::hand;

/// A demonstration whose hands perform `left` and `right` (verbs on one object), one second
/// each with a second between.
tempo::demonstration sequential(const std::string& name, const std::vector<std::string>& left,
                                const std::vector<std::string>& right) {
    tempo::demonstration demo{name, {}, {}};
    for (std::size_t i = 0; i < left.size(); ++i) {
        demo.left.push_back({{left[i], "cup"}, {2.0 * double(i), 2.0 * double(i) + 1.0}});
    }
    for (std::size_t i = 0; i < right.size(); ++i) {
        demo.right.push_back({{right[i], "bowl"}, {2.0 * double(i), 2.0 * double(i) + 1.0}});
    }
    return demo;
}

const std::vector<std::string> cup_steps{"approach", "lift", "pour", "place", "retreat", "wipe"};
const std::vector<std::string> bowl_steps{"grasp", "hold", "stir", "release", "wave"};

/// `count` demonstrations of two fixed sequences of distinct verbs (by default the cup steps
/// on the left, the bowl steps on the right), each action skipped with probability one in
/// eight.
tempo::task_demonstrations with_skips(std::size_t count, std::mt19937_64& random,
                                      const std::vector<std::string>& left = cup_steps,
                                      const std::vector<std::string>& right = bowl_steps,
                                      const std::string& name = "demo_") {
    std::uniform_int_distribution<int> eighth(0, 7);
    tempo::task_demonstrations task{"skips", {}};
    for (std::size_t d = 0; d < count; ++d) {
        std::vector<std::string> kept_left;
        std::vector<std::string> kept_right;
        for (const std::string& verb : left) {
            if (eighth(random) != 0) {
                kept_left.push_back(verb);
            }
        }
        for (const std::string& verb : right) {
            if (eighth(random) != 0) {
                kept_right.push_back(verb);
            }
        }
        task.demonstrations.push_back(sequential(name + std::to_string(d), kept_left, kept_right));
    }
    return task;
}

std::vector<tempo::demonstration_keys<tempo::hand_action_key>> aligned_keys(
    const tempo::task_demonstrations& task) {
    return tempo::aligned_identity{}.keys(task);
}

/// A task without repeated steps: every aligned key is the per-hand key of the first
/// occurrence.
void check_keys_are_per_hand(const tempo::task_demonstrations& task) {
    const auto keys = aligned_keys(task);
    REQUIRE(keys.size() == task.demonstrations.size());
    for (std::size_t d = 0; d < keys.size(); ++d) {
        for (const hand h : tempo::both_hands) {
            const auto& actions = task.demonstrations[d].of(h);
            REQUIRE(keys[d].of(h).size() == actions.size());
            for (std::size_t p = 0; p < actions.size(); ++p) {
                CHECK(keys[d].of(h)[p].key == tempo::per_hand_identity{}(h, actions[p].what, 0));
                CHECK(keys[d].of(h)[p].occurrence == 0);
            }
        }
    }
}

} // namespace

TEST_CASE("correspondence: without repeated steps the aligned keys are the per-hand keys") {
    std::mt19937_64 random(3);
    const tempo::task_demonstrations task = with_skips(30, random);
    check_keys_are_per_hand(task);
}

TEST_CASE("correspondence: an inserted action changes no other action's key") {
    std::mt19937_64 random(5);
    for (int instance = 0; instance < 40; ++instance) {
        CAPTURE(instance);
        const tempo::task_demonstrations task = with_skips(20, random);
        const auto before = aligned_keys(task);
        // Insert a step of a kind already performed, but not next to one of its kind (two
        // adjacent steps of one kind are the one ambiguous case).
        tempo::task_demonstrations inserted = task;
        std::uniform_int_distribution<std::size_t> pick(0, task.demonstrations.size() - 1);
        const std::size_t target = pick(random);
        std::vector<tempo::timed_action>& left = inserted.demonstrations[target].left;
        if (left.size() < 2) {
            continue;
        }
        std::uniform_int_distribution<std::size_t> where(1, left.size() - 1);
        const std::size_t at = where(random);
        const tempo::action copy = left[(at + left.size() / 2) % left.size()].what;
        if (copy == left[at - 1].what || copy == left[at].what) {
            continue;
        }
        // Times stay ordered: every later action moves by 2 s.
        for (std::size_t p = at; p < left.size(); ++p) {
            left[p].time = {left[p].time.start + 2.0, left[p].time.end + 2.0};
        }
        left.insert(
            left.begin() + static_cast<std::ptrdiff_t>(at),
            tempo::timed_action{copy, {left[at - 1].time.end + 0.5, left[at - 1].time.end + 1.5}});
        const auto after = aligned_keys(inserted);
        for (std::size_t d = 0; d < task.demonstrations.size(); ++d) {
            for (const hand h : tempo::both_hands) {
                std::vector<tempo::keyed_action<tempo::hand_action_key>> expected = after[d].of(h);
                if (d == target && h == hand::left) {
                    CHECK(expected[at].key.occurrence == 1);
                    expected.erase(expected.begin() + static_cast<std::ptrdiff_t>(at));
                }
                REQUIRE(expected.size() == before[d].of(h).size());
                for (std::size_t p = 0; p < expected.size(); ++p) {
                    CHECK(expected[p].key == before[d].of(h)[p].key);
                }
            }
        }
    }
}

TEST_CASE("correspondence: demonstrations recorded with the hands swapped are mirrored") {
    std::mt19937_64 random(7);
    for (const std::size_t swapped_count : {std::size_t{0}, std::size_t{3}, std::size_t{14}}) {
        CAPTURE(swapped_count);
        tempo::task_demonstrations task = with_skips(20, random);
        for (std::size_t d = 0; d < swapped_count; ++d) {
            task.demonstrations[d] = tempo::mirrored(task.demonstrations[d]);
        }
        const tempo::action_alignment alignment = tempo::align_actions(task, true);
        REQUIRE(alignment.mirrored.size() == task.demonstrations.size());
        // Fewer than half swapped: those are mirrored; more than half: the others are, so
        // that the hands are named as most demonstrations use them.
        const bool minority = 2 * swapped_count <= task.demonstrations.size();
        for (std::size_t d = 0; d < task.demonstrations.size(); ++d) {
            CAPTURE(d);
            CHECK(alignment.mirrored[d] == ((d < swapped_count) == minority));
        }
        // Once oriented, every demonstration's left hand performs the cup steps.
        const tempo::task_demonstrations oriented = tempo::oriented(task, alignment);
        const std::string left_object = minority ? "cup" : "bowl";
        for (const tempo::demonstration& demo : oriented.demonstrations) {
            for (const tempo::timed_action& step : demo.left) {
                CHECK(step.what.object == left_object);
            }
        }
        CHECK_FALSE(tempo::align_actions(task, false).mirrored_count() > 0);
    }
}

TEST_CASE("correspondence: the keys do not depend on the order of the demonstrations") {
    std::mt19937_64 random(11);
    for (int instance = 0; instance < 10; ++instance) {
        tempo::task_demonstrations task = with_skips(25, random);
        // Repeated steps make the alignment's choices matter.
        for (std::size_t d = 0; d < task.demonstrations.size(); d += 3) {
            std::vector<tempo::timed_action>& right = task.demonstrations[d].right;
            const double end = right.empty() ? 0.0 : right.back().time.end;
            right.push_back({{"grasp", "bowl"}, {end + 1.0, end + 2.0}});
        }
        std::vector<std::size_t> permutation(task.demonstrations.size());
        std::iota(permutation.begin(), permutation.end(), std::size_t{0});
        std::shuffle(permutation.begin(), permutation.end(), random);
        tempo::task_demonstrations permuted{task.name, {}};
        for (const std::size_t d : permutation) {
            permuted.demonstrations.push_back(task.demonstrations[d]);
        }
        const auto keys = aligned_keys(task);
        const auto permuted_keys = aligned_keys(permuted);
        for (std::size_t at = 0; at < permutation.size(); ++at) {
            for (const hand h : tempo::both_hands) {
                const auto& expected = keys[permutation[at]].of(h);
                const auto& got = permuted_keys[at].of(h);
                REQUIRE(got.size() == expected.size());
                for (std::size_t p = 0; p < got.size(); ++p) {
                    CHECK(got[p].key == expected[p].key);
                }
            }
        }
    }
}

TEST_CASE("correspondence: action_set keeps an aligned step however its take numbers it") {
    // Every take performs "pour" once after its "approach"es; one take approaches twice.
    // Counting occurrences, that take's pour is still pour #0, but its second approach is
    // approach #1, which no other take has; the alignment keys both approaches of the odd take
    // apart from the common one only by support.
    tempo::task_demonstrations task{"pour", {}};
    for (int d = 0; d < 5; ++d) {
        task.demonstrations.push_back(
            sequential("take_" + std::to_string(d), {"approach", "lift", "pour"}, {"hold"}));
    }
    task.demonstrations.push_back(
        sequential("odd", {"approach", "lift", "approach", "lift", "pour"}, {"hold"}));
    const tempo::action_set<tempo::aligned_identity> aligned(task, 0.5);
    const tempo::action_set<tempo::per_hand_identity> counted(task, 0.5);
    CHECK(aligned.size() == 4);
    REQUIRE(aligned.left_out().size() == 2);
    // The odd take's first approach and lift are its insertions: the common steps are the
    // ones right before its pour.
    const std::size_t odd = task.demonstrations.size() - 1;
    const std::size_t lift = *aligned.find({hand::left, "lift", "cup", 0});
    REQUIRE(aligned.occurrences()(odd, lift).has_value());
    CHECK(aligned.occurrences()(odd, lift)->position == 3);
    const std::size_t counted_lift = *counted.find({hand::left, "lift", "cup", 0});
    CHECK(counted.occurrences()(odd, counted_lift)->position == 1);
}

TEST_CASE("correspondence: a step some takes perform earlier keeps one key in every take") {
    // Two takes in three wipe the cup last, the others first: the alignment, which keeps each
    // hand's order, puts the two wipes in different columns, and the identity joins them,
    // since no take wipes twice. Without repeated steps the keys are then the per-hand ones.
    tempo::task_demonstrations task{"wipe", {}};
    for (int d = 0; d < 9; ++d) {
        const std::vector<std::string> usual{"approach", "lift", "pour", "place", "wipe"};
        const std::vector<std::string> wiped_first{"wipe", "approach", "lift", "pour", "place"};
        task.demonstrations.push_back(
            sequential("take_" + std::to_string(d), d % 3 == 0 ? wiped_first : usual, {"hold"}));
    }
    const tempo::action_alignment alignment = tempo::align_actions(task, false);
    CHECK(std::count_if(
              alignment.of(hand::left).begin(), alignment.of(hand::left).end(),
              [](const tempo::aligned_column& column) { return column.what.verb == "wipe"; }) == 2);
    check_keys_are_per_hand(task);
    const tempo::action_set<tempo::aligned_identity> actions(task, 0.5);
    CHECK(actions.size() == 6);
    CHECK(actions.left_out().empty());
    CHECK(actions[*actions.find({hand::left, "wipe", "cup", 0})].demonstrations == 9);
}

TEST_CASE("correspondence: a per-action identity counts occurrences per key in time order") {
    // The key ignores the hand, so the three approaches of the cup count 0, 1, 2 across both
    // hands by start time; the lift is the first of its kind.
    tempo::demonstration demo{"take", {}, {}};
    demo.left = {{{"approach", "cup"}, {0.0, 1.0}}, {{"approach", "cup"}, {2.0, 3.0}}};
    demo.right = {{{"approach", "cup"}, {0.5, 1.5}}, {{"lift", "cup"}, {1.5, 2.5}}};
    const tempo::task_demonstrations task{"counted", {demo}};
    const auto keys = tempo::identity_keys(tempo::either_hand_identity{}, task);
    REQUIRE(keys.size() == 1);
    REQUIRE(keys[0].left.size() == 2);
    REQUIRE(keys[0].right.size() == 2);
    CHECK(keys[0].left[0].occurrence == 0);
    CHECK(keys[0].right[0].occurrence == 1);
    CHECK(keys[0].left[1].occurrence == 2);
    CHECK(keys[0].right[1].occurrence == 0);
    CHECK(keys[0].left[1].key == tempo::action_key{"approach", "cup", 2});
    const auto per_hand = tempo::identity_keys(tempo::per_hand_identity{}, task);
    CHECK(per_hand[0].left[1].key == tempo::hand_action_key{hand::left, "approach", "cup", 1});
    CHECK(per_hand[0].right[0].key == tempo::hand_action_key{hand::right, "approach", "cup", 0});
}

TEST_CASE("correspondence: of two alternatives never performed together only one is kept") {
    // Half of the takes lift the cup with the left hand, half with the right.
    tempo::task_demonstrations task{"alternatives", {}};
    for (int d = 0; d < 6; ++d) {
        const std::vector<std::string> lift{"lift"};
        const std::vector<std::string> none;
        tempo::demonstration demo =
            sequential("take_" + std::to_string(d), d < 3 ? lift : none, d < 3 ? none : lift);
        for (tempo::timed_action& step : demo.right) {
            step.what.object = "cup";
        }
        demo.left.push_back({{"wave", "hand"}, {5.0, 6.0}});
        task.demonstrations.push_back(std::move(demo));
    }
    const tempo::action_set<tempo::aligned_identity> actions(task, 0.5);
    REQUIRE(actions.size() == 2);
    CHECK(actions[0].label() == "left: lift cup");
    CHECK(actions[1].label() == "left: wave hand");
    REQUIRE(actions.left_out().size() == 1);
    CHECK(actions.left_out()[0].label() == "right: lift cup");
    CHECK(actions.left_out()[0].demonstrations == 3);
    CHECK(actions.left_out()[0].never_together_with == std::optional<std::size_t>{0});
}

TEST_CASE("correspondence: every two kept actions are performed together somewhere") {
    // Property: takes choose a hand per step at random and skip steps at random; whatever the
    // kept share, no two kept actions lack a take that performs both.
    std::mt19937_64 random(37);
    std::uniform_int_distribution<int> coin(0, 1);
    std::uniform_int_distribution<int> sixth(0, 5);
    const std::vector<std::string> steps{"reach", "grasp", "lift", "carry", "put", "let go"};
    for (int instance = 0; instance < 50; ++instance) {
        CAPTURE(instance);
        tempo::task_demonstrations task{"random hands", {}};
        for (int d = 0; d < 4 + instance % 9; ++d) {
            std::vector<std::string> left;
            std::vector<std::string> right;
            for (const std::string& step : steps) {
                if (sixth(random) != 0) {
                    (coin(random) == 0 ? left : right).push_back(step);
                }
            }
            task.demonstrations.push_back(sequential("take_" + std::to_string(d), left, right));
        }
        for (const double share : {0.3, 0.5}) {
            const tempo::action_set<tempo::aligned_identity> actions(task, share);
            for (std::size_t a = 0; a < actions.size(); ++a) {
                for (std::size_t b = a + 1; b < actions.size(); ++b) {
                    bool together = false;
                    for (std::size_t d = 0; d < task.demonstrations.size(); ++d) {
                        together = together || (actions.occurrences()(d, a).has_value() &&
                                                actions.occurrences()(d, b).has_value());
                    }
                    CHECK(together);
                }
            }
            for (const auto& left_out : actions.left_out()) {
                CHECK((left_out.demonstrations < actions.required_demonstrations() ||
                       left_out.never_together_with.has_value()));
            }
        }
    }
}

namespace {

/// Keys one action too few: action_set must refuse it.
struct short_identity {
    using key_type = int;
    [[nodiscard]] std::vector<tempo::demonstration_keys<int>> keys(
        const tempo::task_demonstrations& task) const {
        std::vector<tempo::demonstration_keys<int>> keys(task.demonstrations.size());
        for (std::size_t d = 0; d < keys.size(); ++d) {
            for (std::size_t p = 1; p < task.demonstrations[d].left.size(); ++p) {
                keys[d].left.push_back({int(p), 0});
            }
        }
        return keys;
    }
};

static_assert(tempo::sequence_identity<tempo::aligned_identity>);
static_assert(tempo::action_identity<tempo::aligned_identity>);
static_assert(!tempo::action_key_identity<tempo::aligned_identity>);
static_assert(tempo::action_identity<tempo::per_hand_identity>);
static_assert(!tempo::sequence_identity<tempo::per_hand_identity>);

} // namespace

TEST_CASE("correspondence: action_set refuses a sequence identity that skips an action") {
    const tempo::task_demonstrations task{"short", {sequential("only", {"a", "b"}, {})}};
    CHECK_THROWS_WITH((void)tempo::action_set<short_identity>(task, 0.5),
                      doctest::Contains("keyed 1 actions of the left hand of demonstration "
                                        "\"only\", which has 2"));
}

TEST_SUITE_END();

TEST_SUITE_BEGIN("clustering");

namespace {

/// Average linkage the slow way: every step recomputes every cluster distance from the items.
std::vector<std::vector<std::size_t>> naive_average_linkage(const tempo::distance_matrix& d,
                                                            double max_distance) {
    std::vector<std::vector<std::size_t>> clusters;
    for (std::size_t a = 0; a < d.size(); ++a) {
        clusters.push_back({a});
    }
    for (;;) {
        double best = std::numeric_limits<double>::infinity();
        std::size_t into = 0;
        std::size_t from = 0;
        for (std::size_t x = 0; x < clusters.size(); ++x) {
            for (std::size_t y = x + 1; y < clusters.size(); ++y) {
                double total = 0.0;
                for (const std::size_t a : clusters[x]) {
                    for (const std::size_t b : clusters[y]) {
                        total += d(a, b);
                    }
                }
                const double mean = total / double(clusters[x].size() * clusters[y].size());
                if (mean < best) {
                    best = mean;
                    into = x;
                    from = y;
                }
            }
        }
        if (clusters.size() < 2 || best > max_distance) {
            return clusters;
        }
        clusters[into].insert(clusters[into].end(), clusters[from].begin(), clusters[from].end());
        std::sort(clusters[into].begin(), clusters[into].end());
        clusters.erase(clusters.begin() + static_cast<std::ptrdiff_t>(from));
    }
}

} // namespace

TEST_CASE("clustering: average linkage agrees with recomputing every cluster distance") {
    std::mt19937_64 random(17);
    // Distances on a grid of eighths are exact in binary, and so are the means the two compute
    // in different orders, except for ties that both break the same way.
    std::uniform_int_distribution<int> eighths(0, 8);
    std::uniform_int_distribution<std::size_t> sizes(1, 9);
    for (int instance = 0; instance < 300; ++instance) {
        CAPTURE(instance);
        tempo::distance_matrix d(sizes(random));
        for (std::size_t a = 0; a < d.size(); ++a) {
            for (std::size_t b = a + 1; b < d.size(); ++b) {
                d.set(a, b, eighths(random) / 8.0);
            }
        }
        const double threshold = eighths(random) / 8.0;
        CHECK(tempo::average_linkage_clusters(d, threshold) == naive_average_linkage(d, threshold));
    }
}

TEST_CASE("clustering: bad distances and thresholds are named") {
    tempo::distance_matrix d(3);
    d.set(0, 2, -1.0);
    CHECK_THROWS_WITH((void)tempo::average_linkage_clusters(d, 0.5),
                      doctest::Contains("the distance of items 0 and 2 is -1"));
    CHECK_THROWS_WITH((void)tempo::average_linkage_clusters(tempo::distance_matrix(2), -0.5),
                      doctest::Contains("max_distance = -0.5"));
}

TEST_CASE("clustering: the adjusted Rand index has its published values") {
    // The examples of scikit-learn's adjusted_rand_score documentation.
    CHECK(tempo::adjusted_rand_index({0, 0, 1, 1}, {0, 0, 1, 1}) == 1.0);
    CHECK(tempo::adjusted_rand_index({0, 0, 1, 1}, {1, 1, 0, 0}) == 1.0);
    CHECK(tempo::adjusted_rand_index({0, 0, 1, 2}, {0, 0, 1, 1}) == doctest::Approx(4.0 / 7.0));
    CHECK(tempo::adjusted_rand_index({0, 0, 1, 1}, {0, 0, 1, 2}) == doctest::Approx(4.0 / 7.0));
    CHECK(tempo::adjusted_rand_index({0, 0, 0, 0}, {0, 1, 2, 3}) == 0.0);
    CHECK(tempo::adjusted_rand_index({0, 0, 1, 1}, {0, 1, 0, 1}) == doctest::Approx(-0.5));
    CHECK_THROWS_WITH((void)tempo::adjusted_rand_index({0}, {0, 1}),
                      doctest::Contains("1 and 2 items"));
}

TEST_SUITE_END();

TEST_SUITE_BEGIN("modes");

namespace {

/// Two ways of doing a task: the cup steps on the left with the bowl steps on the right (the
/// first `first` demonstrations), or the cup steps on the left with plate steps on the right.
struct two_ways {
    tempo::task_demonstrations task;
    std::vector<std::size_t> truth;
};

two_ways two_ways_of(std::size_t first, std::size_t second, std::mt19937_64& random) {
    const std::vector<std::string> plate_steps{"fetch", "rinse", "dry", "stack", "leave"};
    two_ways made{with_skips(first, random, cup_steps, bowl_steps, "bowl_"),
                  std::vector<std::size_t>(first, 0)};
    for (tempo::demonstration& demo :
         with_skips(second, random, cup_steps, plate_steps, "plate_").demonstrations) {
        for (tempo::timed_action& step : demo.right) {
            step.what.object = "plate";
        }
        made.task.demonstrations.push_back(std::move(demo));
        made.truth.push_back(1);
    }
    return made;
}

std::vector<std::size_t> labels_of(const tempo::task_modes& found) {
    std::vector<std::size_t> labels(found.oriented.demonstrations.size());
    for (std::size_t m = 0; m < found.modes.size(); ++m) {
        for (const std::size_t d : found.modes[m].demonstrations) {
            labels[d] = m;
        }
    }
    return labels;
}

} // namespace

TEST_CASE("modes: two ways of doing a task are recovered exactly, in any input order") {
    std::mt19937_64 random(19);
    for (int instance = 0; instance < 10; ++instance) {
        CAPTURE(instance);
        two_ways made = two_ways_of(24, 12, random);
        // A fifth of the takes performed with the hands swapped join their mode, mirrored.
        for (std::size_t d = 0; d < made.task.demonstrations.size(); d += 5) {
            made.task.demonstrations[d] = tempo::mirrored(made.task.demonstrations[d]);
        }
        const tempo::task_modes found = tempo::find_modes(made.task);
        REQUIRE(found.modes.size() == 2);
        CHECK(tempo::adjusted_rand_index(labels_of(found), made.truth) == 1.0);
        CHECK(found.modes[0].size() == 24);
        CHECK(found.modes[0].support == doctest::Approx(24.0 / 36.0));
        CHECK(found.mirrored().size() == 8);
        // The characteristic sequence is the steps as most perform them.
        CHECK(found.modes[1].sequence_of(hand::right).size() == 5);
        CHECK(found.modes[1].sequence_of(hand::right).front() == tempo::action{"fetch", "plate"});
        CHECK(found.modes[0].similarity > found.similarity);

        std::vector<std::size_t> permutation(made.task.demonstrations.size());
        std::iota(permutation.begin(), permutation.end(), std::size_t{0});
        std::shuffle(permutation.begin(), permutation.end(), random);
        tempo::task_demonstrations permuted{made.task.name, {}};
        for (const std::size_t d : permutation) {
            permuted.demonstrations.push_back(made.task.demonstrations[d]);
        }
        const tempo::task_modes again = tempo::find_modes(permuted);
        REQUIRE(again.modes.size() == found.modes.size());
        for (std::size_t m = 0; m < found.modes.size(); ++m) {
            std::vector<std::string> names;
            for (const std::size_t d : found.modes[m].demonstrations) {
                names.push_back(made.task.demonstrations[d].name);
            }
            std::vector<std::string> again_names;
            for (const std::size_t d : again.modes[m].demonstrations) {
                again_names.push_back(permuted.demonstrations[d].name);
            }
            std::sort(names.begin(), names.end());
            std::sort(again_names.begin(), again_names.end());
            CHECK(names == again_names);
            CHECK(again.modes[m].similarity == found.modes[m].similarity);
        }
    }
}

TEST_CASE("modes: the tempo.modes document names every member, mirrored take and step") {
    std::mt19937_64 random(31);
    two_ways made = two_ways_of(6, 4, random);
    made.task.demonstrations[7] = tempo::mirrored(made.task.demonstrations[7]);
    const tempo::task_modes found = tempo::find_modes(made.task);
    const nlohmann::json document =
        nlohmann::json::parse(tempo::modes_to_json(made.task, found).dump());
    CHECK(document.at("format") == "tempo.modes");
    CHECK(document.at("version") == 1);
    CHECK(document.at("demonstrations") == 10);
    CHECK(document.at("similarity").get<double>() == found.similarity);
    CHECK(document.at("mirrored") == nlohmann::json::array({"plate_1"}));
    REQUIRE(document.at("modes").size() == found.modes.size());
    for (std::size_t m = 0; m < found.modes.size(); ++m) {
        const nlohmann::json& mode = document.at("modes").at(m);
        CHECK(mode.at("mode") == m);
        CHECK(mode.at("support").get<double>() == found.modes[m].support);
        REQUIRE(mode.at("demonstrations").size() == found.modes[m].size());
        for (std::size_t at = 0; at < found.modes[m].size(); ++at) {
            CHECK(mode.at("demonstrations").at(at) ==
                  made.task.demonstrations[found.modes[m].demonstrations[at]].name);
        }
        for (const hand h : tempo::both_hands) {
            const nlohmann::json& steps = mode.at("sequence").at(std::string(tempo::to_string(h)));
            REQUIRE(steps.size() == found.modes[m].sequence_of(h).size());
            for (std::size_t at = 0; at < steps.size(); ++at) {
                CHECK(steps.at(at).at("verb") == found.modes[m].sequence_of(h)[at].verb);
            }
        }
    }
    tempo::task_demonstrations fewer = made.task;
    fewer.demonstrations.pop_back();
    CHECK_THROWS_WITH((void)tempo::modes_to_json(fewer, found),
                      doctest::Contains("the modes are of 10 demonstrations, the task \"skips\" "
                                        "has 9"));
}

TEST_CASE("modes: an extra or a missing step in a tenth of the takes moves no take") {
    std::mt19937_64 random(23);
    for (int instance = 0; instance < 10; ++instance) {
        CAPTURE(instance);
        two_ways made = two_ways_of(20, 20, random);
        for (std::size_t d = instance % 10; d < made.task.demonstrations.size(); d += 10) {
            std::vector<tempo::timed_action>& left = made.task.demonstrations[d].left;
            if (d % 20 < 10 && !left.empty()) {
                left.erase(left.begin());
            } else {
                const double end = left.empty() ? 0.0 : left.back().time.end;
                left.push_back({{"shake", "cup"}, {end + 1.0, end + 2.0}});
            }
        }
        const tempo::task_modes found = tempo::find_modes(made.task);
        CHECK(tempo::adjusted_rand_index(labels_of(found), made.truth) >= 0.9);
    }
}

TEST_CASE("modes: mode options out of range and a mode out of range are named") {
    std::mt19937_64 random(29);
    const tempo::task_demonstrations task = with_skips(4, random);
    CHECK_THROWS_WITH((void)tempo::find_modes(task, {.noise_share = 1.0}),
                      doctest::Contains("mode_options.noise_share = 1 is not in [0, 1)"));
    CHECK_THROWS_WITH((void)tempo::find_modes(task, {.merge_similarity = -0.1}),
                      doctest::Contains("mode_options.merge_similarity = -0.1"));
    const tempo::task_modes found = tempo::find_modes(task);
    CHECK_THROWS_WITH((void)found.demonstrations_of(found.modes.size()),
                      doctest::Contains("task \"skips\" has 1 mode(s)"));
}

TEST_CASE("modes: the KIT tasks' modes of five or more takes hold two thirds of the takes") {
    const std::optional<std::filesystem::path> root = tempo::testing::kit_data();
    if (!root) {
        return;
    }
    const std::filesystem::path& kit = *root;
    for (int loaded = 0; loaded < 2 * 6; ++loaded) {
        const int task_number = 1 + loaded % 6;
        const bool from_segments = loaded < 6;
        CAPTURE(task_number);
        CAPTURE(from_segments);
        const tempo::task_demonstrations task =
            from_segments
                ? tempo::load_bimacs_segments(kit / "segments.csv", task_number)
                : tempo::load_bimacs_ground_truth(kit / "reconstructed_ground_truth", task_number);
        const tempo::task_modes found = tempo::find_modes(task);
        std::size_t in_large_modes = 0;
        for (const tempo::demonstrated_mode& mode : found.modes) {
            if (mode.size() >= 5) {
                in_large_modes += mode.size();
                CHECK(mode.similarity >= found.similarity);
            }
        }
        CHECK(3 * in_large_modes >= 2 * task.demonstrations.size());
        // Every take is in exactly one mode.
        std::vector<std::size_t> labels = labels_of(found);
        CHECK(tempo::adjusted_rand_index(labels, labels_of(tempo::find_modes(task))) == 1.0);
        std::size_t members = 0;
        for (const tempo::demonstrated_mode& mode : found.modes) {
            members += mode.size();
        }
        CHECK(members == task.demonstrations.size());
    }
}

// The built-in either_hand_task: two modes that give a five-step chain to different hands.
TEST_CASE("modes: the generator's modes are recovered, with noise and swapped hands") {
    const tempo::synthetic_task model = tempo::either_hand_task();
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        CAPTURE(seed);
        const tempo::labelled_demonstrations clean =
            tempo::generate_labelled_demonstrations(model, 60, seed);
        const tempo::task_modes clean_modes = tempo::find_modes(clean.demonstrations);
        CHECK(tempo::adjusted_rand_index(labels_of(clean_modes), clean.modes) == 1.0);
        CHECK(clean_modes.mirrored().empty());

        tempo::generation_options noisy;
        noisy.missing_share = 0.05;
        noisy.extra_share = 0.05;
        noisy.mirrored_share = 0.1;
        const tempo::labelled_demonstrations generated =
            tempo::generate_labelled_demonstrations(model, 60, seed, noisy);
        const tempo::task_modes found = tempo::find_modes(generated.demonstrations);
        CHECK(tempo::adjusted_rand_index(labels_of(found), generated.modes) >= 0.9);
        std::vector<std::size_t> swapped;
        for (std::size_t d = 0; d < generated.noise.size(); ++d) {
            if (generated.noise[d].mirrored) {
                swapped.push_back(d);
            }
        }
        CHECK(found.mirrored() == swapped);

        // A mode's model holds only its own chain: never the bottle steps of both hands.
        for (std::size_t m = 0; m < found.modes.size(); ++m) {
            if (found.modes[m].size() < 5) {
                continue;
            }
            const tempo::action_set<tempo::aligned_identity> actions(found.demonstrations_of(m));
            bool left_bottle = false;
            bool right_bottle = false;
            for (const auto& entry : actions.actions()) {
                if (entry.what.object == "bottle") {
                    (entry.performer == hand::left ? left_bottle : right_bottle) = true;
                }
            }
            CHECK_FALSE((left_bottle && right_bottle));
        }
    }
}

TEST_CASE("modes: the generator's optional actions and noise are as asked") {
    const tempo::synthetic_task model = tempo::either_hand_task();
    tempo::generation_options noisy;
    noisy.missing_share = 0.5;
    noisy.extra_share = 0.5;
    const tempo::labelled_demonstrations generated =
        tempo::generate_labelled_demonstrations(model, 400, 9, noisy);
    std::size_t missing = 0;
    std::size_t extra = 0;
    for (std::size_t d = 0; d < generated.modes.size(); ++d) {
        const tempo::demonstration& demo = generated.demonstrations.demonstrations[d];
        tempo::validate(demo);
        const std::size_t expected =
            12 - (generated.noise[d].missing ? 1 : 0) + (generated.noise[d].extra ? 1 : 0);
        CHECK(demo.size() == expected);
        missing += generated.noise[d].missing ? 1 : 0;
        extra += generated.noise[d].extra ? 1 : 0;
    }
    // Binomial(400, 1/2): within 5 standard deviations (10) of 200.
    CHECK(missing >= 150);
    CHECK(missing <= 250);
    CHECK(extra >= 150);
    CHECK(extra <= 250);
    tempo::generation_options impossible;
    impossible.missing_share = 1.5;
    CHECK_THROWS_WITH((void)tempo::generate_demonstrations(model, 5, 1, impossible),
                      doctest::Contains("missing_share = 1.5 is not a share in [0, 1]"));
    std::vector<tempo::task_mode> bad_modes = model.modes();
    bad_modes[1].performed[3] = 2.0;
    CHECK_THROWS_WITH(
        (void)tempo::synthetic_task("bad", model.actions(), bad_modes),
        doctest::Contains("mode 1 \"right pours\", action 3 (left hand: press cloth): "
                          "performed = 2 is not a probability"));
}

TEST_SUITE_END();

} // namespace tempo_tests::correspondence
