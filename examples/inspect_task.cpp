// What tempo learns from demonstrations, step by step: the actions it keeps (and leaves
// out), the pre-assigned pairs, the subtasks, and for chosen pairs their relation degrees and
// timing-model components.
//
//   inspect_task                                  the built-in cereal task, 60 synthetic demonstrations
//   inspect_task demonstrations.json [pairs]      tempo's JSON format (see io/demonstration_json.hpp)
//   inspect_task --bimacs DIR|segments.csv --task N [pairs]
//                                                 the KIT Bimanual Actions Dataset
//   pairs: --pair I J (repeatable); without any, the three pairs with the most evenly
//   shared degrees are shown.
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tempo/io/bimacs.hpp"
#include "tempo/io/demonstration_json.hpp"
#include "tempo/synth/cereal_task.hpp"
#include "tempo/synth/generator.hpp"
#include "tempo/task/task_model.hpp"

namespace {

struct arguments {
    std::string json;
    std::string bimacs;
    int task = 0;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
};

std::size_t parse_index(std::string_view text, std::string_view what) {
    std::size_t used = 0;
    const std::string copy(text);
    unsigned long value = 0;
    try {
        value = std::stoul(copy, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != copy.size() || copy.empty()) {
        throw tempo::input_error(std::string(what) + ": \"" + copy + "\" is not a non-negative integer");
    }
    return value;
}

arguments parse(int argc, char** argv) {
    arguments parsed;
    const std::vector<std::string_view> words(argv + 1, argv + argc);
    for (std::size_t at = 0; at < words.size(); ++at) {
        const auto value = [&](std::size_t ahead) {
            if (at + ahead >= words.size()) {
                throw tempo::input_error(std::string(words[at]) + " needs " + std::to_string(ahead) + " value(s)");
            }
            return words[at + ahead];
        };
        if (words[at] == "--bimacs") {
            parsed.bimacs = value(1);
            ++at;
        } else if (words[at] == "--task") {
            parsed.task = static_cast<int>(parse_index(value(1), "--task"));
            ++at;
        } else if (words[at] == "--pair") {
            parsed.pairs.emplace_back(parse_index(value(1), "--pair"), parse_index(value(2), "--pair"));
            at += 2;
        } else if (words[at].starts_with("--")) {
            throw tempo::input_error("unknown option " + std::string(words[at]));
        } else {
            parsed.json = words[at];
        }
    }
    if (!parsed.bimacs.empty() && parsed.task == 0) {
        throw tempo::input_error("--bimacs needs --task N (1..9)");
    }
    return parsed;
}

tempo::task_demonstrations load(const arguments& given) {
    if (!given.json.empty()) {
        return tempo::read_demonstrations(given.json);
    }
    if (!given.bimacs.empty()) {
        const std::filesystem::path path(given.bimacs);
        if (path.extension() == ".csv") {
            return tempo::load_bimacs_segments(path, given.task);
        }
        return tempo::load_bimacs_ground_truth(path, given.task);
    }
    return tempo::generate_demonstrations(tempo::cereal_task(), 60, 1);
}

/// The pairs whose two highest degrees are closest: where the demonstrations disagree.
std::vector<std::pair<std::size_t, std::size_t>> most_ambiguous(const tempo::task_model<>& model, std::size_t count) {
    std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> ranked;
    for (const tempo::observed_pair& pair : model.statistics.pairs.observed()) {
        std::vector<double> degrees;
        for (const tempo::allen::relation r : tempo::allen::all_relations) {
            degrees.push_back(model.statistics.degrees()(pair.first, pair.second, r));
        }
        std::sort(degrees.rbegin(), degrees.rend());
        ranked.push_back({degrees[0] - degrees[1], {pair.first, pair.second}});
    }
    std::sort(ranked.begin(), ranked.end());
    std::vector<std::pair<std::size_t, std::size_t>> chosen;
    for (std::size_t at = 0; at < std::min(count, ranked.size()); ++at) {
        chosen.push_back(ranked[at].second);
    }
    return chosen;
}

void show_pair(const tempo::task_model<>& model, std::size_t i, std::size_t j) {
    const std::vector<std::string> labels = model.action_labels();
    std::cout << "\n(" << i << ") " << labels.at(i) << "  vs  (" << j << ") " << labels.at(j) << '\n';
    const tempo::observed_pair* samples = model.statistics.pairs.find(i, j);
    if (samples == nullptr) {
        std::cout << "  never observed together\n";
        return;
    }
    std::cout << "  observed together in " << samples->size() << " demonstrations\n  degrees:";
    for (const tempo::allen::relation r : tempo::allen::all_relations) {
        const double degree = model.statistics.degrees()(i, j, r);
        if (degree >= 0.005) {
            std::cout << "  " << r << ' ' << std::fixed << std::setprecision(2) << degree;
        }
    }
    std::cout << '\n';
    const tempo::pair_timing_model* timing = model.statistics.timings.find(i, j);
    if (timing == nullptr) {
        return;
    }
    std::cout << "  timing model over (|a|/√2, |b|/√2, offset), " << timing->mixture.size() << " component(s):\n";
    for (std::size_t c = 0; c < timing->mixture.size(); ++c) {
        const auto& component = timing->mixture.component(c);
        std::cout << "    weight " << std::setprecision(2) << timing->mixture.weights()[c] << "  mean ("
                  << std::setprecision(3) << component.mean()(0) << ", " << component.mean()(1) << ", "
                  << component.mean()(2) << ")  sd (" << std::sqrt(component.covariance()(0, 0)) << ", "
                  << std::sqrt(component.covariance()(1, 1)) << ", " << std::sqrt(component.covariance()(2, 2))
                  << ")\n";
    }
}

} // namespace

int main(int argc, char** argv) {
    try {
        const arguments given = parse(argc, argv);
        const tempo::task_demonstrations demonstrations = load(given);
        const tempo::task_model<> model = tempo::learn_task_model(demonstrations);
        const std::vector<std::string> labels = model.action_labels();

        std::cout << "Task \"" << model.name << "\": " << demonstrations.demonstrations.size()
                  << " demonstrations, " << model.actions() << " actions kept (in at least "
                  << model.statistics.actions.required_demonstrations() << " demonstrations):\n";
        for (std::size_t a = 0; a < model.actions(); ++a) {
            std::cout << "  (" << a << ") " << labels[a] << "  in "
                      << model.statistics.actions[a].demonstrations << '\n';
        }
        if (!model.statistics.actions.left_out().empty()) {
            std::cout << "Left out (too rare):";
            for (const auto& rare : model.statistics.actions.left_out()) {
                std::cout << "  " << rare.label() << " (" << rare.demonstrations << ")";
            }
            std::cout << '\n';
        }
        std::cout << "\nPre-assigned pairs: " << model.pre_assignment.pre_assigned.size() << " of "
                  << model.statistics.pairs.pairs().size() << '\n';
        if (!model.pre_assignment.ok()) {
            std::cout << model.pre_assignment.problems();
        }
        std::cout << '\n' << model.subtasks.summary();
        const auto pairs = given.pairs.empty() ? most_ambiguous(model, 3) : given.pairs;
        for (const auto& [i, j] : pairs) {
            if (i >= model.actions() || j >= model.actions() || i == j) {
                throw tempo::input_error("--pair " + std::to_string(i) + " " + std::to_string(j) +
                                         ": give two different actions below " + std::to_string(model.actions()));
            }
            show_pair(model, i, j);
        }
        return EXIT_SUCCESS;
    } catch (const tempo::error& failure) {
        std::cerr << "inspect_task: " << failure.what() << '\n';
        return 2;
    }
}
