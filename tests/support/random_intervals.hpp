// Random intervals on an integer grid, for the tests that need equal endpoints to be common.
#pragma once

#include <random>

#include "tempo/timing/interval.hpp"

namespace tempo::testing {

/// Integer endpoints on a small grid make equal endpoints (meets, starts, ...) common.
inline tempo::interval random_grid_interval(std::mt19937_64& random, int grid) {
    std::uniform_int_distribution<int> position(0, grid - 1);
    const int first = position(random);
    int second = position(random);
    while (second == first) {
        second = position(random);
    }
    return first < second ? tempo::interval{double(first), double(second)}
                          : tempo::interval{double(second), double(first)};
}

} // namespace tempo::testing
