// The network a backtracking search narrows and restores: a dense n x n matrix of relation
// sets, kept converse-consistent, with a trail (undo log) of every narrowing. A search marks
// the trail before a decision and undoes to the mark when the decision fails, so its memory
// is the matrix and the trail, never a copy per depth. Along one path each pair narrows at
// most |B| times (every narrowing removes a relation), so the trail holds at most |B| entries
// per pair: memory proportional to the network (GQR, Gantner, Westphal & Wölfl 2008, splits
// its search the same way into network, trail, propagator and heuristics).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/constraint_network.hpp"

namespace tempo {

template <qualitative_algebra Algebra>
class trailed_network {
public:
    using relation_set = typename Algebra::relation_set;

    explicit trailed_network(const constraint_network<Algebra>& network)
        : size_(network.size()), relations_(size_ * size_) {
        for (std::size_t i = 0; i < size_; ++i) {
            for (std::size_t j = 0; j < size_; ++j) {
                relations_[i * size_ + j] = network(i, j);
            }
        }
    }

    [[nodiscard]] std::size_t size() const noexcept { return size_; }

    /// The relations of i to j (unchecked indices).
    [[nodiscard]] relation_set operator()(std::size_t i, std::size_t j) const noexcept {
        return relations_[i * size_ + j];
    }

    /// Sets the relations of i to j to `relations` and of j to i to their converse, recording
    /// what they were. Only ever narrows, which is what bounds the trail.
    void narrow(std::size_t i, std::size_t j, relation_set relations) {
        const std::size_t cell = i * size_ + j;
        trail_.push_back(
            {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), relations_[cell]});
        relations_[cell] = relations;
        relations_[j * size_ + i] = Algebra::converse(relations);
    }

    /// A point to undo to.
    [[nodiscard]] std::size_t mark() const noexcept { return trail_.size(); }

    /// Restores every pair narrowed since `mark`, latest first.
    void undo_to(std::size_t mark) noexcept {
        while (trail_.size() > mark) {
            const entry& last = trail_.back();
            relations_[last.first * size_ + last.second] = last.previous;
            relations_[last.second * size_ + last.first] = Algebra::converse(last.previous);
            trail_.pop_back();
        }
    }

    /// The entries the trail holds now (for memory accounting and tests).
    [[nodiscard]] std::size_t trail_size() const noexcept { return trail_.size(); }

    /// The current relations as a constraint_network.
    [[nodiscard]] constraint_network<Algebra> network() const {
        constraint_network<Algebra> copy(size_);
        for (std::size_t i = 0; i < size_; ++i) {
            for (std::size_t j = i + 1; j < size_; ++j) {
                copy.set(i, j, (*this)(i, j));
            }
        }
        return copy;
    }

private:
    struct entry {
        std::uint32_t first;
        std::uint32_t second;
        relation_set previous;
    };

    std::size_t size_ = 0;
    std::vector<relation_set> relations_;
    std::vector<entry> trail_;
};

} // namespace tempo
