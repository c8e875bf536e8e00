// A built-in ground truth modelled on "prepare cereals" (task 5 of the KIT Bimanual Actions
// dataset): the demo's embedded default and the ground truth of learning tests. It must stay
// small, plausible and stable: tests learn it back and compare against what is written here.
//
// Actions (index: hand, verb object; duration mean / deviation / minimum in seconds):
//    0 left  approach bowl     0.8 / 0.15 / 0.3
//    1 left  hold bowl         7.2 / 0.6  / 3.0   steadies the bowl while the right hand pours
//    2 left  approach banana   0.8 / 0.15 / 0.3
//    3 left  hold banana       3.6 / 0.5  / 1.5   keeps the banana still for the knife
//    4 right lift cereals      1.0 / 0.2  / 0.4
//    5 right pour cereals      2.0 / 0.4  / 0.8
//    6 right place cereals     0.8 / 0.15 / 0.3
//    7 right lift milk         0.8 / 0.15 / 0.3
//    8 right pour milk         1.6 / 0.3  / 0.6
//    9 right place milk        1.0 / 0.2  / 0.4
//   10 right lift knife        0.8 / 0.15 / 0.3
//   11 right cut banana        2.8 / 0.5  / 1.0   slices the banana over the bowl
// Slack between events: 0.4 / 0.15 / 0.1; start offset 0.5 / 0.25 / 0.
//
// Two subtasks in every mode: "fill the bowl" {0, 1, 4, 5, 6, 7, 8, 9} is strictly before
// "slice the banana" {2, 3, 10, 11} (every pair across them is <).
//
// Task modes, each given by a prototype timeline (seconds) from which its relations are read:
//   mode 0 "cereals first" (weight 0.5)
//     left   approach bowl [0.0, 0.8]  hold bowl [0.8, 8.0]
//            approach banana [9.0, 9.8]  hold banana [9.8, 13.4]
//     right  lift cereals [0.4, 1.4]  pour cereals [1.4, 3.4]  place cereals [3.4, 4.2]
//            lift milk [5.2, 6.0]  pour milk [6.0, 7.6]  place milk [7.6, 8.6]
//            lift knife [9.4, 10.2]  cut banana [10.2, 13.0]
//   mode 1 "bowl grasped as the pour starts" (weight 0.3): as mode 0, but approach bowl
//     [0.6, 1.4] and hold bowl [1.4, 8.0]: the hold starts with the pour
//     (0 f 4, 0 m 5, 4 m 1, 1 si 5 instead of 0 o 4, 0 < 5, 4 o 1, 1 di 5)
//   mode 2 "milk first" (weight 0.2): the right hand pours the milk first
//     right  lift milk [0.4, 1.2]  pour milk [1.2, 2.8]  place milk [2.8, 3.8]
//            lift cereals [4.6, 5.6]  pour cereals [5.6, 7.6]  place cereals [7.6, 8.4]
//     (so 0 o 7, 7 o 1, 1 o 6, 1 di 9, and the cereal actions after the milk actions)
// The same in every mode: the meets of consecutive actions within one hand (0 m 1, 2 m 3,
// 4 m 5 m 6, 7 m 8 m 9, 10 m 11), hold bowl contains both pours (1 di 8; 1 di 5 except in
// mode 1), and the whole banana subtask: 2 o 10, 10 o 3, 3 di 11, 2 < 11.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "tempo/synth/task_model.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

[[nodiscard]] inline synthetic_task cereal_task() {
    const std::vector<synthetic_action> actions = {
        {{"approach", "bowl"}, hand::left, {0.6, 0.1, 0.3}},
        {{"hold", "bowl"}, hand::left, {7.4, 0.7, 3.0}},
        {{"approach", "banana"}, hand::left, {0.8, 0.15, 0.3}},
        {{"hold", "banana"}, hand::left, {4.2, 0.6, 2.0}},
        {{"lift", "cereals"}, hand::right, {1.2, 0.15, 0.5}},
        {{"pour", "cereals"}, hand::right, {2.0, 0.4, 0.8}},
        {{"place", "cereals"}, hand::right, {0.8, 0.15, 0.3}},
        {{"lift", "milk"}, hand::right, {0.8, 0.15, 0.3}},
        {{"pour", "milk"}, hand::right, {1.6, 0.3, 0.6}},
        {{"place", "milk"}, hand::right, {1.0, 0.2, 0.4}},
        {{"lift", "knife"}, hand::right, {0.8, 0.15, 0.3}},
        {{"cut", "banana"}, hand::right, {2.8, 0.3, 1.2}},
    };
    // The banana subtask is the same in every mode.
    const interval approach_banana{9.0, 9.8};
    const interval hold_banana{9.8, 14.0};
    const interval lift_knife{9.4, 10.2};
    const interval cut_banana{10.2, 13.0};

    // clang-format off: one row per subtask (bowl and banana, cereals, milk, knife)
    const std::array<interval, 12> cereals_first = {{
        {0.0, 0.6}, {0.6, 8.0}, approach_banana, hold_banana,
        {0.3, 1.5}, {1.5, 3.5}, {3.5, 4.3},
        {5.3, 6.1}, {6.1, 7.7}, {7.7, 8.7},
        lift_knife, cut_banana,
    }};
    // clang-format on
    std::array<interval, 12> grasp_with_pour = cereals_first;
    grasp_with_pour[0] = {0.9, 1.5};
    grasp_with_pour[1] = {1.5, 8.0};
    // clang-format off: one row per subtask (bowl and banana, cereals, milk, knife)
    const std::array<interval, 12> milk_first = {{
        {0.0, 0.6}, {0.6, 8.0}, approach_banana, hold_banana,
        {4.3, 5.5}, {5.5, 7.5}, {7.5, 8.3},
        {0.3, 1.1}, {1.1, 2.7}, {2.7, 3.7},
        lift_knife, cut_banana,
    }};
    // clang-format on

    std::vector<task_mode> modes = {
        {"cereals first", 0.5, relations_of(cereals_first)},
        {"bowl grasped as the pour starts", 0.3, relations_of(grasp_with_pour)},
        {"milk first", 0.2, relations_of(milk_first)},
    };
    return synthetic_task("prepare cereals", actions, std::move(modes),
                          synthetic_timing{{0.4, 0.15, 0.1}, {0.5, 0.25, 0.0}});
}

} // namespace tempo
