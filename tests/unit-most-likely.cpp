// Tests of most_likely_in: the most likely point of a 3-D Gaussian mixture inside each Allen
// relation's region of T³, checked against a brute-force grid search over the region; and of
// its 1-D case most_likely_at_least (a duration's most likely length above the shortest
// allowed), against closed forms and a grid.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tempo/allen/relation.hpp"
#include "tempo/stats/gaussian.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/stats/most_likely.hpp"
#include "tempo/timing/region.hpp"
#include "tempo/timing/timing_space.hpp"

#include "support/repetitions.hpp"

namespace tempo_tests::most_likely {

TEST_SUITE_BEGIN("most-likely");

namespace {

using tempo::timing3;
using mixture3 = tempo::gaussian_mixture<3>;
namespace allen = tempo::allen;

/// A random mixture of the kind timing models are: lengths of a few seconds, offsets of a
/// few seconds either way, covariances of a fraction of a second.
mixture3 random_timing_mixture(std::mt19937_64& random, std::size_t components) {
    std::uniform_real_distribution<double> length(0.5, 3.0);
    std::uniform_real_distribution<double> offset(-3.0, 3.0);
    std::uniform_real_distribution<double> spread(-0.3, 0.3);
    std::vector<double> weights;
    std::vector<tempo::gaussian<3>> parts;
    double total = 0.0;
    for (std::size_t k = 0; k < components; ++k) {
        const timing3 mean(length(random), length(random), offset(random));
        Eigen::Matrix3d factor = Eigen::Matrix3d::Identity() * 0.3;
        for (int row = 0; row < 3; ++row) {
            for (int column = 0; column < 3; ++column) {
                factor(row, column) += spread(random);
            }
        }
        const Eigen::Matrix3d covariance =
            factor * factor.transpose() + 0.02 * Eigen::Matrix3d::Identity();
        parts.emplace_back(mean, covariance);
        weights.push_back(std::uniform_real_distribution<double>(0.2, 1.0)(random));
        total += weights.back();
    }
    for (double& weight : weights) {
        weight /= total;
    }
    return mixture3(weights, parts);
}

struct grid_best {
    timing3 point = timing3::Zero();
    double log_density = -std::numeric_limits<double>::infinity();
};

/// Brute force: a grid over the region's affine hull (a basis of the null space of its
/// equalities), first coarse over a box that holds every mean generously, then finer and
/// finer around the best point so far. Only points satisfying every inequality count.
constexpr double fine_step = 0.003;

grid_best grid_search(const mixture3& mixture, const tempo::region& area, double coarse) {
    // A basis of the null space of the equalities (at most two rows in T³), by cross products;
    // its first `dims` columns are used. No allocation inside the sweeps: they visit millions of
    // points, and a heap allocation per point made this oracle the slowest test under
    // AddressSanitizer.
    Eigen::Matrix3d basis = Eigen::Matrix3d::Identity();
    Eigen::Index dims = 3;
    if (area.equality_matrix.rows() == 1) {
        const Eigen::Vector3d normal = area.equality_matrix.row(0).transpose().normalized();
        const Eigen::Vector3d helper =
            std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        const Eigen::Vector3d first = normal.cross(helper).normalized();
        basis.col(0) = first;
        basis.col(1) = normal.cross(first);
        dims = 2;
    } else if (area.equality_matrix.rows() == 2) {
        basis.col(0) = Eigen::Vector3d(area.equality_matrix.row(0).transpose().cross(
                                           area.equality_matrix.row(1).transpose()))
                           .normalized();
        dims = 1;
    }
    // Row by row: the product as a whole would allocate its result at every grid point.
    const auto feasible = [&](const timing3& x) {
        for (Eigen::Index row = 0; row < area.inequality_matrix.rows(); ++row) {
            if (area.inequality_matrix.row(row).dot(x) - area.inequality_rhs[row] > 1e-12) {
                return false;
            }
        }
        return true;
    };
    grid_best best;
    // `centre` holds coordinates in the basis; those past `dims` stay 0.
    const auto sweep = [&](const Eigen::Vector3d& centre, double half_width, double step) {
        const int steps = static_cast<int>(std::ceil(2.0 * half_width / step));
        std::array<int, 3> counter{};
        while (true) {
            Eigen::Vector3d t = centre;
            for (Eigen::Index d = 0; d < dims; ++d) {
                t[d] += -half_width + step * counter[static_cast<std::size_t>(d)];
            }
            const timing3 x = basis * t;
            if (feasible(x)) {
                const double density = mixture.log_density(x);
                if (density > best.log_density) {
                    best = {x, density};
                }
            }
            Eigen::Index d = 0;
            while (d < dims && ++counter[static_cast<std::size_t>(d)] > steps) {
                counter[static_cast<std::size_t>(d)] = 0;
                ++d;
            }
            if (d == dims) {
                break;
            }
        }
    };
    sweep(Eigen::Vector3d::Zero(), 8.0, coarse);
    for (const double step : {0.02, fine_step}) {
        if (std::isfinite(best.log_density)) {
            Eigen::Vector3d centre = basis.transpose() * best.point;
            centre.tail(3 - dims).setZero();
            sweep(centre, 12.0 * step, step);
        }
    }
    return best;
}

} // namespace

TEST_CASE("most_likely_in agrees with a grid search on every relation's region") {
    std::mt19937_64 random(53);
    // Every relation with mixtures of 1, 2 and 3 components, however few the trials.
    const std::size_t trials = tempo::testing::repetitions(4, 3);
    std::size_t cases = 0;
    for (std::size_t trial = 0; trial < trials; ++trial) {
        const mixture3 mixture = random_timing_mixture(random, 1 + trial % 3);
        for (const allen::relation r : allen::all_relations) {
            const tempo::region area = tempo::region_of(r, 0.05, 0.1);
            const tempo::most_likely_result<3> found = tempo::most_likely_in(mixture, area);
            INFO("trial " << trial << ", relation " << r);
            REQUIRE(found.found());
            CHECK(area.contains(found.point, 1e-7));
            CHECK(found.log_density == doctest::Approx(mixture.log_density(found.point)));
            CHECK(found.component < mixture.size());
            const grid_best oracle =
                grid_search(mixture, area, r == allen::relation::equals ? 0.02 : 0.12);
            REQUIRE(std::isfinite(oracle.log_density));
            // The grid cannot beat the optimum; it comes within what its resolution allows.
            CHECK(found.log_density >= oracle.log_density - 1e-6);
            // Near the optimum the density falls off at most by its gradient times the distance
            // to the nearest fine grid point.
            const Eigen::VectorXd weights = mixture.responsibilities(found.point);
            timing3 gradient = timing3::Zero();
            for (std::size_t k = 0; k < mixture.size(); ++k) {
                gradient += weights[static_cast<Eigen::Index>(k)] *
                            mixture.component(k).precision() *
                            (mixture.component(k).mean() - found.point);
            }
            CHECK(found.log_density - oracle.log_density <=
                  gradient.norm() * fine_step * std::sqrt(3.0) + 1e-3);
            ++cases;
        }
    }
    CHECK(cases == 13 * trials);
}

TEST_CASE("most_likely_in returns the unconstrained mode when it lies inside the region") {
    std::mt19937_64 random(59);
    for (int trial = 0; trial < 20; ++trial) {
        const timing3 mean(1.5, 2.0, std::uniform_real_distribution<double>(-0.2, 0.2)(random));
        const Eigen::Matrix3d covariance = Eigen::Vector3d(0.05, 0.08, 0.04).asDiagonal();
        const mixture3 single({1.0}, {tempo::gaussian<3>(mean, covariance)});
        // Two equal-length-ish intervals with nearly the same midpoint: a contains or during b,
        // or overlaps; whichever region holds the mean must return the mean itself.
        for (const allen::relation r : allen::all_relations) {
            const tempo::region area = tempo::region_of(r);
            if (!area.contains(mean)) {
                continue;
            }
            const tempo::most_likely_result<3> found = tempo::most_likely_in(single, area);
            REQUIRE(found.found());
            CHECK((found.point - mean).norm() < 1e-9);
        }
        // A two-component mixture whose global mode is far inside the `before` region.
        const timing3 early(1.0, 1.0, 6.0);
        const mixture3 pair({0.7, 0.3}, {tempo::gaussian<3>(early, covariance),
                                         tempo::gaussian<3>(mean, covariance)});
        const tempo::most_likely_result<3> found =
            tempo::most_likely_in(pair, tempo::region_of(allen::relation::before));
        REQUIRE(found.found());
        CHECK((found.point - early).norm() < 1e-4);
        CHECK(found.component == 0);
    }
}

TEST_CASE("most_likely_in finds the point of the line for `=`") {
    const timing3 mean(1.0, 2.0, 0.5);
    const mixture3 single({1.0}, {tempo::gaussian<3>(mean, Eigen::Matrix3d::Identity())});
    const tempo::most_likely_result<3> found =
        tempo::most_likely_in(single, tempo::region_of(allen::relation::equals));
    REQUIRE(found.found());
    // On the line λa = λb, ω = 0 with identity covariance: the projection of the mean.
    CHECK(found.point[0] == doctest::Approx(1.5));
    CHECK(found.point[1] == doctest::Approx(1.5));
    CHECK(std::abs(found.point[2]) < 1e-12);
}

TEST_CASE("most_likely_at_least: one Gaussian's answer is its mean, or the bound above it") {
    const tempo::gaussian_mixture<1> single(
        {1.0},
        {tempo::gaussian<1>(Eigen::Matrix<double, 1, 1>(1.5), Eigen::Matrix<double, 1, 1>(0.04))});
    CHECK(tempo::most_likely_at_least(single, 0.1, {}) == 1.5);
    CHECK(tempo::most_likely_at_least(single, 1.5, {}) == 1.5);
    CHECK(tempo::most_likely_at_least(single, 2.0, {}) == 2.0);
}

TEST_CASE("most_likely_at_least: the most likely value above a bound of random 1-D mixtures, "
          "against a grid") {
    std::mt19937_64 random(67);
    std::uniform_real_distribution<double> mean(0.2, 3.0);
    std::uniform_real_distribution<double> spread(0.05, 0.8);
    std::uniform_real_distribution<double> weight(0.2, 1.0);
    const std::size_t instances = tempo::testing::repetitions(200);
    for (std::size_t instance = 0; instance < instances; ++instance) {
        CAPTURE(instance);
        const std::size_t count = 1 + instance % 3;
        std::vector<double> weights;
        std::vector<tempo::gaussian<1>> parts;
        double highest_mean = 0.0;
        double widest = 0.0;
        for (std::size_t k = 0; k < count; ++k) {
            const double m = mean(random);
            const double sd = spread(random);
            parts.emplace_back(Eigen::Matrix<double, 1, 1>(m),
                               Eigen::Matrix<double, 1, 1>(sd * sd));
            weights.push_back(weight(random));
            highest_mean = std::max(highest_mean, m);
            widest = std::max(widest, sd);
        }
        const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
        for (double& w : weights) {
            w /= total;
        }
        const tempo::gaussian_mixture<1> mixture(weights, parts);
        const auto log_density = [&](double x) {
            return mixture.log_density(Eigen::Matrix<double, 1, 1>(x));
        };
        for (const double minimum : {0.1, 0.5 * highest_mean, highest_mean + 0.01}) {
            CAPTURE(minimum);
            const double found = tempo::most_likely_at_least(mixture, minimum, {});
            CHECK(found >= minimum);
            if (minimum > highest_mean) {
                // Above every mean each component's density falls, so the mixture's does too.
                CHECK(found == minimum);
                continue;
            }
            double grid_best = -std::numeric_limits<double>::infinity();
            const double upper = highest_mean + 6.0 * widest;
            constexpr int steps = 20000;
            for (int step = 0; step <= steps; ++step) {
                grid_best =
                    std::max(grid_best, log_density(minimum + (upper - minimum) * step / steps));
            }
            CHECK(log_density(found) >= grid_best - 1e-6);
        }
    }
}

TEST_SUITE_END();

} // namespace tempo_tests::most_likely
