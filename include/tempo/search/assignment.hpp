// Complete assignments as the search reports them: a cheap view while the search runs
// (valid only during the visitor's call) and an owning result that carries the assignment
// as a constraint_network of basic relations plus its score.
#pragma once

#include <cstddef>
#include <span>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/pair_index.hpp"

namespace tempo {

/// An owned complete assignment: one basic relation per pair, and its score.
template <qualitative_algebra Algebra>
struct scored_assignment {
    constraint_network<Algebra> network;
    double score = 0.0;

    [[nodiscard]] typename Algebra::relation relation(std::size_t i, std::size_t j) const {
        return network.at(i, j).front();
    }
    friend bool operator==(const scored_assignment&, const scored_assignment&) = default;
};

/// A complete assignment seen during the search; copy it with to_result() to keep it.
template <qualitative_algebra Algebra>
class assignment_view {
public:
    using relation = typename Algebra::relation;

    assignment_view(const pair_index& pairs, std::span<const relation> relations,
                    double score) noexcept
        : pairs_(&pairs), relations_(relations), score_(score) {}

    [[nodiscard]] double score() const noexcept { return score_; }
    [[nodiscard]] std::size_t variables() const noexcept { return pairs_->variables(); }
    /// The relation of pair `pair`, lower to higher variable.
    [[nodiscard]] relation of_pair(std::size_t pair) const noexcept { return relations_[pair]; }
    [[nodiscard]] std::span<const relation> relations() const noexcept { return relations_; }
    /// The relation of variable i to variable j.
    [[nodiscard]] relation operator()(std::size_t i, std::size_t j) const noexcept {
        const relation stored = relations_[(*pairs_)(i, j)];
        return i < j ? stored : Algebra::converse(stored);
    }

    [[nodiscard]] constraint_network<Algebra> to_network() const {
        constraint_network<Algebra> network(pairs_->variables());
        for (std::size_t pair = 0; pair < relations_.size(); ++pair) {
            const auto [i, j] = pairs_->endpoints(pair);
            network.set(i, j, typename Algebra::relation_set{relations_[pair]});
        }
        return network;
    }
    [[nodiscard]] scored_assignment<Algebra> to_result() const { return {to_network(), score_}; }

private:
    const pair_index* pairs_;
    std::span<const relation> relations_;
    double score_;
};

} // namespace tempo
