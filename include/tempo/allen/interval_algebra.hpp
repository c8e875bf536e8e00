// Allen's interval algebra: the composition table derived at compile time from the endpoint
// semantics of the 13 relations, composition of relation sets in constant time, and the
// algebra as a model of qualitative_algebra. No table here is typed in.
#pragma once

#include <array>
#include <cstddef>

#include "tempo/allen/composition_table.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/allen/relation_set.hpp"
#include "tempo/allen/tabled_algebra.hpp"

namespace tempo::allen {

namespace detail {

using bits = relation_set::bits_type;

/// compose(r, s) for all basic r, s, found by enumerating every triple of intervals with
/// integer endpoints in [0, 5]: three intervals have at most six distinct endpoints, so every
/// configuration of a, b and c occurs on that grid up to an order-preserving relabelling.
[[nodiscard]] constexpr std::array<bits, relation_count * relation_count> derive_composition() {
    constexpr int grid = 6;
    constexpr std::size_t interval_count = grid * (grid - 1) / 2;
    std::array<int, interval_count> starts{};
    std::array<int, interval_count> ends{};
    std::size_t next = 0;
    for (int start = 0; start < grid; ++start) {
        for (int end = start + 1; end < grid; ++end) {
            starts[next] = start;
            ends[next++] = end;
        }
    }
    // Relations of every pair of grid intervals, computed once: the triple loop below then
    // only looks them up (compilers bound the work of a constant evaluation).
    std::array<std::size_t, interval_count * interval_count> between{};
    for (std::size_t x = 0; x < interval_count; ++x) {
        for (std::size_t y = 0; y < interval_count; ++y) {
            between[x * interval_count + y] =
                index(exact_relation(starts[x], ends[x], starts[y], ends[y]));
        }
    }
    std::array<bits, relation_count * relation_count> table{};
    for (std::size_t a = 0; a < interval_count; ++a) {
        for (std::size_t b = 0; b < interval_count; ++b) {
            const std::size_t row = between[a * interval_count + b] * relation_count;
            for (std::size_t c = 0; c < interval_count; ++c) {
                const std::size_t cell = row + between[b * interval_count + c];
                table[cell] =
                    static_cast<bits>(table[cell] | (1U << between[a * interval_count + c]));
            }
        }
    }
    return table;
}

inline constexpr tempo::detail::set_composition<relation_count, bits> composition{
    derive_composition()};

} // namespace detail

using algebra = tempo::detail::tabled_algebra<relation, relation_count, relation::equals,
                                              all_relations, detail::composition>;

/// The relations a r c can have when a r1 b and b r2 c.
[[nodiscard]] constexpr relation_set compose(relation r1, relation r2) noexcept {
    return algebra::compose(r1, r2);
}
[[nodiscard]] constexpr relation_set compose(relation r1, relation_set s2) noexcept {
    return algebra::compose(r1, s2);
}
[[nodiscard]] constexpr relation_set compose(relation_set s1, relation r2) noexcept {
    return algebra::compose(s1, r2);
}
[[nodiscard]] constexpr relation_set compose(relation_set s1, relation_set s2) noexcept {
    return algebra::compose(s1, s2);
}
[[nodiscard]] constexpr relation_set converse(relation_set set) noexcept {
    return algebra::converse(set);
}

} // namespace tempo::allen

namespace tempo {

/// Allen's interval algebra as a model of qualitative_algebra.
using interval_algebra = allen::algebra;

} // namespace tempo
