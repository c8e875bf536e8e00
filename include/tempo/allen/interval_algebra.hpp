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
    std::array<bits, relation_count * relation_count> table{};
    for (int a0 = 0; a0 < grid; ++a0) {
        for (int a1 = a0 + 1; a1 < grid; ++a1) {
            for (int b0 = 0; b0 < grid; ++b0) {
                for (int b1 = b0 + 1; b1 < grid; ++b1) {
                    const std::size_t ab = index(exact_relation(a0, a1, b0, b1));
                    for (int c0 = 0; c0 < grid; ++c0) {
                        for (int c1 = c0 + 1; c1 < grid; ++c1) {
                            const std::size_t bc = index(exact_relation(b0, b1, c0, c1));
                            const std::size_t ac = index(exact_relation(a0, a1, c0, c1));
                            table[ab * relation_count + bc] =
                                static_cast<bits>(table[ab * relation_count + bc] | (1U << ac));
                        }
                    }
                }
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
