// Compile-time checks of every public concept in include/tempo, in the style of mp-units'
// static_assert suites. For each concept:
//   - a minimal archetype written here, the smallest type that models it: the concept asks
//     for no more than it documents;
//   - the library's own models;
//   - for each requirement a near-miss, the archetype with exactly that requirement removed or
//     given a wrong signature, which must not model it: every requirement is really checked.
// Where a concept accepts something its users cannot work with, a "Gap" comment says so and
// the assert records today's answer; flip it when the concept is tightened.
// Compiling this file is the test.
//
// Archetypes only declare their member functions: a concept looks at signatures, never at
// bodies. The few functions defined (trivially) are free functions and friends, which
// compilers would warn are internal and never defined, and begin()/end(), which the range
// concepts odr-use.
#include <array>
#include <compare>
#include <concepts>
#include <cstddef>
#include <iterator>
#include <ostream>
#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/chordal_graph.hpp"
#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/ord_horn.hpp"
#include "tempo/allen/path_consistency.hpp"
#include "tempo/allen/point_algebra.hpp"
#include "tempo/allen/relation_set.hpp"
#include "tempo/eval/timeline.hpp"
#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/problem.hpp"
#include "tempo/qp/qp_concepts.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/consistency.hpp"
#include "tempo/search/scorers.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/trailed_network.hpp"
#include "tempo/stats/gaussian.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/stats/most_likely.hpp"
#include "tempo/stats/stats_concepts.hpp"
#include "tempo/task/action_set.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/task/learning.hpp"
#include "tempo/task/relation_assessment.hpp"
#include "tempo/task/timing_models.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/region.hpp"

namespace {

// ============================================================================================
// tempo/allen/algebra_concepts.hpp
// ============================================================================================

// The smallest calculus: one basic relation, its own converse and the identity.
enum class minimal_relation : unsigned char { equals };
[[maybe_unused]] std::ostream& operator<<(std::ostream& out, minimal_relation) { return out; }

// The same relation without an operator<<, for the algebra that cannot print its relations.
enum class unprintable_relation : unsigned char { equals };

// --- relation_set_of<Set, Relation> ---------------------------------------------------------
// Promises a small regular, trivially copyable value type with membership, size, front, the
// subset test, union, intersection, difference, insert, construction from one member, and
// forward iteration over its members as `Relation`s.
//
// set_of<Relation> is the archetype; set_of<Relation, flaw> breaks exactly one requirement.
enum class set_flaw {
    none,
    no_default_constructor,        // std::regular
    move_only,                     // std::regular (copyable)
    no_equality,                   // std::regular (equality_comparable)
    copied_by_hand,                // std::is_trivially_copyable
    contains_returns_int,          // contains -> bool
    no_empty,                      // empty -> bool
    size_returns_nothing,          // size -> convertible to std::size_t
    no_is_singleton,               // is_singleton -> bool
    front_returns_index,           // front -> Relation
    no_is_subset_of,               // is_subset_of -> bool
    no_union,                      // | -> Set
    intersection_returns_bool,     // & -> Set
    no_difference,                 // - -> Set
    insert_returns_copy,           // insert -> Set&
    not_constructible_from_member, // Set{member} -> Set
    not_a_range,                   // forward_range
    single_pass,                   // forward_range, not just input_range
    iterates_indices,              // range_value_t == Relation
    // Not relation_set_of requirements. It never prints a set: only qualitative_algebra asks
    // an algebra's sets to be printable. And it asks its queries of a non-const set, so
    // they need not be const (a gap, below).
    unprintable,
    mutable_contains,
};

// How a set is constructed and copied. The near-misses of std::regular and of trivial
// copying change this base and nothing else; set_of inherits its constructors, so its own
// implicit special members follow the base's.
template <class Relation, set_flaw Flaw>
struct set_construction {
    set_construction() = default;
    explicit set_construction(Relation member)
        requires(Flaw != set_flaw::not_constructible_from_member);
};
template <class Relation>
struct set_construction<Relation, set_flaw::no_default_constructor> {
    explicit set_construction(Relation member);
};
template <class Relation>
struct set_construction<Relation, set_flaw::move_only> {
    set_construction() = default;
    explicit set_construction(Relation member);
    set_construction(set_construction&&) = default;
    set_construction& operator=(set_construction&&) = default;
};
template <class Relation>
struct set_construction<Relation, set_flaw::copied_by_hand> {
    set_construction() = default;
    explicit set_construction(Relation member);
    set_construction(const set_construction&); // user-provided: a copy is no longer a memcpy
    set_construction& operator=(const set_construction&) = default;
};

// An iterator that can be read and advanced, but only once over the sequence: it declares
// itself an input iterator, and i++ returns nothing.
template <class Relation>
struct single_pass_iterator {
    using iterator_concept = std::input_iterator_tag;
    using value_type = Relation;
    using difference_type = std::ptrdiff_t;

    Relation operator*() const;
    single_pass_iterator& operator++();
    void operator++(int);
    friend bool operator==(const single_pass_iterator&, std::default_sentinel_t) { return true; }
};

// What begin() and end() return: pointers to the members, unless the flaw says otherwise.
template <class Relation, set_flaw Flaw>
struct set_iteration {
    using iterator = const Relation*;
    using sentinel = const Relation*;
};
template <class Relation>
struct set_iteration<Relation, set_flaw::single_pass> {
    using iterator = single_pass_iterator<Relation>;
    using sentinel = std::default_sentinel_t;
};
template <class Relation>
struct set_iteration<Relation, set_flaw::iterates_indices> {
    using iterator = const std::size_t*;
    using sentinel = const std::size_t*;
};

template <class Relation, set_flaw Flaw = set_flaw::none>
struct set_of : set_construction<Relation, Flaw> {
    using set_construction<Relation, Flaw>::set_construction;

    bool operator==(const set_of&) const
        requires(Flaw != set_flaw::no_equality);

    bool contains(Relation) const
        requires(Flaw != set_flaw::contains_returns_int && Flaw != set_flaw::mutable_contains);
    int contains(Relation) const
        requires(Flaw == set_flaw::contains_returns_int);
    bool contains(Relation)
        requires(Flaw == set_flaw::mutable_contains);

    bool empty() const
        requires(Flaw != set_flaw::no_empty);

    std::size_t size() const
        requires(Flaw != set_flaw::size_returns_nothing);
    void size() const
        requires(Flaw == set_flaw::size_returns_nothing);

    bool is_singleton() const
        requires(Flaw != set_flaw::no_is_singleton);

    Relation front() const
        requires(Flaw != set_flaw::front_returns_index);
    std::size_t front() const
        requires(Flaw == set_flaw::front_returns_index);

    bool is_subset_of(const set_of&) const
        requires(Flaw != set_flaw::no_is_subset_of);

    set_of operator|(const set_of&) const
        requires(Flaw != set_flaw::no_union);

    set_of operator&(const set_of&) const
        requires(Flaw != set_flaw::intersection_returns_bool);
    bool operator&(const set_of&) const
        requires(Flaw == set_flaw::intersection_returns_bool);

    set_of operator-(const set_of&) const
        requires(Flaw != set_flaw::no_difference);

    set_of& insert(Relation)
        requires(Flaw != set_flaw::insert_returns_copy);
    set_of insert(Relation)
        requires(Flaw == set_flaw::insert_returns_copy);

    // Defined, unlike the other members: the range concepts odr-use them.
    typename set_iteration<Relation, Flaw>::iterator begin() const
        requires(Flaw != set_flaw::not_a_range)
    {
        return {};
    }
    typename set_iteration<Relation, Flaw>::sentinel end() const
        requires(Flaw != set_flaw::not_a_range)
    {
        return {};
    }

    friend std::ostream& operator<<(std::ostream& out, const set_of&)
        requires(Flaw != set_flaw::unprintable)
    {
        return out;
    }
};

using minimal_relation_set = set_of<minimal_relation>;

template <set_flaw Flaw>
using flawed_set = set_of<minimal_relation, Flaw>;

template <set_flaw Flaw>
constexpr bool is_relation_set = tempo::relation_set_of<flawed_set<Flaw>, minimal_relation>;

static_assert(tempo::relation_set_of<minimal_relation_set, minimal_relation>);

// The library's sets, and its set template over any enum (the archetype relation included).
static_assert(tempo::relation_set_of<tempo::allen::relation_set, tempo::allen::relation>);
static_assert(tempo::relation_set_of<tempo::point::relation_set, tempo::point::relation>);
static_assert(
    tempo::relation_set_of<tempo::basic_relation_set<minimal_relation, 1>, minimal_relation>);

// A set is a set *of* its relations: not of another algebra's.
static_assert(!tempo::relation_set_of<tempo::allen::relation_set, tempo::point::relation>);
static_assert(!tempo::relation_set_of<minimal_relation_set, unprintable_relation>);

static_assert(!is_relation_set<set_flaw::no_default_constructor>);
static_assert(!is_relation_set<set_flaw::move_only>);
static_assert(!is_relation_set<set_flaw::no_equality>);
static_assert(!is_relation_set<set_flaw::copied_by_hand>);
static_assert(!is_relation_set<set_flaw::contains_returns_int>);
static_assert(!is_relation_set<set_flaw::no_empty>);
static_assert(!is_relation_set<set_flaw::size_returns_nothing>);
static_assert(!is_relation_set<set_flaw::no_is_singleton>);
static_assert(!is_relation_set<set_flaw::front_returns_index>);
static_assert(!is_relation_set<set_flaw::no_is_subset_of>);
static_assert(!is_relation_set<set_flaw::no_union>);
static_assert(!is_relation_set<set_flaw::intersection_returns_bool>);
static_assert(!is_relation_set<set_flaw::no_difference>);
static_assert(!is_relation_set<set_flaw::insert_returns_copy>);
static_assert(!is_relation_set<set_flaw::not_constructible_from_member>);
static_assert(!is_relation_set<set_flaw::not_a_range>);
static_assert(!is_relation_set<set_flaw::single_pass>);
static_assert(!is_relation_set<set_flaw::iterates_indices>);
// Printing is the algebra's business (see below).
static_assert(is_relation_set<set_flaw::unprintable>);

// Gap: the archetype has no erase, bits, is_universe or &=, and still models the concept;
// the search (assignment_search.hpp, backward_checking.hpp, triangle_bound.hpp) and
// constraint_network.hpp call all four on an algebra's relation_set.
// Gap: the queries are asked of a non-const set, so a set whose contains() is not const
// models the concept; the search calls contains() on a const set (assignment_search.hpp).
static_assert(is_relation_set<set_flaw::mutable_contains>);

// --- qualitative_algebra<Algebra> -----------------------------------------------------------
// Promises the types relation (an enum) and relation_set (a relation_set_of them), the count
// of basic relations, the basic relations as a forward range, the identity, the universe,
// converse of a relation and of a set, composition of every mix of relations and sets, and
// printing of both.
//
// algebra_of<Relation, Set> is the archetype; the flaw breaks exactly one requirement. The
// requirements on the types themselves (an enum, a relation set, printable) are broken
// through the template arguments instead.
enum class algebra_flaw {
    none,
    no_relation_type,
    no_relation_set_type,
    no_relation_count,
    basic_relations_not_a_range,
    identity_returns_set,
    universe_returns_relation,
    no_relation_converse,
    no_set_converse,
    no_relation_relation_composition,
    no_relation_set_composition,
    no_set_relation_composition,
    no_set_set_composition,
};

// The algebra's member types and count; the near-misses that lack one specialise this.
template <class Relation, class Set, algebra_flaw Flaw>
struct algebra_types {
    using relation = Relation;
    using relation_set = Set;
    static constexpr std::size_t relation_count = 1;
};
template <class Relation, class Set>
struct algebra_types<Relation, Set, algebra_flaw::no_relation_type> {
    using relation_set = Set;
    static constexpr std::size_t relation_count = 1;
};
template <class Relation, class Set>
struct algebra_types<Relation, Set, algebra_flaw::no_relation_set_type> {
    using relation = Relation;
    static constexpr std::size_t relation_count = 1;
};
template <class Relation, class Set>
struct algebra_types<Relation, Set, algebra_flaw::no_relation_count> {
    using relation = Relation;
    using relation_set = Set;
};

template <class Relation, class Set, algebra_flaw Flaw = algebra_flaw::none>
struct algebra_of : algebra_types<Relation, Set, Flaw> {
    static const std::array<Relation, 1>& basic_relations()
        requires(Flaw != algebra_flaw::basic_relations_not_a_range);
    static Relation basic_relations()
        requires(Flaw == algebra_flaw::basic_relations_not_a_range);

    static Relation identity()
        requires(Flaw != algebra_flaw::identity_returns_set);
    static Set identity()
        requires(Flaw == algebra_flaw::identity_returns_set);

    static Set universe()
        requires(Flaw != algebra_flaw::universe_returns_relation);
    static Relation universe()
        requires(Flaw == algebra_flaw::universe_returns_relation);

    static Relation converse(Relation)
        requires(Flaw != algebra_flaw::no_relation_converse);
    static Set converse(Set)
        requires(Flaw != algebra_flaw::no_set_converse);

    static Set compose(Relation, Relation)
        requires(Flaw != algebra_flaw::no_relation_relation_composition);
    static Set compose(Relation, Set)
        requires(Flaw != algebra_flaw::no_relation_set_composition);
    static Set compose(Set, Relation)
        requires(Flaw != algebra_flaw::no_set_relation_composition);
    static Set compose(Set, Set)
        requires(Flaw != algebra_flaw::no_set_set_composition);
};

using minimal_algebra = algebra_of<minimal_relation, minimal_relation_set>;

template <algebra_flaw Flaw>
constexpr bool is_algebra =
    tempo::qualitative_algebra<algebra_of<minimal_relation, minimal_relation_set, Flaw>>;

static_assert(tempo::qualitative_algebra<minimal_algebra>);

static_assert(tempo::qualitative_algebra<tempo::interval_algebra>);
static_assert(tempo::qualitative_algebra<tempo::point_algebra>);

static_assert(!is_algebra<algebra_flaw::no_relation_type>);
static_assert(!is_algebra<algebra_flaw::no_relation_set_type>);
static_assert(!is_algebra<algebra_flaw::no_relation_count>);
static_assert(!is_algebra<algebra_flaw::basic_relations_not_a_range>);
static_assert(!is_algebra<algebra_flaw::identity_returns_set>);
static_assert(!is_algebra<algebra_flaw::universe_returns_relation>);
static_assert(!is_algebra<algebra_flaw::no_relation_converse>);
static_assert(!is_algebra<algebra_flaw::no_set_converse>);
static_assert(!is_algebra<algebra_flaw::no_relation_relation_composition>);
static_assert(!is_algebra<algebra_flaw::no_relation_set_composition>);
static_assert(!is_algebra<algebra_flaw::no_set_relation_composition>);
static_assert(!is_algebra<algebra_flaw::no_set_set_composition>);

// Relations numbered by plain integers: everything else is in place, but not an enum.
static_assert(tempo::relation_set_of<set_of<int>, int>);
static_assert(!tempo::qualitative_algebra<algebra_of<int, set_of<int>>>);
// Sets as raw bitmasks: not a relation_set_of.
static_assert(!tempo::qualitative_algebra<algebra_of<minimal_relation, unsigned char>>);
// A set that is a fine relation_set_of, but cannot be printed.
static_assert(
    !tempo::qualitative_algebra<algebra_of<minimal_relation, flawed_set<set_flaw::unprintable>>>);
// Relations that cannot be printed (their sets can).
static_assert(
    !tempo::qualitative_algebra<algebra_of<unprintable_relation, set_of<unprintable_relation>>>);

// Gap: relation_count need not be a constant expression, but the search sizes a std::array
// by it (assignment_search.hpp, frame::order).
struct algebra_with_runtime_count : minimal_algebra {
    static const std::size_t relation_count; // declared, never initialised: not a constant
};
static_assert(tempo::qualitative_algebra<algebra_with_runtime_count>);

// ============================================================================================
// tempo/allen/path_consistency.hpp, tempo/allen/chordal_graph.hpp
// ============================================================================================

// --- narrowable_network<Network, Algebra> ---------------------------------------------------
// Promises what path consistency reads and writes: a const size(), a const (i, j) giving the
// relation set, and a mutable narrow(i, j, relations).
struct minimal_narrowable_network {
    std::size_t size() const;
    minimal_relation_set operator()(std::size_t i, std::size_t j) const;
    void narrow(std::size_t i, std::size_t j, minimal_relation_set relations);
};
static_assert(tempo::narrowable_network<minimal_narrowable_network, minimal_algebra>);

static_assert(tempo::narrowable_network<tempo::trailed_network<tempo::interval_algebra>,
                                        tempo::interval_algebra>);
static_assert(
    tempo::narrowable_network<tempo::trailed_network<tempo::point_algebra>, tempo::point_algebra>);
static_assert(tempo::narrowable_network<tempo::path_consistency_access<tempo::interval_algebra>,
                                        tempo::interval_algebra>);
// A network of one algebra's relations is not narrowed by another's.
static_assert(!tempo::narrowable_network<tempo::trailed_network<tempo::interval_algebra>,
                                         tempo::point_algebra>);
// constraint_network itself only sets through checked, converse-writing set(); path
// consistency narrows it through path_consistency_access.
static_assert(!tempo::narrowable_network<tempo::constraint_network<tempo::interval_algebra>,
                                         tempo::interval_algebra>);

struct network_without_size : minimal_narrowable_network {
    std::size_t size() const = delete;
};
struct network_reading_mutably : minimal_narrowable_network { // propagation reads through const
    minimal_relation_set operator()(std::size_t i, std::size_t j) const = delete;
    minimal_relation_set operator()(std::size_t i, std::size_t j);
};
struct network_reading_a_relation : minimal_narrowable_network { // a set, not one relation
    minimal_relation operator()(std::size_t i, std::size_t j) const;
};
struct network_without_narrow : minimal_narrowable_network {
    void narrow(std::size_t i, std::size_t j, minimal_relation_set relations) = delete;
};
static_assert(!tempo::narrowable_network<network_without_size, minimal_algebra>);
static_assert(!tempo::narrowable_network<network_reading_mutably, minimal_algebra>);
static_assert(!tempo::narrowable_network<network_reading_a_relation, minimal_algebra>);
static_assert(!tempo::narrowable_network<network_without_narrow, minimal_algebra>);

// --- triangle_graph<Graph> ------------------------------------------------------------------
// Promises a const for_each_third(i, j, visit) that returns bool and takes a visitor of the
// third variable that returns bool (false stops it).
struct minimal_triangle_graph {
    bool for_each_third(std::size_t i, std::size_t j, bool (*visit)(std::size_t)) const;
};
static_assert(tempo::triangle_graph<minimal_triangle_graph>);

static_assert(tempo::triangle_graph<tempo::complete_graph>);
static_assert(tempo::triangle_graph<tempo::chordal_graph>);

struct graph_visiting_mutably { // path consistency holds its graph by const reference
    bool for_each_third(std::size_t i, std::size_t j, bool (*visit)(std::size_t));
};
struct graph_that_cannot_stop { // no way to say that a visit stopped it
    void for_each_third(std::size_t i, std::size_t j, bool (*visit)(std::size_t)) const;
};
struct graph_of_one_variable { // a triangle needs the pair
    bool for_each_third(std::size_t i, bool (*visit)(std::size_t)) const;
};
static_assert(!tempo::triangle_graph<graph_visiting_mutably>);
static_assert(!tempo::triangle_graph<graph_that_cannot_stop>);
static_assert(!tempo::triangle_graph<graph_of_one_variable>);

// ============================================================================================
// tempo/search/search_concepts.hpp
// ============================================================================================

// --- relation_scorer<Scorer, Algebra> -------------------------------------------------------
// Promises an additive score: a const scorer gives each (pair, relation) a contribution
// convertible to double, over a qualitative algebra.
struct minimal_scorer {
    double contribution(std::size_t pair, minimal_relation r) const;
};
static_assert(tempo::relation_scorer<minimal_scorer, minimal_algebra>);

static_assert(tempo::relation_scorer<tempo::degree_sum_scorer<tempo::interval_algebra>,
                                     tempo::interval_algebra>);
static_assert(
    tempo::relation_scorer<tempo::degree_sum_scorer<tempo::point_algebra>, tempo::point_algebra>);
static_assert(
    tempo::relation_scorer<tempo::paper_scorer<tempo::interval_algebra>, tempo::interval_algebra>);
static_assert(
    tempo::relation_scorer<tempo::paper_scorer<tempo::point_algebra>, tempo::point_algebra>);
// degree_sum_scorer is generic over the algebra: even the minimal one.
static_assert(tempo::relation_scorer<tempo::degree_sum_scorer<minimal_algebra>, minimal_algebra>);
// A scorer scores one algebra's relations.
static_assert(!tempo::relation_scorer<tempo::degree_sum_scorer<tempo::interval_algebra>,
                                      tempo::point_algebra>);

struct scorer_without_contribution {
    double score(std::size_t pair, minimal_relation r) const;
};
struct scorer_with_mutable_contribution { // the search holds its scorer by const reference
    double contribution(std::size_t pair, minimal_relation r);
};
struct scorer_returning_nothing {
    void contribution(std::size_t pair, minimal_relation r) const;
};
struct scorer_of_relations_alone { // the degree depends on the pair too
    double contribution(minimal_relation r) const;
};
static_assert(!tempo::relation_scorer<scorer_without_contribution, minimal_algebra>);
static_assert(!tempo::relation_scorer<scorer_with_mutable_contribution, minimal_algebra>);
static_assert(!tempo::relation_scorer<scorer_returning_nothing, minimal_algebra>);
static_assert(!tempo::relation_scorer<scorer_of_relations_alone, minimal_algebra>);
// The algebra must be one: the scorer is fine, the algebra lacks a composition.
static_assert(
    !tempo::relation_scorer<minimal_scorer, algebra_of<minimal_relation, minimal_relation_set,
                                                       algebra_flaw::no_set_set_composition>>);

// --- splitting_policy<Policy, Algebra> (tempo/search/consistency.hpp) ------------------------
// Promises static tractable(relations) -> bool and parts(relations), a forward range of the
// algebra's relation sets.
struct minimal_splitting {
    static bool tractable(minimal_relation_set relations);
    static std::array<minimal_relation_set, 1> parts(minimal_relation_set relations);
};
static_assert(tempo::splitting_policy<minimal_splitting, minimal_algebra>);

static_assert(tempo::splitting_policy<tempo::basic_splitting<tempo::interval_algebra>,
                                      tempo::interval_algebra>);
static_assert(
    tempo::splitting_policy<tempo::basic_splitting<tempo::point_algebra>, tempo::point_algebra>);
static_assert(tempo::splitting_policy<tempo::allen::ord_horn_splitting, tempo::interval_algebra>);
// ORD-Horn is a subclass of Allen's relations only.
static_assert(!tempo::splitting_policy<tempo::allen::ord_horn_splitting, tempo::point_algebra>);

struct splitting_without_tractable {
    static std::array<minimal_relation_set, 1> parts(minimal_relation_set relations);
};
struct splitting_of_members { // the search asks the policy, it never builds one
    bool tractable(minimal_relation_set relations) const;
    std::array<minimal_relation_set, 1> parts(minimal_relation_set relations) const;
};
struct splitting_into_relations { // parts are relation sets, not single relations
    static bool tractable(minimal_relation_set relations);
    static std::array<minimal_relation, 1> parts(minimal_relation_set relations);
};
struct splitting_into_one_set { // parts is a range of sets, not a set
    static bool tractable(minimal_relation_set relations);
    static minimal_relation_set parts(minimal_relation_set relations);
};
static_assert(!tempo::splitting_policy<splitting_without_tractable, minimal_algebra>);
static_assert(!tempo::splitting_policy<splitting_of_members, minimal_algebra>);
static_assert(!tempo::splitting_policy<splitting_into_relations, minimal_algebra>);
static_assert(!tempo::splitting_policy<splitting_into_one_set, minimal_algebra>);

// --- search_visitor<Visitor, Algebra> -------------------------------------------------------
// Promises the five events on a mutable visitor: decide(pair, relation, state),
// propagate(pair, domain, state), conflict(pair, state), backtrack(pair, state), each with a
// const search_state_view, and solution(view). What they return is not looked at.
using minimal_state = tempo::search_state_view<minimal_algebra>;
struct minimal_visitor {
    void decide(std::size_t pair, minimal_relation r, const minimal_state& state);
    void propagate(std::size_t pair, minimal_relation_set domain, const minimal_state& state);
    void conflict(std::size_t pair, const minimal_state& state);
    void backtrack(std::size_t pair, const minimal_state& state);
    void solution(const tempo::assignment_view<minimal_algebra>& found);
};
static_assert(tempo::search_visitor<minimal_visitor, minimal_algebra>);

static_assert(tempo::search_visitor<tempo::null_search_visitor<tempo::interval_algebra>,
                                    tempo::interval_algebra>);
static_assert(
    tempo::search_visitor<tempo::null_search_visitor<tempo::point_algebra>, tempo::point_algebra>);
static_assert(tempo::search_visitor<tempo::null_search_visitor<minimal_algebra>, minimal_algebra>);

// The documented use of null_search_visitor: derive from it and hide the events you want.
struct solution_counter : tempo::null_search_visitor<tempo::interval_algebra> {
    std::size_t solutions = 0;
    void solution(const tempo::assignment_view<tempo::interval_algebra>& found);
};
static_assert(tempo::search_visitor<solution_counter, tempo::interval_algebra>);
// A visitor of one algebra's search does not visit another's.
static_assert(!tempo::search_visitor<tempo::null_search_visitor<tempo::interval_algebra>,
                                     tempo::point_algebra>);

// Each near-miss hides one event of the archetype: with a deleted function (as if it were
// absent) or with a wrong signature.
struct visitor_without_decide : minimal_visitor {
    void decide(std::size_t pair, minimal_relation r, const minimal_state& state) = delete;
};
struct visitor_deciding_state_first : minimal_visitor { // arguments in the wrong order
    void decide(const minimal_state& state, std::size_t pair, minimal_relation r);
};
struct visitor_deciding_by_depth : minimal_visitor { // the events before the state view
    void decide(std::size_t pair, minimal_relation r, std::size_t depth);
};
struct visitor_without_propagate : minimal_visitor {
    void propagate(std::size_t pair, minimal_relation_set domain,
                   const minimal_state& state) = delete;
};
struct visitor_without_conflict : minimal_visitor {
    void conflict(std::size_t pair, const minimal_state& state) = delete;
};
struct visitor_without_backtrack : minimal_visitor {
    void backtrack(std::size_t pair, const minimal_state& state) = delete;
};
struct visitor_editing_the_state : minimal_visitor { // the search hands out a const view
    void backtrack(std::size_t pair, minimal_state& state);
};
struct visitor_without_solution : minimal_visitor {
    void solution(const tempo::assignment_view<minimal_algebra>& found) = delete;
};
struct visitor_editing_solutions : minimal_visitor { // the search hands out a const view
    void solution(tempo::assignment_view<minimal_algebra>& found);
};
static_assert(!tempo::search_visitor<visitor_without_decide, minimal_algebra>);
static_assert(!tempo::search_visitor<visitor_deciding_state_first, minimal_algebra>);
static_assert(!tempo::search_visitor<visitor_deciding_by_depth, minimal_algebra>);
static_assert(!tempo::search_visitor<visitor_without_propagate, minimal_algebra>);
static_assert(!tempo::search_visitor<visitor_without_conflict, minimal_algebra>);
static_assert(!tempo::search_visitor<visitor_without_backtrack, minimal_algebra>);
static_assert(!tempo::search_visitor<visitor_editing_the_state, minimal_algebra>);
static_assert(!tempo::search_visitor<visitor_without_solution, minimal_algebra>);
static_assert(!tempo::search_visitor<visitor_editing_solutions, minimal_algebra>);
// The algebra must be one: the visitor is fine, the algebra lacks the converse of a relation.
static_assert(
    !tempo::search_visitor<minimal_visitor, algebra_of<minimal_relation, minimal_relation_set,
                                                       algebra_flaw::no_relation_converse>>);

// --- propagation_policy<Propagation, Algebra> (search/assignment_search.hpp) -----------------
// A policy names itself and, for each algebra, a propagator of the one engine: start at the
// root, mark and undo, decide a pair (reporting the pairs it forces), count the last two
// pairs, show its state; and either look ahead (keep every open pair's domain) or follow a
// fixed order (pair_at, domain_at).
using ia = tempo::interval_algebra;
struct minimal_propagator {
    static constexpr bool looks_ahead = false;
    template <class Visitor>
    bool start(Visitor& visitor);
    [[nodiscard]] std::size_t mark() const;
    void undo_to(std::size_t mark);
    template <class Visitor, class Forced>
    bool decide(std::size_t depth, std::size_t pair, ia::relation choice, Visitor& visitor,
                Forced&& forced);
    template <class Visitor>
    [[nodiscard]] std::size_t count_last_two(std::size_t depth, tempo::search_report& report,
                                             Visitor& visitor) const;
    [[nodiscard]] tempo::search_state_view<ia> state(std::size_t depth) const;
    [[nodiscard]] std::size_t pair_at(std::size_t depth) const;
    [[nodiscard]] ia::relation_set domain_at(std::size_t depth) const;
};
template <class Propagator>
struct policy_of {
    static constexpr std::string_view name = "minimal";
    template <class Algebra>
    using propagator = Propagator;
};
static_assert(tempo::propagation_policy<policy_of<minimal_propagator>, ia>);
static_assert(tempo::detail::fixed_order_propagator<minimal_propagator, ia>);
static_assert(!tempo::detail::look_ahead_propagator<minimal_propagator, ia>);

static_assert(tempo::propagation_policy<tempo::propagation::forward_checking, ia>);
static_assert(tempo::propagation_policy<tempo::propagation::path_consistency, ia>);
static_assert(tempo::propagation_policy<tempo::propagation::backward_checking, ia>);
static_assert(
    tempo::propagation_policy<tempo::propagation::forward_checking, tempo::point_algebra>);
static_assert(
    tempo::propagation_policy<tempo::propagation::backward_checking, tempo::point_algebra>);
static_assert(
    tempo::detail::look_ahead_propagator<tempo::propagation::path_consistency::propagator<ia>, ia>);
static_assert(tempo::detail::fixed_order_propagator<
              tempo::propagation::backward_checking::propagator<ia>, ia>);

// Near-misses: each lacks one part of the archetype.
struct propagator_without_decide : minimal_propagator {
    template <class Visitor, class Forced>
    bool decide(std::size_t depth, std::size_t pair, ia::relation choice, Visitor& visitor,
                Forced&& forced) = delete;
};
struct propagator_deciding_unforced : minimal_propagator { // no way to report forced pairs
    template <class Visitor, class Forced>
    bool decide(std::size_t depth, std::size_t pair, ia::relation choice, Visitor& visitor,
                Forced&& forced) = delete;
    template <class Visitor>
    bool decide(std::size_t depth, std::size_t pair, ia::relation choice, Visitor& visitor);
};
struct propagator_starting_without_verdict : minimal_propagator { // start must say if it holds
    template <class Visitor>
    void start(Visitor& visitor);
};
struct propagator_without_undo : minimal_propagator {
    void undo_to(std::size_t mark) = delete;
};
struct propagator_without_state : minimal_propagator {
    [[nodiscard]] tempo::search_state_view<ia> state(std::size_t depth) const = delete;
};
struct propagator_counting_by_mutation : minimal_propagator { // counting must not change it
    template <class Visitor>
    std::size_t count_last_two(std::size_t depth, tempo::search_report& report, Visitor& visitor);
    template <class Visitor>
    std::size_t count_last_two(std::size_t, tempo::search_report&, Visitor&) const = delete;
};
struct unnamed_policy {
    template <class Algebra>
    using propagator = minimal_propagator;
};
static_assert(!tempo::propagation_policy<policy_of<propagator_without_decide>, ia>);
static_assert(!tempo::propagation_policy<policy_of<propagator_deciding_unforced>, ia>);
static_assert(!tempo::propagation_policy<policy_of<propagator_starting_without_verdict>, ia>);
static_assert(!tempo::propagation_policy<policy_of<propagator_without_undo>, ia>);
static_assert(!tempo::propagation_policy<policy_of<propagator_without_state>, ia>);
static_assert(!tempo::propagation_policy<policy_of<propagator_counting_by_mutation>, ia>);
static_assert(!tempo::propagation_policy<unnamed_policy, ia>);
// A fixed order without its order is neither kind the engine accepts.
struct propagator_without_order : minimal_propagator {
    [[nodiscard]] std::size_t pair_at(std::size_t depth) const = delete;
};
static_assert(!tempo::detail::fixed_order_propagator<propagator_without_order, ia>);
static_assert(!tempo::detail::look_ahead_propagator<propagator_without_order, ia>);

// ============================================================================================
// tempo/qp/qp_concepts.hpp
// ============================================================================================

// --- qp_solver<Solver, Scalar = double> -----------------------------------------------------
// Promises solve(problem) on a mutable solver (it may keep a workspace), taking a const
// qp_problem<Scalar> and returning a qp_result<Scalar> by value.
struct minimal_qp_solver {
    tempo::qp_result<double> solve(const tempo::qp_problem<double>& problem);
};
static_assert(tempo::qp_solver<minimal_qp_solver>);

static_assert(tempo::qp_solver<tempo::dual_active_set_solver<double>>);
static_assert(tempo::qp_solver<tempo::dual_active_set_solver<float>, float>);
// A solver solves problems of its own scalar type.
static_assert(!tempo::qp_solver<tempo::dual_active_set_solver<float>>);
static_assert(!tempo::qp_solver<tempo::dual_active_set_solver<double>, float>);

struct qp_solver_without_solve {
    tempo::qp_result<double> operator()(const tempo::qp_problem<double>& problem);
};
struct qp_solver_returning_status { // the caller needs the point, not only whether it exists
    tempo::qp_status solve(const tempo::qp_problem<double>& problem);
};
struct qp_solver_returning_workspace { // a reference into the solver, overwritten by the next solve
    const tempo::qp_result<double>& solve(const tempo::qp_problem<double>& problem);
};
struct qp_solver_scaling_in_place { // the problem is the caller's
    tempo::qp_result<double> solve(tempo::qp_problem<double>& problem);
};
struct float_qp_solver {
    tempo::qp_result<float> solve(const tempo::qp_problem<float>& problem);
};
static_assert(!tempo::qp_solver<qp_solver_without_solve>);
static_assert(!tempo::qp_solver<qp_solver_returning_status>);
static_assert(!tempo::qp_solver<qp_solver_returning_workspace>);
static_assert(!tempo::qp_solver<qp_solver_scaling_in_place>);
static_assert(!tempo::qp_solver<float_qp_solver>);
static_assert(tempo::qp_solver<float_qp_solver, float>);

// ============================================================================================
// tempo/stats/stats_concepts.hpp
// ============================================================================================

// --- timing_model<Model, D, Scalar = double> ------------------------------------------------
// Promises a compile-time Model::dimension equal to D, and log_density of a D-dimensional
// point on a const model, convertible to Scalar.
struct minimal_timing_model {
    static constexpr int dimension = 1;
    double log_density(const Eigen::Matrix<double, 1, 1>& point) const;
};
static_assert(tempo::timing_model<minimal_timing_model, 1>);

static_assert(tempo::timing_model<tempo::gaussian<1>, 1>);
static_assert(tempo::timing_model<tempo::gaussian<3>, 3>);
static_assert(tempo::timing_model<tempo::gaussian<2, float>, 2, float>);
static_assert(tempo::timing_model<tempo::gaussian_mixture<1>, 1>);
static_assert(tempo::timing_model<tempo::gaussian_mixture<3>, 3>);
// The reason the dimension is a constant: a 3-D model is not a 1-D one.
static_assert(!tempo::timing_model<tempo::gaussian<3>, 1>);
static_assert(!tempo::timing_model<tempo::gaussian_mixture<1>, 3>);

struct timing_model_without_dimension {
    double log_density(const Eigen::Matrix<double, 1, 1>& point) const;
};
struct timing_model_of_other_dimension {
    static constexpr int dimension = 2;
    double log_density(const Eigen::Matrix<double, 1, 1>& point) const;
};
struct timing_model_without_log_density {
    static constexpr int dimension = 1;
    double density(const Eigen::Matrix<double, 1, 1>& point) const;
};
struct timing_model_with_mutable_log_density { // models are read through const references
    static constexpr int dimension = 1;
    double log_density(const Eigen::Matrix<double, 1, 1>& point);
};
struct timing_model_returning_nothing {
    static constexpr int dimension = 1;
    void log_density(const Eigen::Matrix<double, 1, 1>& point) const;
};
static_assert(!tempo::timing_model<timing_model_without_dimension, 1>);
static_assert(!tempo::timing_model<timing_model_of_other_dimension, 1>);
static_assert(!tempo::timing_model<timing_model_without_log_density, 1>);
static_assert(!tempo::timing_model<timing_model_with_mutable_log_density, 1>);
static_assert(!tempo::timing_model<timing_model_returning_nothing, 1>);

// Gap: the point log_density takes is not checked. Eigen's converting constructors are not
// constrained, so a parameter of another size (or scalar type) accepts the D-dimensional
// point in overload resolution, and only a call fails, deep inside Eigen.
struct timing_model_of_2d_points {
    static constexpr int dimension = 1;
    double log_density(const Eigen::Vector2d& point) const;
};
struct timing_model_of_float_points {
    static constexpr int dimension = 1;
    double log_density(const Eigen::Matrix<float, 1, 1>& point) const;
};
static_assert(tempo::timing_model<timing_model_of_2d_points, 1>);
static_assert(tempo::timing_model<timing_model_of_float_points, 1>);

// ============================================================================================
// tempo/stats/most_likely.hpp
// ============================================================================================

// --- linear_region<Region> ------------------------------------------------------------------
// Promises, on a const region, the shapes of E x = e and A x <= b: the rows and columns of
// equality_matrix, the rows of inequality_matrix, and the sizes of both right-hand sides.
// Any matrix-like types will do; they need not be Eigen's.
struct rows_and_columns {
    Eigen::Index rows() const;
    Eigen::Index cols() const;
};
struct rows_only {
    Eigen::Index rows() const;
};
struct sized {
    Eigen::Index size() const;
};
struct minimal_region {
    rows_and_columns equality_matrix;
    sized equality_rhs;
    rows_only inequality_matrix; // the columns of A are never asked for
    sized inequality_rhs;
};
static_assert(tempo::linear_region<minimal_region>);

static_assert(tempo::linear_region<tempo::region>);
// A QP's constraints are a region too: same member names, same shapes.
static_assert(tempo::linear_region<tempo::qp_problem<double>>);
static_assert(tempo::linear_region<tempo::qp_problem<float>>);

struct region_without_equality_matrix {
    sized equality_rhs;
    rows_only inequality_matrix;
    sized inequality_rhs;
};
struct region_with_uncounted_equality_columns {
    rows_only equality_matrix;
    sized equality_rhs;
    rows_only inequality_matrix;
    sized inequality_rhs;
};
struct region_without_equality_rhs {
    rows_and_columns equality_matrix;
    rows_only inequality_matrix;
    sized inequality_rhs;
};
struct region_without_inequality_matrix {
    rows_and_columns equality_matrix;
    sized equality_rhs;
    sized inequality_rhs;
};
struct region_without_inequality_rhs {
    rows_and_columns equality_matrix;
    sized equality_rhs;
    rows_only inequality_matrix;
};
struct rows_counted_by_mutation { // rows() that only a mutable matrix answers
    Eigen::Index rows();
};
struct region_with_mutable_rows { // the region is read through a const reference
    rows_and_columns equality_matrix;
    sized equality_rhs;
    rows_counted_by_mutation inequality_matrix;
    sized inequality_rhs;
};
struct unsized { // a size that is not a count
    void size() const;
};
struct region_with_unsized_rhs {
    rows_and_columns equality_matrix;
    sized equality_rhs;
    rows_only inequality_matrix;
    unsized inequality_rhs;
};
static_assert(!tempo::linear_region<region_without_equality_matrix>);
static_assert(!tempo::linear_region<region_with_uncounted_equality_columns>);
static_assert(!tempo::linear_region<region_without_equality_rhs>);
static_assert(!tempo::linear_region<region_without_inequality_matrix>);
static_assert(!tempo::linear_region<region_without_inequality_rhs>);
static_assert(!tempo::linear_region<region_with_mutable_rows>);
static_assert(!tempo::linear_region<region_with_unsized_rhs>);

// Gap: minimal_region models linear_region, but most_likely_in, the only user of the
// concept, reads each member through `.template cast<Scalar>()`: only Eigen types work.

// ============================================================================================
// tempo/task/action_set.hpp
// ============================================================================================

// --- action_identity<Identity> --------------------------------------------------------------
// Promises a copyable policy callable on a const object as identity(hand, action,
// occurrence), giving a key that is totally ordered and copyable (keys index a std::map).
struct minimal_identity {
    int operator()(tempo::hand performer, const tempo::action& what, std::size_t occurrence) const;
};
static_assert(tempo::action_identity<minimal_identity>);

static_assert(tempo::action_identity<tempo::per_hand_identity>);
static_assert(tempo::action_identity<tempo::either_hand_identity>);

struct move_only_identity {
    move_only_identity() = default;
    move_only_identity(move_only_identity&&) = default;
    move_only_identity& operator=(move_only_identity&&) = default;
    int operator()(tempo::hand performer, const tempo::action& what, std::size_t occurrence) const;
};
struct identity_with_mutable_call { // action_set calls it through a const reference
    int operator()(tempo::hand performer, const tempo::action& what, std::size_t occurrence);
};
struct identity_without_occurrence { // cannot tell the second cut from the first
    int operator()(tempo::hand performer, const tempo::action& what) const;
};
struct identity_editing_actions { // the demonstrations are the caller's
    int operator()(tempo::hand performer, tempo::action& what, std::size_t occurrence) const;
};
struct hashable_key { // equality only, as for an unordered_map
    bool operator==(const hashable_key&) const;
};
struct identity_with_unordered_key {
    hashable_key operator()(tempo::hand performer, const tempo::action& what,
                            std::size_t occurrence) const;
};
struct move_only_key {
    move_only_key(move_only_key&&) = default;
    move_only_key& operator=(move_only_key&&) = default;
    bool operator==(const move_only_key&) const;
    std::strong_ordering operator<=>(const move_only_key&) const;
};
struct identity_with_move_only_key {
    move_only_key operator()(tempo::hand performer, const tempo::action& what,
                             std::size_t occurrence) const;
};
static_assert(!tempo::action_identity<move_only_identity>);
static_assert(!tempo::action_identity<identity_with_mutable_call>);
static_assert(!tempo::action_identity<identity_without_occurrence>);
static_assert(!tempo::action_identity<identity_editing_actions>);
static_assert(!tempo::action_identity<identity_with_unordered_key>);
static_assert(!tempo::action_identity<identity_with_move_only_key>);
static_assert(std::totally_ordered<move_only_key>); // so only copyability is missing

// ============================================================================================
// tempo/task/relation_assessment.hpp
// ============================================================================================

// --- t_norm<Norm> ---------------------------------------------------------------------------
// Promises a default-constructible, copyable binary operation on degrees, called on a const
// object and convertible to double. Its laws (commutative, associative, monotone, 1 as
// identity) cannot be checked by a concept; the unit tests check them for the two models.
struct minimal_t_norm {
    double operator()(double x, double y) const;
};
static_assert(tempo::t_norm<minimal_t_norm>);

static_assert(tempo::t_norm<tempo::minimum_t_norm>);
static_assert(tempo::t_norm<tempo::product_t_norm>);

// E.g. a Hamacher t-norm without a default parameter: relation_degrees' `norm = {}` needs one.
struct parametrised_t_norm {
    explicit parametrised_t_norm(double parameter);
    double operator()(double x, double y) const;
};
struct move_only_t_norm {
    move_only_t_norm() = default;
    move_only_t_norm(move_only_t_norm&&) = default;
    move_only_t_norm& operator=(move_only_t_norm&&) = default;
    double operator()(double x, double y) const;
};
struct t_norm_with_mutable_call { // called through a const reference
    double operator()(double x, double y);
};
struct unary_t_norm { // a negation, not a conjunction
    double operator()(double x) const;
};
struct t_norm_returning_nothing {
    void operator()(double x, double y) const;
};
static_assert(!tempo::t_norm<parametrised_t_norm>);
static_assert(!tempo::t_norm<move_only_t_norm>);
static_assert(!tempo::t_norm<t_norm_with_mutable_call>);
static_assert(!tempo::t_norm<unary_t_norm>);
static_assert(!tempo::t_norm<t_norm_returning_nothing>);

// ============================================================================================
// tempo/task/timing_models.hpp
// ============================================================================================

// --- mixture_estimator<Estimator> -----------------------------------------------------------
// Promises a call on a const estimator with a timing sample matrix (3 × n) or a length sample
// row (1 × n) and the EM settings, giving a mixture of that dimension. That it is
// deterministic for a seed is a promise no concept can check; the unit tests check it for the
// library's estimator.
struct minimal_mixture_estimator {
    tempo::gaussian_mixture<3> operator()(const Eigen::Matrix3Xd& timings,
                                          const tempo::model_selection_options& options) const;
    tempo::gaussian_mixture<1> operator()(const Eigen::RowVectorXd& lengths,
                                          const tempo::model_selection_options& options) const;
};
static_assert(tempo::mixture_estimator<minimal_mixture_estimator>);

static_assert(tempo::mixture_estimator<tempo::bic_mixture_estimator>);

struct estimator_of_timings_only { // durations need a 1-D model too
    tempo::gaussian_mixture<3> operator()(const Eigen::Matrix3Xd& timings,
                                          const tempo::model_selection_options& options) const;
};
struct estimator_of_lengths_only {
    tempo::gaussian_mixture<1> operator()(const Eigen::RowVectorXd& lengths,
                                          const tempo::model_selection_options& options) const;
};
struct estimator_with_mutable_call { // called through a const reference
    tempo::gaussian_mixture<3> operator()(const Eigen::Matrix3Xd& timings,
                                          const tempo::model_selection_options& options);
    tempo::gaussian_mixture<1> operator()(const Eigen::RowVectorXd& lengths,
                                          const tempo::model_selection_options& options);
};
struct estimator_without_options { // the seed and the bounds on K come with the call
    tempo::gaussian_mixture<3> operator()(const Eigen::Matrix3Xd& timings) const;
    tempo::gaussian_mixture<1> operator()(const Eigen::RowVectorXd& lengths) const;
};
struct estimator_of_one_gaussian { // a timing model is a mixture, whatever its K
    tempo::gaussian<3> operator()(const Eigen::Matrix3Xd& timings,
                                  const tempo::model_selection_options& options) const;
    tempo::gaussian<1> operator()(const Eigen::RowVectorXd& lengths,
                                  const tempo::model_selection_options& options) const;
};
static_assert(!tempo::mixture_estimator<estimator_of_timings_only>);
static_assert(!tempo::mixture_estimator<estimator_of_lengths_only>);
static_assert(!tempo::mixture_estimator<estimator_with_mutable_call>);
static_assert(!tempo::mixture_estimator<estimator_without_options>);
static_assert(!tempo::mixture_estimator<estimator_of_one_gaussian>);

// ============================================================================================
// tempo/task/learning.hpp
// ============================================================================================

// --- relation_assessor<Assessor> ------------------------------------------------------------
// Promises a const call that makes the search's degrees from the two assessments learn()
// makes (fuzzy and crisp), by value or by reference.
using interval_degrees = tempo::degree_table<tempo::interval_algebra>;
struct minimal_assessor {
    interval_degrees degrees(const tempo::fuzzy_relation_assessment& fuzzy,
                             const interval_degrees& crisp) const;
};
static_assert(tempo::relation_assessor<minimal_assessor>);

static_assert(tempo::relation_assessor<tempo::fuzzy_assessor>);
static_assert(tempo::relation_assessor<tempo::crisp_share_assessor>);

struct assessor_of_fuzzy_only { // the crisp shares come with the call
    interval_degrees degrees(const tempo::fuzzy_relation_assessment& fuzzy) const;
};
struct assessor_with_mutable_call { // called through a const reference
    interval_degrees degrees(const tempo::fuzzy_relation_assessment& fuzzy,
                             const interval_degrees& crisp);
};
struct assessor_of_one_pair { // every pair's degrees, not one
    double degrees(const tempo::fuzzy_relation_assessment& fuzzy,
                   const interval_degrees& crisp) const;
};
static_assert(!tempo::relation_assessor<assessor_of_fuzzy_only>);
static_assert(!tempo::relation_assessor<assessor_with_mutable_call>);
static_assert(!tempo::relation_assessor<assessor_of_one_pair>);

// ============================================================================================
// tempo/search/scorers.hpp: assignment_score
// ============================================================================================

// --- assignment_score<Score> ----------------------------------------------------------------
// Promises a name and a const call making a relation_scorer from a problem's degrees. The
// pipeline's timing_objective concept is not asserted here: its header brings in the whole
// planning floor, and run_pipeline requires it of both objectives, so compiling
// unit-pipeline.cpp proves it for them.
struct minimal_score {
    static constexpr std::string_view name = "minimal";
    tempo::degree_sum_scorer<tempo::interval_algebra> scorer(const interval_degrees& degrees) const;
};
static_assert(tempo::assignment_score<minimal_score>);

static_assert(tempo::assignment_score<tempo::degree_sum_score>);
static_assert(tempo::assignment_score<tempo::paper_score>);

struct score_without_name { // the command line and messages call it by its name
    tempo::degree_sum_scorer<tempo::interval_algebra> scorer(const interval_degrees& degrees) const;
};
struct score_giving_a_number { // a scorer for the search, not a score
    [[maybe_unused]] static constexpr std::string_view name = "number";
    double scorer(const interval_degrees& degrees) const;
};
struct score_with_mutable_call { // called through a const reference
    [[maybe_unused]] static constexpr std::string_view name = "mutable";
    tempo::degree_sum_scorer<tempo::interval_algebra> scorer(const interval_degrees& degrees);
};
static_assert(!tempo::assignment_score<score_without_name>);
static_assert(!tempo::assignment_score<score_giving_a_number>);
static_assert(!tempo::assignment_score<score_with_mutable_call>);

// ============================================================================================
// tempo/eval/timeline.hpp
// ============================================================================================

// --- timeline_planner<Planner> --------------------------------------------------------------
// Promises a call on a const planner with the training demonstrations' indices as a
// std::span<const std::size_t>, giving something convertible to a timeline. That it is safe
// to call from several threads at once is a promise no concept can check.
struct minimal_planner {
    tempo::timeline operator()(std::span<const std::size_t> training) const;
};
static_assert(tempo::timeline_planner<minimal_planner>);

// The library's own model, pipeline/experiments.hpp's subtask_planner, is not asserted here: that
// header adds half to this file's compile time, and subtask_learning_curve passes it where the
// concept is required, so compiling unit-pipeline.cpp already proves it.

// A plain function is a planner.
static_assert(tempo::timeline_planner<tempo::timeline (*)(std::span<const std::size_t>)>);

struct planner_with_mutable_call { // called through a const reference, from several threads
    tempo::timeline operator()(std::span<const std::size_t> training);
};
struct planner_of_vectors { // a span does not convert to a vector
    tempo::timeline operator()(const std::vector<std::size_t>& training) const;
};
struct planner_editing_indices { // the indices are the evaluation's
    tempo::timeline operator()(std::span<std::size_t> training) const;
};
struct planner_without_absences { // a timeline marks an absent action with an empty optional
    std::vector<tempo::interval> operator()(std::span<const std::size_t> training) const;
};
struct planner_returning_nothing {
    void operator()(std::span<const std::size_t> training) const;
};
static_assert(!tempo::timeline_planner<planner_with_mutable_call>);
static_assert(!tempo::timeline_planner<planner_of_vectors>);
static_assert(!tempo::timeline_planner<planner_editing_indices>);
static_assert(!tempo::timeline_planner<planner_without_absences>);
static_assert(!tempo::timeline_planner<planner_returning_nothing>);

} // namespace
