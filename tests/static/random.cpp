// Compile-time checks of core/random.hpp's seed derivations: SplitMix64's published outputs
// and the identities that make the derived seeds what their comments say. Compiling this file
// is the test.
#include <cstdint>

#include "tempo/core/random.hpp"

namespace {

constexpr std::uint64_t golden_gamma = 0x9E3779B97F4A7C15ULL;

// SplitMix64 from state 0 (Vigna's reference splitmix64.c): its first three outputs.
static_assert(tempo::splitmix64(0) == 0xE220A8397B1DCDAFULL);
static_assert(tempo::splitmix64(golden_gamma) == 0x6E789E6AA1B965F4ULL);
static_assert(tempo::splitmix64(2 * golden_gamma) == 0x06C45D188009454FULL);

// Entry i of stream 0 is SplitMix64's (i + 1)-th output from state `seed`.
static_assert(tempo::derived_seed(0, 0, 0) == 0xE220A8397B1DCDAFULL);
static_assert(tempo::derived_seed(0, 0, 2) == 0x06C45D188009454FULL);

// Seeds differ between neighbouring seeds, indices and streams.
static_assert(tempo::derived_seed(1, 2, 3) != tempo::derived_seed(1, 2, 4));
static_assert(tempo::derived_seed(1, 2, 3) != tempo::derived_seed(1, 3, 3));
static_assert(tempo::derived_seed(1, 2, 3) != tempo::derived_seed(2, 2, 3));
static_assert(tempo::item_seed(1, 0) != tempo::item_seed(1, 1));
static_assert(tempo::item_seed(1, 0) != tempo::item_seed(2, 0));
static_assert(tempo::item_seed(7, 5) == tempo::splitmix64(7 ^ tempo::splitmix64(5)));

} // namespace
