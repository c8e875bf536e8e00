// Tests of core/: the draws behind every random choice (random.hpp: the engine is the one the
// standard specifies, and each draw has the distribution it claims, counts within five
// standard errors of their expectation, so a correct draw fails about once in 3.5 million),
// running tasks in parallel with results and failures independent of the thread count, and
// the cycle-recording depth-first search (graph_cycle.hpp) against Boost's topological_sort and
// a recursive reference search.
#include <doctest/doctest.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/exception.hpp>
#include <boost/graph/topological_sort.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tempo/core/graph_cycle.hpp"
#include "tempo/core/parallel.hpp"
#include "tempo/core/random.hpp"

namespace tempo_tests::core {

TEST_SUITE_BEGIN("core");

namespace {

/// |observed − expected| within five standard deviations of a binomial count.
void check_count(std::size_t observed, std::size_t trials, double probability) {
    const double expected = double(trials) * probability;
    const double deviation = std::sqrt(double(trials) * probability * (1.0 - probability));
    CHECK(std::abs(double(observed) - expected) <= 5.0 * deviation);
}

} // namespace

TEST_CASE("random: the engine is the standard's mt19937_64, the same under every library") {
    // [rand.predef]: the 10000th consecutive invocation of a default-constructed
    // mt19937_64 produces 9981545732273789042.
    tempo::random_engine engine;
    engine.discard(9999);
    CHECK(engine() == 9981545732273789042ULL);
}

TEST_CASE("random: uniform_unit is the top 53 bits of one draw, at least 0 and below 1") {
    tempo::random_engine engine(3);
    tempo::random_engine copy(3);
    std::size_t below_quarter = 0;
    constexpr std::size_t draws = 100000;
    for (std::size_t i = 0; i < draws; ++i) {
        const double u = tempo::uniform_unit(engine);
        CHECK(u == std::ldexp(double(copy() >> 11U), -53));
        CHECK(u >= 0.0);
        CHECK(u < 1.0);
        below_quarter += u < 0.25 ? 1 : 0;
    }
    check_count(below_quarter, draws, 0.25);
}

TEST_CASE("random: uniform_below is uniform on the integers below its bound") {
    tempo::random_engine engine(5);
    for (const std::uint64_t bound : {std::uint64_t{1}, std::uint64_t{3}, std::uint64_t{7}}) {
        std::vector<std::size_t> counts(bound, 0);
        constexpr std::size_t draws = 70000;
        for (std::size_t i = 0; i < draws; ++i) {
            const std::uint64_t value = tempo::uniform_below(engine, bound);
            REQUIRE(value < bound);
            ++counts[value];
        }
        for (const std::size_t count : counts) {
            check_count(count, draws, 1.0 / double(bound));
        }
    }
    // Just above 2^63, almost half of all draws are rejected; without the rejection the
    // lower half of the range would be twice as likely as the upper.
    const std::uint64_t large = (std::uint64_t{1} << 63U) + 1;
    std::size_t lower_half = 0;
    constexpr std::size_t draws = 20000;
    for (std::size_t i = 0; i < draws; ++i) {
        const std::uint64_t value = tempo::uniform_below(engine, large);
        REQUIRE(value < large);
        lower_half += value < large / 2 ? 1 : 0;
    }
    check_count(lower_half, draws, 0.5);
}

TEST_CASE("random: shuffle yields every order of three items equally often") {
    tempo::random_engine engine(7);
    std::map<std::array<int, 3>, std::size_t> counts;
    constexpr std::size_t shuffles = 60000;
    for (std::size_t i = 0; i < shuffles; ++i) {
        std::array<int, 3> items = {0, 1, 2};
        tempo::shuffle(std::span<int>(items), engine);
        ++counts[items];
    }
    REQUIRE(counts.size() == 6);
    for (const auto& [order, count] : counts) {
        check_count(count, shuffles, 1.0 / 6.0);
    }
}

TEST_CASE("random: standard_normal has mean 0, variance 1 and the normal's tails") {
    tempo::random_engine engine(11);
    constexpr std::size_t draws = 200000;
    double sum = 0.0;
    double squares = 0.0;
    std::size_t beyond_two = 0;
    for (std::size_t i = 0; i < draws; ++i) {
        const double z = tempo::standard_normal(engine);
        REQUIRE(std::isfinite(z));
        sum += z;
        squares += z * z;
        beyond_two += std::abs(z) > 2.0 ? 1 : 0;
    }
    const double mean = sum / double(draws);
    CHECK(std::abs(mean) <= 5.0 / std::sqrt(double(draws)));
    // The variance of z² is 2 for a standard normal.
    CHECK(std::abs(squares / double(draws) - 1.0) <= 5.0 * std::sqrt(2.0 / double(draws)));
    check_count(beyond_two, draws, std::erfc(2.0 / std::sqrt(2.0)));
}

TEST_CASE("parallel: worker_count uses the hardware's threads for 0, never more than the tasks") {
    CHECK(tempo::worker_count(3, 10) == 3);
    CHECK(tempo::worker_count(8, 2) == 2);
    CHECK(tempo::worker_count(4, 0) == 1);
    CHECK(tempo::worker_count(0, 1) == 1);
    CHECK(tempo::worker_count(0, 1000) >= 1);
}

TEST_CASE("parallel: every task runs once, and the lowest failing task's error is rethrown "
          "whatever the thread count") {
    constexpr std::size_t count = 200;
    for (std::size_t workers = 1; workers <= 4; ++workers) {
        CAPTURE(workers);
        std::vector<std::atomic<int>> runs(count);
        tempo::run_in_parallel(count, workers, [&](std::size_t index) { ++runs[index]; });
        CHECK(std::all_of(runs.begin(), runs.end(),
                          [](const std::atomic<int>& r) { return r == 1; }));

        std::vector<std::atomic<int>> reached(count);
        std::string message;
        try {
            tempo::run_in_parallel(count, workers, [&](std::size_t index) {
                ++reached[index];
                if (index == 37 || index == 90 || index == 150) {
                    throw std::runtime_error("task " + std::to_string(index));
                }
            });
        } catch (const std::runtime_error& error) {
            message = error.what();
        }
        CHECK(message == "task 37");
        for (std::size_t index = 0; index < 37; ++index) {
            CHECK(reached[index] == 1);
        }
    }
}

namespace {

using digraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
using vertex_pair = std::pair<std::size_t, std::size_t>;

digraph graph_of(std::size_t vertices, const std::vector<vertex_pair>& edges) {
    digraph graph(vertices);
    for (const auto& [from, to] : edges) {
        boost::add_edge(from, to, graph);
    }
    return graph;
}

std::vector<vertex_pair> ends_of(const std::vector<digraph::edge_descriptor>& edges,
                                 const digraph& graph) {
    std::vector<vertex_pair> ends;
    for (const digraph::edge_descriptor& edge : edges) {
        ends.emplace_back(boost::source(edge, graph), boost::target(edge, graph));
    }
    return ends;
}

/// The textbook recursive search, vertices in index order and out-edges in insertion order:
/// at the first edge into a vertex still on the path, the path from that vertex on, closed.
struct reference_search {
    enum class mark { unseen, on_path, finished };

    const digraph& graph;
    std::vector<mark> marks;
    std::vector<std::size_t> path;
    std::vector<vertex_pair> cycle;

    explicit reference_search(const digraph& searched)
        : graph(searched), marks(boost::num_vertices(searched), mark::unseen) {
        for (std::size_t root = 0; root < marks.size() && cycle.empty(); ++root) {
            if (marks[root] == mark::unseen) {
                visit(root);
            }
        }
    }

    void visit(std::size_t at) {
        marks[at] = mark::on_path;
        path.push_back(at);
        for (const auto& edge : boost::make_iterator_range(boost::out_edges(at, graph))) {
            if (!cycle.empty()) {
                return;
            }
            const std::size_t next = boost::target(edge, graph);
            if (marks[next] == mark::on_path) {
                const auto from = std::find(path.begin(), path.end(), next);
                for (auto step = from; step != path.end(); ++step) {
                    const auto after = std::next(step);
                    cycle.emplace_back(*step, after == path.end() ? next : *after);
                }
            } else if (marks[next] == mark::unseen) {
                visit(next);
            }
        }
        marks[at] = mark::finished;
        path.pop_back();
    }
};

/// Each edge ends where the next starts, the last where the first starts, and each is an edge
/// of the graph.
void check_closed_chain(const std::vector<vertex_pair>& cycle, const digraph& graph) {
    REQUIRE(!cycle.empty());
    for (std::size_t at = 0; at < cycle.size(); ++at) {
        CHECK(cycle[at].second == cycle[(at + 1) % cycle.size()].first);
        CHECK(boost::edge(cycle[at].first, cycle[at].second, graph).second);
    }
}

/// A random graph on `vertices` whose edges (each present with probability 1/3) go from lower
/// to higher vertices, in a shuffled order; `backwards` more edges go the other way.
digraph random_graph(tempo::random_engine& engine, std::size_t vertices, std::size_t backwards) {
    std::vector<vertex_pair> edges;
    for (std::size_t from = 0; from < vertices; ++from) {
        for (std::size_t to = from + 1; to < vertices; ++to) {
            if (tempo::uniform_below(engine, 3) == 0) {
                edges.emplace_back(from, to);
            }
        }
    }
    for (std::size_t added = 0; added < backwards && vertices > 1; ++added) {
        const std::size_t to = tempo::uniform_below(engine, vertices - 1);
        const std::size_t from = to + 1 + tempo::uniform_below(engine, vertices - 1 - to);
        edges.emplace_back(from, to);
    }
    tempo::shuffle(std::span{edges}, engine);
    return graph_of(vertices, edges);
}

} // namespace

TEST_CASE("graph_cycle: on a DAG the finishing order is Boost's topological_sort, reversed "
          "along every edge") {
    tempo::random_engine engine(12);
    for (std::size_t repetition = 0; repetition < 200; ++repetition) {
        const std::size_t vertices = tempo::uniform_below(engine, 12);
        const digraph graph = random_graph(engine, vertices, 0);
        const tempo::depth_first_record<digraph> record = tempo::record_depth_first_search(graph);
        CHECK(record.acyclic());
        std::vector<std::size_t> boost_order;
        boost::topological_sort(graph, std::back_inserter(boost_order));
        CHECK(record.finishing_order == boost_order);
        std::vector<std::size_t> position(vertices, vertices);
        for (std::size_t at = 0; at < record.finishing_order.size(); ++at) {
            position[record.finishing_order[at]] = at;
        }
        CHECK(std::find(position.begin(), position.end(), vertices) == position.end());
        for (const auto& edge : boost::make_iterator_range(boost::edges(graph))) {
            CHECK(position[boost::target(edge, graph)] < position[boost::source(edge, graph)]);
        }
    }
}

TEST_CASE("graph_cycle: a planted cycle is found as edges that chain and close") {
    // 0 -> 1 -> 2 and 3 -> 4 -> 5 -> 3, with 2 -> 3 leading into the cycle.
    const digraph graph = graph_of(6, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 3}});
    const tempo::depth_first_record<digraph> record = tempo::record_depth_first_search(graph);
    CHECK(!record.acyclic());
    const std::vector<vertex_pair> cycle = ends_of(record.cycle, graph);
    check_closed_chain(cycle, graph);
    CHECK(cycle == std::vector<vertex_pair>{{3, 4}, {4, 5}, {5, 3}});
    CHECK(record.finishing_order.size() == 6);
}

TEST_CASE("graph_cycle: a self-loop is a cycle of one edge") {
    const digraph graph = graph_of(3, {{0, 1}, {1, 2}, {1, 1}});
    const tempo::depth_first_record<digraph> record = tempo::record_depth_first_search(graph);
    CHECK(ends_of(record.cycle, graph) == std::vector<vertex_pair>{{1, 1}});
}

TEST_CASE("graph_cycle: of several cycles, the first back edge's is reported") {
    // Cycles 0 -> 1 -> 0, 1 -> 2 -> 3 -> 1 and 2 -> 3 -> 2. From 0 the search goes 0 -> 1
    // -> 2 -> 3, whose first out-edge 3 -> 1 is the first back edge; 1 -> 0 comes after 1 -> 2
    // in 1's list, so the cycle through 0 is never the one reported.
    const digraph graph = graph_of(4, {{0, 1}, {1, 2}, {1, 0}, {2, 3}, {3, 1}, {3, 2}});
    const tempo::depth_first_record<digraph> record = tempo::record_depth_first_search(graph);
    CHECK(ends_of(record.cycle, graph) == std::vector<vertex_pair>{{1, 2}, {2, 3}, {3, 1}});

    // The same cycles with 1's out-edges the other way round: 1 -> 0 is met first.
    const digraph swapped = graph_of(4, {{0, 1}, {1, 0}, {1, 2}, {2, 3}, {3, 1}, {3, 2}});
    CHECK(ends_of(tempo::record_depth_first_search(swapped).cycle, swapped) ==
          std::vector<vertex_pair>{{0, 1}, {1, 0}});
}

TEST_CASE("graph_cycle: the cycle is the recursive reference search's, and found exactly when "
          "topological_sort fails") {
    tempo::random_engine engine(7);
    for (std::size_t repetition = 0; repetition < 500; ++repetition) {
        const std::size_t vertices = 1 + tempo::uniform_below(engine, 10);
        const digraph graph = random_graph(engine, vertices, tempo::uniform_below(engine, 3));
        const tempo::depth_first_record<digraph> record = tempo::record_depth_first_search(graph);
        bool sortable = true;
        try {
            std::vector<std::size_t> order;
            boost::topological_sort(graph, std::back_inserter(order));
        } catch (const boost::not_a_dag&) {
            sortable = false;
        }
        CHECK(record.acyclic() == sortable);
        const std::vector<vertex_pair> cycle = ends_of(record.cycle, graph);
        CHECK(cycle == reference_search(graph).cycle);
        if (!sortable) {
            check_closed_chain(cycle, graph);
        }
    }
}

TEST_SUITE_END();

} // namespace tempo_tests::core
