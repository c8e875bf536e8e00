// How many ways can n intervals relate? The assignment search counts every consistent
// scenario (OEIS A055203) and then finds the best assignments of a small degree table.
#include <chrono>
#include <cstddef>
#include <iomanip>
#include <iostream>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/scorers.hpp"

int main() {
    using tempo::interval_algebra;
    using tempo::allen::relation;

    // Without look-ahead each node costs a few table reads: the fastest way to count.
    using counting = tempo::propagation::backward_checking;
    std::cout << "Consistent scenarios of n intervals (all 13 relations on every pair):\n";
    for (std::size_t n = 1; n <= 6; ++n) {
        const auto start = std::chrono::steady_clock::now();
        const tempo::search_report report =
            tempo::count_assignments<counting>(tempo::assignment_problem<interval_algebra>(n));
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cout << "  n = " << n << ": " << std::setw(10) << report.solutions << "  in "
                  << std::fixed << std::setprecision(3) << seconds << " s\n";
    }

    // Three actions of a breakfast: the left hand holds the bowl, the right pours cereals,
    // then milk. Degrees as a relation assessment of demonstrations might give them.
    enum : std::size_t { hold_bowl, pour_cereals, pour_milk };
    tempo::assignment_problem<interval_algebra> task(3);
    task.assign(pour_cereals, pour_milk, relation::before);
    tempo::degree_table<interval_algebra> degrees(3);
    degrees.set(hold_bowl, pour_cereals, relation::contains, 0.8);
    degrees.set(hold_bowl, pour_cereals, relation::started_by, 0.3);
    degrees.set(hold_bowl, pour_milk, relation::contains, 0.6);
    degrees.set(hold_bowl, pour_milk, relation::finished_by, 0.5);
    degrees.set(hold_bowl, pour_milk, relation::overlaps, 0.2);
    const tempo::paper_scorer<interval_algebra> scorer(degrees);

    const auto best = tempo::best_assignments(task, scorer, 5);
    std::cout << "\nBest 5 assignments (bowl-cereals, bowl-milk, cereals-milk) and their scores:\n";
    for (const auto& assignment : best.assignments) {
        std::cout << "  " << std::setw(2) << assignment.relation(hold_bowl, pour_cereals) << "  "
                  << std::setw(2) << assignment.relation(hold_bowl, pour_milk) << "  "
                  << std::setw(2) << assignment.relation(pour_cereals, pour_milk) << "   score "
                  << std::setprecision(2) << assignment.score << '\n';
    }
    return best.report.complete() ? 0 : 1;
}
