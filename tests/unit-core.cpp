// Tests of core/: the draws behind every random choice (random.hpp: the engine is the one the
// standard specifies, and each draw has the distribution it claims, counts within five
// standard errors of their expectation, so a correct draw fails about once in 3.5 million),
// and running tasks in parallel with results and failures independent of the thread count.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "tempo/core/parallel.hpp"
#include "tempo/core/random.hpp"

namespace tempo_tests::core {

TEST_SUITE_BEGIN("core");

namespace {

/// |observed − expected| within five standard deviations of a binomial count.
void check_count(std::size_t observed, std::size_t trials, double probability) {
    const double expected = double(trials) * probability;
    const double deviation = std::sqrt(double(trials) * probability * (1.0 - probability));
    CHECK(std::abs(double(observed) - expected) <= 5.0 * deviation);
}

} // namespace

TEST_CASE("random: the engine is the standard's mt19937_64, the same under every library") {
    // [rand.predef]: the 10000th consecutive invocation of a default-constructed
    // mt19937_64 produces 9981545732273789042.
    tempo::random_engine engine;
    engine.discard(9999);
    CHECK(engine() == 9981545732273789042ULL);
}

TEST_CASE("random: uniform_unit is the top 53 bits of one draw, at least 0 and below 1") {
    tempo::random_engine engine(3);
    tempo::random_engine copy(3);
    std::size_t below_quarter = 0;
    constexpr std::size_t draws = 100000;
    for (std::size_t i = 0; i < draws; ++i) {
        const double u = tempo::uniform_unit(engine);
        CHECK(u == std::ldexp(double(copy() >> 11U), -53));
        CHECK(u >= 0.0);
        CHECK(u < 1.0);
        below_quarter += u < 0.25 ? 1 : 0;
    }
    check_count(below_quarter, draws, 0.25);
}

TEST_CASE("random: uniform_below is uniform on the integers below its bound") {
    tempo::random_engine engine(5);
    for (const std::uint64_t bound : {std::uint64_t{1}, std::uint64_t{3}, std::uint64_t{7}}) {
        std::vector<std::size_t> counts(bound, 0);
        constexpr std::size_t draws = 70000;
        for (std::size_t i = 0; i < draws; ++i) {
            const std::uint64_t value = tempo::uniform_below(engine, bound);
            REQUIRE(value < bound);
            ++counts[value];
        }
        for (const std::size_t count : counts) {
            check_count(count, draws, 1.0 / double(bound));
        }
    }
    // Just above 2^63, almost half of all draws are rejected; without the rejection the
    // lower half of the range would be twice as likely as the upper.
    const std::uint64_t large = (std::uint64_t{1} << 63U) + 1;
    std::size_t lower_half = 0;
    constexpr std::size_t draws = 20000;
    for (std::size_t i = 0; i < draws; ++i) {
        const std::uint64_t value = tempo::uniform_below(engine, large);
        REQUIRE(value < large);
        lower_half += value < large / 2 ? 1 : 0;
    }
    check_count(lower_half, draws, 0.5);
}

TEST_CASE("random: shuffle yields every order of three items equally often") {
    tempo::random_engine engine(7);
    std::map<std::array<int, 3>, std::size_t> counts;
    constexpr std::size_t shuffles = 60000;
    for (std::size_t i = 0; i < shuffles; ++i) {
        std::array<int, 3> items = {0, 1, 2};
        tempo::shuffle(std::span<int>(items), engine);
        ++counts[items];
    }
    REQUIRE(counts.size() == 6);
    for (const auto& [order, count] : counts) {
        check_count(count, shuffles, 1.0 / 6.0);
    }
}

TEST_CASE("random: standard_normal has mean 0, variance 1 and the normal's tails") {
    tempo::random_engine engine(11);
    constexpr std::size_t draws = 200000;
    double sum = 0.0;
    double squares = 0.0;
    std::size_t beyond_two = 0;
    for (std::size_t i = 0; i < draws; ++i) {
        const double z = tempo::standard_normal(engine);
        REQUIRE(std::isfinite(z));
        sum += z;
        squares += z * z;
        beyond_two += std::abs(z) > 2.0 ? 1 : 0;
    }
    const double mean = sum / double(draws);
    CHECK(std::abs(mean) <= 5.0 / std::sqrt(double(draws)));
    // The variance of z² is 2 for a standard normal.
    CHECK(std::abs(squares / double(draws) - 1.0) <= 5.0 * std::sqrt(2.0 / double(draws)));
    check_count(beyond_two, draws, std::erfc(2.0 / std::sqrt(2.0)));
}

TEST_CASE("parallel: worker_count uses the hardware's threads for 0, never more than the tasks") {
    CHECK(tempo::worker_count(3, 10) == 3);
    CHECK(tempo::worker_count(8, 2) == 2);
    CHECK(tempo::worker_count(4, 0) == 1);
    CHECK(tempo::worker_count(0, 1) == 1);
    CHECK(tempo::worker_count(0, 1000) >= 1);
}

TEST_CASE("parallel: every task runs once, and the lowest failing task's error is rethrown "
          "whatever the thread count") {
    constexpr std::size_t count = 200;
    for (std::size_t workers = 1; workers <= 4; ++workers) {
        CAPTURE(workers);
        std::vector<std::atomic<int>> runs(count);
        tempo::run_in_parallel(count, workers, [&](std::size_t index) { ++runs[index]; });
        CHECK(std::all_of(runs.begin(), runs.end(), [](const std::atomic<int>& r) { return r == 1; }));

        std::vector<std::atomic<int>> reached(count);
        std::string message;
        try {
            tempo::run_in_parallel(count, workers, [&](std::size_t index) {
                ++reached[index];
                if (index == 37 || index == 90 || index == 150) {
                    throw std::runtime_error("task " + std::to_string(index));
                }
            });
        } catch (const std::runtime_error& error) {
            message = error.what();
        }
        CHECK(message == "task 37");
        for (std::size_t index = 0; index < 37; ++index) {
            CHECK(reached[index] == 1);
        }
    }
}

TEST_SUITE_END();

} // namespace tempo_tests::core
