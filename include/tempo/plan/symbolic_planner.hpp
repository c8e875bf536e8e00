// The symbolic planner: from a complete assignment (one basic Allen relation per pair)
// integer timings that realise every relation exactly, each endpoint at the layer of its
// class in the endpoint order (allen/endpoint_classes.hpp). It only numbers; it must never
// pick a duration or call a solver (that is the parametrizer's job).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "tempo/allen/constraint_network.hpp"
#include "tempo/allen/endpoint_classes.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// Integer timings (as doubles) of a complete assignment: every endpoint at its class's
/// layer, so the first endpoint is at 0, consecutive distinct times differ by 1 and every
/// assigned relation holds exactly. Raises input_error like order_endpoint_classes.
[[nodiscard]] inline std::vector<interval> symbolic_timings(
    const constraint_network<interval_algebra>& network,
    std::string_view caller = "symbolic_timings") {
    const endpoint_classes classes = order_endpoint_classes(network, caller);
    std::vector<interval> timings;
    timings.reserve(network.size());
    for (std::size_t i = 0; i < network.size(); ++i) {
        timings.push_back({static_cast<double>(classes.layer[classes.start_class[i]]),
                           static_cast<double>(classes.layer[classes.end_class[i]])});
    }
    return timings;
}

} // namespace tempo
