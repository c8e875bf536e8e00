// Runtime tests of the timing densities: Gaussian and mixture densities against closed forms
// computed independently (determinant and inverse, explicit sums), sampling, EM recovery of
// known mixtures, the monotone likelihood of EM on many random datasets, BIC model selection,
// degenerate data, determinism under a seed, and every input_error path.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "tempo/stats/em.hpp"
#include "tempo/stats/gaussian.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/stats/stats_concepts.hpp"

#include "support/errors.hpp"
#include "support/text.hpp"

// doctest names a type through a specialisation in namespace doctest, written at global scope,
// so the dimension tags come before the rest of the file.
namespace tempo_tests::stats {
namespace {

/// Dimension tags for TEST_CASE_TEMPLATE.
struct one_dimension {
    static constexpr int value = 1;
};
struct three_dimensions {
    static constexpr int value = 3;
};

} // namespace
} // namespace tempo_tests::stats

TYPE_TO_STRING_AS("1-D", tempo_tests::stats::one_dimension);
TYPE_TO_STRING_AS("3-D", tempo_tests::stats::three_dimensions);

namespace tempo_tests::stats {

TEST_SUITE_BEGIN("stats");

namespace {

using tempo::testing::contains;
using tempo::testing::input_error_message;

template <int D>
using vector_t = Eigen::Matrix<double, D, 1>;
template <int D>
using matrix_t = Eigen::Matrix<double, D, D>;
template <int D>
using samples_t = Eigen::Matrix<double, D, Eigen::Dynamic>;

static_assert(tempo::timing_model<tempo::gaussian<3>, 3>);
static_assert(tempo::timing_model<tempo::gaussian<1>, 1>);
static_assert(tempo::timing_model<tempo::gaussian_mixture<3>, 3>);
static_assert(tempo::timing_model<tempo::gaussian_mixture<1>, 1>);
static_assert(tempo::timing_model<tempo::gaussian<2, float>, 2, float>);
static_assert(!tempo::timing_model<tempo::gaussian<3>, 1>);
static_assert(!tempo::timing_model<tempo::gaussian_mixture<1>, 3>);
static_assert(!tempo::timing_model<int, 1>);

/// The textbook normal log-density through the determinant and the inverse (Eigen's
/// cofactor formulas for these sizes), independent of the Cholesky path under test.
template <int D>
double closed_form_log_density(const vector_t<D>& x, const vector_t<D>& mean,
                               const matrix_t<D>& covariance) {
    const vector_t<D> difference = x - mean;
    const double quadratic = difference.dot(covariance.inverse() * difference);
    return -0.5 *
           (D * std::log(2 * std::numbers::pi) + std::log(covariance.determinant()) + quadratic);
}

template <int D>
matrix_t<D> random_covariance(std::mt19937_64& random, double low, double high) {
    // A random rotation as a product of plane rotations, one per pair of axes.
    std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
    std::uniform_real_distribution<double> spread(low, high);
    matrix_t<D> rotation = matrix_t<D>::Identity();
    for (int i = 0; i < D; ++i) {
        for (int j = i + 1; j < D; ++j) {
            const double turn = angle(random);
            matrix_t<D> plane = matrix_t<D>::Identity();
            plane(i, i) = std::cos(turn);
            plane(j, j) = std::cos(turn);
            plane(i, j) = -std::sin(turn);
            plane(j, i) = std::sin(turn);
            rotation = (rotation * plane).eval();
        }
    }
    vector_t<D> eigenvalues;
    for (int i = 0; i < D; ++i) {
        eigenvalues(i) = spread(random);
    }
    const matrix_t<D> covariance = rotation * eigenvalues.asDiagonal() * rotation.transpose();
    return (covariance + covariance.transpose()) / 2;
}

/// K well-separated components: means 12 apart along the first axis (and spread over the
/// others), covariances with eigenvalues in [0.3, 1.5].
template <int D>
tempo::gaussian_mixture<D> separated_model(std::size_t components, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::vector<double> weights;
    std::vector<tempo::gaussian<D>> gaussians;
    const std::vector<double> shares = components == 1   ? std::vector<double>{1.0}
                                       : components == 2 ? std::vector<double>{0.4, 0.6}
                                                         : std::vector<double>{0.2, 0.3, 0.5};
    for (std::size_t k = 0; k < components; ++k) {
        vector_t<D> mean;
        for (int i = 0; i < D; ++i) {
            mean(i) = i == 0 ? 12.0 * double(k) : 3.0 * double(k) - double(i);
        }
        weights.push_back(shares[k]);
        gaussians.emplace_back(mean, random_covariance<D>(random, 0.3, 1.5));
    }
    return tempo::gaussian_mixture<D>(weights, gaussians);
}

template <int D>
samples_t<D> draw(const tempo::gaussian_mixture<D>& model, std::size_t count, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    return model.sample(random, count);
}

/// Checks the invariants every fitted mixture must keep, whatever the data.
template <int D>
void check_valid_fit(const tempo::em_result<D>& fit, const samples_t<D>& samples) {
    REQUIRE(fit.mixture.size() >= 1);
    CHECK(std::isfinite(fit.log_likelihood));
    CHECK(fit.iterations == fit.log_likelihood_history.size());
    REQUIRE_FALSE(fit.log_likelihood_history.empty());
    CHECK(fit.log_likelihood_history.back() == fit.log_likelihood);
    double weight_sum = 0;
    for (std::size_t k = 0; k < fit.mixture.size(); ++k) {
        const tempo::gaussian<D>& component = fit.mixture.component(k);
        CHECK(fit.mixture.weight(k) > 0);
        weight_sum += fit.mixture.weight(k);
        CHECK(component.mean().allFinite());
        CHECK(component.covariance().allFinite());
        CHECK(component.cholesky().info() == Eigen::Success);
        CHECK(std::isfinite(component.log_normalizer()));
    }
    CHECK(weight_sum == doctest::Approx(1.0).epsilon(1e-12));
    const double recomputed = fit.mixture.log_likelihood(samples);
    CHECK(recomputed == doctest::Approx(fit.log_likelihood).epsilon(1e-9));
}

/// Every covariance of a fit is at least the regularisation times the identity, as each
/// M-step makes it.
template <int D>
void check_floor(const tempo::em_result<D>& fit, double regularization) {
    for (std::size_t k = 0; k < fit.mixture.size(); ++k) {
        matrix_t<D> excess = fit.mixture.component(k).covariance();
        excess.diagonal().array() -= regularization * (1 - 1e-9);
        CHECK(Eigen::LLT<matrix_t<D>>(excess).info() == Eigen::Success);
    }
}

void check_monotone(const std::vector<double>& history) {
    for (std::size_t at = 1; at < history.size(); ++at) {
        const double slack = 1e-9 * std::max(1.0, std::abs(history[at - 1]));
        CHECK(history[at] >= history[at - 1] - slack);
    }
}

/// The fitted component nearest to each true component's mean; each must be used once.
template <int D>
std::vector<std::size_t> match_components(const tempo::gaussian_mixture<D>& truth,
                                          const tempo::gaussian_mixture<D>& fitted) {
    std::vector<std::size_t> match;
    std::set<std::size_t> used;
    for (std::size_t k = 0; k < truth.size(); ++k) {
        std::size_t nearest = 0;
        for (std::size_t j = 1; j < fitted.size(); ++j) {
            if ((fitted.component(j).mean() - truth.component(k).mean()).norm() <
                (fitted.component(nearest).mean() - truth.component(k).mean()).norm()) {
                nearest = j;
            }
        }
        match.push_back(nearest);
        used.insert(nearest);
    }
    CHECK(used.size() == truth.size());
    return match;
}

} // namespace

TEST_CASE("gaussian log_density matches the closed form in 1-D") {
    const tempo::gaussian<1> normal(vector_t<1>(1.5), matrix_t<1>(0.25));
    for (const double x : {-3.0, 0.0, 1.5, 2.0, 40.0}) {
        const double expected =
            -0.5 * std::log(2 * std::numbers::pi * 0.25) - (x - 1.5) * (x - 1.5) / (2 * 0.25);
        CHECK(normal.log_density(vector_t<1>(x)) == doctest::Approx(expected).epsilon(1e-13));
        CHECK(normal.squared_mahalanobis(vector_t<1>(x)) ==
              doctest::Approx((x - 1.5) * (x - 1.5) / 0.25).epsilon(1e-13));
    }
    CHECK(normal.log_determinant() == doctest::Approx(std::log(0.25)).epsilon(1e-14));
    CHECK(normal.precision()(0, 0) == doctest::Approx(4.0).epsilon(1e-14));
}

TEST_CASE("gaussian log_density matches the closed form in 3-D") {
    // A diagonal case by hand: variances 1, 4, 9 at x − μ = (1, 2, 3): d² = 3, det = 36.
    matrix_t<3> diagonal = matrix_t<3>::Zero();
    diagonal.diagonal() << 1, 4, 9;
    const tempo::gaussian<3> axis_aligned(vector_t<3>(1, 1, 1), diagonal);
    const double by_hand = -0.5 * (3 * std::log(2 * std::numbers::pi) + std::log(36.0) + 3.0);
    CHECK(axis_aligned.log_density(vector_t<3>(2, 3, 4)) ==
          doctest::Approx(by_hand).epsilon(1e-13));

    std::mt19937_64 random(3);
    std::normal_distribution<double> coordinate(0.0, 2.0);
    for (int trial = 0; trial < 20; ++trial) {
        const matrix_t<3> covariance = random_covariance<3>(random, 0.05, 3.0);
        const vector_t<3> mean(coordinate(random), coordinate(random), coordinate(random));
        const tempo::gaussian<3> normal(mean, covariance);
        CHECK((normal.precision() - covariance.inverse()).norm() <=
              1e-10 * covariance.inverse().norm());
        CHECK(normal.log_determinant() ==
              doctest::Approx(std::log(covariance.determinant())).epsilon(1e-11));
        for (int point = 0; point < 5; ++point) {
            const vector_t<3> x(coordinate(random), coordinate(random), coordinate(random));
            CHECK(normal.log_density(x) ==
                  doctest::Approx(closed_form_log_density<3>(x, mean, covariance)).epsilon(1e-10));
        }
    }
}

TEST_CASE_TEMPLATE("gaussian samples converge to its mean and covariance", Dimension, one_dimension,
                   three_dimensions) {
    constexpr int D = Dimension::value;
    std::mt19937_64 random(11);
    const matrix_t<D> covariance = random_covariance<D>(random, 0.5, 2.0);
    vector_t<D> mean;
    for (int i = 0; i < D; ++i) {
        mean(i) = 1.0 - 2.0 * i;
    }
    const tempo::gaussian<D> normal(mean, covariance);
    constexpr int count = 20000;
    samples_t<D> drawn(D, count);
    for (int at = 0; at < count; ++at) {
        drawn.col(at) = normal.sample(random);
    }
    const vector_t<D> sample_mean = drawn.rowwise().mean();
    const samples_t<D> centered = drawn.colwise() - sample_mean;
    const matrix_t<D> sample_covariance = centered * centered.transpose() / double(count - 1);
    // Standard errors are about √(2/20000) = 0.01 of the scale: 5 of them.
    for (int i = 0; i < D; ++i) {
        CHECK(std::abs(sample_mean(i) - mean(i)) <= 0.05 * std::sqrt(covariance(i, i)));
    }
    CHECK((sample_covariance - covariance).norm() <= 0.05 * covariance.norm());
}

TEST_CASE("gaussian rejects non-finite, asymmetric and indefinite parameters with the values") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const std::string bad_mean = input_error_message(
        [&] { (void)tempo::gaussian<3>(vector_t<3>(0, nan, 1), matrix_t<3>::Identity()); });
    CHECK(contains(bad_mean, "mean coordinate 1 is nan"));
    matrix_t<3> infinite = matrix_t<3>::Identity();
    infinite(0, 2) = inf;
    const std::string bad_entry =
        input_error_message([&] { (void)tempo::gaussian<3>(vector_t<3>::Zero(), infinite); });
    CHECK(contains(bad_entry, "entry (0, 2) is inf"));
    matrix_t<2> asymmetric;
    asymmetric << 1, 0.5, 0.7, 1;
    const std::string bad_symmetry =
        input_error_message([&] { (void)tempo::gaussian<2>(Eigen::Vector2d::Zero(), asymmetric); });
    CHECK(contains(bad_symmetry, "not symmetric"));
    CHECK(contains(bad_symmetry, "entry (0, 1) is 0.5 but entry (1, 0) is 0.7"));
    matrix_t<2> indefinite;
    indefinite << 1, 2, 2, 1;
    const std::string bad_definite =
        input_error_message([&] { (void)tempo::gaussian<2>(Eigen::Vector2d::Zero(), indefinite); });
    CHECK(contains(bad_definite, "[[1, 2], [2, 1]] is not positive definite"));
    CHECK(contains(bad_definite, "Cholesky pivot 1 is -3"));
    CHECK(contains(
        input_error_message([] { (void)tempo::gaussian<1>(vector_t<1>(0), matrix_t<1>(0)); }),
        "not positive definite (Cholesky pivot 0 is 0)"));
    // A subnormal variance factorises, but its inverse overflows to inf.
    const std::string subnormal =
        input_error_message([] { (void)tempo::gaussian<1>(vector_t<1>(0), matrix_t<1>(1e-310)); });
    CHECK(contains(subnormal, "is too close to singular: its inverse overflows"));
    matrix_t<3> tiny = matrix_t<3>::Identity();
    tiny(2, 2) = 1e-310;
    CHECK(
        contains(input_error_message([&] { (void)tempo::gaussian<3>(vector_t<3>::Zero(), tiny); }),
                 "too close to singular"));
    // Rounding-level asymmetry is accepted and removed.
    matrix_t<2> nearly = matrix_t<2>::Identity();
    nearly(0, 1) = 0.3;
    nearly(1, 0) = 0.3 + 1e-15;
    const tempo::gaussian<2> accepted(Eigen::Vector2d::Zero(), nearly);
    CHECK(accepted.covariance()(0, 1) == accepted.covariance()(1, 0));
}

TEST_CASE("gaussian_mixture log_density equals the log of the weighted sum of densities") {
    const tempo::gaussian_mixture<3> mixture = separated_model<3>(3, 5);
    std::mt19937_64 random(6);
    std::normal_distribution<double> coordinate(8.0, 12.0);
    for (int point = 0; point < 50; ++point) {
        const vector_t<3> x(coordinate(random), coordinate(random), coordinate(random));
        // Long double keeps the explicit sum representable where double densities underflow.
        long double sum = 0;
        for (std::size_t k = 0; k < mixture.size(); ++k) {
            const tempo::gaussian<3>& component = mixture.component(k);
            sum += static_cast<long double>(mixture.weight(k)) *
                   std::exp(static_cast<long double>(
                       closed_form_log_density<3>(x, component.mean(), component.covariance())));
        }
        const double expected = double(std::log(sum));
        CHECK(mixture.log_density(x) ==
              doctest::Approx(expected).epsilon(1e-11).scale(std::abs(expected) + 1));
    }
    // Far from every component each density underflows in double; log-sum-exp does not.
    const vector_t<3> far(500, -400, 300);
    CHECK(std::isfinite(mixture.log_density(far)));
    CHECK(mixture.log_density(far) < -1000);
}

TEST_CASE("gaussian_mixture responsibilities sum to one and follow the weighted densities") {
    const tempo::gaussian_mixture<1> mixture(
        {0.25, 0.75}, {tempo::gaussian<1>(vector_t<1>(0.0), matrix_t<1>(1.0)),
                       tempo::gaussian<1>(vector_t<1>(2.0), matrix_t<1>(0.5))});
    for (const double x : {-5.0, 0.0, 1.0, 2.0, 3.0, 60.0}) {
        const Eigen::VectorXd responsibilities = mixture.responsibilities(vector_t<1>(x));
        REQUIRE(responsibilities.size() == 2);
        CHECK(responsibilities.sum() == doctest::Approx(1.0).epsilon(1e-14));
        const double first = 0.25 * std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi);
        const double second =
            0.75 * std::exp(-(x - 2) * (x - 2)) / std::sqrt(2 * std::numbers::pi * 0.5);
        if (first + second > 1e-300) {
            CHECK(responsibilities(0) == doctest::Approx(first / (first + second)).epsilon(1e-12));
        }
        Eigen::VectorXd written(2);
        const double log_density = mixture.log_density(vector_t<1>(x), written);
        CHECK(log_density == mixture.log_density(vector_t<1>(x)));
        CHECK((written - responsibilities).norm() <= 1e-15);
    }
    // At 60 the narrower second component's share is e^-1560 or so: the posterior is all the
    // first's, although both densities underflow.
    CHECK(mixture.responsibilities(vector_t<1>(60.0))(0) == 1.0);
}

TEST_CASE("conditioned_on re-weights a mixture to the mean responsibilities of its samples") {
    const tempo::gaussian_mixture<1> mixture(
        {0.5, 0.5}, {tempo::gaussian<1>(vector_t<1>(0.0), matrix_t<1>(0.25)),
                     tempo::gaussian<1>(vector_t<1>(3.0), matrix_t<1>(0.25))});
    CHECK(tempo::conditioned_on<1>(mixture, Eigen::Matrix<double, 1, Eigen::Dynamic>(1, 0))
              .weights() == mixture.weights());

    Eigen::Matrix<double, 1, Eigen::Dynamic> samples(1, 3);
    samples << 0.1, 1.4, 2.9;
    const tempo::gaussian_mixture<1> conditioned = tempo::conditioned_on<1>(mixture, samples);
    REQUIRE(conditioned.size() == 2);
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(2);
    for (Eigen::Index column = 0; column < samples.cols(); ++column) {
        expected += mixture.responsibilities(vector_t<1>(samples(0, column)));
    }
    expected /= 3.0;
    CHECK(conditioned.weights()[0] == doctest::Approx(expected(0)).epsilon(1e-14));
    CHECK(conditioned.weights()[1] == doctest::Approx(expected(1)).epsilon(1e-14));
    for (std::size_t k = 0; k < 2; ++k) {
        CHECK(conditioned.component(k).mean() == mixture.component(k).mean());
        CHECK(conditioned.component(k).covariance() == mixture.component(k).covariance());
    }

    // Samples all from the first component leave the second a trace weight, never zero.
    Eigen::Matrix<double, 1, Eigen::Dynamic> near_first(1, 2);
    near_first << -0.1, 0.05;
    const tempo::gaussian_mixture<1> first = tempo::conditioned_on<1>(mixture, near_first);
    CHECK(first.weights()[0] > 0.999999);
    CHECK(first.weights()[1] > 0.0);
    CHECK(first.weights()[0] + first.weights()[1] == doctest::Approx(1.0).epsilon(1e-15));
}

TEST_CASE("gaussian_mixture rejects bad weights and indices with the values") {
    const tempo::gaussian<1> unit(vector_t<1>(0), matrix_t<1>(1));
    using mixture = tempo::gaussian_mixture<1>;
    CHECK(contains(input_error_message([&] { (void)mixture({}, {}); }), "no components"));
    CHECK(contains(input_error_message([&] { (void)mixture({0.5, 0.5}, {unit, unit, unit}); }),
                   "2 weights but 3 components"));
    CHECK(contains(input_error_message([&] { (void)mixture({1.25, -0.25}, {unit, unit}); }),
                   "weight 1 is -0.25"));
    CHECK(contains(input_error_message([&] {
                       (void)mixture({std::numeric_limits<double>::quiet_NaN(), 1}, {unit, unit});
                   }),
                   "weight 0 is nan"));
    const std::string sum = input_error_message([&] { (void)mixture({0.5, 0.4}, {unit, unit}); });
    CHECK(contains(sum, "[0.5, 0.4] sum to 0.9"));
    CHECK(contains(sum, "not 1"));
    const mixture valid({0.0, 1.0}, {unit, unit});
    CHECK(valid.log_weight(0) == -std::numeric_limits<double>::infinity());
    CHECK(valid.log_density(vector_t<1>(0)) == doctest::Approx(unit.log_density(vector_t<1>(0))));
    CHECK(contains(input_error_message([&] { (void)valid.weight(2); }),
                   "index 2 is out of range (2"));
    CHECK(contains(input_error_message([&] { (void)valid.component(5); }),
                   "index 5 is out of range"));
    const samples_t<1> none(1, 0);
    CHECK(contains(input_error_message([&] { (void)valid.bic(none); }), "no samples"));
    CHECK(contains(input_error_message([&] { (void)valid.aic(none); }), "no samples"));
}

TEST_CASE("parameter_count, BIC and AIC follow their formulas") {
    // D = 3, K = 2: 1 weight + 2·3 mean coordinates + 2·6 covariance entries = 19.
    const tempo::gaussian_mixture<3> three = separated_model<3>(2, 1);
    CHECK(three.parameter_count() == 19);
    // D = 1, K = 3: 2 + 3 + 3 = 8.
    const tempo::gaussian_mixture<1> one = separated_model<1>(3, 1);
    CHECK(one.parameter_count() == 8);
    CHECK(separated_model<3>(1, 1).parameter_count() == 9);

    const samples_t<3> samples = draw(three, 40, 2);
    double log_likelihood = 0;
    for (Eigen::Index at = 0; at < samples.cols(); ++at) {
        double sum = 0;
        for (std::size_t k = 0; k < three.size(); ++k) {
            sum += three.weight(k) *
                   std::exp(closed_form_log_density<3>(samples.col(at), three.component(k).mean(),
                                                       three.component(k).covariance()));
        }
        log_likelihood += std::log(sum);
    }
    CHECK(three.log_likelihood(samples) == doctest::Approx(log_likelihood).epsilon(1e-11));
    CHECK(three.bic(samples) ==
          doctest::Approx(19 * std::log(40.0) - 2 * log_likelihood).epsilon(1e-11));
    CHECK(three.aic(samples) == doctest::Approx(2 * 19 - 2 * log_likelihood).epsilon(1e-11));
}

TEST_CASE("gaussian_mixture samples follow the weights and the mixture mean") {
    const tempo::gaussian_mixture<3> mixture = separated_model<3>(3, 8);
    const samples_t<3> drawn = draw(mixture, 30000, 9);
    vector_t<3> expected_mean = vector_t<3>::Zero();
    for (std::size_t k = 0; k < mixture.size(); ++k) {
        expected_mean += mixture.weight(k) * mixture.component(k).mean();
    }
    const vector_t<3> sample_mean = drawn.rowwise().mean();
    // The mixture's spread along the first axis is about 10, so 0.2 is about 3.5 standard
    // errors.
    CHECK((sample_mean - expected_mean).norm() <= 0.2);
    // Components are 12 apart on the first axis: the nearest mean tells the component.
    std::vector<double> shares(3, 0.0);
    for (Eigen::Index at = 0; at < drawn.cols(); ++at) {
        const double position = drawn(0, at) / 12.0;
        shares[std::size_t(std::clamp(std::lround(position), 0L, 2L))] += 1.0 / 30000;
    }
    for (std::size_t k = 0; k < 3; ++k) {
        CHECK(shares[k] == doctest::Approx(mixture.weight(k)).epsilon(0.05));
    }
}

TEST_CASE_TEMPLATE("EM recovers the parameters of well-separated mixtures", Dimension,
                   one_dimension, three_dimensions) {
    constexpr int D = Dimension::value;
    for (const std::size_t components : {std::size_t(2), std::size_t(3)}) {
        CAPTURE(components);
        const tempo::gaussian_mixture<D> truth = separated_model<D>(components, 20 + D);
        const samples_t<D> samples = draw(truth, 3000, 21);
        tempo::em_options options;
        options.components = components;
        const tempo::em_result<D> fit = tempo::fit_gaussian_mixture(samples, options);
        check_valid_fit(fit, samples);
        CHECK(fit.converged);
        REQUIRE(fit.mixture.size() == components);
        CHECK(fit.dropped_components == 0);
        const std::vector<std::size_t> match = match_components(truth, fit.mixture);
        for (std::size_t k = 0; k < components; ++k) {
            CAPTURE(k);
            const tempo::gaussian<D>& expected = truth.component(k);
            const tempo::gaussian<D>& found = fit.mixture.component(match[k]);
            // Standard errors with ≥ 600 samples per component: weight 0.02, mean 0.05 of a
            // standard deviation, covariance 6 %; the bounds are about 3 of them.
            CHECK(fit.mixture.weight(match[k]) == doctest::Approx(truth.weight(k)).epsilon(0.15));
            CHECK(std::abs(fit.mixture.weight(match[k]) - truth.weight(k)) <= 0.04);
            const vector_t<D> scale = expected.covariance().diagonal().cwiseSqrt();
            CHECK(((found.mean() - expected.mean()).cwiseQuotient(scale)).cwiseAbs().maxCoeff() <=
                  0.2);
            CHECK((found.covariance() - expected.covariance()).norm() <=
                  0.2 * expected.covariance().norm());
        }
        // The fit explains its own sample at least as well as the truth does.
        CHECK(fit.log_likelihood >= truth.log_likelihood(samples) - 1e-6);
    }
}

TEST_CASE_TEMPLATE("EM log-likelihood never decreases over iterations on random datasets",
                   Dimension, one_dimension, three_dimensions) {
    constexpr int D = Dimension::value;
    std::mt19937_64 random(31 + D);
    std::uniform_int_distribution<std::size_t> sample_count(1, 90);
    std::uniform_int_distribution<std::size_t> true_components(1, 3);
    std::uniform_real_distribution<double> offset(-3.0, 3.0);
    for (std::uint64_t dataset = 0; dataset < 250; ++dataset) {
        CAPTURE(dataset);
        // Random, often overlapping components: the case where EM crawls and the
        // extrapolation does the most work.
        std::vector<double> weights;
        std::vector<tempo::gaussian<D>> gaussians;
        const std::size_t truth_size = true_components(random);
        for (std::size_t k = 0; k < truth_size; ++k) {
            vector_t<D> mean;
            for (int i = 0; i < D; ++i) {
                mean(i) = offset(random);
            }
            weights.push_back(1.0 / double(truth_size));
            gaussians.emplace_back(mean, random_covariance<D>(random, 0.05, 2.0));
        }
        const tempo::gaussian_mixture<D> truth(weights, gaussians);
        const samples_t<D> samples = draw(truth, sample_count(random), dataset);
        tempo::em_options options;
        options.components = 1 + dataset % 4;
        options.restarts = 1 + dataset % 3;
        options.seed = dataset;
        options.screening_tolerance = dataset % 2 == 0 ? 1e-3 : 0.0;
        const tempo::em_result<D> fit = tempo::fit_gaussian_mixture(samples, options);
        check_valid_fit(fit, samples);
        check_monotone(fit.log_likelihood_history);
        check_floor(fit, options.regularization);
        CHECK(fit.mixture.size() + fit.dropped_components == options.components);
    }
}

TEST_CASE_TEMPLATE("BIC selects the true number of components on clear cases", Dimension,
                   one_dimension, three_dimensions) {
    constexpr int D = Dimension::value;
    for (const std::size_t components : {std::size_t(1), std::size_t(2), std::size_t(3)}) {
        CAPTURE(components);
        const tempo::gaussian_mixture<D> truth = separated_model<D>(components, 40 + D);
        const samples_t<D> samples = draw(truth, 400, 41);
        const tempo::model_selection_result<D> selected =
            tempo::select_gaussian_mixture(samples, tempo::model_selection_options{});
        CHECK(selected.components == components);
        CHECK(selected.best.mixture.size() == components);
        REQUIRE(selected.bic.size() == 4);
        for (std::size_t k = 0; k < 4; ++k) {
            CHECK(std::isfinite(selected.bic[k]));
            CHECK(selected.bic[k] >= selected.bic[components - 1]);
        }
        check_valid_fit(selected.best, samples);
    }
}

TEST_CASE("model selection fits each K exactly as fit_gaussian_mixture does") {
    const samples_t<3> samples = draw(separated_model<3>(2, 50), 80, 51);
    tempo::model_selection_options options;
    options.max_components = 3;
    options.em.seed = 9;
    const tempo::model_selection_result<3> selected =
        tempo::select_gaussian_mixture(samples, options);
    for (std::size_t k = 1; k <= 3; ++k) {
        tempo::em_options single = options.em;
        single.components = k;
        const tempo::em_result<3> fit = tempo::fit_gaussian_mixture(samples, single);
        CHECK(selected.bic[k - 1] ==
              double(fit.mixture.parameter_count()) * std::log(80.0) - 2 * fit.log_likelihood);
    }
    CHECK(selected.best.mixture.bic(samples) ==
          doctest::Approx(selected.bic[selected.components - 1]).epsilon(1e-10));
}

TEST_CASE("EM fits a single sample") {
    samples_t<3> one(3, 1);
    one << 0.5, 1.5, -2.0;
    tempo::em_options options;
    options.components = 3;
    const tempo::em_result<3> fit = tempo::fit_gaussian_mixture(one, options);
    check_valid_fit(fit, one);
    REQUIRE(fit.mixture.size() == 1);
    CHECK(fit.dropped_components == 2);
    CHECK(fit.mixture.component(0).mean() == one.col(0));
    CHECK(fit.mixture.component(0).covariance() == 1e-6 * matrix_t<3>::Identity());
    // log N(x; x, 1e-6 I) = −(3/2) log(2π · 1e-6).
    CHECK(fit.log_likelihood ==
          doctest::Approx(-1.5 * std::log(2 * std::numbers::pi * 1e-6)).epsilon(1e-12));

    const tempo::model_selection_result<3> selected =
        tempo::select_gaussian_mixture(one, tempo::model_selection_options{});
    CHECK(selected.components == 1);
    CHECK(std::isfinite(selected.bic[0]));
    for (std::size_t k = 1; k < 4; ++k) {
        CHECK(selected.bic[k] == std::numeric_limits<double>::infinity());
    }
}

TEST_CASE("EM with fewer samples than components keeps one component per distinct sample") {
    samples_t<1> two(1, 2);
    two << 1.0, 3.0;
    tempo::em_options options;
    options.components = 4;
    const tempo::em_result<1> fit = tempo::fit_gaussian_mixture(two, options);
    check_valid_fit(fit, two);
    REQUIRE(fit.mixture.size() == 2);
    CHECK(fit.dropped_components == 2);
    CHECK(fit.mixture.weight(0) == doctest::Approx(0.5));
    const std::set<double> means{fit.mixture.component(0).mean()(0),
                                 fit.mixture.component(1).mean()(0)};
    CHECK(means == std::set<double>{1.0, 3.0});

    const tempo::model_selection_result<1> selected =
        tempo::select_gaussian_mixture(two, tempo::model_selection_options{});
    CHECK(selected.components <= 2);
    CHECK(std::isfinite(selected.bic[0]));
    CHECK(std::isfinite(selected.bic[1]));
    CHECK(selected.bic[2] == std::numeric_limits<double>::infinity());
    CHECK(selected.bic[3] == std::numeric_limits<double>::infinity());
}

TEST_CASE("EM on identical samples stays finite, with and without regularisation") {
    const samples_t<3> same = vector_t<3>(2.0, -1.0, 0.25).replicate(1, 12);
    for (const double regularization : {1e-6, 0.0}) {
        CAPTURE(regularization);
        for (std::size_t components = 1; components <= 3; ++components) {
            tempo::em_options options;
            options.components = components;
            options.regularization = regularization;
            const tempo::em_result<3> fit = tempo::fit_gaussian_mixture(same, options);
            check_valid_fit(fit, same);
            CHECK(fit.mixture.size() == 1);
            CHECK(fit.mixture.component(0).mean() == same.col(0));
        }
        tempo::model_selection_options selection;
        selection.em.regularization = regularization;
        const tempo::model_selection_result<3> selected =
            tempo::select_gaussian_mixture(same, selection);
        CHECK(selected.components == 1);
        CHECK(selected.bic[1] == std::numeric_limits<double>::infinity());
    }
}

TEST_CASE("EM on collinear samples in 3-D stays finite, with and without regularisation") {
    std::mt19937_64 random(61);
    std::normal_distribution<double> along(0.0, 1.0);
    samples_t<3> line(3, 40);
    const vector_t<3> origin(1.0, 2.0, 3.0);
    const vector_t<3> direction = vector_t<3>(1.0, -2.0, 0.5).normalized();
    for (Eigen::Index at = 0; at < line.cols(); ++at) {
        const double t = at < 20 ? along(random) : 6.0 + along(random);
        line.col(at) = origin + t * direction;
    }
    for (const double regularization : {1e-6, 0.0}) {
        CAPTURE(regularization);
        for (std::size_t components = 1; components <= 4; ++components) {
            tempo::em_options options;
            options.components = components;
            options.regularization = regularization;
            const tempo::em_result<3> fit = tempo::fit_gaussian_mixture(line, options);
            check_valid_fit(fit, line);
            check_monotone(fit.log_likelihood_history);
            check_floor(fit, regularization);
        }
        tempo::model_selection_options selection;
        selection.em.regularization = regularization;
        const tempo::model_selection_result<3> selected =
            tempo::select_gaussian_mixture(line, selection);
        check_valid_fit(selected.best, line);
        CHECK(selected.components >= 1);
    }
}

TEST_CASE("EM is deterministic under a seed") {
    const samples_t<3> samples = draw(separated_model<3>(1, 70), 60, 71);
    tempo::em_options options;
    options.components = 3;
    options.seed = 12345;
    const tempo::em_result<3> first = tempo::fit_gaussian_mixture(samples, options);
    const tempo::em_result<3> second = tempo::fit_gaussian_mixture(samples, options);
    REQUIRE(first.mixture.size() == second.mixture.size());
    CHECK(first.log_likelihood_history == second.log_likelihood_history);
    for (std::size_t k = 0; k < first.mixture.size(); ++k) {
        CHECK(first.mixture.weight(k) == second.mixture.weight(k));
        CHECK(first.mixture.component(k).mean() == second.mixture.component(k).mean());
        CHECK(first.mixture.component(k).covariance() == second.mixture.component(k).covariance());
    }
    // Overfitting one cluster with 4 components has many local optima: single restarts from
    // different seeds reach more than one of them.
    std::set<double> optima;
    options.components = 4;
    options.restarts = 1;
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
        options.seed = seed;
        optima.insert(tempo::fit_gaussian_mixture(samples, options).log_likelihood);
    }
    CHECK(optima.size() > 1);
}

TEST_CASE("EM stops at the iteration limit and reports it") {
    const samples_t<3> samples = draw(separated_model<3>(1, 80), 60, 81);
    tempo::em_options options;
    options.components = 4;
    options.max_iterations = 3;
    const tempo::em_result<3> fit = tempo::fit_gaussian_mixture(samples, options);
    check_valid_fit(fit, samples);
    CHECK(fit.iterations == 3);
    CHECK_FALSE(fit.converged);
    options.max_iterations = 1;
    CHECK(tempo::fit_gaussian_mixture(samples, options).iterations == 1);
    // One component converges at once: its first M-step is already the maximum.
    options.components = 1;
    options.max_iterations = 300;
    const tempo::em_result<3> single = tempo::fit_gaussian_mixture(samples, options);
    CHECK(single.converged);
    CHECK(single.iterations == 2);
}

TEST_CASE("EM works in single precision") {
    const samples_t<1> doubles = draw(separated_model<1>(2, 90), 500, 91);
    const Eigen::Matrix<float, 1, Eigen::Dynamic> floats = doubles.cast<float>();
    tempo::em_options options;
    options.components = 2;
    const tempo::em_result<1, float> fit = tempo::fit_gaussian_mixture(floats, options);
    REQUIRE(fit.mixture.size() == 2);
    CHECK(std::isfinite(fit.log_likelihood));
    CHECK(fit.log_likelihood == doctest::Approx(fit.mixture.log_likelihood(floats)).epsilon(1e-4));
    const tempo::em_result<1> reference = tempo::fit_gaussian_mixture(doubles, options);
    CHECK(fit.log_likelihood == doctest::Approx(reference.log_likelihood).epsilon(1e-4));
}

TEST_CASE("EM and model selection reject invalid input with the values") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const tempo::em_options defaults;
    const samples_t<3> none(3, 0);
    CHECK(contains(input_error_message([&] { (void)tempo::fit_gaussian_mixture(none, defaults); }),
                   "fit_gaussian_mixture: no samples"));
    CHECK(contains(input_error_message([&] {
                       (void)tempo::select_gaussian_mixture(none, tempo::model_selection_options{});
                   }),
                   "select_gaussian_mixture: no samples"));
    samples_t<3> samples = draw(separated_model<3>(1, 100), 10, 101);
    samples(2, 4) = nan;
    CHECK(
        contains(input_error_message([&] { (void)tempo::fit_gaussian_mixture(samples, defaults); }),
                 "sample 4, coordinate 2 is nan"));
    samples(2, 4) = 0;
    samples(0, 7) = -inf;
    CHECK(contains(input_error_message([&] {
                       (void)tempo::select_gaussian_mixture(samples,
                                                            tempo::model_selection_options{});
                   }),
                   "sample 7, coordinate 0 is -inf"));
    samples(0, 7) = 1e300;
    CHECK(
        contains(input_error_message([&] { (void)tempo::fit_gaussian_mixture(samples, defaults); }),
                 "sample 7, coordinate 0 is 1e+300 (too large"));
    samples(0, 7) = 0;

    const auto rejected = [&](auto change, const std::string& expected) {
        tempo::em_options options;
        change(options);
        const std::string message =
            input_error_message([&] { (void)tempo::fit_gaussian_mixture(samples, options); });
        CAPTURE(message);
        CHECK(contains(message, expected));
    };
    rejected([](tempo::em_options& o) { o.components = 0; }, "em_options.components is 0");
    rejected([](tempo::em_options& o) { o.restarts = 0; }, "em_options.restarts is 0");
    rejected([](tempo::em_options& o) { o.max_iterations = 0; }, "max_iterations is 0");
    rejected([](tempo::em_options& o) { o.regularization = -1e-3; },
             "regularization is -0.001; it must be finite and non-negative");
    rejected([&](tempo::em_options& o) { o.regularization = nan; }, "regularization is nan");
    rejected([&](tempo::em_options& o) { o.regularization = inf; }, "regularization is inf");
    rejected([](tempo::em_options& o) { o.tolerance = -1; }, "tolerance is -1");
    rejected([&](tempo::em_options& o) { o.tolerance = nan; }, "tolerance is nan");
    rejected([&](tempo::em_options& o) { o.screening_tolerance = inf; },
             "screening_tolerance is inf");

    tempo::model_selection_options selection;
    selection.max_components = 0;
    CHECK(contains(
        input_error_message([&] { (void)tempo::select_gaussian_mixture(samples, selection); }),
        "max_components is 0"));
    selection.max_components = 2;
    selection.em.regularization = -1;
    CHECK(contains(
        input_error_message([&] { (void)tempo::select_gaussian_mixture(samples, selection); }),
        "select_gaussian_mixture: em_options.regularization is -1"));
}

TEST_SUITE_END();

} // namespace tempo_tests::stats
