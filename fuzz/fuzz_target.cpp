// One libFuzzer target: the harness of fuzz/harnesses.hpp named by TEMPO_FUZZ_HARNESS (set by
// fuzz/CMakeLists.txt). A harness that raises anything but tempo's errors, or trips a
// sanitizer, is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "harnesses.hpp"

namespace {

const tempo::fuzz::harness& chosen_harness() {
    static const tempo::fuzz::harness* const chosen = [] {
        for (const tempo::fuzz::harness& candidate : tempo::fuzz::harnesses) {
            if (candidate.name == TEMPO_FUZZ_HARNESS) {
                return &candidate;
            }
        }
        std::abort();
    }();
    return *chosen;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    tempo::fuzz::run_input(chosen_harness(),
                           std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
