// tempo, the command line: learn a bimanual task from demonstrations and plan it.
//
//   tempo plan         subtasks, chosen assignments and the plan as a table; --json, --svg
//   tempo assignments  the ranked assignments of a subtask with their scores
//   tempo evaluate     the learning curve and (KIT data) leave-one-subject-out, CSV + SVG
//   tempo inspect      what is learned: kept and left-out actions, pre-assignments, subtasks,
//                      and for chosen pairs (--pair I J) the degrees and timing components
//   tempo consistency  decide Allen networks in the GQR format; --scenario prints one
//   tempo closure      their path-consistent closure
//
// Input: a demonstrations file in tempo's JSON format, or --bimacs DIR|segments.csv --task N
// for the KIT Bimanual Actions Dataset; with neither, the built-in synthetic cereal task.
// Exit status: 0 done, 1 a step failed, 2 bad input or usage.
//
// Each subcommand is a file of its own (plan.cpp, ...) that registers its options and runs it;
// cli.hpp holds what they share.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <vector>

#include "cli.hpp"
#include "tempo/core/error.hpp"

// Each defined in the file of its name.
namespace tempo::cli {
subcommand add_plan(CLI::App& app);
subcommand add_assignments(CLI::App& app);
subcommand add_evaluate(CLI::App& app);
subcommand add_inspect(CLI::App& app);
subcommand add_modes(CLI::App& app);
subcommand add_consistency(CLI::App& app);
subcommand add_closure(CLI::App& app);
} // namespace tempo::cli

int main(int argc, char** argv) {
    CLI::App app{
        "tempo: learn the temporal structure of a bimanual task from demonstrations and plan it"};
    app.require_subcommand(1);
    // In the order `tempo --help` lists them.
    const std::vector<tempo::cli::subcommand> subcommands{
        tempo::cli::add_plan(app),     tempo::cli::add_assignments(app),
        tempo::cli::add_evaluate(app), tempo::cli::add_inspect(app),
        tempo::cli::add_modes(app),    tempo::cli::add_consistency(app),
        tempo::cli::add_closure(app),
    };

    // CLI11 would say only that a subcommand is required.
    if (argc > 1 && argv[1][0] != '-' &&
        std::ranges::none_of(subcommands, [&](const tempo::cli::subcommand& s) {
            return s.command->get_name() == argv[1];
        })) {
        std::cerr << "tempo: unknown subcommand \"" << argv[1] << "\" (expected one of:";
        for (const tempo::cli::subcommand& s : subcommands) {
            std::cerr << ' ' << s.command->get_name();
        }
        std::cerr << ")\n";
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& failure) {
        const int status = app.exit(failure);
        return status == 0 ? 0 : 2;
    }
    try {
        // require_subcommand(1): a successful parse chose exactly one.
        return std::ranges::find_if(
                   subcommands, [](const tempo::cli::subcommand& s) { return s.command->parsed(); })
            ->run();
    } catch (const tempo::input_error& failure) {
        std::cerr << "tempo: " << failure.what() << '\n';
        return 2;
    } catch (const tempo::error& failure) {
        std::cerr << "tempo: " << failure.what() << '\n';
        return 1;
    } catch (const std::exception& failure) {
        // Nothing may escape main: an unexpected failure is a failed step with its message.
        std::cerr << "tempo: unexpected failure: " << failure.what() << '\n';
        return 1;
    } catch (...) {
        std::cerr << "tempo: unexpected failure of an unknown kind\n";
        return 1;
    }
}
