// Compile-time checks of the ORD-Horn subclass (allen/ord_horn.hpp): its published size, the
// convex relations inside it, and that it is a subalgebra (closed under converse,
// intersection and composition), which is what makes path consistency decide its networks.
// Compiling this file is the test.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/ord_horn.hpp"

namespace {

using tempo::allen::all_relations;
using tempo::allen::is_convex;
using tempo::allen::is_ord_horn;
using tempo::allen::relation;
using tempo::allen::relation_set;

constexpr std::size_t count_members(const std::array<std::uint64_t, 128>& words) {
    std::size_t count = 0;
    for (const std::uint64_t word : words) {
        count += static_cast<std::size_t>(std::popcount(word));
    }
    return count;
}

// Nebel & Bürckert (1995): 868 ORD-Horn relations, the empty one included; Ligozat (1994):
// 82 non-empty convex relations.
static_assert(count_members(tempo::allen::detail::subclasses.ord_horn) == 868);
static_assert(count_members(tempo::allen::detail::subclasses.convex) == 83);

constexpr bool holds_basic_relations_and_the_universe() {
    for (const relation r : all_relations) {
        if (!is_ord_horn(relation_set{r})) {
            return false;
        }
    }
    return is_ord_horn(relation_set::universe());
}
static_assert(holds_basic_relations_and_the_universe());

constexpr bool convex_relations_are_ord_horn() {
    for (unsigned bits = 0; bits < 8192; ++bits) {
        const relation_set set =
            relation_set::from_bits(static_cast<relation_set::bits_type>(bits));
        if (is_convex(set) && !is_ord_horn(set)) {
            return false;
        }
    }
    return true;
}
static_assert(convex_relations_are_ord_horn());

// {<, >} is the classic relation outside the subclass: "before or after" has no ORD-Horn
// clause form (Nebel & Bürckert 1995, Section 4).
static_assert(!is_ord_horn(relation_set{relation::before, relation::after}));
static_assert(is_ord_horn(relation_set{relation::before, relation::meets, relation::overlaps}));

constexpr auto members = tempo::allen::ord_horn_relations();

constexpr bool closed_under_converse() {
    for (const relation_set set : members) {
        if (!is_ord_horn(tempo::allen::converse(set))) {
            return false;
        }
    }
    return true;
}
static_assert(closed_under_converse());

// Pairs of members checked in rows [first, last), one constant evaluation per block of rows
// since compilers bound the work of each. Half the pairs suffice: the subclass is closed
// under converse (checked above), and converse maps A ∩ B to A' ∩ B' and A ∘ B to B' ∘ A'.
// Row i takes the columns j whose converse is member i or later: each pair or its image
// under converse is among them. Composition distributes over union, so a row's composition
// with any set is the union of its compositions with the set's low 7 and high 6 members,
// read from two small tables built per row. The loops work on plain arrays of bits: a
// constant evaluation pays for every function call.
constexpr bool closed_under_intersection_and_composition(std::size_t first, std::size_t last) {
    constexpr std::size_t count = members.size();
    constexpr std::size_t low_width = 7;
    constexpr std::size_t high_base = std::size_t{1} << low_width;
    std::uint64_t words[128] = {};
    for (std::size_t word = 0; word < 128; ++word) {
        words[word] = tempo::allen::detail::subclasses.ord_horn[word];
    }
    unsigned bits_of[count] = {};
    unsigned converse_bits_of[count] = {};
    for (std::size_t at = 0; at < count; ++at) {
        bits_of[at] = members[at].bits();
        converse_bits_of[at] = tempo::allen::converse(members[at]).bits();
    }
    for (std::size_t row = first; row < last; ++row) {
        unsigned with_basic[13] = {};
        for (const relation r : all_relations) {
            with_basic[tempo::allen::index(r)] =
                tempo::allen::compose(members[row], relation_set{r}).bits();
        }
        // Entries [0, 128) by the low members, [128, 192) by the high ones.
        unsigned with_part[high_base + (std::size_t{1} << (13 - low_width))] = {};
        for (std::size_t bit = 0; bit < 13; ++bit) {
            const std::size_t base = bit < low_width ? 0 : high_base;
            const std::size_t span = std::size_t{1} << (bit < low_width ? bit : bit - low_width);
            for (std::size_t value = span; value < 2 * span; ++value) {
                with_part[base + value] = with_part[base + value - span] | with_basic[bit];
            }
        }
        for (std::size_t image = row; image < count; ++image) {
            const unsigned column = converse_bits_of[image];
            const unsigned meet = bits_of[row] & column;
            const unsigned composed =
                with_part[column & (high_base - 1)] | with_part[high_base + (column >> low_width)];
            if (((words[meet / 64] >> (meet % 64)) & 1U) == 0 ||
                ((words[composed / 64] >> (composed % 64)) & 1U) == 0) {
                return false;
            }
        }
    }
    return true;
}
static_assert(closed_under_intersection_and_composition(0, 45));
static_assert(closed_under_intersection_and_composition(45, 92));
static_assert(closed_under_intersection_and_composition(92, 142));
static_assert(closed_under_intersection_and_composition(142, 196));
static_assert(closed_under_intersection_and_composition(196, 255));
static_assert(closed_under_intersection_and_composition(255, 320));
static_assert(closed_under_intersection_and_composition(320, 393));
static_assert(closed_under_intersection_and_composition(393, 481));
static_assert(closed_under_intersection_and_composition(481, 594));
static_assert(closed_under_intersection_and_composition(594, 720));
static_assert(closed_under_intersection_and_composition(720, 868));

} // namespace
