// The 13 basic relations of Allen's interval algebra, numbered as in DESIGN.md so that the
// converse of index i is 12 - i, with their names and their endpoint semantics (the sign
// pattern of the four keypoint differences). Pure constexpr data; must never allocate except
// when formatting an error.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "tempo/allen/relation_set.hpp"
#include "tempo/core/error.hpp"

namespace tempo::allen {

/// How interval a relates to interval b.
enum class relation : std::uint8_t {
    before,        ///< `<`  a⁺ < b⁻
    meets,         ///< `m`  a⁺ = b⁻
    overlaps,      ///< `o`  a⁻ < b⁻ < a⁺ < b⁺
    finished_by,   ///< `fi` a⁻ < b⁻, a⁺ = b⁺
    contains,      ///< `di` a⁻ < b⁻, b⁺ < a⁺
    started_by,    ///< `si` a⁻ = b⁻, b⁺ < a⁺
    equals,        ///< `=`  a⁻ = b⁻, a⁺ = b⁺
    starts,        ///< `s`  a⁻ = b⁻, a⁺ < b⁺
    during,        ///< `d`  b⁻ < a⁻, a⁺ < b⁺
    finishes,      ///< `f`  b⁻ < a⁻, a⁺ = b⁺
    overlapped_by, ///< `oi` b⁻ < a⁻ < b⁺ < a⁺
    met_by,        ///< `mi` a⁻ = b⁺
    after,         ///< `>`  b⁺ < a⁻
};

inline constexpr std::size_t relation_count = 13;

using relation_set = basic_relation_set<relation, relation_count>;

inline constexpr std::array<relation, relation_count> all_relations = {
    relation::before,   relation::meets,      relation::overlaps,      relation::finished_by,
    relation::contains, relation::started_by, relation::equals,        relation::starts,
    relation::during,   relation::finishes,   relation::overlapped_by, relation::met_by,
    relation::after,
};

[[nodiscard]] constexpr std::size_t index(relation r) noexcept {
    return static_cast<std::size_t>(r);
}

[[nodiscard]] constexpr relation converse(relation r) noexcept {
    return static_cast<relation>(relation_count - 1 - index(r));
}

inline constexpr std::array<std::string_view, relation_count> short_names = {
    "<", "m", "o", "fi", "di", "si", "=", "s", "d", "f", "oi", "mi", ">"};

inline constexpr std::array<std::string_view, relation_count> long_names = {
    "before", "meets",  "overlaps", "finished-by",   "contains", "started-by", "equals",
    "starts", "during", "finishes", "overlapped-by", "met-by",   "after"};

[[nodiscard]] constexpr std::string_view short_name(relation r) noexcept {
    return short_names[index(r)];
}
[[nodiscard]] constexpr std::string_view long_name(relation r) noexcept {
    return long_names[index(r)];
}

/// The relation named `name` by its short ("oi") or long ("overlapped-by") name; long names
/// also accept '_' for '-' ("overlapped_by"). Empty when nothing matches.
[[nodiscard]] constexpr std::optional<relation> find_relation(std::string_view name) noexcept {
    for (const relation r : all_relations) {
        if (name == short_name(r) || name == long_name(r)) {
            return r;
        }
        const std::string_view spelled = long_name(r);
        if (name.size() == spelled.size()) {
            bool same = true;
            for (std::size_t at = 0; at < name.size() && same; ++at) {
                same = name[at] == spelled[at] || (spelled[at] == '-' && name[at] == '_');
            }
            if (same) {
                return r;
            }
        }
    }
    return std::nullopt;
}

/// Like find_relation, but raises input_error naming the unknown text and the valid names.
[[nodiscard]] inline relation parse_relation(std::string_view name) {
    if (const std::optional<relation> found = find_relation(name)) {
        return *found;
    }
    std::string known;
    for (const relation r : all_relations) {
        known += known.empty() ? "" : ", ";
        known += short_name(r);
    }
    throw input_error("unknown Allen relation \"" + std::string(name) + "\": expected one of " +
                      known + " or their long names");
}

inline std::ostream& operator<<(std::ostream& out, relation r) { return out << short_name(r); }

/// Sign of one keypoint difference.
enum class sign : std::uint8_t { less, equal, greater };

/// The signs of (a⁻ − b⁻, a⁻ − b⁺, a⁺ − b⁻, a⁺ − b⁺) that define a relation.
using sign_pattern = std::array<sign, 4>;

/// Each relation's defining sign pattern (DESIGN.md §3); 13 of the 81 patterns occur.
[[nodiscard]] constexpr sign_pattern pattern_of(relation r) noexcept {
    constexpr sign lt = sign::less;
    constexpr sign eq = sign::equal;
    constexpr sign gt = sign::greater;
    constexpr std::array<sign_pattern, relation_count> patterns = {{
        {lt, lt, lt, lt}, // <
        {lt, lt, eq, lt}, // m
        {lt, lt, gt, lt}, // o
        {lt, lt, gt, eq}, // fi
        {lt, lt, gt, gt}, // di
        {eq, lt, gt, gt}, // si
        {eq, lt, gt, eq}, // =
        {eq, lt, gt, lt}, // s
        {gt, lt, gt, lt}, // d
        {gt, lt, gt, eq}, // f
        {gt, lt, gt, gt}, // oi
        {gt, eq, gt, gt}, // mi
        {gt, gt, gt, gt}, // >
    }};
    return patterns[index(r)];
}

namespace detail {

[[nodiscard]] constexpr std::size_t pattern_code(sign_pattern pattern) noexcept {
    std::size_t code = 0;
    for (const sign s : pattern) {
        code = code * 3 + static_cast<std::size_t>(s);
    }
    return code;
}

/// For each of the 81 pattern codes, 1 + the index of its relation, or 0 when unrealisable.
inline constexpr std::array<std::uint8_t, 81> relation_by_pattern = [] {
    std::array<std::uint8_t, 81> table{};
    for (const relation r : all_relations) {
        table[pattern_code(pattern_of(r))] = static_cast<std::uint8_t>(index(r) + 1);
    }
    return table;
}();

} // namespace detail

/// The relation with sign pattern `pattern`, or empty when no pair of intervals has it.
[[nodiscard]] constexpr std::optional<relation> relation_with_pattern(
    sign_pattern pattern) noexcept {
    const std::uint8_t entry = detail::relation_by_pattern[detail::pattern_code(pattern)];
    if (entry == 0) {
        return std::nullopt;
    }
    return static_cast<relation>(entry - 1);
}

template <class T>
[[nodiscard]] constexpr sign sign_of_difference(T left, T right) noexcept {
    return left < right ? sign::less : (right < left ? sign::greater : sign::equal);
}

/// The exact relation of [a_start, a_end] to [b_start, b_end]; both must have end > start.
template <class T>
[[nodiscard]] constexpr relation exact_relation(T a_start, T a_end, T b_start, T b_end) noexcept {
    return *relation_with_pattern(
        {sign_of_difference(a_start, b_start), sign_of_difference(a_start, b_end),
         sign_of_difference(a_end, b_start), sign_of_difference(a_end, b_end)});
}

} // namespace tempo::allen
