// A built-in ground truth with task modes that differ in which hand performs a step chain, for
// the tests and the demo of correspondence and modes (task/modes.hpp): "pour with either
// hand". The left hand folds a cloth, the right hand opens and closes a jar, and a five-step
// bottle chain (approach, lift, pour, place, retreat) is done by the left hand after the cloth
// in one mode and by the right hand after the jar in the other. Seven steps are the same in both
// modes and five change hands: the modes share fewer than half of their steps (so they are two
// modes), and fewer than half of the steps change hands (so neither is the other recorded with
// the hands swapped). It must stay stable: tests recover its modes exactly.
//
// Actions (index: hand, verb object; duration mean / deviation / minimum in seconds):
//    0-3   left   fold, smooth, lay, press cloth           1.0 / 0.1 / 0.5
//    4-6   right  open, hold, close jar                    1.0 / 0.1 / 0.5
//    7-11  left   approach, lift, pour, place, retreat bottle   0.8 / 0.1 / 0.4
//   12-16  right  approach, lift, pour, place, retreat bottle   0.8 / 0.1 / 0.4
//
// Modes (prototype timelines: each hand's steps one after the other, 1 s each with 0.5 s
// between, both hands starting at 0; the actions a mode never performs follow its own):
//   mode 0 "left pours" (weight 0.6): performs 0-11, never 12-16
//   mode 1 "right pours" (weight 0.4): performs 0-6 and 12-16, never 7-11
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tempo/synth/task_model.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

[[nodiscard]] inline synthetic_task either_hand_task() {
    const std::vector<std::string> cloth_steps{"fold", "smooth", "lay", "press"};
    const std::vector<std::string> jar_steps{"open", "hold", "close"};
    const std::vector<std::string> bottle_steps{"approach", "lift", "pour", "place", "retreat"};
    std::vector<synthetic_action> actions;
    for (const std::string& verb : cloth_steps) {
        actions.push_back({{verb, "cloth"}, hand::left, {1.0, 0.1, 0.5}});
    }
    for (const std::string& verb : jar_steps) {
        actions.push_back({{verb, "jar"}, hand::right, {1.0, 0.1, 0.5}});
    }
    for (const hand performer : both_hands) {
        for (const std::string& verb : bottle_steps) {
            actions.push_back({{verb, "bottle"}, performer, {0.8, 0.1, 0.4}});
        }
    }
    constexpr std::size_t shared = 7;
    constexpr std::size_t chain = 5;
    constexpr std::size_t left_chain = shared;
    constexpr std::size_t right_chain = shared + chain;
    const auto timeline = [&](std::size_t performed_chain, std::size_t other_chain) {
        std::vector<interval> times(actions.size());
        double next[2] = {0.0, 0.0};
        const auto place = [&](std::size_t i) {
            double& at = next[static_cast<std::size_t>(actions[i].performer)];
            times[i] = {at, at + 1.0};
            at += 1.5;
        };
        for (std::size_t i = 0; i < shared; ++i) {
            place(i);
        }
        for (std::size_t i = 0; i < chain; ++i) {
            place(performed_chain + i);
        }
        for (std::size_t i = 0; i < chain; ++i) {
            place(other_chain + i);
        }
        return times;
    };
    const auto performing = [&](std::size_t never_from) {
        std::vector<double> performed(actions.size(), 1.0);
        for (std::size_t i = 0; i < chain; ++i) {
            performed[never_from + i] = 0.0;
        }
        return performed;
    };
    std::vector<task_mode> modes{
        {"left pours", 0.6, relations_of(timeline(left_chain, right_chain)),
         performing(right_chain)},
        {"right pours", 0.4, relations_of(timeline(right_chain, left_chain)),
         performing(left_chain)}};
    return synthetic_task("pour with either hand", std::move(actions), std::move(modes));
}

} // namespace tempo
