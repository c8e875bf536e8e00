// The triangle bound of best-k branch and bound (see triangle_bound below): an upper bound
// on the score of any completion of a partial assignment, from the best consistent choice in
// every triangle of pairs under weights tuned by max-sum diffusion. It only bounds and
// filters; it never decides or reports anything, and it must stay admissible for any
// weights: the search's exactness depends on that.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/pair_index.hpp"

namespace tempo::detail {

/// An upper bound on the best score of any completion, much tighter than "each open pair
/// its best relation": the pairs' contributions are spread over the triangles {i < j < k}
/// as weights (each pair's weights over its triangles sum to its contribution, relation by
/// relation), and the bound is the sum over all triangles of the best consistent
/// (r_ij, r_jk, r_ik ∈ compose(r_ij, r_jk)) weight within the current domains. Any
/// complete assignment is consistent in every triangle, so its score, which is the sum of
/// its weights, is at most the bound, whatever the weights. The per-pair bound misses that
/// relations that score well seldom compose (degrees from a relation assessment are like
/// that: every pair has a few confusions, but they rarely fit one scenario).
///
/// The weights are chosen to make the bound small by max-sum diffusion, which moves weight
/// between the triangles of a pair until they agree on each relation's best completion (a
/// coordinate descent on the dual of the triangle LP relaxation; it never raises the
/// bound). Each frame first recomputes, with its parent's weights, only the triangles of
/// pairs whose domains changed; when that already prunes, it stops there. Otherwise it
/// re-diffuses from its parent's weights for its own domains, recomputes every triangle,
/// removes every relation whose best completion through all its triangles falls below
/// the threshold, and records each relation's loss, which orders the next decision.
/// Re-diffusing at every frame costs far more per node than the per-pair bound, but on
/// assessment-like degrees it cuts the nodes by orders of magnitude. Memory is (pairs + 1)
/// · triangles values plus one weight table per frame up to a cap; the bound switches
/// itself off on very large problems (about 35 variables), which fall back on the per-pair
/// bound.
template <qualitative_algebra Algebra>
class triangle_bound {
public:
    using relation = typename Algebra::relation;
    using relation_set = typename Algebra::relation_set;
    static constexpr double infeasible = -std::numeric_limits<double>::infinity();

    /// Builds the triangles of `index` and their weights from `contribution(pair, r)`, for
    /// `frames` frames (one per depth).
    template <class Contribution>
    void prepare(const pair_index& index, const Contribution& contribution, std::size_t frames) {
        const std::size_t n = index.variables();
        pairs_ = index.size();
        const std::size_t count = n < 3 ? 0 : n * (n - 1) * (n - 2) / 6;
        active_ = count > 0 && count * frames <= max_stored_values &&
                  2 * count * sizeof(weight_table) / sizeof(double) <= max_stored_weights;
        if (!active_) {
            return;
        }
        triangles_.clear();
        triangles_.reserve(count);
        for (std::size_t k = 2; k < n; ++k) {
            for (std::size_t j = 1; j < k; ++j) {
                for (std::size_t i = 0; i < j; ++i) {
                    triangles_.push_back({static_cast<std::uint32_t>(index(i, j)),
                                          static_cast<std::uint32_t>(index(j, k)),
                                          static_cast<std::uint32_t>(index(i, k))});
                }
            }
        }
        of_pair_.assign(pairs_, {});
        for (std::size_t at = 0; at < count; ++at) {
            for (std::uint8_t side = 0; side < 3; ++side) {
                of_pair_[triangles_[at][side]].push_back({static_cast<std::uint32_t>(at), side});
            }
        }
        deepest_table_ = std::min(
            frames - 1, max_stored_weights / (count * sizeof(weight_table) / sizeof(double)) - 1);
        weights_.assign((deepest_table_ + 1) * count, {});
        const double share = 1.0 / static_cast<double>(n - 2);
        for (std::size_t at = 0; at < count; ++at) {
            for (std::size_t side = 0; side < 3; ++side) {
                for (const relation r : Algebra::basic_relations()) {
                    weights_[at][side][index_of(r)] = contribution(triangles_[at][side], r) * share;
                }
            }
        }
        contributions_.assign(pairs_, {});
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            for (const relation r : Algebra::basic_relations()) {
                contributions_[pair][index_of(r)] = contribution(pair, r);
            }
        }
        values_.assign(frames * count, 0.0);
        totals_.assign(frames, 0.0);
        seen_.assign(frames * pairs_, relation_set{});
        touched_.assign(count, 0);
        stamp_ = 0;
        drops_.assign(pairs_, {});
    }

    [[nodiscard]] bool active() const noexcept { return active_; }

    /// True when the last evaluation was of frame `depth` and measured every relation's
    /// loss: how much the bound would drop at most by fixing it (see evaluate_all).
    [[nodiscard]] bool has_losses(std::size_t depth) const noexcept {
        return active_ && losses_depth_ == depth;
    }
    [[nodiscard]] double loss(std::size_t pair, relation r) const noexcept {
        return drops_[pair][index_of(r)];
    }

    /// The bound at frame `depth` (the parent frame depth - 1 must be evaluated already);
    /// `infeasible` when some triangle has no consistent triple left. Relations that cannot
    /// reach `threshold` are removed through `narrow(pair, narrowed)`, which must set the
    /// pair's domain in `domains` to `narrowed` (the search trails it); these are not yet
    /// reflected in the bound returned.
    template <class Narrow>
    double evaluate(std::size_t depth, const relation_set* domains, double threshold,
                    Narrow&& narrow) {
        losses_depth_ = no_losses;
        const std::size_t count = triangles_.size();
        if (depth == 0) {
            diffuse(weights_.data(), domains, root_rounds);
            return evaluate_all(0, domains, threshold, narrow);
        }
        // The parent's weights first: when they already prune, diffusing is not needed.
        const double inherited = evaluate_changed(depth, domains);
        if (inherited == infeasible || inherited < threshold || depth > deepest_table_) {
            return inherited;
        }
        std::copy_n(&weights_[(depth - 1) * count], count, &weights_[depth * count]);
        diffuse(&weights_[depth * count], domains, frame_rounds);
        return evaluate_all(depth, domains, threshold, narrow);
    }

private:
    using weight_row = std::array<double, Algebra::relation_count>;
    using weight_table = std::array<weight_row, 3>;
    /// The pairs (i, j), (j, k), (i, k) of i < j < k: r_ik must be in compose(r_ij, r_jk).
    using triangle_pairs = std::array<std::uint32_t, 3>;
    struct membership {
        std::uint32_t triangle;
        std::uint8_t side;
    };

    // Triangle values of 2^22 doubles (32 MiB) at most.
    static constexpr std::size_t max_stored_values = std::size_t{1} << 22;
    // Diffusion rounds: many at the root, where the weights start from an even split; a
    // few at every other frame, which starts from its parent's weights. At the root, 100
    // rounds beat 30 on every one of 12 bimanual problems of 12-16 actions (1.28 s in all
    // beside 1.95 s, best_ten/16/bimanual/5 % 584 nodes beside 1,752); 150 is no better, and
    // diffusing to convergence (a largest shift below 1e-4) is worse, 1.71 s: the weights
    // that bound the root best are not the best start for its children. Measured on
    // best_ten/16/bimanual/5 %: 1 round 6,726 nodes, 2 rounds 3,760, 3 rounds 3,167 (0.72 s
    // beside 0.77 s), 4 rounds 2,956 at the same time as 3; 3 costs 2 ms more on the
    // small problems of 10-12 actions and saves a third on 10-12 actions with 20 %.
    static constexpr int root_rounds = 100;
    static constexpr int frame_rounds = 3;
    // Weight tables of 2^21 doubles (16 MiB) at most: frames deeper than that many tables
    // keep the deepest table's weights (by then most pairs are decided).
    static constexpr std::size_t max_stored_weights = std::size_t{1} << 21;

    [[nodiscard]] static std::size_t index_of(relation r) noexcept {
        return static_cast<std::size_t>(r);
    }

    [[nodiscard]] const weight_table* weights_at(std::size_t depth) const noexcept {
        return &weights_[std::min(depth, deepest_table_) * triangles_.size()];
    }

    /// Every triangle from scratch, with each relation's loss: how far below the triangle's
    /// best its best triple through that relation is. A relation whose losses over its
    /// triangles exceed the slack cannot be in a completion that reaches the threshold.
    template <class Narrow>
    double evaluate_all(std::size_t depth, const relation_set* domains, double threshold,
                        Narrow& narrow) {
        const std::size_t count = triangles_.size();
        const weight_table* weights = weights_at(depth);
        double* values = &values_[depth * count];
        for (weight_row& row : drops_) {
            row.fill(0.0);
        }
        double total = 0.0;
        weight_table marginals;
        for (std::size_t at = 0; at < count; ++at) {
            values[at] = max_marginals(triangles_[at], weights[at], domains, marginals);
            if (values[at] == infeasible) {
                return infeasible;
            }
            total += values[at];
            for (std::size_t side = 0; side < 3; ++side) {
                weight_row& drop = drops_[triangles_[at][side]];
                for (const relation r : domains[triangles_[at][side]]) {
                    drop[index_of(r)] += values[at] - marginals[side][index_of(r)];
                }
            }
        }
        std::copy_n(domains, pairs_, &seen_[depth * pairs_]);
        totals_[depth] = total;
        losses_depth_ = depth;
        if (threshold == infeasible || total < threshold) {
            return total;
        }
        const double slack = total - threshold;
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            relation_set kept = domains[pair];
            for (const relation r : domains[pair]) {
                if (drops_[pair][index_of(r)] > slack) {
                    kept.erase(r);
                }
            }
            if (kept != domains[pair]) {
                narrow(pair, kept);
            }
            if (kept.empty()) {
                return infeasible;
            }
        }
        return total;
    }

    /// The triangles of every pair whose domain differs from the parent frame's, the rest
    /// taken from the parent, with the parent's weights.
    double evaluate_changed(std::size_t depth, const relation_set* domains) {
        const std::size_t count = triangles_.size();
        const weight_table* weights = weights_at(depth - 1);
        double* values = &values_[depth * count];
        std::copy_n(&values_[(depth - 1) * count], count, values);
        const relation_set* before = &seen_[(depth - 1) * pairs_];
        double total = totals_[depth - 1];
        if (++stamp_ == 0) {
            std::fill(touched_.begin(), touched_.end(), 0);
            stamp_ = 1;
        }
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            if (domains[pair] == before[pair]) {
                continue;
            }
            for (const membership& m : of_pair_[pair]) {
                if (touched_[m.triangle] == stamp_) {
                    continue;
                }
                touched_[m.triangle] = stamp_;
                const double updated = value(triangles_[m.triangle], weights[m.triangle], domains);
                if (updated == infeasible) {
                    return infeasible;
                }
                total += updated - values[m.triangle];
                values[m.triangle] = updated;
            }
        }
        std::copy_n(domains, pairs_, &seen_[depth * pairs_]);
        totals_[depth] = total;
        return total;
    }

    /// The best total weight of a consistent triple within `domains`; a choice is skipped
    /// as soon as even the best weights on the remaining sides cannot beat the best so far.
    [[nodiscard]] static double value(const triangle_pairs& t, const weight_table& weights,
                                      const relation_set* domains) noexcept {
        const relation_set second = domains[t[1]];
        const relation_set third = domains[t[2]];
        const double top_second = best_weight(weights[1], second);
        const double top_third = best_weight(weights[2], third);
        double best = infeasible;
        for (const relation a : domains[t[0]]) {
            const double with_a = weights[0][index_of(a)];
            if (with_a + top_second + top_third <= best) {
                continue;
            }
            for (const relation b : second) {
                const double with_b = with_a + weights[1][index_of(b)];
                if (with_b + top_third <= best) {
                    continue;
                }
                const relation_set allowed = Algebra::compose(a, b) & third;
                if (!allowed.empty()) {
                    best = std::max(best, with_b + best_weight(weights[2], allowed));
                }
            }
        }
        return best;
    }

    [[nodiscard]] static double best_weight(const weight_row& weights, relation_set set) noexcept {
        double best = infeasible;
        for (const relation r : set) {
            best = std::max(best, weights[index_of(r)]);
        }
        return best;
    }

    /// The triangle's value, and for each side and relation the best total weight of a
    /// consistent triple with that relation on that side (infeasible when there is none).
    static double max_marginals(const triangle_pairs& t, const weight_table& weights,
                                const relation_set* domains, weight_table& marginals) noexcept {
        for (weight_row& row : marginals) {
            row.fill(infeasible);
        }
        double best = infeasible;
        for (const relation a : domains[t[0]]) {
            for (const relation b : domains[t[1]]) {
                const double with_b = weights[0][index_of(a)] + weights[1][index_of(b)];
                for (const relation c : Algebra::compose(a, b) & domains[t[2]]) {
                    const double total = with_b + weights[2][index_of(c)];
                    double& on_a = marginals[0][index_of(a)];
                    double& on_b = marginals[1][index_of(b)];
                    double& on_c = marginals[2][index_of(c)];
                    on_a = std::max(on_a, total);
                    on_b = std::max(on_b, total);
                    on_c = std::max(on_c, total);
                    best = std::max(best, total);
                }
            }
        }
        return best;
    }

    /// One side of max_marginals, all diffusion needs of a triangle when it balances one of
    /// its pairs: a third of the work where the side's relation is fixed per outer loop,
    /// and the same sums in the same order, so the same values to the last bit (addition is
    /// monotone, so the best c of w_ab + w_c is w_ab plus the best w_c).
    static void side_marginal(const triangle_pairs& t, const weight_table& weights,
                              const relation_set* domains, std::size_t side,
                              weight_row& marginal) noexcept {
        marginal.fill(infeasible);
        const relation_set first = domains[t[0]];
        const relation_set second = domains[t[1]];
        const relation_set third = domains[t[2]];
        if (side == 2) {
            for (const relation a : first) {
                for (const relation b : second) {
                    const double with_b = weights[0][index_of(a)] + weights[1][index_of(b)];
                    for (const relation c : Algebra::compose(a, b) & third) {
                        double& on_c = marginal[index_of(c)];
                        on_c = std::max(on_c, with_b + weights[2][index_of(c)]);
                    }
                }
            }
            return;
        }
        // Sides 0 and 1: the best completion through each a (or b), kept in a register.
        const relation_set outer = side == 0 ? first : second;
        const relation_set inner = side == 0 ? second : first;
        for (const relation fixed : outer) {
            double best = infeasible;
            for (const relation other : inner) {
                const relation a = side == 0 ? fixed : other;
                const relation b = side == 0 ? other : fixed;
                const relation_set allowed = Algebra::compose(a, b) & third;
                if (!allowed.empty()) {
                    const double with_b = weights[0][index_of(a)] + weights[1][index_of(b)];
                    best = std::max(best, with_b + best_weight(weights[2], allowed));
                }
            }
            marginal[index_of(fixed)] = best;
        }
    }

    /// Max-sum diffusion: pair by pair, shift each relation's weight among the pair's
    /// triangles so that their best completions through it become equal. A relation that
    /// some triangle cannot complete keeps its weights (no completion uses it anyway).
    /// Afterwards each pair's weights are re-summed to its contributions, so that rounding
    /// in the shifts cannot accumulate and make the bound inadmissible.
    void diffuse(weight_table* weights, const relation_set* domains, int rounds) {
        for (int round = 0; round < rounds; ++round) {
            for (std::size_t pair = 0; pair < pairs_; ++pair) {
                // Balancing a pair with one relation left moves a constant between its
                // triangles (every triple of each has that relation on its side): the bound
                // and every loss stay as they are, up to rounding, so it is skipped.
                if (domains[pair].size() <= 1) {
                    continue;
                }
                const std::vector<membership>& through = of_pair_[pair];
                marginals_.resize(through.size());
                for (std::size_t at = 0; at < through.size(); ++at) {
                    const std::uint32_t t = through[at].triangle;
                    side_marginal(triangles_[t], weights[t], domains, through[at].side,
                                  marginals_[at]);
                }
                for (const relation r : domains[pair]) {
                    double sum = 0.0;
                    bool completes = true;
                    for (std::size_t at = 0; at < through.size(); ++at) {
                        const double m = marginals_[at][index_of(r)];
                        completes = completes && m != infeasible;
                        sum += m;
                    }
                    if (!completes) {
                        continue;
                    }
                    const double mean = sum / static_cast<double>(through.size());
                    for (std::size_t at = 0; at < through.size(); ++at) {
                        weights[through[at].triangle][through[at].side][index_of(r)] +=
                            mean - marginals_[at][index_of(r)];
                    }
                }
            }
        }
        for (std::size_t pair = 0; pair < pairs_; ++pair) {
            const std::vector<membership>& through = of_pair_[pair];
            for (const relation r : Algebra::basic_relations()) {
                double sum = 0.0;
                for (const membership& m : through) {
                    sum += weights[m.triangle][m.side][index_of(r)];
                }
                const membership& last = through.back();
                weights[last.triangle][last.side][index_of(r)] +=
                    contributions_[pair][index_of(r)] - sum;
            }
        }
    }

    bool active_ = false;
    std::size_t pairs_ = 0;
    std::size_t deepest_table_ = 0;
    std::vector<triangle_pairs> triangles_;
    std::vector<std::vector<membership>> of_pair_;
    /// One table per triangle for each depth up to deepest_table_; deeper frames share the last.
    std::vector<weight_table> weights_;
    std::vector<weight_row> contributions_;
    std::vector<double> values_;
    std::vector<double> totals_;
    std::vector<relation_set> seen_;
    std::vector<std::uint32_t> touched_;
    std::uint32_t stamp_ = 0;
    std::vector<weight_row> drops_;
    static constexpr std::size_t no_losses = std::numeric_limits<std::size_t>::max();
    std::size_t losses_depth_ = no_losses;
    /// Diffusion's scratch: per triangle of the pair being balanced, its side's marginals.
    std::vector<weight_row> marginals_;
};

} // namespace tempo::detail
