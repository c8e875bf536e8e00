// The ORD-Horn subclass of Allen's algebra (Nebel & Bürckert 1995): the 868 relation sets
// whose networks path consistency decides, the unique maximal tractable subclass that holds
// every basic relation. Derived at compile time, not typed in, through Ligozat's geometric
// characterisation (Ligozat 1996, "A new proof of tractability for ORD-Horn relations"): the
// ORD-Horn relations are the pre-convex ones.
//
// Each basic relation of a to b is a point of the lattice {0..4}²: the positions of a⁻ and
// of a⁺ among b's endpoints (0 before b⁻, 1 at b⁻, 2 between, 3 at b⁺, 4 after b⁺). Its
// dimension is the number of coordinates not at an endpoint (before is 2, meets 1, equals 0).
// A set is convex when it holds every basic relation of the lattice box its members span,
// and pre-convex when that box adds only basic relations of lower dimension than the set's
// own largest one. The test suite checks the count (868) and closure under converse,
// intersection and composition at compile time.
#pragma once

#include <boost/container/static_vector.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/allen/relation_set.hpp"

namespace tempo::allen {

namespace detail {

/// A relation's two lattice coordinates, from its sign pattern: the position of an endpoint
/// of a is the number of b's endpoints it has passed, an equal one counting a half (times 2).
struct lattice_point {
    std::size_t start = 0;
    std::size_t end = 0;
};

[[nodiscard]] constexpr std::size_t position(sign versus_start, sign versus_end) noexcept {
    return static_cast<std::size_t>(versus_start) + static_cast<std::size_t>(versus_end);
}

[[nodiscard]] constexpr lattice_point lattice_point_of(relation r) noexcept {
    const sign_pattern signs = pattern_of(r);
    return {position(signs[0], signs[1]), position(signs[2], signs[3])};
}

[[nodiscard]] constexpr std::size_t dimension(relation r) noexcept {
    const lattice_point point = lattice_point_of(r);
    return (point.start % 2 == 0 ? 1U : 0U) + (point.end % 2 == 0 ? 1U : 0U);
}

inline constexpr std::size_t set_count = std::size_t{1} << relation_count;

/// Membership of every one of the 8192 sets in the two subclasses, one bit each.
struct subclass_bits {
    std::array<std::uint64_t, set_count / 64> ord_horn{};
    std::array<std::uint64_t, set_count / 64> convex{};
};

/// Each set's lattice box and largest dimension come from the set without its lowest
/// member's, grown by that member's; then a set is convex when its box adds nothing, and
/// pre-convex when it adds only relations of lower dimension. On plain arrays: headers pay
/// for this constant evaluation wherever they are included, and a constant evaluation pays
/// for every call.
inline constexpr subclass_bits subclasses = [] {
    unsigned start[relation_count] = {};
    unsigned end[relation_count] = {};
    unsigned dimension_of[relation_count] = {};
    for (std::size_t r = 0; r < relation_count; ++r) {
        const lattice_point point = lattice_point_of(all_relations[r]);
        start[r] = static_cast<unsigned>(point.start);
        end[r] = static_cast<unsigned>(point.end);
        dimension_of[r] = static_cast<unsigned>(dimension(all_relations[r]));
    }
    // The basic relations inside each box [low start, high start] x [low end, high end].
    unsigned box_members[5][5][5][5] = {};
    for (unsigned low_start = 0; low_start < 5; ++low_start) {
        for (unsigned high_start = low_start; high_start < 5; ++high_start) {
            for (unsigned low_end = 0; low_end < 5; ++low_end) {
                for (unsigned high_end = low_end; high_end < 5; ++high_end) {
                    unsigned inside = 0;
                    for (std::size_t r = 0; r < relation_count; ++r) {
                        if (low_start <= start[r] && start[r] <= high_start && low_end <= end[r] &&
                            end[r] <= high_end) {
                            inside |= 1U << r;
                        }
                    }
                    box_members[low_start][high_start][low_end][high_end] = inside;
                }
            }
        }
    }
    unsigned char low_start[set_count] = {};
    unsigned char high_start[set_count] = {};
    unsigned char low_end[set_count] = {};
    unsigned char high_end[set_count] = {};
    unsigned char largest_dimension[set_count] = {};
    for (std::size_t set = 1; set < set_count; ++set) {
        std::size_t lowest = 0;
        while (((set >> lowest) & 1U) == 0) {
            ++lowest;
        }
        const std::size_t rest = set & (set - 1);
        const auto merge = [rest](const unsigned char* bound, unsigned value, bool take_min) {
            if (rest == 0) {
                return static_cast<unsigned char>(value);
            }
            const unsigned other = bound[rest];
            return static_cast<unsigned char>(take_min ? (value < other ? value : other)
                                                       : (value > other ? value : other));
        };
        low_start[set] = merge(low_start, start[lowest], true);
        high_start[set] = merge(high_start, start[lowest], false);
        low_end[set] = merge(low_end, end[lowest], true);
        high_end[set] = merge(high_end, end[lowest], false);
        largest_dimension[set] = merge(largest_dimension, dimension_of[lowest], false);
    }
    subclass_bits bits;
    // The empty set: the subclasses are closed under intersection (before and after).
    bits.ord_horn[0] = 1;
    bits.convex[0] = 1;
    for (std::size_t set = 1; set < set_count; ++set) {
        const unsigned closure =
            box_members[low_start[set]][high_start[set]][low_end[set]][high_end[set]];
        const unsigned added = closure & ~static_cast<unsigned>(set);
        const std::uint64_t bit = std::uint64_t{1} << (set % 64);
        if (added == 0) {
            bits.convex[set / 64] |= bit;
        }
        if (added == 0 || largest_dimension[added] < largest_dimension[set]) {
            bits.ord_horn[set / 64] |= bit;
        }
    }
    return bits;
}();

[[nodiscard]] constexpr bool member(const std::array<std::uint64_t, set_count / 64>& words,
                                    relation_set set) noexcept {
    const std::size_t bits = set.bits();
    return ((words[bits / 64] >> (bits % 64)) & 1U) != 0;
}

} // namespace detail

/// True when `set` is an ORD-Horn relation.
[[nodiscard]] constexpr bool is_ord_horn(relation_set set) noexcept {
    return detail::member(detail::subclasses.ord_horn, set);
}

/// True when `set` is convex: every basic relation in the lattice box its members span is in
/// it (the 82 non-empty convex relations, Ligozat 1994). Convex relations are ORD-Horn.
[[nodiscard]] constexpr bool is_convex(relation_set set) noexcept {
    return detail::member(detail::subclasses.convex, set);
}

/// The ORD-Horn relations, ordered by their bits.
[[nodiscard]] constexpr std::array<relation_set, 868> ord_horn_relations() noexcept {
    std::array<relation_set, 868> members{};
    std::size_t next = 0;
    for (std::size_t set = 0; set < detail::set_count && next < members.size(); ++set) {
        const relation_set candidate =
            relation_set::from_bits(static_cast<relation_set::bits_type>(set));
        if (is_ord_horn(candidate)) {
            members[next++] = candidate;
        }
    }
    return members;
}

/// The parts a relation splits into: at most one per basic relation.
using relation_parts = boost::container::static_vector<relation_set, relation_count>;

/// Splits a relation into disjoint ORD-Horn relations whose union it is, few of them: the
/// largest ORD-Horn subset of what is left, repeatedly (a singleton always is one, so this
/// ends). A relation that is ORD-Horn is its own only part. The parts come largest first.
[[nodiscard]] inline relation_parts split_into_ord_horn(relation_set set) noexcept {
    relation_parts parts;
    relation_set rest = set;
    while (!rest.empty()) {
        relation_set largest{rest.front()};
        // Every subset of `rest`, by the bits of `rest`.
        using bits_type = relation_set::bits_type;
        const bits_type all = rest.bits();
        for (bits_type subset = all; subset != 0;
             subset = static_cast<bits_type>((subset - 1) & all)) {
            const relation_set candidate = relation_set::from_bits(subset);
            if (candidate.size() > largest.size() && is_ord_horn(candidate)) {
                largest = candidate;
            }
        }
        parts.push_back(largest);
        rest -= largest;
    }
    return parts;
}

/// The splitting policy of a consistency search over Allen's algebra that branches on
/// ORD-Horn relations rather than basic ones (Nebel 1997): path consistency decides a network
/// of ORD-Horn relations, so the search stops splitting there, and each split has fewer parts.
/// Every relation's parts are computed once, on first use.
struct ord_horn_splitting {
    [[nodiscard]] static bool tractable(relation_set set) noexcept { return is_ord_horn(set); }

    [[nodiscard]] static const relation_parts& parts(relation_set set) {
        static const std::vector<relation_parts> table = [] {
            std::vector<relation_parts> parts(detail::set_count);
            for (std::size_t bits = 0; bits < detail::set_count; ++bits) {
                parts[bits] = split_into_ord_horn(
                    relation_set::from_bits(static_cast<relation_set::bits_type>(bits)));
            }
            return parts;
        }();
        return table[set.bits()];
    }
};

} // namespace tempo::allen
