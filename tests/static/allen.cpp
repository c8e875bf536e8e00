// Compile-time checks of the derived composition tables: the published counts for Allen's
// algebra, its algebraic laws, and the point algebra's table. Compiling this file is the test.
#include <cstddef>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/point_algebra.hpp"

namespace {

using tempo::allen::all_relations;
using tempo::allen::compose;
using tempo::allen::converse;
using tempo::allen::relation;
using tempo::allen::relation_set;

static_assert(tempo::qualitative_algebra<tempo::interval_algebra>);
static_assert(tempo::qualitative_algebra<tempo::point_algebra>);

struct table_counts {
    std::size_t members = 0;
    std::size_t singletons = 0;
    std::size_t full = 0;
};

constexpr table_counts count_cells() {
    table_counts counts;
    for (const relation r : all_relations) {
        for (const relation s : all_relations) {
            const relation_set cell = compose(r, s);
            counts.members += cell.size();
            counts.singletons += cell.is_singleton() ? 1 : 0;
            counts.full += cell.is_universe() ? 1 : 0;
        }
    }
    return counts;
}

// Allen (1983), and the number of consistent atomic networks on 3 intervals (OEIS A055203).
static_assert(count_cells().members == 409);
static_assert(count_cells().singletons == 97);
static_assert(count_cells().full == 3);

constexpr bool equals_is_identity() {
    for (const relation r : all_relations) {
        if (compose(relation::equals, r) != relation_set{r} ||
            compose(r, relation::equals) != relation_set{r}) {
            return false;
        }
    }
    return true;
}
static_assert(equals_is_identity());

constexpr bool converse_reverses_composition() {
    for (const relation r : all_relations) {
        for (const relation s : all_relations) {
            if (converse(compose(r, s)) != compose(converse(s), converse(r))) {
                return false;
            }
        }
    }
    return true;
}
static_assert(converse_reverses_composition());

constexpr bool converse_is_involution() {
    for (const relation r : all_relations) {
        if (converse(converse(r)) != r ||
            tempo::allen::index(converse(r)) != 12 - tempo::allen::index(r)) {
            return false;
        }
    }
    for (unsigned bits = 0; bits < 8192; ++bits) {
        const relation_set set =
            relation_set::from_bits(static_cast<relation_set::bits_type>(bits));
        if (converse(converse(set)) != set || converse(set).size() != set.size()) {
            return false;
        }
    }
    return true;
}
static_assert(converse_is_involution());

// A few cells everyone knows (Allen 1983, Table 4).
static_assert(compose(relation::before, relation::before) == relation_set{relation::before});
static_assert(compose(relation::meets, relation::meets) == relation_set{relation::before});
static_assert(compose(relation::before, relation::after).is_universe());
static_assert(compose(relation::during, relation::contains).is_universe());
static_assert(compose(relation::overlaps, relation::overlaps) ==
              relation_set{relation::before, relation::meets, relation::overlaps});
static_assert(compose(relation::starts, relation::started_by) ==
              relation_set{relation::started_by, relation::equals, relation::starts});

// Set composition is the union of its members' cells.
static_assert(compose(relation_set{relation::meets, relation::starts}, relation::during) ==
              (compose(relation::meets, relation::during) |
               compose(relation::starts, relation::during)));
static_assert(compose(relation_set::universe(), relation_set{relation::equals}).is_universe());
static_assert(compose(relation_set{}, relation_set::universe()).empty());

namespace point = tempo::point;
static_assert(point::compose(point::relation::before, point::relation::before) ==
              point::relation_set{point::relation::before});
static_assert(point::compose(point::relation::before, point::relation::equals) ==
              point::relation_set{point::relation::before});
static_assert(point::compose(point::relation::before, point::relation::after).is_universe());
static_assert(point::compose(point::relation::after, point::relation::before).is_universe());
static_assert(point::compose(point::relation::equals, point::relation::after) ==
              point::relation_set{point::relation::after});
static_assert(point::converse(point::relation_set{point::relation::before}) ==
              point::relation_set{point::relation::after});

constexpr std::size_t point_table_members() {
    std::size_t members = 0;
    for (const point::relation r : point::all_relations) {
        for (const point::relation s : point::all_relations) {
            members += point::compose(r, s).size();
        }
    }
    return members;
}
// 13 consistent networks of three points: the ordered Bell number for n = 3.
static_assert(point_table_members() == 13);

} // namespace
