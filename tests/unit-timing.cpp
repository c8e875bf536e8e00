// Tests of the timing spaces T⁴ and T³ (the shift-quotient property, round trips) and of
// Allen relations as regions of T³ (each pair of intervals lies in exactly its own region).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "tempo/allen/relation.hpp"
#include "tempo/timing/interval.hpp"
#include "tempo/timing/region.hpp"
#include "tempo/timing/relation_of.hpp"
#include "tempo/timing/timing_space.hpp"

#include "support/errors.hpp"
#include "support/random_intervals.hpp"

namespace tempo_tests::timing {

TEST_SUITE_BEGIN("timing");

namespace {

using tempo::interval;
using tempo::timing3;
using tempo::timing4;
namespace allen = tempo::allen;
using tempo::testing::random_grid_interval;

interval random_interval(std::mt19937_64& random, double horizon) {
    std::uniform_real_distribution<double> position(-horizon, horizon);
    const double first = position(random);
    const double length = std::uniform_real_distribution<double>(0.01, horizon)(random);
    return {first, first + length};
}

/// min over s of ‖τ⁴₁ − (τ⁴₂ + s·1)‖ by golden-section search, independent of the closed form.
double shift_minimised_distance(const timing4& first, const timing4& second) {
    const auto at = [&](double shift) {
        return (first - (second.array() + shift).matrix()).norm();
    };
    double low = -1e3;
    double high = 1e3;
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int step = 0; step < 200; ++step) {
        const double left = high - ratio * (high - low);
        const double right = low + ratio * (high - low);
        if (at(left) < at(right)) {
            high = right;
        } else {
            low = left;
        }
    }
    return at(0.5 * (low + high));
}

} // namespace

TEST_CASE("distance in T3 equals the shift-minimised distance in T4") {
    std::mt19937_64 random(41);
    for (int trial = 0; trial < 2000; ++trial) {
        const timing4 first =
            tempo::to_timing4(random_interval(random, 10.0), random_interval(random, 10.0));
        const timing4 second =
            tempo::to_timing4(random_interval(random, 10.0), random_interval(random, 10.0));
        const double in_t3 = tempo::distance(tempo::to_timing3(first), tempo::to_timing3(second));
        CHECK(in_t3 == doctest::Approx(shift_minimised_distance(first, second)).epsilon(1e-7));
        CHECK(in_t3 ==
              doctest::Approx(tempo::shift_invariant_distance(first, second)).epsilon(1e-12));
    }
}

TEST_CASE("T3 forgets shifts and the conversions round-trip") {
    std::mt19937_64 random(43);
    for (int trial = 0; trial < 2000; ++trial) {
        const interval a = random_interval(random, 10.0);
        const interval b = random_interval(random, 10.0);
        const double shift = std::uniform_real_distribution<double>(-100.0, 100.0)(random);
        const timing3 tau = tempo::to_timing3(a, b);
        const timing3 shifted = tempo::to_timing3(interval{a.start + shift, a.end + shift},
                                                  interval{b.start + shift, b.end + shift});
        CHECK((tau - shifted).norm() < 1e-9);
        CHECK(tau[0] == doctest::Approx(a.length() / std::sqrt(2.0)));
        CHECK(tau[1] == doctest::Approx(b.length() / std::sqrt(2.0)));
        CHECK(tau[2] == doctest::Approx(b.midpoint() - a.midpoint()));

        // τ³ -> τ⁴ anchored at a's midpoint gives back the original endpoints.
        const timing4 back = tempo::to_timing4(tau, a.midpoint());
        CHECK((back - tempo::to_timing4(a, b)).norm() < 1e-9);
        const tempo::interval_pair pair = tempo::to_intervals(tau, a.midpoint());
        CHECK(std::abs(pair.a.start - a.start) < 1e-9);
        CHECK(std::abs(pair.b.end - b.end) < 1e-9);
        // ... and τ⁴ -> τ³ -> τ⁴ at any anchor differs from the original by a uniform shift.
        const timing4 anywhere = tempo::to_timing4(tau, shift);
        const timing4 difference = anywhere - tempo::to_timing4(a, b);
        CHECK((difference.array() - difference[0]).abs().maxCoeff() < 1e-9);
        CHECK((tempo::to_timing3(anywhere) - tau).norm() < 1e-9);
    }
}

TEST_CASE("every pair of intervals lies in its own relation's region and in no other") {
    std::mt19937_64 random(47);
    for (int trial = 0; trial < 6000; ++trial) {
        const bool on_grid = trial % 2 == 0;
        const interval a = on_grid ? random_grid_interval(random, 6) : random_interval(random, 5.0);
        const interval b = on_grid ? random_grid_interval(random, 6) : random_interval(random, 5.0);
        const allen::relation actual = allen::relation_of(a, b);
        const timing3 tau = tempo::to_timing3(a, b);
        for (const allen::relation r : allen::all_relations) {
            INFO("a = [" << a.start << ", " << a.end << "], b = [" << b.start << ", " << b.end
                         << "], region " << r);
            CHECK(tempo::region_of(r).contains(tau, 1e-9) == (r == actual));
        }
    }
}

TEST_CASE("regions have the dimensions DESIGN.md lists") {
    using allen::relation;
    for (const relation r : {relation::before, relation::overlaps, relation::contains,
                             relation::during, relation::overlapped_by, relation::after}) {
        CHECK(tempo::region_of(r).dimension() == 3);
    }
    for (const relation r : {relation::meets, relation::finished_by, relation::started_by,
                             relation::starts, relation::finishes, relation::met_by}) {
        CHECK(tempo::region_of(r).dimension() == 2);
    }
    CHECK(tempo::region_of(relation::equals).dimension() == 1);
    // Four keypoint rows minus the equalities, plus the two lengths.
    for (const relation r : allen::all_relations) {
        const tempo::region area = tempo::region_of(r);
        CHECK(area.inequality_matrix.rows() == 6 - area.equality_matrix.rows());
        CHECK(area.inequality_rhs.size() == area.inequality_matrix.rows());
        CHECK(area.equality_rhs.size() == area.equality_matrix.rows());
    }
}

TEST_CASE("margins and minimum lengths shrink the region as promised") {
    using allen::relation;
    const double margin = 0.5;
    const double min_length = 1.0;
    // a = [0, 2], b = [2.4, 4]: a before b by 0.4, less than the margin.
    const timing3 close = tempo::to_timing3(interval{0, 2}, interval{2.4, 4});
    CHECK(tempo::region_of(relation::before).contains(close));
    CHECK_FALSE(tempo::region_of(relation::before, margin).contains(close));
    const timing3 far = tempo::to_timing3(interval{0, 2}, interval{2.6, 4});
    CHECK(tempo::region_of(relation::before, margin).contains(far));
    // On the boundary of the margin, the closed region holds the point.
    const timing3 boundary = tempo::to_timing3(interval{0, 2}, interval{2.5, 4});
    CHECK(tempo::region_of(relation::before, margin).contains(boundary));

    const timing3 short_a = tempo::to_timing3(interval{0, 0.8}, interval{0, 3});
    CHECK(tempo::region_of(relation::starts).contains(short_a));
    CHECK_FALSE(tempo::region_of(relation::starts, 0.0, min_length).contains(short_a));
    CHECK(tempo::region_of(relation::starts, 0.0, min_length)
              .contains(tempo::to_timing3(interval{0, 1.0}, interval{0, 3})));
}

TEST_CASE("region_of rejects bad margins and lengths, naming them") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(tempo::testing::input_error_message([] {
              (void)tempo::region_of(allen::relation::meets, -1.0);
          }).find("region_of(m): margin = -1") != std::string::npos);
    CHECK(tempo::testing::input_error_message([&] {
              (void)tempo::region_of(allen::relation::during, 0.0, nan);
          }).find("min_length = nan") != std::string::npos);
    CHECK(tempo::testing::input_error_message([] {
              (void)tempo::region_of(allen::relation::during, 0.0,
                                     std::numeric_limits<double>::infinity());
          }).find("finite") != std::string::npos);
}

TEST_SUITE_END();

} // namespace tempo_tests::timing
