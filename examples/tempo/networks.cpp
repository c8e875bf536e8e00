// tempo consistency and tempo closure: qualitative networks of Allen's algebra in the format of
// GQR (io/qualitative_network.hpp), decided by the consistency search
// (search/consistency.hpp) or closed under path consistency. A file may hold several networks;
// each gets its own answer.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/ord_horn.hpp"
#include "tempo/io/qualitative_network.hpp"
#include "tempo/io/text_file.hpp"
#include "tempo/search/consistency.hpp"

// A namespace per subcommand file: the target compiles its files as one unity translation unit.
namespace tempo::cli::networks_command {

using allen_network = tempo::named_network<tempo::interval_algebra>;

struct consistency_arguments {
    std::string file;
    std::string split{"ord-horn"};
    bool scenario = false;
    std::size_t decision_limit = 0;
};

struct closure_arguments {
    std::string file;
    std::string output;
};

[[nodiscard]] std::vector<allen_network> read_networks(const std::string& file) {
    return tempo::parse_qualitative_networks<tempo::interval_algebra>(tempo::read_text_file(file),
                                                                      file);
}

[[nodiscard]] std::string network_title(const allen_network& network, std::size_t position) {
    return network.name.empty() ? "network " + std::to_string(position + 1) : network.name;
}

template <class Split>
[[nodiscard]] tempo::consistency_result<tempo::interval_algebra> decide(
    const allen_network& network, const consistency_arguments& given) {
    tempo::consistency_options options;
    options.decision_limit = given.decision_limit;
    return given.scenario
               ? tempo::find_scenario<tempo::interval_algebra, Split>(network.network, options)
               : tempo::check_consistency<tempo::interval_algebra, Split>(network.network, options);
}

int run_consistency(const consistency_arguments& given) {
    const std::vector<allen_network> networks = read_networks(given.file);
    bool every_decided = true;
    for (std::size_t position = 0; position < networks.size(); ++position) {
        const allen_network& network = networks[position];
        const auto result =
            given.split == "basic"
                ? decide<tempo::basic_splitting<tempo::interval_algebra>>(network, given)
                : decide<tempo::allen::ord_horn_splitting>(network, given);
        every_decided = every_decided && result.verdict != tempo::consistency_verdict::undecided;
        std::cout << network_title(network, position) << ": " << result.verdict << " ("
                  << network.network.size() << " variables, " << result.decisions << " decisions, "
                  << result.backtracks << " backtracks)\n";
        if (result.scenario) {
            std::cout << tempo::format_qualitative_network(
                *result.scenario, network_title(network, position) + ", a scenario");
        }
    }
    return every_decided ? 0 : 1;
}

int run_closure(const closure_arguments& given) {
    if (!given.output.empty() && same_file(given.output, given.file)) {
        throw tempo::input_error("--output " + given.output +
                                 " is the input file: writing it would replace the networks");
    }
    std::vector<allen_network> networks = read_networks(given.file);
    std::string closed;
    for (std::size_t position = 0; position < networks.size(); ++position) {
        allen_network& network = networks[position];
        const tempo::path_consistency_result result =
            tempo::enforce_path_consistency(network.network);
        if (!result.consistent) {
            std::cout << network_title(network, position)
                      << ": inconsistent, path consistency left pair (" << result.empty_pair->first
                      << ", " << result.empty_pair->second << ") without a relation\n";
            continue;
        }
        const std::string text =
            tempo::format_qualitative_network(network.network, network_title(network, position));
        if (given.output.empty()) {
            std::cout << text;
        } else {
            closed += text;
        }
    }
    if (!given.output.empty()) {
        tempo::write_text_file(given.output, closed);
        std::cout << "wrote " << given.output << '\n';
    }
    return 0;
}

} // namespace tempo::cli::networks_command

namespace tempo::cli {

subcommand add_consistency(CLI::App& app) {
    const auto given = std::make_shared<networks_command::consistency_arguments>();
    CLI::App* command = app.add_subcommand(
        "consistency", "decide Allen networks (GQR format): is there a scenario?");
    command->add_option("file", given->file, "the networks, in GQR format")
        ->required()
        ->check(CLI::ExistingFile);
    command
        ->add_option("--split", given->split,
                     "how the search branches: on ORD-Horn relations or on basic relations")
        ->check(CLI::IsMember({"ord-horn", "basic"}))
        ->capture_default_str();
    command->add_flag("--scenario", given->scenario,
                      "print a scenario of each consistent network, in the same format");
    command
        ->add_option("--decision-limit", given->decision_limit,
                     "decisions per network at most (0: none); a network not decided within "
                     "them is undecided and the exit status 1")
        ->check(CLI::Range(std::size_t{0}, std::size_t{1'000'000'000}))
        ->capture_default_str();
    return {command, [given] { return networks_command::run_consistency(*given); }};
}

subcommand add_closure(CLI::App& app) {
    const auto given = std::make_shared<networks_command::closure_arguments>();
    CLI::App* command =
        app.add_subcommand("closure", "the path-consistent closure of Allen networks (GQR format)");
    command->add_option("file", given->file, "the networks, in GQR format")
        ->required()
        ->check(CLI::ExistingFile);
    command->add_option("--output", given->output,
                        "write the closures to this file instead of the standard output");
    return {command, [given] { return networks_command::run_closure(*given); }};
}

} // namespace tempo::cli
