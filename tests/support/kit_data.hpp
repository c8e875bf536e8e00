// Where the tests find the KIT Bimanual Actions data (TEMPO_BIMACS_DIR, by default
// ../shared/data/bimacs beside the project), and the one message that says a test is skipped
// because a clone has no such folder beside it.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <optional>
#include <system_error>

namespace tempo::testing {

/// The kit_bimacs_marusta folder, with its segments.csv and reconstructed_ground_truth; none,
/// and a message that the calling test is skipped, when they are not there.
inline std::optional<std::filesystem::path> kit_data() {
    const std::filesystem::path root =
        std::filesystem::path(TEMPO_BIMACS_DIR) / "kit_bimacs_marusta";
    std::error_code ignored;
    if (std::filesystem::is_regular_file(root / "segments.csv", ignored) &&
        std::filesystem::is_directory(root / "reconstructed_ground_truth", ignored)) {
        return root;
    }
    MESSAGE("skipped: the KIT Bimanual Actions data is not at " << root.string());
    return std::nullopt;
}

} // namespace tempo::testing
