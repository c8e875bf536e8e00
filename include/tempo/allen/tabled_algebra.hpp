// A qualitative algebra whose composition is given by a compile-time table of its basic
// relations: the shared implementation behind interval_algebra and point_algebra. Both
// number their relations so that the converse of index i is Count - 1 - i, which this
// template relies on (converse of a set = bit reversal).
#pragma once

#include <array>
#include <cstddef>

#include "tempo/allen/composition_table.hpp"
#include "tempo/allen/relation_set.hpp"

namespace tempo::detail {

template <class Relation, std::size_t Count, Relation Identity,
          const std::array<Relation, Count>& AllRelations,
          const set_composition<Count, typename basic_relation_set<Relation, Count>::bits_type>&
              Composition>
struct tabled_algebra {
    using relation = Relation;
    using relation_set = basic_relation_set<Relation, Count>;

    static constexpr std::size_t relation_count = Count;

    [[nodiscard]] static constexpr const std::array<Relation, Count>& basic_relations() noexcept {
        return AllRelations;
    }
    [[nodiscard]] static constexpr relation identity() noexcept { return Identity; }
    [[nodiscard]] static constexpr relation_set universe() noexcept {
        return relation_set::universe();
    }
    [[nodiscard]] static constexpr relation converse(relation r) noexcept {
        return static_cast<relation>(Count - 1 - index(r));
    }
    [[nodiscard]] static constexpr relation_set converse(relation_set s) noexcept {
        if constexpr (Count <= converse_table_limit) {
            return relation_set::from_bits(converse_table[s.bits()]);
        } else {
            return relation_set::from_bits(reverse_low_bits<Count>(s.bits()));
        }
    }
    [[nodiscard]] static constexpr relation_set compose(relation r1, relation r2) noexcept {
        return relation_set::from_bits(Composition.basic(index(r1), index(r2)));
    }
    [[nodiscard]] static constexpr relation_set compose(relation r1, relation_set s2) noexcept {
        return relation_set::from_bits(Composition.relation_with_set(index(r1), s2.bits()));
    }
    [[nodiscard]] static constexpr relation_set compose(relation_set s1, relation r2) noexcept {
        return relation_set::from_bits(Composition.set_with_relation(s1.bits(), index(r2)));
    }
    [[nodiscard]] static constexpr relation_set compose(relation_set s1, relation_set s2) noexcept {
        return relation_set::from_bits(Composition.sets(s1.bits(), s2.bits()));
    }

private:
    using bits_type = typename relation_set::bits_type;

    // The converse of a set is on the search's hot path; up to 2^13 sets (16 KiB for Allen)
    // a table beats reversing bits.
    static constexpr std::size_t converse_table_limit = 13;
    static constexpr auto converse_table = [] {
        std::array<bits_type, (std::size_t{1} << (Count <= converse_table_limit ? Count : 1))>
            table{};
        for (std::size_t bits = 0; bits < table.size(); ++bits) {
            table[bits] = reverse_low_bits<Count>(static_cast<bits_type>(bits));
        }
        return table;
    }();

    [[nodiscard]] static constexpr std::size_t index(relation r) noexcept {
        return static_cast<std::size_t>(r);
    }
};

} // namespace tempo::detail
