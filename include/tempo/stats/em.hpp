// Fitting Gaussian mixtures to samples by expectation-maximisation (full covariances, a
// regularised diagonal, k-means++ initialisation, seeded restarts, squared extrapolation to
// speed EM up where it crawls) and choosing the number of components by BIC. Fitting is
// deterministic under a seed and works on degenerate data (one sample, fewer samples than
// components, identical or collinear samples) without NaN and without throwing; only invalid
// input (no samples, non-finite samples, bad options) throws. Memory is one D x N copy of the
// samples, one K x N responsibility table, a few rows of N and one partition of N labels per
// restart, allocated once per call and reused by every restart, iteration and K; an EM
// iteration never allocates.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tempo/core/cholesky.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/random.hpp"
#include "tempo/stats/gaussian.hpp"
#include "tempo/stats/gaussian_mixture.hpp"

namespace tempo {

struct em_options {
    /// K, the number of components to fit.
    std::size_t components = 1;
    /// Independent k-means++ initialisations (seeded from `seed` and the restart index); the
    /// fit with the highest log-likelihood is kept. A restart whose k-means partition repeats
    /// an earlier one's would repeat its EM run exactly, so it is not run again.
    std::size_t restarts = 4;
    std::uint64_t seed = 0;
    /// EM stops when a plain EM step raises the mean log-likelihood per sample by less than
    /// this.
    double tolerance = 1e-8;
    /// With several distinct initialisations, each is first run only until its gain falls
    /// below this (the "short runs" strategy of Biernacki, Celeux and Govaert 2003), and only
    /// the most likely is run on to `tolerance`: restarts that would end up at the same or a
    /// worse optimum stop early. A value at or below `tolerance` runs every restart fully.
    double screening_tolerance = 1e-3;
    std::size_t max_iterations = 300;
    /// Added to every covariance diagonal in every M-step, in squared units of the samples
    /// (1e-6 s² is a standard deviation floor of 1 ms): it keeps the covariances of one
    /// sample, identical samples or collinear samples positive definite.
    double regularization = 1e-6;
};

template <int D, std::floating_point Scalar = double>
    requires(D >= 1)
struct em_result {
    gaussian_mixture<D, Scalar> mixture;
    /// Σ over the samples of log mixture.log_density, as computed by the last E-step.
    Scalar log_likelihood;
    /// log_likelihood_history.size(), at most em_options::max_iterations.
    std::size_t iterations;
    /// False when the iteration limit stopped EM before the tolerance did.
    bool converged;
    /// The total log-likelihood of each point the returned restart went through (entry 0:
    /// its k-means initialisation; then plain EM steps and kept extrapolations); the last is
    /// log_likelihood. It never decreases: the regularisation makes the M-step a maximiser
    /// only up to terms of its order, and a step that would lose likelihood ends the run at
    /// the better point instead (converged = true).
    std::vector<Scalar> log_likelihood_history;
    /// Requested components the data could not support: a k-means++ initialisation finds at
    /// most as many clusters as there are distinct samples, and a component whose total
    /// responsibility falls below N machine epsilons is dropped (its weight is shared out by
    /// renormalising). mixture.size() = components − dropped_components.
    std::size_t dropped_components;
};

struct model_selection_options {
    /// K is chosen from 1..max_components.
    std::size_t max_components = 4;
    /// Options of every fit; em.components is ignored (each K is fitted in turn).
    em_options em;
};

template <int D, std::floating_point Scalar = double>
    requires(D >= 1)
struct model_selection_result {
    /// The fit with the lowest BIC.
    em_result<D, Scalar> best;
    /// Its number of components.
    std::size_t components;
    /// bic[k − 1] for K = k; +inf when K exceeds the number of distinct samples (not fitted)
    /// or when the K-component fit had to drop a component (it is then a fit of a smaller K).
    std::vector<Scalar> bic;
};

namespace detail {

/// The workspace and the algorithm of one fitting call: the samples as D contiguous rows (so
/// that every per-component pass over the samples is a contiguous, vectorisable loop), the
/// K x N table of log-responsibilities turned responsibilities in place, and four small sets
/// of component parameters that the accelerated EM cycle moves between.
template <int D, class Scalar>
class em_engine {
public:
    using samples = Eigen::Matrix<Scalar, D, Eigen::Dynamic>;
    using vector = Eigen::Matrix<Scalar, D, 1>;
    using matrix = Eigen::Matrix<Scalar, D, D>;

    em_engine(const samples& points, std::size_t max_components)
        : points_(points), responsibilities_(Eigen::Index(max_components), points.cols()),
          block_max_(std::min(points.cols(), block_size)),
          block_sum_(std::min(points.cols(), block_size)), nearest_(points.cols()),
          distance_(points.cols()), labels_(points.cols()), assignment_(points.cols()),
          scale_(data_scale(points)) {
        for (parameters& slot : slots_) {
            slot.reserve(max_components);
        }
        best_.reserve(max_components);
        centers_.reserve(max_components);
        center_sums_.reserve(max_components);
        center_counts_.reserve(max_components);
    }

    /// The number of distinct samples, counted up to `limit` (exact comparison).
    [[nodiscard]] std::size_t distinct_samples(std::size_t limit) const {
        std::vector<Eigen::Index> representatives;
        for (Eigen::Index at = 0; at < points_.cols() && representatives.size() < limit; ++at) {
            const bool repeated = std::any_of(
                representatives.begin(), representatives.end(),
                [&](Eigen::Index other) { return points_.col(at) == points_.col(other); });
            if (!repeated) {
                representatives.push_back(at);
            }
        }
        return representatives.size();
    }

    /// All restarts' k-means partitions first (repeats dropped), then EM from each: to
    /// convergence when there is one, else screened to em_options::screening_tolerance with
    /// only the most likely continued to em_options::tolerance.
    [[nodiscard]] em_result<D, Scalar> fit(const em_options& options, std::size_t components) {
        std::vector<std::pair<Eigen::Array<int, 1, Eigen::Dynamic>, std::size_t>> partitions;
        for (std::size_t restart = 0; restart < options.restarts; ++restart) {
            random_engine generator(derived_seed(options.seed, 0, restart));
            const std::size_t clusters = k_means(generator, components);
            if (std::none_of(partitions.begin(), partitions.end(),
                             [&](const auto& seen) { return (seen.first == labels_).all(); })) {
                partitions.emplace_back(labels_, clusters);
            }
        }
        const Scalar tolerance = Scalar(options.tolerance) * Scalar(points_.cols());
        const Scalar screening = Scalar(std::max(options.tolerance, options.screening_tolerance)) *
                                 Scalar(points_.cols());
        const bool screened = partitions.size() > 1 && screening > tolerance;
        std::optional<restart_outcome> best;
        for (const auto& [partition, clusters] : partitions) {
            restart_outcome outcome =
                start(partition, clusters, options, screened ? screening : tolerance);
            // A fit that kept more of the requested components wins; then the likelihood.
            if (!best || outcome.fitted->size() > best_.size() ||
                (outcome.fitted->size() == best_.size() &&
                 outcome.log_likelihood > best->log_likelihood)) {
                best_ = *outcome.fitted;
                best = std::move(outcome);
            }
        }
        if (screened) {
            if (best->history.size() < options.max_iterations) {
                resume(*best, best_, options, tolerance);
                best_ = *best->fitted;
            } else {
                // The limit ended the screening run; its convergence was only the screening's.
                best->converged = false;
            }
        }
        std::vector<Scalar> weights;
        std::vector<gaussian<D, Scalar>> gaussians;
        weights.reserve(best_.size());
        gaussians.reserve(best_.size());
        for (const component& fitted : best_) {
            weights.push_back(fitted.weight);
            gaussians.emplace_back(fitted.mean, fitted.covariance);
        }
        const std::size_t iterations = best->history.size();
        return em_result<D, Scalar>{
            gaussian_mixture<D, Scalar>(std::move(weights), std::move(gaussians)),
            best->log_likelihood,
            iterations,
            best->converged,
            std::move(best->history),
            components - best_.size()};
    }

private:
    struct component {
        Scalar weight;
        vector mean;
        matrix covariance;
        /// L⁻¹ for covariance = L Lᵀ: the squared Mahalanobis distance is ‖L⁻¹(x − μ)‖².
        matrix inverse_factor;
        /// log weight − ½ (D log 2π + log det covariance).
        Scalar log_offset;
    };
    using parameters = std::vector<component>;

    struct restart_outcome {
        const parameters* fitted;
        Scalar log_likelihood;
        bool converged;
        std::vector<Scalar> history;
    };

    /// The largest per-coordinate variance of all samples, else the largest squared
    /// coordinate, else 1: the unit of the jitter that rescues a covariance which rounding left
    /// indefinite (possible only with a regularisation that is 0 or tiny for the data).
    static Scalar data_scale(const samples& points) {
        const vector mean = points.rowwise().mean();
        const Scalar variance =
            (points.colwise() - mean).rowwise().squaredNorm().maxCoeff() / Scalar(points.cols());
        if (variance > 0) {
            return variance;
        }
        const Scalar square = points.cwiseAbs2().maxCoeff();
        return square > 0 ? square : Scalar(1);
    }

    /// k-means++ seeding then Lloyd iterations; leaves in labels_ the partition with clusters
    /// numbered by first appearance (so equal partitions compare equal, and their EM runs are
    /// identical) and returns the number of clusters, which is less than `clusters` when the
    /// samples have fewer distinct values.
    std::size_t k_means(random_engine& generator, std::size_t clusters) {
        const Eigen::Index count = points_.cols();
        centers_.clear();
        const Eigen::Index first =
            std::min(Eigen::Index(uniform_unit(generator) * double(count)), count - 1);
        centers_.push_back(points_.col(first));
        squared_distances(centers_.front(), nearest_);
        while (centers_.size() < clusters) {
            const double total = double(nearest_.sum());
            if (!(total > 0)) {
                break;
            }
            // Squared-distance-proportional draw; the last positive sample absorbs rounding.
            const double target = uniform_unit(generator) * total;
            double cumulative = 0;
            Eigen::Index chosen = -1;
            for (Eigen::Index at = 0; at < count; ++at) {
                if (nearest_(at) > 0) {
                    chosen = at;
                    cumulative += double(nearest_(at));
                    if (cumulative > target) {
                        break;
                    }
                }
            }
            centers_.push_back(points_.col(chosen));
            squared_distances(centers_.back(), distance_);
            nearest_ = nearest_.min(distance_);
        }
        const std::size_t seeded = centers_.size();
        center_sums_.assign(seeded, vector::Zero());
        center_counts_.assign(seeded, 0);
        for (std::size_t round = 0; round < lloyd_rounds; ++round) {
            // Nearest centre of every sample, ties to the lower index, one centre at a time
            // over all samples so that each pass is a vectorised array operation.
            squared_distances(centers_[0], nearest_);
            assignment_.setZero();
            for (std::size_t k = 1; k < seeded; ++k) {
                squared_distances(centers_[k], distance_);
                assignment_ = (distance_ < nearest_).select(int(k), assignment_);
                nearest_ = nearest_.min(distance_);
            }
            if (round > 0 && (assignment_ == labels_).all()) {
                break;
            }
            labels_.swap(assignment_);
            std::fill(center_sums_.begin(), center_sums_.end(), vector::Zero());
            std::fill(center_counts_.begin(), center_counts_.end(), 0);
            for (Eigen::Index at = 0; at < count; ++at) {
                center_sums_[std::size_t(labels_(at))] += points_.col(at);
                ++center_counts_[std::size_t(labels_(at))];
            }
            // An emptied cluster keeps its centre and may win samples back next round.
            for (std::size_t k = 0; k < seeded; ++k) {
                if (center_counts_[k] > 0) {
                    centers_[k] = center_sums_[k] / Scalar(center_counts_[k]);
                }
            }
        }
        // center_counts_ is free now: it maps old cluster numbers to new ones.
        constexpr std::size_t unnamed = std::numeric_limits<std::size_t>::max();
        std::fill(center_counts_.begin(), center_counts_.end(), unnamed);
        int named = 0;
        for (Eigen::Index at = 0; at < count; ++at) {
            std::size_t& renamed = center_counts_[std::size_t(labels_(at))];
            if (renamed == unnamed) {
                renamed = std::size_t(named++);
            }
            labels_(at) = int(renamed);
        }
        return std::size_t(named);
    }

    /// ‖xₙ − center‖² for every sample n, into `out`, in one loop over the sample rows that the
    /// compiler vectorises.
    void squared_distances(const vector& center,
                           Eigen::Array<Scalar, 1, Eigen::Dynamic>& out) const {
        const Scalar* rows[D];
        for (int i = 0; i < D; ++i) {
            rows[i] = points_.row(i).data();
        }
        Scalar* target = out.data();
        for (Eigen::Index at = 0; at < points_.cols(); ++at) {
            Scalar sum = 0;
            for (int i = 0; i < D; ++i) {
                const Scalar difference = rows[i][at] - center(i);
                sum += difference * difference;
            }
            target[at] = sum;
        }
    }

    /// EM from a hard partition (its M-step gives the initial parameters).
    restart_outcome start(const Eigen::Array<int, 1, Eigen::Dynamic>& partition,
                          std::size_t clusters, const em_options& options, Scalar tolerance) {
        restart_outcome outcome{&slots_[0], Scalar(0), false, {}};
        outcome.history.reserve(options.max_iterations);
        responsibilities_.topRows(Eigen::Index(clusters)).setZero();
        for (Eigen::Index at = 0; at < points_.cols(); ++at) {
            responsibilities_(Eigen::Index(partition(at)), at) = Scalar(1);
        }
        maximisation(clusters, Scalar(options.regularization), slots_[0]);
        outcome.log_likelihood = expectation(slots_[0]);
        outcome.history.push_back(outcome.log_likelihood);
        iterate(outcome, options, tolerance);
        return outcome;
    }

    /// Continues a screened run from its parameters (its last E-step is repeated to refill
    /// the table, not recorded again).
    void resume(restart_outcome& outcome, const parameters& from, const em_options& options,
                Scalar tolerance) {
        slots_[0] = from;
        outcome.fitted = &slots_[0];
        static_cast<void>(expectation(slots_[0]));
        iterate(outcome, options, tolerance);
    }

    /// EM accelerated by squared extrapolation (SQUAREM, Varadhan and Roland 2008) from the
    /// point outcome.fitted, whose responsibilities are in the table, until a plain EM step
    /// gains less than `tolerance` (total, not per sample) or the iteration limit: after two
    /// plain EM steps θ₀ → θ₁ → θ₂, the point θ₀ − 2α r + α² v (r = θ₁ − θ₀,
    /// v = θ₂ − 2θ₁ + θ₀, α ≤ −1) is tried and kept only when its log-likelihood is at least
    /// that of θ₁; a plain EM step follows every kept point. Every recorded point is therefore
    /// at least as likely as the one before it, and convergence is tested on plain EM steps
    /// only, so the tolerance means what it means for plain EM. Where EM crawls (overlapping
    /// components, more components than clusters) this needs several times fewer E-steps.
    void iterate(restart_outcome& outcome, const em_options& options, Scalar tolerance) {
        const Scalar regularization = Scalar(options.regularization);
        const auto record = [&](const parameters& evaluated, Scalar log_likelihood) {
            outcome.fitted = &evaluated;
            outcome.log_likelihood = log_likelihood;
            outcome.history.push_back(log_likelihood);
        };
        const auto exhausted = [&] { return outcome.history.size() >= options.max_iterations; };
        // Evaluates `to`, a plain EM step from `from`, and records it unless it lost
        // likelihood: with the regularisation the M-step is a maximiser only up to a term of
        // the order of the regularisation, so near convergence a step can lose a little;
        // then the run ends at `from`, the better point. False when the run ends.
        const auto evaluate_step = [&](const parameters& from, parameters& to) {
            const Scalar before = outcome.log_likelihood;
            const Scalar after = expectation(to);
            if (after < before) {
                outcome.fitted = &from;
                outcome.converged = true;
                return false;
            }
            record(to, after);
            outcome.converged = after - before < tolerance;
            return !outcome.converged && !exhausted();
        };
        outcome.converged = false;
        // The roles rotate between the four slots, starting from the one outcome.fitted is in.
        const std::size_t first = std::size_t(outcome.fitted - slots_.data());
        parameters* zero = &slots_[first];
        parameters* one = &slots_[(first + 1) % slots_.size()];
        parameters* two = &slots_[(first + 2) % slots_.size()];
        parameters* trial = &slots_[(first + 3) % slots_.size()];
        Scalar step_limit = 1;
        while (!exhausted()) {
            // θ₀ = *zero is the latest point; the table holds its responsibilities.
            maximisation(zero->size(), regularization, *one);
            if (!evaluate_step(*zero, *one)) {
                break;
            }
            if (one->size() != zero->size()) {
                std::swap(zero, one);
                continue;
            }
            const Scalar one_log_likelihood = outcome.log_likelihood;
            maximisation(one->size(), regularization, *two);
            const parameters* latest = nullptr;
            if (two->size() == one->size()) {
                // The step bound grows 4-fold while steps reach it and shrinks on a rejection.
                const Scalar step =
                    extrapolate(*zero, *one, *two, *trial, step_limit, regularization);
                bool rejected = false;
                if (step < Scalar(-1)) {
                    const Scalar trial_log_likelihood = expectation(*trial);
                    rejected = !(trial_log_likelihood >= one_log_likelihood);
                    if (!rejected) {
                        record(*trial, trial_log_likelihood);
                        latest = trial;
                    }
                }
                if (rejected) {
                    step_limit = std::max(Scalar(1), step_limit / Scalar(4));
                } else if (step <= -step_limit) {
                    step_limit *= Scalar(4);
                }
            }
            if (latest == nullptr) {
                if (!evaluate_step(*one, *two)) {
                    break;
                }
                if (two->size() != one->size()) {
                    std::swap(zero, two);
                    continue;
                }
                latest = two;
            } else if (exhausted()) {
                break;
            }
            // θ₀ is no longer needed: its slot takes the next cycle's start.
            maximisation(latest->size(), regularization, *zero);
            if (!evaluate_step(*latest, *zero)) {
                break;
            }
        }
    }

    /// The squared extrapolation of θ₀, θ₁, θ₂ into `trial` with the step α chosen from the
    /// norms of r and v (clamped to [−limit, −1]) and moved halfway to −1 until every weight
    /// stays positive. Every covariance must stay at least `regularization` · I, as every
    /// M-step's does, so that a kept trial is a point plain EM could have produced. Returns
    /// α; −1 means "no extrapolation", θ₂ itself.
    Scalar extrapolate(const parameters& zero, const parameters& one, const parameters& two,
                       parameters& trial, Scalar limit, Scalar regularization) const {
        Scalar first_difference = 0;
        Scalar second_difference = 0;
        for (std::size_t k = 0; k < zero.size(); ++k) {
            const component& a = zero[k];
            const component& b = one[k];
            const component& c = two[k];
            first_difference += square(b.weight - a.weight) + (b.mean - a.mean).squaredNorm() +
                                (b.covariance - a.covariance).squaredNorm();
            second_difference += square(c.weight - 2 * b.weight + a.weight) +
                                 (c.mean - 2 * b.mean + a.mean).squaredNorm() +
                                 (c.covariance - 2 * b.covariance + a.covariance).squaredNorm();
        }
        if (!(second_difference > 0)) {
            return Scalar(-1);
        }
        Scalar step =
            std::clamp(-std::sqrt(first_difference / second_difference), -limit, Scalar(-1));
        trial.resize(zero.size());
        for (; step < Scalar(-1.01); step = (step - Scalar(1)) / Scalar(2)) {
            const Scalar along = -2 * step;
            const Scalar bend = step * step;
            Scalar total_weight = 0;
            bool valid = true;
            for (std::size_t k = 0; k < zero.size() && valid; ++k) {
                const component& a = zero[k];
                const component& b = one[k];
                const component& c = two[k];
                component& target = trial[k];
                target.weight = a.weight + along * (b.weight - a.weight) +
                                bend * (c.weight - 2 * b.weight + a.weight);
                target.mean =
                    a.mean + along * (b.mean - a.mean) + bend * (c.mean - 2 * b.mean + a.mean);
                target.covariance = a.covariance + along * (b.covariance - a.covariance) +
                                    bend * (c.covariance - 2 * b.covariance + a.covariance);
                // A covariance extrapolated below the floor (typically a component shrinking
                // onto a few samples) keeps θ₂'s value; the rest of the step stands.
                matrix excess = target.covariance;
                excess.diagonal().array() -= regularization;
                if (!cholesky_in_place(excess, pivot_floor).succeeded()) {
                    target.covariance = c.covariance;
                }
                valid = target.weight > 0 && factor(target, false);
                total_weight += target.weight;
            }
            if (valid) {
                finish_weights(trial, total_weight);
                return step;
            }
        }
        return Scalar(-1);
    }

    static Scalar square(Scalar value) { return value * value; }

    /// E-step: responsibilities of `evaluated`'s components from their parameters, through a
    /// log-sum-exp over the components of each sample; returns the total log-likelihood. It
    /// runs block by block of samples so that its passes over the table stay in cache.
    Scalar expectation(const parameters& evaluated) {
        const Eigen::Index rows = Eigen::Index(evaluated.size());
        Scalar log_likelihood = 0;
        for (Eigen::Index start = 0; start < points_.cols(); start += block_size) {
            const Eigen::Index length = std::min(block_size, points_.cols() - start);
            for (Eigen::Index k = 0; k < rows; ++k) {
                log_joint(evaluated[std::size_t(k)], start, length, &responsibilities_(k, start));
            }
            log_likelihood += normalise(rows, start, length);
        }
        return log_likelihood;
    }

    /// Turns the log-joints of one block into responsibilities; returns the block's
    /// log-likelihood Σₙ log Σₖ exp(log-joint).
    Scalar normalise(Eigen::Index rows, Eigen::Index start, Eigen::Index length) {
        using row_map = Eigen::Map<Eigen::Array<Scalar, 1, Eigen::Dynamic>>;
        if (rows == 1) {
            row_map only(&responsibilities_(0, start), length);
            const Scalar log_likelihood = only.sum();
            only.setOnes();
            return log_likelihood;
        }
        row_map maxima(block_max_.data(), length);
        row_map sums(block_sum_.data(), length);
        maxima = row_map(&responsibilities_(0, start), length);
        for (Eigen::Index k = 1; k < rows; ++k) {
            maxima = maxima.max(row_map(&responsibilities_(k, start), length));
        }
        // Below e^(min_exponent) a term is 0 against the maximum's 1, and the clamp keeps the
        // exponential's range reduction valid.
        for (Eigen::Index k = 0; k < rows; ++k) {
            row_map values(&responsibilities_(k, start), length);
            values = (values - maxima).max(Scalar(min_exponent));
            exponentiate(values.data(), length);
        }
        sums = row_map(&responsibilities_(0, start), length);
        for (Eigen::Index k = 1; k < rows; ++k) {
            sums += row_map(&responsibilities_(k, start), length);
        }
        const Scalar log_likelihood = maxima.sum() + log_of_product(sums, rows);
        sums = sums.inverse();
        for (Eigen::Index k = 0; k < rows; ++k) {
            row_map(&responsibilities_(k, start), length) *= sums;
        }
        return log_likelihood;
    }

    /// e^x in place for x in [min_exponent, 0]. For double it is written out so that the
    /// compiler vectorises it (at -O3 about twice as fast as Eigen's SSE2 exp, and the
    /// exponentials are most of an E-step): x = k ln 2 + r with |r| ≤ ½ ln 2 (Cody–Waite
    /// split of ln 2 so that k ln 2 is exact), e^r by a degree-10 Chebyshev fit on that
    /// interval (fitted in 40-digit arithmetic; constant term exactly 1, so e^0 = 1; relative
    /// error below 2.5 ulp), 2^k by writing the exponent bits. Other scalars use Eigen's.
    static void exponentiate(Scalar* values, Eigen::Index count) {
        if constexpr (std::is_same_v<Scalar, double>) {
            constexpr double shifter = 0x1.8p52;
            constexpr double log2_e = 0x1.71547652b82fep0;
            constexpr double ln2_high = 0x1.62e42feep-1;
            constexpr double ln2_low = 0x1.a39ef35793c76p-33;
            for (Eigen::Index at = 0; at < count; ++at) {
                const double x = values[at];
                // Adding 1.5·2⁵² rounds x log₂e to the integer k, held in the low mantissa bits.
                const double shifted = x * log2_e + shifter;
                const double k = shifted - shifter;
                const double r = (x - k * ln2_high) - k * ln2_low;
                double polynomial = 0x1.28a2c0a7209fbp-22;
                polynomial = polynomial * r + 0x1.72faf024b693bp-19;
                polynomial = polynomial * r + 0x1.a019a66a75dd4p-16;
                polynomial = polynomial * r + 0x1.a01978c6baf81p-13;
                polynomial = polynomial * r + 0x1.6c16c17f43a58p-10;
                polynomial = polynomial * r + 0x1.1111112dd67c5p-7;
                polynomial = polynomial * r + 0x1.55555555520afp-5;
                polynomial = polynomial * r + 0x1.555555554b757p-3;
                polynomial = polynomial * r + 0x1.0000000000005p-1;
                polynomial = polynomial * r + 0x1.000000000001ep+0;
                polynomial = polynomial * r + 1.0;
                const std::uint64_t exponent = std::bit_cast<std::uint64_t>(shifted) -
                                               std::bit_cast<std::uint64_t>(shifter) + 1023;
                values[at] = polynomial * std::bit_cast<double>(exponent << 52);
            }
        } else {
            Eigen::Map<Eigen::Array<Scalar, Eigen::Dynamic, 1>> all(values, count);
            all = all.exp();
        }
    }

    /// Σ log sₙ for sums sₙ in [1, terms] as the logs of products of chunks small enough not
    /// to overflow: one logarithm per chunk instead of one per sample.
    static Scalar log_of_product(const Eigen::Map<Eigen::Array<Scalar, 1, Eigen::Dynamic>>& sums,
                                 Eigen::Index terms) {
        const Eigen::Index chunk = std::max<Eigen::Index>(
            1, Eigen::Index(Scalar(std::numeric_limits<Scalar>::max_exponent - 2) /
                            std::log2(Scalar(terms))));
        Scalar total = 0;
        for (Eigen::Index start = 0; start < sums.size(); start += chunk) {
            total += std::log(sums.segment(start, std::min(chunk, sums.size() - start)).prod());
        }
        return total;
    }

    /// log(weight · density) of one component at samples [start, start + count), written to
    /// `out`: one pass over the sample rows with the whitening L⁻¹(x − μ) unrolled over the
    /// fixed dimension (fixed loop bounds with the triangle as a condition, so that the
    /// compiler unrolls them and vectorises over the samples).
    void log_joint(const component& source, Eigen::Index start, Eigen::Index count,
                   Scalar* out) const {
        const Scalar* rows[D];
        Scalar mean[D];
        Scalar factor[D][D];
        for (int i = 0; i < D; ++i) {
            rows[i] = points_.row(i).data() + start;
            mean[i] = source.mean(i);
            for (int j = 0; j < D; ++j) {
                factor[i][j] = source.inverse_factor(i, j);
            }
        }
        const Scalar offset = source.log_offset;
        for (Eigen::Index at = 0; at < count; ++at) {
            Scalar centered[D];
            for (int j = 0; j < D; ++j) {
                centered[j] = rows[j][at] - mean[j];
            }
            Scalar squared = 0;
            for (int i = 0; i < D; ++i) {
                Scalar whitened = 0;
                for (int j = 0; j < D; ++j) {
                    if (j <= i) {
                        whitened += factor[i][j] * centered[j];
                    }
                }
                squared += whitened * whitened;
            }
            out[at] = offset - squared / Scalar(2);
        }
    }

    /// M-step from the responsibilities of `live` components into `out`, in two streaming
    /// passes over the samples: weights and means, then the scatter about the new means
    /// (stable for components far from the origin, unlike one pass of raw moments). A
    /// component whose total responsibility is below N epsilons is dropped: it changes no
    /// density by more than rounding, and its mean would be 0/0.
    void maximisation(std::size_t live, Scalar regularization, parameters& out) {
        out.resize(live);
        for (component& target : out) {
            target.weight = 0;
            target.mean.setZero();
            target.covariance.setZero();
        }
        for (Eigen::Index start = 0; start < points_.cols(); start += block_size) {
            const Eigen::Index length = std::min(block_size, points_.cols() - start);
            for (std::size_t k = 0; k < live; ++k) {
                component& target = out[k];
                target.weight +=
                    responsibilities_.row(Eigen::Index(k)).segment(start, length).sum();
                for (int i = 0; i < D; ++i) {
                    target.mean(i) +=
                        (responsibilities_.row(Eigen::Index(k)).segment(start, length) *
                         points_.row(i).segment(start, length).array())
                            .sum();
                }
            }
        }
        const Scalar negligible = Scalar(points_.cols()) * std::numeric_limits<Scalar>::epsilon();
        for (component& target : out) {
            if (target.weight > negligible) {
                target.mean /= target.weight;
            }
        }
        for (Eigen::Index start = 0; start < points_.cols(); start += block_size) {
            const Eigen::Index length = std::min(block_size, points_.cols() - start);
            for (std::size_t k = 0; k < live; ++k) {
                component& target = out[k];
                if (!(target.weight > negligible)) {
                    continue;
                }
                for (int i = 0; i < D; ++i) {
                    for (int j = 0; j <= i; ++j) {
                        target.covariance(i, j) +=
                            (responsibilities_.row(Eigen::Index(k)).segment(start, length) *
                             (points_.row(i).segment(start, length).array() - target.mean(i)) *
                             (points_.row(j).segment(start, length).array() - target.mean(j)))
                                .sum();
                    }
                }
            }
        }
        std::size_t kept = 0;
        Scalar kept_mass = 0;
        for (std::size_t k = 0; k < live; ++k) {
            component& target = out[k];
            if (!(target.weight > negligible)) {
                continue;
            }
            for (int i = 0; i < D; ++i) {
                for (int j = 0; j < i; ++j) {
                    target.covariance(j, i) = target.covariance(i, j);
                }
            }
            target.covariance /= target.weight;
            target.covariance.diagonal().array() += regularization;
            if (!factor(target, true)) {
                continue;
            }
            kept_mass += target.weight;
            if (kept != k) {
                out[kept] = target;
            }
            ++kept;
        }
        out.resize(kept);
        finish_weights(out, kept_mass);
    }

    /// Divides the weights by their total and adds log weight − ½ D log 2π to each offset.
    static void finish_weights(parameters& out, Scalar total) {
        const Scalar half_log_two_pi =
            Scalar(D) * std::log(Scalar(2) * std::numbers::pi_v<Scalar>) / Scalar(2);
        for (component& target : out) {
            target.weight /= total;
            target.log_offset += std::log(target.weight) - half_log_two_pi;
        }
    }

    /// Factors the covariance, sets inverse_factor and log_offset (−½ log det for now). With
    /// `jitter`, a covariance that rounding left indefinite gets its diagonal raised from √ε
    /// of its scale, 16-fold per try: after a few tries it is diagonally dominant, so this
    /// succeeds for any finite covariance. Without, false when it is not positive definite.
    bool factor(component& target, bool jitter) const {
        bool factored = cholesky(target);
        if (jitter && !factored) {
            Scalar raise = std::sqrt(std::numeric_limits<Scalar>::epsilon()) *
                           std::max(target.covariance.trace() / Scalar(D),
                                    scale_ * std::numeric_limits<Scalar>::epsilon());
            for (int attempt = 0; !factored && attempt < jitter_attempts; ++attempt) {
                target.covariance.diagonal().array() += raise;
                raise *= Scalar(16);
                factored = cholesky(target);
            }
        }
        return factored;
    }

    /// covariance = L Lᵀ, then L⁻¹ by forward substitution and −log det L, as the log of the
    /// product of the pivots unless that product leaves the normal range.
    static bool cholesky(component& target) {
        // L in the lower triangle; the upper keeps covariance entries, which nothing here reads.
        matrix factor = target.covariance;
        if (!cholesky_in_place(factor, pivot_floor).succeeded()) {
            return false;
        }
        matrix& inverse = target.inverse_factor;
        inverse.setZero();
        Scalar pivots = 1;
        for (int i = 0; i < D; ++i) {
            inverse(i, i) = Scalar(1) / factor(i, i);
            pivots *= factor(i, i);
            for (int j = 0; j < i; ++j) {
                Scalar entry = 0;
                for (int m = j; m < i; ++m) {
                    entry -= factor(i, m) * inverse(m, j);
                }
                inverse(i, j) = entry * inverse(i, i);
            }
        }
        if (pivots >= std::numeric_limits<Scalar>::min() &&
            pivots <= std::numeric_limits<Scalar>::max()) {
            target.log_offset = -std::log(pivots);
        } else {
            target.log_offset = -factor.diagonal().array().log().sum();
        }
        return std::isfinite(target.log_offset);
    }

    /// A pivot must exceed 16 D ε times its diagonal entry, more than rounding can make up: a
    /// covariance accepted here is accepted by any Cholesky implementation (gaussian's, Eigen's
    /// LLT) as well.
    static constexpr Scalar pivot_floor = Scalar(16 * D) * std::numeric_limits<Scalar>::epsilon();

    /// e^-708 is still a normal double, so 2^k in exponentiate stays representable.
    static constexpr Scalar min_exponent = -708;
    /// Samples per block of the E- and M-steps: a block of the table and of the samples stays
    /// in the first-level cache.
    static constexpr Eigen::Index block_size = 256;
    /// Lloyd's rounds creep on large samples; EM refines the partition anyway.
    static constexpr std::size_t lloyd_rounds = 20;
    /// 16^32 √ε is far beyond what makes a finite covariance diagonally dominant.
    static constexpr int jitter_attempts = 32;

    Eigen::Matrix<Scalar, D, Eigen::Dynamic, Eigen::RowMajor> points_;
    Eigen::Array<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> responsibilities_;
    Eigen::Array<Scalar, 1, Eigen::Dynamic> block_max_;
    Eigen::Array<Scalar, 1, Eigen::Dynamic> block_sum_;
    Eigen::Array<Scalar, 1, Eigen::Dynamic> nearest_;
    Eigen::Array<Scalar, 1, Eigen::Dynamic> distance_;
    Eigen::Array<int, 1, Eigen::Dynamic> labels_;
    Eigen::Array<int, 1, Eigen::Dynamic> assignment_;
    Scalar scale_;
    std::array<parameters, 4> slots_;
    parameters best_;
    std::vector<vector> centers_;
    std::vector<vector> center_sums_;
    std::vector<std::size_t> center_counts_;
};

inline void check_em_options(const em_options& options, const char* caller) {
    const std::string prefix = std::string(caller) + ": em_options.";
    if (options.components == 0) {
        throw input_error(prefix + "components is 0; at least one component is needed");
    }
    if (options.restarts == 0) {
        throw input_error(prefix + "restarts is 0; at least one restart is needed");
    }
    if (options.max_iterations == 0) {
        throw input_error(prefix + "max_iterations is 0; at least one iteration is needed");
    }
    if (!std::isfinite(options.tolerance) || options.tolerance < 0) {
        throw input_error(prefix + "tolerance is " + format_number(options.tolerance) +
                          "; it must be finite and non-negative");
    }
    if (!std::isfinite(options.screening_tolerance) || options.screening_tolerance < 0) {
        throw input_error(prefix + "screening_tolerance is " +
                          format_number(options.screening_tolerance) +
                          "; it must be finite and non-negative");
    }
    if (!std::isfinite(options.regularization) || options.regularization < 0) {
        throw input_error(prefix + "regularization is " + format_number(options.regularization) +
                          "; it must be finite and non-negative");
    }
}

/// Rejects no samples and non-finite coordinates, and coordinates so large that a sum of N of
/// their squares would overflow (the covariance could not be formed).
template <int D, class Scalar>
void check_samples(const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& samples, const char* caller) {
    if (samples.cols() == 0) {
        throw input_error(std::string(caller) + ": no samples");
    }
    const Scalar largest =
        std::sqrt(std::numeric_limits<Scalar>::max() / Scalar(4 * samples.cols()));
    for (Eigen::Index at = 0; at < samples.cols(); ++at) {
        for (int coordinate = 0; coordinate < D; ++coordinate) {
            const Scalar value = samples(coordinate, at);
            if (!std::isfinite(value) || std::abs(value) > largest) {
                throw input_error(
                    std::string(caller) + ": sample " + std::to_string(at) + ", coordinate " +
                    std::to_string(coordinate) + " is " +
                    format_number(static_cast<double>(value)) +
                    (std::isfinite(value) ? " (too large: its square would overflow)" : ""));
            }
        }
    }
}

} // namespace detail

/// Fits options.components Gaussians to the samples (one per column) by EM; see em_options
/// and em_result for what is returned and what degenerate data does. Raises input_error for no
/// samples, a non-finite coordinate (naming the sample and the coordinate) and bad options.
template <int D, std::floating_point Scalar>
    requires(D >= 1)
[[nodiscard]] em_result<D, Scalar> fit_gaussian_mixture(
    const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& samples, const em_options& options) {
    detail::check_em_options(options, "fit_gaussian_mixture");
    detail::check_samples(samples, "fit_gaussian_mixture");
    detail::em_engine<D, Scalar> engine(samples, options.components);
    return engine.fit(options, options.components);
}

/// Fits K = 1..max_components components and keeps the fit with the lowest BIC (ties go to
/// the smaller K). K beyond the number of distinct samples is not fitted (its BIC is +inf):
/// k-means++ could not place that many distinct components. Each K's fit is exactly
/// fit_gaussian_mixture with em.components = K, and bic[K − 1] = p ln N − 2 log L with that
/// fit's log_likelihood. Raises input_error like fit_gaussian_mixture, and for
/// max_components = 0.
template <int D, std::floating_point Scalar>
    requires(D >= 1)
[[nodiscard]] model_selection_result<D, Scalar> select_gaussian_mixture(
    const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& samples,
    const model_selection_options& options) {
    if (options.max_components == 0) {
        throw input_error(
            "select_gaussian_mixture: model_selection_options.max_components is 0; at least one "
            "component is needed");
    }
    em_options em = options.em;
    em.components = 1;
    detail::check_em_options(em, "select_gaussian_mixture");
    detail::check_samples(samples, "select_gaussian_mixture");
    detail::em_engine<D, Scalar> engine(samples, options.max_components);
    const std::size_t distinct = engine.distinct_samples(options.max_components);
    const Scalar log_count = std::log(Scalar(samples.cols()));
    std::vector<Scalar> bic(options.max_components, std::numeric_limits<Scalar>::infinity());
    std::optional<em_result<D, Scalar>> best;
    std::size_t best_index = 0;
    for (std::size_t k = 1; k <= distinct; ++k) {
        em.components = k;
        em_result<D, Scalar> fitted = engine.fit(em, k);
        if (fitted.mixture.size() < k) {
            continue;
        }
        bic[k - 1] = Scalar(fitted.mixture.parameter_count()) * log_count -
                     Scalar(2) * fitted.log_likelihood;
        if (!best || bic[k - 1] < bic[best_index]) {
            best = std::move(fitted);
            best_index = k - 1;
        }
    }
    return model_selection_result<D, Scalar>{std::move(*best), best_index + 1, std::move(bic)};
}

} // namespace tempo
