// A first look at Allen's interval algebra: the relations of a few measured intervals, a
// composition, and a small network tightened by path consistency.
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/relation_of.hpp"

int main() {
    using tempo::allen::relation;
    using tempo::allen::relation_set;

    struct named_interval {
        std::string name;
        tempo::interval span;
    };
    // A breakfast scene, in seconds: the left hand holds the bowl while the right hand pours.
    const std::vector<named_interval> actions = {
        {"hold bowl", {0.0, 9.0}},
        {"pour cereals", {1.0, 4.0}},
        {"pour milk", {4.0, 7.5}},
        {"stir", {7.5, 9.0}},
    };
    const double frame = 1.0 / 30.0;

    std::cout << "Relations between the actions (tolerance one frame at 30 fps):\n";
    for (const named_interval& a : actions) {
        for (const named_interval& b : actions) {
            if (&a == &b) {
                continue;
            }
            const relation r = tempo::allen::relation_of(a.span, b.span, frame);
            std::cout << "  " << std::left << std::setw(13) << a.name << ' ' << std::setw(2) << r
                      << "  (" << tempo::allen::long_name(r) << ") " << b.name << '\n';
        }
    }

    std::cout << "\nComposition: if a overlaps b and b during c, then a "
              << tempo::allen::compose(relation::overlaps, relation::during) << " c\n";

    // What follows from: cereals before milk, milk meets stirring, the bowl held throughout
    // the cereals (started or contained)?
    enum : std::size_t { bowl, cereals, milk, stir };
    tempo::constraint_network<tempo::interval_algebra> network(4);
    network.set(cereals, milk, {relation::before, relation::meets});
    network.set(milk, stir, {relation::meets});
    network.set(bowl, cereals, {relation::started_by, relation::contains});
    network.set(bowl, stir, {relation::finished_by});

    const std::vector<std::string> names = {"hold bowl", "pour cereals", "pour milk", "stir"};
    const auto print_pairs = [&] {
        for (std::size_t i = 0; i < names.size(); ++i) {
            for (std::size_t j = i + 1; j < names.size(); ++j) {
                const relation_set relations = network(i, j);
                std::cout << "  " << std::left << std::setw(13) << names[i] << ' ' << std::setw(13)
                          << names[j] << ' '
                          << (relations.is_universe() ? std::string("anything")
                                                      : (std::ostringstream() << relations).str())
                          << '\n';
            }
        }
    };
    std::cout << "\nWhat we were told:\n";
    print_pairs();
    const tempo::path_consistency_result result = tempo::enforce_path_consistency(network);
    std::cout << "\nWhat follows, by path consistency ("
              << (result.consistent ? "consistent" : "inconsistent") << ", " << result.revisions
              << " pairs narrowed):\n";
    print_pairs();
    return result.consistent ? 0 : 1;
}
