// The concepts generic code over qualitative algebras is written against: a relation-set
// type (a small value type with set operations) and an algebra (basic relations, identity,
// universe, converse and composition). interval_algebra and point_algebra model them.
#pragma once

#include <concepts>
#include <cstddef>
#include <ostream>
#include <ranges>
#include <type_traits>

namespace tempo {

/// A set of basic relations `Relation`: cheap to copy, with membership, size, and the usual
/// set operations.
template <class Set, class Relation>
concept relation_set_of = std::regular<Set> && std::is_trivially_copyable_v<Set> &&
                          requires(Set set, const Set& other, Relation member) {
                              { set.contains(member) } -> std::same_as<bool>;
                              { set.empty() } -> std::same_as<bool>;
                              { set.size() } -> std::convertible_to<std::size_t>;
                              { set.is_singleton() } -> std::same_as<bool>;
                              { set.front() } -> std::same_as<Relation>;
                              { set.is_subset_of(other) } -> std::same_as<bool>;
                              { set | other } -> std::same_as<Set>;
                              { (set & other) } -> std::same_as<Set>;
                              { set - other } -> std::same_as<Set>;
                              { set.insert(member) } -> std::same_as<Set&>;
                              { Set{member} } -> std::same_as<Set>;
                              requires std::ranges::forward_range<Set>;
                              requires std::same_as<std::ranges::range_value_t<Set>, Relation>;
                          };

/// A qualitative calculus: a finite set of jointly exhaustive, pairwise disjoint basic
/// relations closed under converse, with an identity and a composition table.
template <class Algebra>
concept qualitative_algebra =
    requires {
        typename Algebra::relation;
        typename Algebra::relation_set;
        { Algebra::relation_count } -> std::convertible_to<std::size_t>;
    } && std::is_enum_v<typename Algebra::relation> &&
    relation_set_of<typename Algebra::relation_set, typename Algebra::relation> &&
    requires(typename Algebra::relation r, typename Algebra::relation_set s, std::ostream& out) {
        { Algebra::basic_relations() } -> std::ranges::forward_range;
        { Algebra::identity() } -> std::same_as<typename Algebra::relation>;
        { Algebra::universe() } -> std::same_as<typename Algebra::relation_set>;
        { Algebra::converse(r) } -> std::same_as<typename Algebra::relation>;
        { Algebra::converse(s) } -> std::same_as<typename Algebra::relation_set>;
        { Algebra::compose(r, r) } -> std::same_as<typename Algebra::relation_set>;
        { Algebra::compose(r, s) } -> std::same_as<typename Algebra::relation_set>;
        { Algebra::compose(s, r) } -> std::same_as<typename Algebra::relation_set>;
        { Algebra::compose(s, s) } -> std::same_as<typename Algebra::relation_set>;
        { out << r } -> std::same_as<std::ostream&>;
        { out << s } -> std::same_as<std::ostream&>;
    };

} // namespace tempo
