// The one source of randomness of tempo, so that DESIGN.md's determinism rule ("every random
// choice takes a seed; same input, same output") holds on every standard library: the engine
// is std::mt19937_64, whose output sequence the standard fixes, and every draw is written here
// because the standard's distributions (uniform_real_distribution, normal_distribution,
// shuffle, ...) are not specified exactly and differ between implementations.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <utility>

namespace tempo {

/// The engine behind every random choice.
using random_engine = std::mt19937_64;

/// SplitMix64's output for the state before `state` (Steele, Lea & Flood, "Fast splittable
/// pseudorandom number generators", OOPSLA 2014; the constants of Vigna's reference
/// implementation): the state advanced by the golden gamma, then finalised. Its bits are
/// well mixed, so neighbouring inputs (seeds 1, 2, 3; repetition 0, 1, 2) give unrelated
/// engine seeds. From state 0 it yields SplitMix64's published sequence 0xE220A8397B1DCDAF,
/// 0x6E789E6AA1B965F4, 0x06C45D188009454F, ...
[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t state) noexcept {
    std::uint64_t mixed = state + 0x9E3779B97F4A7C15ULL;
    mixed = (mixed ^ (mixed >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    mixed = (mixed ^ (mixed >> 27U)) * 0x94D049BB133111EBULL;
    return mixed ^ (mixed >> 31U);
}

/// The seed of item `index` (a demonstration, a repetition) of a sequence seeded with `seed`:
/// item d is the same whatever the number of items.
[[nodiscard]] constexpr std::uint64_t item_seed(std::uint64_t seed, std::uint64_t index) noexcept {
    return splitmix64(seed ^ splitmix64(index));
}

/// The seed of entry `index` of stream `stream` (one kind of fit: a pair's timing, an action's
/// duration, an EM restart) under `seed`: the seed depends on what is drawn for, not on the
/// order in which the draws are made. Streams are spread by an odd 64-bit constant.
///
/// Two derivations exist, this one and item_seed, because tempo's published results (the
/// fits, the experiments, the built-in demonstrations) were made with them; either mixes as
/// well as the other, and merging them would change every one of those results.
[[nodiscard]] constexpr std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream,
                                                   std::uint64_t index) noexcept {
    return splitmix64(seed + stream * 0xD1B54A32D192ED03ULL + index * 0x9E3779B97F4A7C15ULL);
}

/// Uniform on [0, 1) from the top 53 bits of one draw: every double it yields is a multiple
/// of 2^-53, so none rounds up to 1.
[[nodiscard]] inline double uniform_unit(random_engine& engine) {
    return static_cast<double>(engine() >> 11U) * 0x1.0p-53;
}

/// Uniform on {0, ..., bound - 1} by rejection of the 2^64 mod bound lowest draws, which
/// would otherwise favour small values; bound must be positive.
[[nodiscard]] inline std::uint64_t uniform_below(random_engine& engine, std::uint64_t bound) {
    const std::uint64_t rejected_below = (0 - bound) % bound;
    for (;;) {
        const std::uint64_t drawn = engine();
        if (drawn >= rejected_below) {
            return drawn % bound;
        }
    }
}

/// A standard normal draw by Box–Muller (the cosine branch); 1 - u keeps the logarithm's
/// argument in (0, 1].
[[nodiscard]] inline double standard_normal(random_engine& engine) {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform_unit(engine)));
    const double angle = 2.0 * 3.14159265358979323846 * uniform_unit(engine);
    return radius * std::cos(angle);
}

/// Fisher–Yates: every order of `items` is equally likely.
template <class T>
void shuffle(std::span<T> items, random_engine& engine) {
    for (std::size_t i = items.size(); i > 1; --i) {
        using std::swap;
        swap(items[i - 1], items[uniform_below(engine, i)]);
    }
}

} // namespace tempo
