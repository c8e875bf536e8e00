// A disjoint-set forest, the oracle for the tests that check how actions group into subtasks.
#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace tempo::testing {

/// Disjoint sets over 0..n-1 with path halving; `find` names a set by its root.
struct union_find {
    std::vector<std::size_t> parent;
    explicit union_find(std::size_t size) : parent(size) {
        std::iota(parent.begin(), parent.end(), std::size_t{0});
    }
    std::size_t find(std::size_t x) {
        while (parent[x] != x) {
            x = parent[x] = parent[parent[x]];
        }
        return x;
    }
    void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

} // namespace tempo::testing
