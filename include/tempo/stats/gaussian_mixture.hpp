// A finite mixture of Gaussians in a fixed dimension D, the timing model of an action pair:
// density, posterior responsibilities, likelihood, information criteria and sampling. It
// validates once at construction; evaluation works in log space (no underflow for points far
// from every component), never allocates for a single point and never throws.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/stats/gaussian.hpp"

namespace tempo {

template <int D, std::floating_point Scalar = double>
    requires(D >= 1)
class gaussian_mixture {
public:
    static constexpr int dimension = D;
    using scalar = Scalar;
    using component_type = gaussian<D, Scalar>;
    using vector = typename component_type::vector;
    using matrix = typename component_type::matrix;
    /// One sample per column.
    using samples = Eigen::Matrix<Scalar, D, Eigen::Dynamic>;
    using component_values = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

    /// Raises input_error when there are no components, when the numbers of weights and
    /// components differ, when a weight is negative or not finite, or when the weights do not
    /// sum to 1 within 1e-9. A zero weight is allowed: that component never contributes.
    gaussian_mixture(std::vector<Scalar> weights, std::vector<component_type> components)
        : weights_(std::move(weights)), components_(std::move(components)) {
        check_weights();
        log_weights_.reserve(weights_.size());
        for (const Scalar weight : weights_) {
            log_weights_.push_back(std::log(weight));
        }
    }

    [[nodiscard]] std::size_t size() const noexcept { return components_.size(); }

    /// Raises input_error for an index out of range.
    [[nodiscard]] Scalar weight(std::size_t index) const {
        check_index(index, "weight");
        return weights_[index];
    }

    /// log weight(index), cached; −inf for a zero weight.
    [[nodiscard]] Scalar log_weight(std::size_t index) const {
        check_index(index, "log_weight");
        return log_weights_[index];
    }

    /// Raises input_error for an index out of range.
    [[nodiscard]] const component_type& component(std::size_t index) const {
        check_index(index, "component");
        return components_[index];
    }

    [[nodiscard]] const std::vector<Scalar>& weights() const noexcept { return weights_; }
    [[nodiscard]] const std::vector<component_type>& components() const noexcept {
        return components_;
    }

    /// log Σₖ wₖ N(x; μₖ, Σₖ), summed in one pass with a running maximum so that it neither
    /// underflows nor needs a buffer of the K terms.
    [[nodiscard]] Scalar log_density(const Eigen::Ref<const vector>& x) const {
        Scalar largest = -std::numeric_limits<Scalar>::infinity();
        Scalar scaled_sum = 0;
        for (std::size_t k = 0; k < components_.size(); ++k) {
            const Scalar term = log_weights_[k] + components_[k].log_density(x);
            if (!(term > -std::numeric_limits<Scalar>::infinity())) {
                continue;
            }
            if (term > largest) {
                scaled_sum = scaled_sum * std::exp(largest - term) + Scalar(1);
                largest = term;
            } else {
                scaled_sum += std::exp(term - largest);
            }
        }
        return scaled_sum > 0 ? largest + std::log(scaled_sum) : largest;
    }

    /// The log density at x, and each component's posterior probability at x written into
    /// `responsibilities`, which must hold size() entries: no allocation, for loops that
    /// need both (a fixed-point ascent on the density). When every term underflows (x
    /// absurdly far from all components) the responsibilities are the weights.
    [[nodiscard]] Scalar log_density(const Eigen::Ref<const vector>& x,
                                     Eigen::Ref<component_values> responsibilities) const {
        Scalar largest = -std::numeric_limits<Scalar>::infinity();
        for (std::size_t k = 0; k < components_.size(); ++k) {
            const Scalar term = log_weights_[k] + components_[k].log_density(x);
            responsibilities(Eigen::Index(k)) = term;
            largest = std::max(largest, term);
        }
        if (!(largest > -std::numeric_limits<Scalar>::infinity())) {
            for (std::size_t k = 0; k < components_.size(); ++k) {
                responsibilities(Eigen::Index(k)) = weights_[k];
            }
            return largest;
        }
        responsibilities = (responsibilities.array() - largest).exp();
        const Scalar scaled_sum = responsibilities.sum();
        responsibilities /= scaled_sum;
        return largest + std::log(scaled_sum);
    }

    /// The posterior probability of each component at x; they sum to 1.
    [[nodiscard]] component_values responsibilities(const Eigen::Ref<const vector>& x) const {
        component_values values(Eigen::Index(components_.size()));
        static_cast<void>(log_density(x, values));
        return values;
    }

    /// Σ over the columns of log_density.
    [[nodiscard]] Scalar log_likelihood(const samples& points) const {
        Scalar total = 0;
        for (Eigen::Index at = 0; at < points.cols(); ++at) {
            total += log_density(points.col(at));
        }
        return total;
    }

    /// Free parameters: K − 1 weights, K D mean coordinates, K D(D + 1)/2 covariance entries.
    [[nodiscard]] std::size_t parameter_count() const noexcept {
        const std::size_t k = components_.size();
        const std::size_t d = D;
        return (k - 1) + k * d + k * d * (d + 1) / 2;
    }

    /// Bayesian information criterion p ln N − 2 log L (lower is better). Raises input_error
    /// for no samples.
    [[nodiscard]] Scalar bic(const samples& points) const {
        check_not_empty(points, "bic");
        return Scalar(parameter_count()) * std::log(Scalar(points.cols())) -
               Scalar(2) * log_likelihood(points);
    }

    /// Akaike information criterion 2p − 2 log L (lower is better). Raises input_error for no
    /// samples.
    [[nodiscard]] Scalar aic(const samples& points) const {
        check_not_empty(points, "aic");
        return Scalar(2) * Scalar(parameter_count()) - Scalar(2) * log_likelihood(points);
    }

    /// `count` independent draws, one per column: a component by weight, then a point of it.
    template <class Generator>
    [[nodiscard]] samples sample(Generator& generator, std::size_t count) const {
        std::discrete_distribution<std::size_t> pick(weights_.begin(), weights_.end());
        samples drawn(D, Eigen::Index(count));
        for (Eigen::Index at = 0; at < drawn.cols(); ++at) {
            drawn.col(at) = components_[pick(generator)].sample(generator);
        }
        return drawn;
    }

private:
    void check_weights() const {
        if (components_.empty()) {
            throw input_error("gaussian_mixture: no components");
        }
        if (weights_.size() != components_.size()) {
            throw input_error("gaussian_mixture: " + std::to_string(weights_.size()) +
                              " weights but " + std::to_string(components_.size()) + " components");
        }
        Scalar sum = 0;
        for (std::size_t k = 0; k < weights_.size(); ++k) {
            if (!std::isfinite(weights_[k]) || weights_[k] < 0) {
                throw input_error("gaussian_mixture: weight " + std::to_string(k) + " is " +
                                  format_number(static_cast<double>(weights_[k])) +
                                  "; weights must be finite and non-negative");
            }
            sum += weights_[k];
        }
        // Weights a caller computed in Scalar carry rounding of order K epsilon.
        const Scalar tolerance = std::max(Scalar(1e-9), Scalar(8 * weights_.size()) *
                                                            std::numeric_limits<Scalar>::epsilon());
        if (!(std::abs(sum - Scalar(1)) <= tolerance)) {
            std::string listed;
            for (std::size_t k = 0; k < weights_.size(); ++k) {
                listed += (k == 0 ? "" : ", ") + format_number(static_cast<double>(weights_[k]));
            }
            throw input_error("gaussian_mixture: weights [" + listed + "] sum to " +
                              format_number(static_cast<double>(sum)) + ", not 1 (tolerance " +
                              format_number(static_cast<double>(tolerance)) + ")");
        }
    }

    void check_index(std::size_t index, const char* what) const {
        if (index >= components_.size()) {
            throw input_error("gaussian_mixture::" + std::string(what) + ": index " +
                              std::to_string(index) + " is out of range (" +
                              std::to_string(components_.size()) + " components)");
        }
    }

    static void check_not_empty(const samples& points, const char* what) {
        if (points.cols() == 0) {
            throw input_error("gaussian_mixture::" + std::string(what) +
                              ": no samples (an information criterion needs at least one)");
        }
    }

    std::vector<Scalar> weights_;
    std::vector<component_type> components_;
    std::vector<Scalar> log_weights_;
};

/// `mixture` with its weights replaced by the mean responsibilities of `samples` (one per
/// column): the mixture of the components those samples came from. Unchanged without
/// samples.
template <int D>
[[nodiscard]] gaussian_mixture<D> conditioned_on(
    const gaussian_mixture<D>& mixture, const Eigen::Matrix<double, D, Eigen::Dynamic>& samples) {
    if (samples.cols() == 0) {
        return mixture;
    }
    Eigen::VectorXd responsibilities(Eigen::Index(mixture.size()));
    Eigen::VectorXd total = Eigen::VectorXd::Zero(Eigen::Index(mixture.size()));
    for (Eigen::Index column = 0; column < samples.cols(); ++column) {
        const Eigen::Matrix<double, D, 1> sample = samples.col(column);
        (void)mixture.log_density(sample, responsibilities);
        total += responsibilities;
    }
    std::vector<double> weights;
    std::vector<typename gaussian_mixture<D>::component_type> components;
    for (std::size_t k = 0; k < mixture.size(); ++k) {
        // Components no agreeing sample comes from drop out; keep a trace so that weights stay
        // positive, as a mixture requires.
        weights.push_back(
            std::max(total(Eigen::Index(k)) / static_cast<double>(samples.cols()), 1e-12));
        components.push_back(mixture.component(k));
    }
    const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
    for (double& weight : weights) {
        weight /= sum;
    }
    return gaussian_mixture<D>(std::move(weights), std::move(components));
}

} // namespace tempo
