// One depth-first search of a directed Boost.Graph that both sorts and explains: it records the
// order in which vertices finish (with no cycle, a reverse topological order: Boost's own
// topological_sort is this search pushing on finish_vertex) and, at the first back edge, the
// cycle that edge closes, as edges, so that a caller reporting a contradiction names the links
// of one concrete cycle without searching a second time. Vertices are visited in index order
// and out-edges in the graph's order, as boost::depth_first_search does, so the cycle found is
// a function of the graph alone. It never decides what a cycle means: callers word the error.
#pragma once

#include <boost/graph/depth_first_search.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>

#include <algorithm>
#include <optional>
#include <vector>

namespace tempo {

/// What one depth-first search of `Graph` (every vertex a root in index order when still
/// undiscovered) saw.
template <class Graph>
struct depth_first_record {
    using vertex = typename boost::graph_traits<Graph>::vertex_descriptor;
    using edge = typename boost::graph_traits<Graph>::edge_descriptor;

    explicit depth_first_record(const Graph& graph) : discovered_by(num_vertices(graph)) {}

    /// Every vertex, in the order the search finished it. When `cycle` is empty this is a
    /// reverse topological order: a vertex finishes after everything it reaches.
    std::vector<vertex> finishing_order;
    /// The cycle closed by the first back edge, empty when the graph has none: edges e₀ ... eₖ
    /// where each ends where the next starts and eₖ (the back edge) ends where e₀ starts; the
    /// tree edges from the back edge's target down to its source come first. A self-loop is a
    /// cycle of one edge.
    std::vector<edge> cycle;
    /// Per vertex index, the tree edge through which the search discovered the vertex (none
    /// for the roots): the path a cycle is read back along.
    std::vector<std::optional<edge>> discovered_by;

    [[nodiscard]] bool acyclic() const noexcept { return cycle.empty(); }
};

/// The Boost.Graph visitor filling a depth_first_record. Boost copies visitors, so it holds
/// the record by address: every copy writes to the same record, which must outlive the search.
/// The search continues past the first back edge (the finishing order stays complete) but the
/// cycle recorded is the first one's. The graph's functions (source, target, get) are called
/// unqualified: argument-dependent lookup finds them where the graph type declares them.
template <class Graph>
class cycle_recording_visitor : public boost::dfs_visitor<> {
public:
    using vertex = typename depth_first_record<Graph>::vertex;
    using edge = typename depth_first_record<Graph>::edge;

    explicit cycle_recording_visitor(depth_first_record<Graph>& record) : record_(&record) {}

    void tree_edge(const edge& tree, const Graph& graph) const {
        record_->discovered_by[get(boost::vertex_index, graph, target(tree, graph))] = tree;
    }

    void back_edge(const edge& back, const Graph& graph) const {
        if (!record_->cycle.empty()) {
            return;
        }
        // The back edge's target is an ancestor of its source still on the search path, so
        // the tree edges walked up from the source reach it.
        record_->cycle.push_back(back);
        for (vertex at = source(back, graph); at != target(back, graph);) {
            const edge tree = *record_->discovered_by[get(boost::vertex_index, graph, at)];
            record_->cycle.push_back(tree);
            at = source(tree, graph);
        }
        std::reverse(record_->cycle.begin(), record_->cycle.end());
    }

    void finish_vertex(const vertex& finished, const Graph&) const {
        record_->finishing_order.push_back(finished);
    }

private:
    depth_first_record<Graph>* record_;
};

/// A depth-first search of `graph` with a cycle_recording_visitor.
template <class Graph>
[[nodiscard]] depth_first_record<Graph> record_depth_first_search(const Graph& graph) {
    depth_first_record<Graph> record(graph);
    boost::depth_first_search(graph, boost::visitor(cycle_recording_visitor<Graph>(record)));
    return record;
}

} // namespace tempo
