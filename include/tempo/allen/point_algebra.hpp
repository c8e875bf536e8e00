// The point algebra (<, =, >) on time points: the second model of qualitative_algebra, with
// its composition table derived at compile time from the order of integers, as Allen's is.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "tempo/allen/composition_table.hpp"
#include "tempo/allen/relation_set.hpp"
#include "tempo/allen/tabled_algebra.hpp"
#include "tempo/core/error.hpp"

namespace tempo::point {

/// How time point p relates to time point q; the converse of index i is 2 - i.
enum class relation : std::uint8_t { before, equals, after };

inline constexpr std::size_t relation_count = 3;

using relation_set = basic_relation_set<relation, relation_count>;

inline constexpr std::array<relation, relation_count> all_relations = {
    relation::before, relation::equals, relation::after};

[[nodiscard]] constexpr std::size_t index(relation r) noexcept {
    return static_cast<std::size_t>(r);
}
[[nodiscard]] constexpr relation converse(relation r) noexcept {
    return static_cast<relation>(relation_count - 1 - index(r));
}
inline constexpr std::array<std::string_view, relation_count> short_names = {"<", "=", ">"};
inline constexpr std::array<std::string_view, relation_count> long_names = {"before", "equals",
                                                                            "after"};

[[nodiscard]] constexpr std::string_view short_name(relation r) noexcept {
    return short_names[index(r)];
}
[[nodiscard]] constexpr std::string_view long_name(relation r) noexcept {
    return long_names[index(r)];
}

[[nodiscard]] constexpr std::optional<relation> find_relation(std::string_view name) noexcept {
    for (const relation r : all_relations) {
        if (name == short_name(r) || name == long_name(r)) {
            return r;
        }
    }
    return std::nullopt;
}

/// Like find_relation, but raises input_error naming the unknown text.
[[nodiscard]] inline relation parse_relation(std::string_view name) {
    if (const std::optional<relation> found = find_relation(name)) {
        return *found;
    }
    throw input_error("unknown point relation \"" + std::string(name) +
                      "\": expected one of <, =, > or before, equals, after");
}

inline std::ostream& operator<<(std::ostream& out, relation r) { return out << short_name(r); }

template <class T>
[[nodiscard]] constexpr relation relation_of(T p, T q) noexcept {
    return p < q ? relation::before : (q < p ? relation::after : relation::equals);
}

namespace detail {

using bits = relation_set::bits_type;

/// compose(r, s) from every triple of points in {0, 1, 2}: three points have at most three
/// distinct values, so the grid realises every configuration.
[[nodiscard]] constexpr std::array<bits, relation_count * relation_count> derive_composition() {
    constexpr int grid = 3;
    std::array<bits, relation_count * relation_count> table{};
    for (int p = 0; p < grid; ++p) {
        for (int q = 0; q < grid; ++q) {
            for (int r = 0; r < grid; ++r) {
                const std::size_t cell =
                    index(relation_of(p, q)) * relation_count + index(relation_of(q, r));
                table[cell] = static_cast<bits>(table[cell] | (1U << index(relation_of(p, r))));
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

} // namespace tempo::point

namespace tempo {

/// The point algebra as a model of qualitative_algebra.
using point_algebra = point::algebra;

} // namespace tempo
