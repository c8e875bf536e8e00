// The Allen relation between two measured intervals, with a tolerance for frame-quantised
// data. Validates its input (input_error names the values); never returns a relation the
// intervals cannot have at tolerance zero on the differences that are clearly non-zero.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo::allen {

/// The relation of a to b where endpoints closer than `tolerance` count as equal.
///
/// Reading each keypoint difference with the tolerance can give one of the 68 sign patterns
/// no pair of intervals has (a shorter than the tolerance "equals" both ends of b's start).
/// Then the result is the realisable pattern nearest to it: it keeps the sign of every
/// difference larger than the tolerance, reads each small difference as equal or as its
/// exact sign, keeps as many equalities as possible, and among those prefers the one that
/// equates the smallest total distance (then the lowest relation index). With tolerance 0
/// this is the exact relation.
[[nodiscard]] inline relation relation_of(const interval& a, const interval& b,
                                          double tolerance = 0.0) {
    check_interval(a, "relation_of: interval a");
    check_interval(b, "relation_of: interval b");
    if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
        throw input_error("relation_of: tolerance = " + format_number(tolerance) +
                          " is invalid: it must be finite and non-negative");
    }
    const std::array<double, 4> differences = {a.start - b.start, a.start - b.end, a.end - b.start,
                                               a.end - b.end};
    sign_pattern tolerant{};
    for (std::size_t at = 0; at < differences.size(); ++at) {
        tolerant[at] = std::abs(differences[at]) <= tolerance
                           ? sign::equal
                           : sign_of_difference(differences[at], 0.0);
    }
    if (const std::optional<relation> found = relation_with_pattern(tolerant)) {
        return *found;
    }
    relation best = relation::before;
    std::size_t best_equalities = 0;
    double best_snapped = std::numeric_limits<double>::infinity();
    for (const relation candidate : all_relations) {
        const sign_pattern pattern = pattern_of(candidate);
        bool admissible = true;
        std::size_t equalities = 0;
        double snapped = 0.0;
        for (std::size_t at = 0; at < differences.size() && admissible; ++at) {
            const sign exact = sign_of_difference(differences[at], 0.0);
            if (pattern[at] == sign::equal) {
                admissible = tolerant[at] == sign::equal;
                ++equalities;
                snapped += std::abs(differences[at]);
            } else {
                admissible = pattern[at] == exact;
            }
        }
        if (admissible && (equalities > best_equalities ||
                           (equalities == best_equalities && snapped < best_snapped))) {
            best = candidate;
            best_equalities = equalities;
            best_snapped = snapped;
        }
    }
    return best;
}

} // namespace tempo::allen
