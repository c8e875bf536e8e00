// Whole files of text, read and written the one way every format of tempo uses: reading names
// the path of whatever keeps a file from being read; writing never leaves a partial file and
// never replaces what is not a regular file.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "tempo/core/error.hpp"

namespace tempo {

namespace detail {

/// What a path that is not a regular file is, for messages.
inline std::string file_kind(std::filesystem::file_type type) {
    switch (type) {
    case std::filesystem::file_type::directory: return "a directory";
    case std::filesystem::file_type::symlink: return "a symbolic link";
    case std::filesystem::file_type::block:
    case std::filesystem::file_type::character: return "a device";
    case std::filesystem::file_type::fifo: return "a pipe";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "something";
    }
}

} // namespace detail

/// The whole content of a regular file; anything that keeps it from being read is an
/// input_error naming the path.
inline std::string read_text_file(const std::filesystem::path& file) {
    std::error_code status;
    const std::filesystem::file_status kind = std::filesystem::status(file, status);
    if (kind.type() == std::filesystem::file_type::not_found) {
        throw input_error(file.string() + ": the file does not exist");
    }
    if (status) {
        throw input_error(file.string() + ": cannot be inspected: " + status.message());
    }
    if (kind.type() != std::filesystem::file_type::regular) {
        throw input_error(file.string() + ": is not a regular file");
    }
    std::ifstream stream(file, std::ios::binary);
    if (!stream) {
        throw input_error(file.string() + ": cannot be opened for reading");
    }
    // One read of the announced size, then whatever a growing file still holds.
    const std::uintmax_t announced = std::filesystem::file_size(file, status);
    std::string text(status ? 0 : static_cast<std::size_t>(announced), '\0');
    std::size_t filled = 0;
    while (stream) {
        if (filled == text.size()) {
            text.resize(std::max<std::size_t>(4096, 2 * text.size()));
        }
        stream.read(text.data() + filled, static_cast<std::streamsize>(text.size() - filled));
        filled += static_cast<std::size_t>(stream.gcount());
    }
    if (stream.bad()) {
        throw input_error(file.string() + ": could not be read completely");
    }
    text.resize(filled);
    return text;
}

/// Writes `text` to `file`, replacing a regular file of that name. The text goes to a
/// temporary file beside it, is flushed and checked (a full device is a failure, never a
/// truncated file), and is then renamed over `file`, so that a failure leaves the old file as
/// it was. A path that exists and is not a regular file (a directory, a device, a symbolic
/// link) is refused, never replaced: renaming over a link would replace the link, not write
/// its target, and a device would become a regular file. Failures are input_error naming the
/// path.
inline void write_text_file(const std::filesystem::path& file, const std::string& text) {
    std::error_code status;
    const std::filesystem::file_status kind = std::filesystem::symlink_status(file, status);
    if (!status && kind.type() != std::filesystem::file_type::not_found &&
        kind.type() != std::filesystem::file_type::regular) {
        throw input_error(file.string() + ": " + detail::file_kind(kind.type()) +
                          ", not a regular file: tempo writes regular files only and does not "
                          "replace it");
    }
    std::filesystem::path temporary = file;
    temporary += ".tmp";
    {
        std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
        if (!stream) {
            throw input_error(file.string() + ": cannot be opened for writing");
        }
        stream.write(text.data(), static_cast<std::streamsize>(text.size()));
        stream.flush();
        stream.close();
        if (!stream) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw input_error(file.string() + ": could not be written completely");
        }
    }
    std::filesystem::rename(temporary, file, status);
    if (status) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw input_error(file.string() + ": cannot be replaced: " + status.message());
    }
}

} // namespace tempo
