// Agglomerative clustering with average linkage (UPGMA): start from singletons and merge the two
// clusters whose members are closest on average, until the closest two are farther apart than
// a threshold. A threshold in the distance's own units, not a number of clusters, is the
// stopping rule, so the caller states what "too different to be one group" means and the data
// decide how many groups there are. The result depends only on the distances and the order of
// the items (ties go to the pair of clusters whose first members come first), never on
// addresses or hashing. The adjusted Rand index compares a clustering with a known partition.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"

namespace tempo {

/// A symmetric matrix of distances between `size` items, row-major and dense.
class distance_matrix {
public:
    explicit distance_matrix(std::size_t size) : size_(size), cells_(size * size, 0.0) {}

    [[nodiscard]] std::size_t size() const noexcept { return size_; }
    [[nodiscard]] double operator()(std::size_t a, std::size_t b) const noexcept {
        return cells_[a * size_ + b];
    }
    /// Sets both (a, b) and (b, a).
    void set(std::size_t a, std::size_t b, double distance) noexcept {
        cells_[a * size_ + b] = distance;
        cells_[b * size_ + a] = distance;
    }

private:
    std::size_t size_;
    std::vector<double> cells_;
};

/// The clusters of average-linkage clustering stopped before the first merge of two clusters
/// whose mean pairwise distance exceeds `max_distance`: each cluster's items ascending, the
/// clusters by their first item. Raises input_error for a negative or non-finite distance or
/// threshold, naming the pair.
[[nodiscard]] inline std::vector<std::vector<std::size_t>> average_linkage_clusters(
    const distance_matrix& distances, double max_distance) {
    if (!(max_distance >= 0.0) || !std::isfinite(max_distance)) {
        throw input_error("average_linkage_clusters: max_distance = " +
                          format_number(max_distance) + " must be finite and not negative");
    }
    const std::size_t count = distances.size();
    for (std::size_t a = 0; a < count; ++a) {
        for (std::size_t b = a + 1; b < count; ++b) {
            if (!(distances(a, b) >= 0.0) || !std::isfinite(distances(a, b))) {
                throw input_error("average_linkage_clusters: the distance of items " +
                                  std::to_string(a) + " and " + std::to_string(b) + " is " +
                                  format_number(distances(a, b)) +
                                  " (it must be finite and not negative)");
            }
        }
    }
    // Active clusters by position; linkage(x, y) is the mean distance of their members,
    // updated by the Lance–Williams rule for average linkage when two clusters merge.
    std::vector<std::vector<std::size_t>> clusters(count);
    for (std::size_t a = 0; a < count; ++a) {
        clusters[a] = {a};
    }
    distance_matrix linkage = distances;
    std::vector<bool> active(count, true);
    for (std::size_t remaining = count; remaining > 1; --remaining) {
        double best = std::numeric_limits<double>::infinity();
        std::size_t into = 0;
        std::size_t from = 0;
        for (std::size_t x = 0; x < count; ++x) {
            if (!active[x]) {
                continue;
            }
            for (std::size_t y = x + 1; y < count; ++y) {
                if (active[y] && linkage(x, y) < best) {
                    best = linkage(x, y);
                    into = x;
                    from = y;
                }
            }
        }
        if (best > max_distance) {
            break;
        }
        const double into_size = double(clusters[into].size());
        const double from_size = double(clusters[from].size());
        for (std::size_t z = 0; z < count; ++z) {
            if (active[z] && z != into && z != from) {
                linkage.set(into, z,
                            (into_size * linkage(into, z) + from_size * linkage(from, z)) /
                                (into_size + from_size));
            }
        }
        std::vector<std::size_t> merged;
        merged.reserve(clusters[into].size() + clusters[from].size());
        std::size_t i = 0;
        std::size_t j = 0;
        while (i < clusters[into].size() || j < clusters[from].size()) {
            if (j == clusters[from].size() ||
                (i < clusters[into].size() && clusters[into][i] < clusters[from][j])) {
                merged.push_back(clusters[into][i++]);
            } else {
                merged.push_back(clusters[from][j++]);
            }
        }
        clusters[into] = std::move(merged);
        clusters[from].clear();
        active[from] = false;
    }
    std::vector<std::vector<std::size_t>> result;
    for (std::size_t x = 0; x < count; ++x) {
        if (active[x]) {
            result.push_back(std::move(clusters[x]));
        }
    }
    return result;
}

/// The adjusted Rand index of two labellings of the same items (Hubert & Arabie 1985): the
/// Rand index corrected for chance, 1 when the partitions are equal, about 0 for independent
/// ones. Computed from the contingency table, in exact integer pair counts up to the final
/// division. Two partitions of fewer than two items, or both with a single cluster, agree (1).
/// Raises input_error when the labellings differ in length.
[[nodiscard]] inline double adjusted_rand_index(const std::vector<std::size_t>& first,
                                                const std::vector<std::size_t>& second) {
    if (first.size() != second.size()) {
        throw input_error("adjusted_rand_index: the labellings have " +
                          std::to_string(first.size()) + " and " + std::to_string(second.size()) +
                          " items");
    }
    const auto pairs = [](std::size_t n) { return n * (n - 1) / 2; };
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> cells;
    std::map<std::size_t, std::size_t> rows;
    std::map<std::size_t, std::size_t> columns;
    for (std::size_t item = 0; item < first.size(); ++item) {
        ++cells[{first[item], second[item]}];
        ++rows[first[item]];
        ++columns[second[item]];
    }
    std::size_t together = 0;
    for (const auto& [labels, count] : cells) {
        together += pairs(count);
    }
    std::size_t first_pairs = 0;
    for (const auto& [label, count] : rows) {
        first_pairs += pairs(count);
    }
    std::size_t second_pairs = 0;
    for (const auto& [label, count] : columns) {
        second_pairs += pairs(count);
    }
    const double all = double(pairs(first.size()));
    const double expected = all == 0.0 ? 0.0 : double(first_pairs) * double(second_pairs) / all;
    const double largest = 0.5 * double(first_pairs + second_pairs);
    if (largest == expected) {
        return 1.0;
    }
    return (double(together) - expected) / (largest - expected);
}

} // namespace tempo
