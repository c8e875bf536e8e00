// A qualitative constraint network over any qualitative_algebra: n variables and a relation
// set for every ordered pair, kept converse-consistent, plus path consistency. The network
// owns one dense n x n matrix; path consistency (allen/path_consistency.hpp) allocates only
// its queue.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/path_consistency.hpp"
#include "tempo/core/error.hpp"

namespace tempo {

template <qualitative_algebra Algebra>
class constraint_network {
public:
    using algebra = Algebra;
    using relation = typename Algebra::relation;
    using relation_set = typename Algebra::relation_set;

    constraint_network() = default;

    /// `size` variables, every pair unconstrained (the universe), each variable identical to
    /// itself.
    explicit constraint_network(std::size_t size)
        : size_(size), relations_(size * size, Algebra::universe()) {
        for (std::size_t variable = 0; variable < size; ++variable) {
            relations_[variable * size + variable] = relation_set{Algebra::identity()};
        }
    }

    [[nodiscard]] std::size_t size() const noexcept { return size_; }

    /// The relations variable i may have to variable j (unchecked indices).
    [[nodiscard]] relation_set operator()(std::size_t i, std::size_t j) const noexcept {
        return relations_[i * size_ + j];
    }

    /// Like operator(), but raises input_error for an index out of range.
    [[nodiscard]] relation_set at(std::size_t i, std::size_t j) const {
        check_pair(i, j, "at");
        return (*this)(i, j);
    }

    /// Sets the relations of i to j, and of j to i to their converse.
    void set(std::size_t i, std::size_t j, relation_set relations) {
        check_pair(i, j, "set");
        if (i == j) {
            throw input_error("constraint_network::set: pair (" + std::to_string(i) + ", " +
                              std::to_string(j) +
                              ") relates a variable to itself, which is fixed to the identity");
        }
        assign(i, j, relations);
    }

    /// Intersects the relations of i to j with `relations`; true when that removed any.
    bool constrain(std::size_t i, std::size_t j, relation_set relations) {
        check_pair(i, j, "constrain");
        const relation_set narrowed = (*this)(i, j) & relations;
        if (narrowed == (*this)(i, j)) {
            return false;
        }
        assign(i, j, narrowed);
        return true;
    }

    /// True when every pair holds exactly one basic relation (a scenario).
    [[nodiscard]] bool is_atomic() const noexcept {
        for (const relation_set relations : relations_) {
            if (!relations.is_singleton()) {
                return false;
            }
        }
        return true;
    }

    friend bool operator==(const constraint_network&, const constraint_network&) = default;

    /// One row per variable, each cell the relation set of that row's variable to the column's.
    friend std::ostream& operator<<(std::ostream& out, const constraint_network& network) {
        for (std::size_t i = 0; i < network.size(); ++i) {
            for (std::size_t j = 0; j < network.size(); ++j) {
                out << (j == 0 ? "" : " ") << network(i, j);
            }
            out << '\n';
        }
        return out;
    }

private:
    template <qualitative_algebra>
    friend class path_consistency_access;

    void assign(std::size_t i, std::size_t j, relation_set relations) noexcept {
        relations_[i * size_ + j] = relations;
        relations_[j * size_ + i] = Algebra::converse(relations);
    }

    void check_pair(std::size_t i, std::size_t j, const char* operation) const {
        if (i >= size_ || j >= size_) {
            throw_out_of_range(i, j, operation);
        }
    }

    [[noreturn]] void throw_out_of_range(std::size_t i, std::size_t j,
                                         const char* operation) const {
        throw input_error(std::string("constraint_network::") + operation + ": pair (" +
                          std::to_string(i) + ", " + std::to_string(j) +
                          ") is out of range for a network of " + std::to_string(size_) +
                          " variables");
    }

    std::size_t size_ = 0;
    std::vector<relation_set> relations_;
};

/// A constraint_network seen by path consistency: reads and narrows without index checks.
template <qualitative_algebra Algebra>
class path_consistency_access {
public:
    explicit path_consistency_access(constraint_network<Algebra>& network) noexcept
        : network_(&network) {}

    [[nodiscard]] std::size_t size() const noexcept { return network_->size(); }
    [[nodiscard]] typename Algebra::relation_set operator()(std::size_t i,
                                                            std::size_t j) const noexcept {
        return (*network_)(i, j);
    }
    void narrow(std::size_t i, std::size_t j, typename Algebra::relation_set relations) noexcept {
        network_->assign(i, j, relations);
    }

private:
    constraint_network<Algebra>* network_;
};

/// Enforces path consistency in place: afterwards R(i, k) ⊆ R(i, j) ∘ R(j, k) for all i, j, k,
/// or the result says which pair became empty (the network is then left partly narrowed).
/// Queue-based, lightest pair first (path_consistency_queue): a pair is revisited only
/// through triangles on which one of its edges changed.
template <qualitative_algebra Algebra>
path_consistency_result enforce_path_consistency(constraint_network<Algebra>& network) {
    path_consistency_result result;
    for (std::size_t i = 0; i < network.size(); ++i) {
        for (std::size_t j = i + 1; j < network.size(); ++j) {
            if (network(i, j).empty()) {
                result.consistent = false;
                result.empty_pair = std::pair{i, j};
                return result;
            }
        }
    }
    path_consistency_access<Algebra> access(network);
    path_consistency_queue<Algebra> queue;
    queue.reset(network.size());
    queue.push_constrained(access);
    queue.propagate(access, result);
    return result;
}

} // namespace tempo
