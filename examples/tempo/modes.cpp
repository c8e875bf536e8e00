// tempo modes: the ways the demonstrations perform the task (task/modes.hpp): which takes were
// recorded with the hands swapped, and per mode its support, its members and the steps each
// hand performs in most of them. `--mode M` of the other subcommands plans one of these.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "tempo/io/modes_json.hpp"
#include "tempo/task/modes.hpp"

// A namespace per subcommand file: the target compiles its files as one unity translation unit.
namespace tempo::cli::modes_command {

struct arguments {
    input_options input;
    std::string json;
};

void print_modes(const tempo::task_demonstrations& task, const tempo::task_modes& found) {
    const std::size_t count = task.demonstrations.size();
    std::cout << "Task \"" << task.name << "\": " << count << " demonstrations in "
              << found.modes.size() << " mode(s); mean similarity of their step sets " << std::fixed
              << std::setprecision(2) << found.similarity << '\n';
    const std::vector<std::size_t> mirrored = found.mirrored();
    std::cout << "Mirrored (hands swapped): " << mirrored.size();
    for (const std::size_t d : mirrored) {
        std::cout << (d == mirrored.front() ? ": " : ", ") << task.demonstrations[d].name;
    }
    std::cout << '\n';
    for (std::size_t m = 0; m < found.modes.size(); ++m) {
        const tempo::demonstrated_mode& mode = found.modes[m];
        std::cout << "\nMode " << m << ": " << mode.size() << " demonstrations (" << std::fixed
                  << std::setprecision(0) << 100.0 * mode.support << " %), similarity "
                  << std::setprecision(2) << mode.similarity << "\n  members:";
        for (const std::size_t d : mode.demonstrations) {
            std::cout << ' ' << task.demonstrations[d].name;
        }
        std::cout << '\n';
        for (const tempo::hand h : tempo::both_hands) {
            std::cout << "  " << std::left << std::setw(6) << tempo::to_string(h) << std::right;
            for (std::size_t s = 0; s < mode.sequence_of(h).size(); ++s) {
                std::cout << (s == 0 ? "" : " → ") << mode.sequence_of(h)[s].label();
            }
            std::cout << '\n';
        }
    }
}

int run(const arguments& given) {
    check_outputs(given.input, {{"--json", given.json}});
    const tempo::task_demonstrations task = load_demonstrations(given.input);
    const tempo::task_modes found = tempo::find_modes(task);
    print_modes(task, found);
    if (!given.json.empty()) {
        tempo::write_modes(given.json, task, found);
        std::cout << "\nwrote " << given.json << '\n';
    }
    return 0;
}

} // namespace tempo::cli::modes_command

namespace tempo::cli {

subcommand add_modes(CLI::App& app) {
    const auto given = std::make_shared<modes_command::arguments>();
    CLI::App* command = app.add_subcommand(
        "modes", "the task modes: ways the demonstrations perform the task, and mirrored takes");
    add_input_options(*command, given->input);
    command->add_option(
        "--json", given->json,
        "write the modes as JSON (tempo.modes, see io/modes_json.hpp) to this file");
    return {command, [given] { return modes_command::run(*given); }};
}

} // namespace tempo::cli
