// The endpoint order of a complete assignment (one basic Allen relation per pair): the 2n
// endpoints merged into classes of equal times (union-find), the strict orderings between the
// classes as a DAG (Boost.Graph) that is sorted topologically and layered: each class sits
// one layer above the latest class before it. Contradictory relations are reported as the
// pairs that force an endpoint before itself. It only orders; it never picks a time (the
// symbolic planner numbers the layers, the parametrizer picks durations).
//
// An atomic network compares every two endpoints (each pair's relation is one sign pattern of
// its four keypoint differences, and every action starts before it ends), so for consistent
// input the classes are totally ordered: the DAG is a tournament, its transitive reduction a
// chain, and the layer of a class is its rank. The general DAG machinery is kept because it
// costs nothing at these sizes and states the construction directly.
#pragma once

#include <boost/graph/adjacency_list.hpp>
#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/graph_cycle.hpp"

namespace tempo {

/// The endpoint classes of an atomic network. Classes are numbered in time order (by layer,
/// then by their first endpoint), so class 0 is the earliest.
struct endpoint_classes {
    std::vector<std::size_t> start_class; ///< per action
    std::vector<std::size_t> end_class;   ///< per action
    std::size_t count = 0;                ///< number of classes (distinct times)
    /// (earlier class, later class): the transitive reduction of the strict orderings,
    /// sorted. Every strict ordering of two endpoints follows from a path of these.
    std::vector<std::pair<std::size_t, std::size_t>> strict_order;
    /// Per class: 0 when no class is before it, else 1 + the largest layer before it, which
    /// is the length of the longest chain of strict orderings ending at it.
    std::vector<std::size_t> layer;
};

namespace detail {

/// Endpoint 2 i is action i's start, 2 i + 1 its end.
[[nodiscard]] inline std::string endpoint_name(std::size_t endpoint) {
    return std::string(endpoint % 2 == 0 ? "start" : "end") + " of action " +
           std::to_string(endpoint / 2);
}

/// One comparison the network fixes: `earlier` before (or equal to) `later`, because of the
/// relation of pair (first, second), or, when first == second, because an action starts
/// before it ends.
struct endpoint_link {
    std::size_t earlier;
    std::size_t later;
    std::size_t first;
    std::size_t second;
};

class endpoint_union_find {
public:
    explicit endpoint_union_find(std::size_t size) : parent_(size) {
        std::iota(parent_.begin(), parent_.end(), std::size_t{0});
    }
    [[nodiscard]] std::size_t root(std::size_t item) {
        while (parent_[item] != item) {
            parent_[item] = parent_[parent_[item]];
            item = parent_[item];
        }
        return item;
    }
    void join(std::size_t left, std::size_t right) {
        const std::size_t a = root(left);
        const std::size_t b = root(right);
        // The lower root wins, so that the result does not depend on the order of joins.
        parent_[std::max(a, b)] = std::min(a, b);
    }

private:
    std::vector<std::size_t> parent_;
};

/// Everything order_endpoint_classes derives before sorting, kept for explaining a cycle.
struct endpoint_graph {
    std::vector<endpoint_link> strict;
    std::vector<endpoint_link> equal;
    std::vector<std::size_t> class_of; ///< per endpoint, provisional class
    std::size_t count = 0;
};

[[nodiscard]] inline std::string link_text(const constraint_network<interval_algebra>& network,
                                           const endpoint_link& link) {
    if (link.first == link.second) {
        return "action " + std::to_string(link.first) + " starts before it ends";
    }
    return "action " + std::to_string(link.first) + " " +
           std::string(allen::short_name(network(link.first, link.second).front())) + " action " +
           std::to_string(link.second);
}

/// Equality links joining endpoint `from` to endpoint `to` of the same class (breadth first,
/// so the explanation uses as few pairs as it can).
[[nodiscard]] inline std::vector<std::size_t> equality_path(const endpoint_graph& graph,
                                                            std::size_t from, std::size_t to) {
    const std::size_t endpoints = graph.class_of.size();
    constexpr std::size_t unseen = static_cast<std::size_t>(-1);
    std::vector<std::size_t> via(endpoints, unseen);
    std::vector<std::size_t> queue{from};
    std::vector<unsigned char> seen(endpoints, 0);
    seen[from] = 1;
    for (std::size_t head = 0; head < queue.size() && seen[to] == 0; ++head) {
        const std::size_t at = queue[head];
        for (std::size_t link = 0; link < graph.equal.size(); ++link) {
            const endpoint_link& edge = graph.equal[link];
            const std::size_t other = edge.earlier == at ? edge.later
                                      : edge.later == at ? edge.earlier
                                                         : unseen;
            if (other != unseen && seen[other] == 0) {
                seen[other] = 1;
                via[other] = link;
                queue.push_back(other);
            }
        }
    }
    std::vector<std::size_t> path;
    for (std::size_t at = to; at != from;) {
        const endpoint_link& edge = graph.equal[via[at]];
        path.push_back(via[at]);
        at = edge.earlier == at ? edge.later : edge.earlier;
    }
    std::reverse(path.begin(), path.end());
    return path;
}

/// The input_error for a cycle of provisional classes (each entry a strict link whose later
/// endpoint's class holds the next link's earlier endpoint, the last leading back to the
/// first): the pairs whose relations force an endpoint before itself, in the order they do.
[[noreturn]] inline void throw_cycle(const constraint_network<interval_algebra>& network,
                                     const endpoint_graph& graph,
                                     const std::vector<std::size_t>& cycle,
                                     std::string_view caller) {
    std::vector<std::string> reasons;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    const auto note = [&](const endpoint_link& link) {
        std::string text = link_text(network, link);
        if (std::find(reasons.begin(), reasons.end(), text) == reasons.end()) {
            reasons.push_back(std::move(text));
        }
        const std::pair<std::size_t, std::size_t> pair{link.first, link.second};
        if (link.first != link.second &&
            std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) {
            pairs.push_back(pair);
        }
    };
    for (std::size_t at = 0; at < cycle.size(); ++at) {
        const endpoint_link& link = graph.strict[cycle[at]];
        note(link);
        const endpoint_link& next = graph.strict[cycle[(at + 1) % cycle.size()]];
        for (const std::size_t equality : equality_path(graph, link.later, next.earlier)) {
            note(graph.equal[equality]);
        }
    }
    std::string joined;
    for (std::size_t at = 0; at < reasons.size(); ++at) {
        joined += (at == 0 ? "" : at + 1 == reasons.size() ? " and " : ", ") + reasons[at];
    }
    std::string pair_list;
    for (std::size_t at = 0; at < pairs.size(); ++at) {
        pair_list += (at == 0 ? "(" : ", (") + std::to_string(pairs[at].first) + ", " +
                     std::to_string(pairs[at].second) + ")";
    }
    throw input_error(std::string(caller) + ": the relations cannot all hold at once: " + joined +
                      " would put the " + endpoint_name(graph.strict[cycle.front()].earlier) +
                      " before itself (pairs " + pair_list + ")");
}

/// Raises input_error unless every pair holds exactly one relation.
inline void check_complete_assignment(const constraint_network<interval_algebra>& network,
                                      std::string_view caller) {
    const std::size_t size = network.size();
    for (std::size_t i = 0; i < size; ++i) {
        for (std::size_t j = i + 1; j < size; ++j) {
            const allen::relation_set relations = network(i, j);
            if (!relations.is_singleton()) {
                std::ostringstream listed;
                listed << relations;
                throw input_error(std::string(caller) + ": pair (" + std::to_string(i) + ", " +
                                  std::to_string(j) + ") holds " +
                                  (relations.empty() ? std::string("no relation")
                                                     : std::to_string(relations.size()) +
                                                           " relations " + listed.str()) +
                                  "; a complete assignment has exactly one relation per pair");
            }
        }
    }
}

/// The strict and equal links of a complete assignment: first each action's own start-end
/// order, then each pair's four keypoint comparisons, pairs in order (the order links are
/// numbered in, which decides the cycle a contradiction is explained by).
[[nodiscard]] inline endpoint_graph link_endpoints(
    const constraint_network<interval_algebra>& network) {
    const std::size_t size = network.size();
    endpoint_graph graph;
    graph.strict.reserve(size + 2 * size * (size > 0 ? size - 1 : 0));
    for (std::size_t i = 0; i < size; ++i) {
        graph.strict.push_back({2 * i, 2 * i + 1, i, i});
    }
    for (std::size_t i = 0; i < size; ++i) {
        for (std::size_t j = i + 1; j < size; ++j) {
            const allen::sign_pattern pattern = allen::pattern_of(network(i, j).front());
            for (std::size_t at = 0; at < pattern.size(); ++at) {
                // Keypoint differences in order a⁻−b⁻, a⁻−b⁺, a⁺−b⁻, a⁺−b⁺.
                const std::size_t p = 2 * i + at / 2;
                const std::size_t q = 2 * j + at % 2;
                switch (pattern[at]) {
                case allen::sign::less: graph.strict.push_back({p, q, i, j}); break;
                case allen::sign::greater: graph.strict.push_back({q, p, i, j}); break;
                case allen::sign::equal: graph.equal.push_back({p, q, i, j}); break;
                }
            }
        }
    }
    return graph;
}

/// Merges the endpoints the equal links join (union-find) and numbers the classes by their
/// first endpoint: graph.class_of and graph.count.
inline void number_provisional_classes(endpoint_graph& graph, std::size_t endpoints) {
    endpoint_union_find classes(endpoints);
    for (const endpoint_link& link : graph.equal) {
        classes.join(link.earlier, link.later);
    }
    constexpr std::size_t unnumbered = static_cast<std::size_t>(-1);
    std::vector<std::size_t> number_of_root(endpoints, unnumbered);
    graph.class_of.resize(endpoints);
    for (std::size_t p = 0; p < endpoints; ++p) {
        std::size_t& number = number_of_root[classes.root(p)];
        if (number == unnumbered) {
            number = graph.count++;
        }
        graph.class_of[p] = number;
    }
}

/// The strict orderings between provisional classes, one edge per ordered pair of classes,
/// each edge holding the index of the first strict link that gave it.
using class_dag = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS,
                                        boost::no_property, std::size_t>;

/// The class DAG, edges added in link order. Raises input_error, as a cycle of one link, at
/// the first strict link between two endpoints of one class.
[[nodiscard]] inline class_dag build_class_dag(const constraint_network<interval_algebra>& network,
                                               const endpoint_graph& graph,
                                               std::string_view caller) {
    class_dag dag(graph.count);
    std::vector<unsigned char> linked(graph.count * graph.count, 0);
    for (std::size_t link = 0; link < graph.strict.size(); ++link) {
        const std::size_t from = graph.class_of[graph.strict[link].earlier];
        const std::size_t to = graph.class_of[graph.strict[link].later];
        if (from == to) {
            throw_cycle(network, graph, {link}, caller);
        }
        if (linked[from * graph.count + to] == 0) {
            linked[from * graph.count + to] = 1;
            boost::add_edge(from, to, link, dag);
        }
    }
    return dag;
}

/// The classes in reverse topological order, from one depth-first search that, when the
/// relations are contradictory, also yields the cycle the input_error explains (the one
/// Boost's topological_sort, the same search, would have stopped at).
[[nodiscard]] inline std::vector<std::size_t> reverse_topological_classes(
    const constraint_network<interval_algebra>& network, const endpoint_graph& graph,
    const class_dag& dag, std::string_view caller) {
    depth_first_record<class_dag> search = record_depth_first_search(dag);
    if (!search.acyclic()) {
        std::vector<std::size_t> cycle;
        for (const auto& edge : search.cycle) {
            cycle.push_back(dag[edge]);
        }
        throw_cycle(network, graph, cycle, caller);
    }
    return std::move(search.finishing_order);
}

/// Per provisional class, the length of the longest chain of strict orderings ending at it.
[[nodiscard]] inline std::vector<std::size_t> layer_classes(
    const class_dag& dag, const std::vector<std::size_t>& reverse_order) {
    std::vector<std::size_t> layer(boost::num_vertices(dag), 0);
    for (auto at = reverse_order.rbegin(); at != reverse_order.rend(); ++at) {
        for (const auto& edge : boost::make_iterator_range(boost::out_edges(*at, dag))) {
            std::size_t& later = layer[boost::target(edge, dag)];
            later = std::max(later, layer[*at] + 1);
        }
    }
    return layer;
}

/// Per provisional class, its final number: by layer, then by provisional number. Layers grow
/// along every edge, so this is a topological order too.
[[nodiscard]] inline std::vector<std::size_t> number_classes_by_time(
    const std::vector<std::size_t>& provisional_layer) {
    std::vector<std::size_t> by_time(provisional_layer.size());
    std::iota(by_time.begin(), by_time.end(), std::size_t{0});
    std::sort(by_time.begin(), by_time.end(), [&](std::size_t left, std::size_t right) {
        return std::pair{provisional_layer[left], left} <
               std::pair{provisional_layer[right], right};
    });
    std::vector<std::size_t> final_number(by_time.size());
    for (std::size_t at = 0; at < by_time.size(); ++at) {
        final_number[by_time[at]] = at;
    }
    return final_number;
}

/// The transitive reduction of the class DAG in final numbers, sorted. Latest class first: an
/// edge u -> v is implied exactly when v is reachable from another successor of u, and every
/// such successor is numbered below v, so scanning u's successors in increasing order finds v
/// already covered.
[[nodiscard]] inline std::vector<std::pair<std::size_t, std::size_t>> transitive_reduction(
    const class_dag& dag, const std::vector<std::size_t>& final_number) {
    const std::size_t count = final_number.size();
    const std::size_t words = (count + 63) / 64;
    std::vector<std::uint64_t> reach(count * words, 0);
    std::vector<std::vector<std::size_t>> successors(count);
    for (std::size_t from = 0; from < count; ++from) {
        for (const auto& edge : boost::make_iterator_range(boost::out_edges(from, dag))) {
            successors[final_number[from]].push_back(final_number[boost::target(edge, dag)]);
        }
    }
    std::vector<std::pair<std::size_t, std::size_t>> reduction;
    for (std::size_t u = count; u-- > 0;) {
        std::sort(successors[u].begin(), successors[u].end());
        std::uint64_t* covered = reach.data() + u * words;
        for (const std::size_t v : successors[u]) {
            if (((covered[v / 64] >> (v % 64)) & 1U) == 0) {
                reduction.emplace_back(u, v);
                const std::uint64_t* from_v = reach.data() + v * words;
                for (std::size_t word = 0; word < words; ++word) {
                    covered[word] |= from_v[word];
                }
                covered[v / 64] |= std::uint64_t{1} << (v % 64);
            }
        }
    }
    std::sort(reduction.begin(), reduction.end());
    return reduction;
}

} // namespace detail

/// The endpoint classes of a complete assignment. Raises input_error naming the pair and its
/// relations when a pair does not hold exactly one relation, and naming the pairs whose
/// relations force an endpoint before itself when the relations are contradictory; `caller`
/// heads those messages (pass your own function's name when you check input through this).
[[nodiscard]] inline endpoint_classes order_endpoint_classes(
    const constraint_network<interval_algebra>& network,
    std::string_view caller = "order_endpoint_classes") {
    detail::check_complete_assignment(network, caller);
    const std::size_t size = network.size();
    detail::endpoint_graph graph = detail::link_endpoints(network);
    detail::number_provisional_classes(graph, 2 * size);
    const detail::class_dag dag = detail::build_class_dag(network, graph, caller);
    const std::vector<std::size_t> reverse_order =
        detail::reverse_topological_classes(network, graph, dag, caller);
    const std::vector<std::size_t> provisional_layer = detail::layer_classes(dag, reverse_order);
    const std::vector<std::size_t> final_number = detail::number_classes_by_time(provisional_layer);

    endpoint_classes result;
    result.count = graph.count;
    result.layer.resize(graph.count);
    for (std::size_t provisional = 0; provisional < graph.count; ++provisional) {
        result.layer[final_number[provisional]] = provisional_layer[provisional];
    }
    for (std::size_t i = 0; i < size; ++i) {
        result.start_class.push_back(final_number[graph.class_of[2 * i]]);
        result.end_class.push_back(final_number[graph.class_of[2 * i + 1]]);
    }
    result.strict_order = detail::transitive_reduction(dag, final_number);
    return result;
}

} // namespace tempo
