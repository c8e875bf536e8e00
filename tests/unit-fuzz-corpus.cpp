// The stored fuzz corpora (fuzz/corpus/<harness>/), replayed through their harnesses on every
// test run, under the sanitizers in CI: a finding once fixed and added to a corpus stays
// fixed. A harness may only return or raise tempo's errors (fuzz/harnesses.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "harnesses.hpp"
#include "tempo/io/text_file.hpp"

TEST_CASE("fuzz corpus: every stored input of every harness ends in a result or tempo's error") {
    const std::filesystem::path corpora = TEMPO_FUZZ_CORPUS_DIR;
    for (const tempo::fuzz::harness& harness : tempo::fuzz::harnesses) {
        CAPTURE(harness.name);
        const std::filesystem::path folder = corpora / std::string(harness.name);
        REQUIRE(std::filesystem::is_directory(folder));
        std::vector<std::filesystem::path> inputs;
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
            inputs.push_back(entry.path());
        }
        std::sort(inputs.begin(), inputs.end());
        // Each corpus starts from a valid example of its format.
        CHECK_FALSE(inputs.empty());
        for (const std::filesystem::path& input : inputs) {
            CAPTURE(input);
            CHECK_NOTHROW(tempo::fuzz::run_input(harness, tempo::read_text_file(input)));
        }
    }
}

TEST_CASE("fuzz corpus: the seed of each format is read without error") {
    // A seed that no longer reads would leave its harness fuzzing the error path only.
    const std::filesystem::path corpora = TEMPO_FUZZ_CORPUS_DIR;
    for (const tempo::fuzz::harness& harness : tempo::fuzz::harnesses) {
        CAPTURE(harness.name);
        bool read = false;
        for (const auto& entry :
             std::filesystem::directory_iterator(corpora / std::string(harness.name))) {
            try {
                harness.run(tempo::read_text_file(entry.path()));
                read = true;
            } catch (const tempo::error&) {
                // Inputs that found bugs are refused now; the seeds must still read.
            }
        }
        CHECK(read);
    }
}
