// The most likely point of a Gaussian mixture inside a polyhedral region (E x = e, A x ≤ b):
// how tempo turns a learned timing model and an assigned Allen relation into the most
// likely timing. Each component's constrained maximiser (a small strictly convex QP in its
// precision matrix) starts a constrained fixed-point ascent on the whole mixture. Never
// throws on numerical trouble: the result carries the QP status.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/problem.hpp"
#include "tempo/qp/qp_concepts.hpp"
#include "tempo/stats/gaussian_mixture.hpp"

namespace tempo {

/// A polyhedron given by equalities E x = e and inequalities A x ≤ b (timing `region`s are).
template <class Region>
concept linear_region = requires(const Region& region) {
    { region.equality_matrix.rows() } -> std::convertible_to<Eigen::Index>;
    { region.equality_matrix.cols() } -> std::convertible_to<Eigen::Index>;
    { region.equality_rhs.size() } -> std::convertible_to<Eigen::Index>;
    { region.inequality_matrix.rows() } -> std::convertible_to<Eigen::Index>;
    { region.inequality_rhs.size() } -> std::convertible_to<Eigen::Index>;
};

struct most_likely_options {
    /// Fixed-point steps per start at most.
    std::size_t max_iterations = 100;
    /// A start stops when a step raises the log-density by less than this.
    double tolerance = 1e-12;
};

template <int D, class Scalar = double>
struct most_likely_result {
    using vector = Eigen::Matrix<Scalar, D, 1>;

    /// optimal when a point was found; otherwise why not (infeasible region, ...).
    qp_status status = qp_status::infeasible;
    vector point = vector::Zero();
    Scalar log_density = -std::numeric_limits<Scalar>::infinity();
    /// The component whose constrained maximiser started the winning ascent.
    std::size_t component = 0;
    /// Fixed-point steps summed over all starts.
    std::size_t iterations = 0;

    [[nodiscard]] bool found() const noexcept { return status == qp_status::optimal; }
};

/// Maximises the mixture's density over the region.
///
/// The fixed-point step is a minorise-maximise step: with responsibilities r_j at the current
/// point, log p(x) ≥ Σ r_j log(w_j N_j(x) / r_j), with equality at the current point, and
/// maximising that bound over the region is the QP min Σ r_j ½ (x − μ_j)ᵀ P_j (x − μ_j).
/// Each step therefore never lowers the density; the best point over all starts is kept.
template <int D, class Scalar, linear_region Region,
          qp_solver<Scalar> Solver = dual_active_set_solver<Scalar>>
[[nodiscard]] most_likely_result<D, Scalar> most_likely_in(
    const gaussian_mixture<D, Scalar>& mixture, const Region& region,
    const most_likely_options& options = {}, Solver solver = Solver{}) {
    using vector = Eigen::Matrix<Scalar, D, 1>;
    using matrix = Eigen::Matrix<Scalar, D, D>;

    const std::size_t components = mixture.size();
    std::vector<matrix> precisions;
    std::vector<vector> scaled_means;
    precisions.reserve(components);
    scaled_means.reserve(components);
    for (std::size_t k = 0; k < components; ++k) {
        precisions.push_back(mixture.component(k).precision());
        scaled_means.push_back(precisions.back() * mixture.component(k).mean());
    }

    qp_problem<Scalar> problem;
    problem.equality_matrix = region.equality_matrix.template cast<Scalar>();
    problem.equality_rhs = region.equality_rhs.template cast<Scalar>();
    problem.inequality_matrix = region.inequality_matrix.template cast<Scalar>();
    problem.inequality_rhs = region.inequality_rhs.template cast<Scalar>();

    // min Σ r_j ½ (x − μ_j)ᵀ P_j (x − μ_j): G = Σ r_j P_j, g = −Σ r_j P_j μ_j.
    const auto solve_weighted = [&](const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& weights) {
        matrix hessian = matrix::Zero();
        vector gradient = vector::Zero();
        for (std::size_t k = 0; k < components; ++k) {
            const auto at = static_cast<Eigen::Index>(k);
            if (weights[at] > Scalar(0)) {
                hessian.noalias() += weights[at] * precisions[k];
                gradient.noalias() -= weights[at] * scaled_means[k];
            }
        }
        problem.hessian = hessian;
        problem.gradient = gradient;
        return solver.solve(problem);
    };

    most_likely_result<D, Scalar> best;
    for (std::size_t start = 0; start < components; ++start) {
        Eigen::Matrix<Scalar, Eigen::Dynamic, 1> weights =
            Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Zero(static_cast<Eigen::Index>(components));
        weights[static_cast<Eigen::Index>(start)] = Scalar(1);
        qp_result<Scalar> step = solve_weighted(weights);
        if (!step.optimal()) {
            if (!best.found()) {
                best.status = step.status;
            }
            continue;
        }
        vector point = step.x;
        Scalar density = mixture.log_density(point);
        for (std::size_t iteration = 0; iteration < options.max_iterations; ++iteration) {
            ++best.iterations;
            step = solve_weighted(mixture.responsibilities(point));
            if (!step.optimal()) {
                break;
            }
            const vector next = step.x;
            const Scalar next_density = mixture.log_density(next);
            if (!(next_density > density)) {
                break;
            }
            const Scalar gain = next_density - density;
            point = next;
            density = next_density;
            if (gain < static_cast<Scalar>(options.tolerance)) {
                break;
            }
        }
        if (!best.found() || density > best.log_density) {
            best.status = qp_status::optimal;
            best.point = point;
            best.log_density = density;
            best.component = start;
        }
    }
    return best;
}

/// The most likely value at least `minimum` under a 1-D mixture (a duration's most likely
/// length above the shortest allowed): from every component's
/// mean (clipped) the minorise-maximise ascent of most_likely_in, whose QP step in one
/// dimension is the responsibility-weighted precision mean, clipped to the bound.
[[nodiscard]] inline double most_likely_at_least(const gaussian_mixture<1>& mixture, double minimum,
                                                 const most_likely_options& options) {
    const auto density = [&](double x) {
        return mixture.log_density(Eigen::Matrix<double, 1, 1>(x));
    };
    double best = std::max(minimum, mixture.component(0).mean()(0));
    double best_density = density(best);
    for (std::size_t start = 0; start < mixture.size(); ++start) {
        double x = std::max(minimum, mixture.component(start).mean()(0));
        double current = density(x);
        for (std::size_t step = 0; step < options.max_iterations; ++step) {
            double weight = 0.0;
            double weighted_mean = 0.0;
            for (std::size_t k = 0; k < mixture.size(); ++k) {
                const auto& component = mixture.component(k);
                const double r =
                    std::exp(std::log(mixture.weights()[k]) +
                             component.log_density(Eigen::Matrix<double, 1, 1>(x)) - current);
                const double precision = 1.0 / component.covariance()(0, 0);
                weight += r * precision;
                weighted_mean += r * precision * component.mean()(0);
            }
            const double next = std::max(minimum, weighted_mean / weight);
            const double next_density = density(next);
            if (!(next_density > current)) {
                break;
            }
            const double gain = next_density - current;
            x = next;
            current = next_density;
            if (gain < options.tolerance) {
                break;
            }
        }
        if (current > best_density) {
            best = x;
            best_density = current;
        }
    }
    return best;
}

} // namespace tempo
