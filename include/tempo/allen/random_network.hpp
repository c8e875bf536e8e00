// Random qualitative networks from the standard model of the literature, A(n, d, l) (Nebel
// 1997, "Solving hard qualitative temporal reasoning problems"; Renz & Nebel 2001): n
// variables, each pair constrained with probability d / (n - 1) so that a variable has d
// constrained pairs on average, and each constrained pair labelled with a non-empty relation
// that holds each basic relation with probability l / |B|. Hard instances sit at the phase
// transition, d ≈ 9.5 for Allen with l = 6.5. Seeded through core/random.hpp: the same seed
// gives the same network everywhere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/constraint_network.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/random.hpp"

namespace tempo {

/// The parameters of A(n, d, l).
struct random_network_model {
    std::size_t variables = 0; ///< n
    double degree = 0;         ///< d, in [0, n - 1]
    double label_size = 0;     ///< l, in (0, |B|]
};

/// Accepts every label.
struct any_label {
    template <class RelationSet>
    [[nodiscard]] constexpr bool operator()(RelationSet) const noexcept {
        return true;
    }
};

/// A network of A(n, d, l). A label is drawn again when it is empty or `accept` refuses it
/// (the model restricted to a subclass, such as Nebel's H(n, d, l) with ORD-Horn labels);
/// `accept` must take some non-empty relation, or this never ends.
template <qualitative_algebra Algebra, class Accept = any_label>
[[nodiscard]] constraint_network<Algebra> random_network(const random_network_model& model,
                                                         std::uint64_t seed, Accept accept = {}) {
    const double count = static_cast<double>(Algebra::relation_count);
    const double largest_degree =
        model.variables < 2 ? 0.0 : static_cast<double>(model.variables - 1);
    if (!(model.degree >= 0.0 && model.degree <= largest_degree)) {
        throw input_error("random_network: degree " + format_number(model.degree) +
                          " is not in [0, " + format_number(largest_degree) + "] for " +
                          std::to_string(model.variables) + " variables");
    }
    if (!(model.label_size > 0.0 && model.label_size <= count)) {
        throw input_error("random_network: label size " + format_number(model.label_size) +
                          " is not in (0, " + format_number(count) + "]");
    }
    using relation_set = typename Algebra::relation_set;
    random_engine engine(seed);
    const double constrained = model.variables < 2 ? 0.0 : model.degree / largest_degree;
    const double member = model.label_size / count;
    constraint_network<Algebra> network(model.variables);
    for (std::size_t i = 0; i < model.variables; ++i) {
        for (std::size_t j = i + 1; j < model.variables; ++j) {
            if (!(uniform_unit(engine) < constrained)) {
                continue;
            }
            relation_set label;
            while (label.empty() || !accept(label)) {
                label = relation_set{};
                for (const auto r : Algebra::basic_relations()) {
                    if (uniform_unit(engine) < member) {
                        label.insert(r);
                    }
                }
            }
            network.set(i, j, label);
        }
    }
    return network;
}

} // namespace tempo
