// What every JSON format of tempo shares: messages "<source>: <JSON pointer>: <what is wrong>",
// parsing text with syntax errors named by byte (files are read and written by
// io/text_file.hpp), and a checked reader of typed fields. It knows no format
// of its own and must never repair a value or accept one it was not asked for.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/io/text_file.hpp"

namespace tempo::detail {

/// "source: " or nothing, so that messages about in-memory JSON stay readable.
inline std::string source_prefix(std::string_view source) {
    return source.empty() ? std::string() : std::string(source) + ": ";
}

/// A JSON pointer for messages; the root pointer "" is spelled out.
inline std::string pointer_text(const std::string& pointer) {
    return pointer.empty() ? std::string("top level") : pointer;
}

[[noreturn]] inline void throw_json_error(std::string_view source, const std::string& pointer,
                                          const std::string& what) {
    throw input_error(source_prefix(source) + pointer_text(pointer) + ": " + what);
}

/// nlohmann's message without its "[json.exception.parse_error.101] " tag.
inline std::string without_json_exception_tag(const char* message) {
    const std::string_view text(message);
    const std::size_t tag_end =
        text.starts_with("[json.exception.") ? text.find("] ") : std::string_view::npos;
    return std::string(tag_end == std::string_view::npos ? text : text.substr(tag_end + 2));
}

/// The type of a JSON value and, for scalars, the value itself: "string \"4s\"", "null".
inline std::string describe_json_value(const nlohmann::json& value) {
    std::string description = value.type_name();
    if (value.is_primitive() && !value.is_null()) {
        std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        constexpr std::size_t longest = 40;
        if (text.size() > longest) {
            text = text.substr(0, longest) + "...";
        }
        description += " " + text;
    }
    return description;
}

/// A member name as a JSON pointer token (RFC 6901: "~" as "~0", "/" as "~1").
inline std::string pointer_token(std::string_view name) {
    std::string token;
    for (const char c : name) {
        token += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    }
    return token;
}

/// Where the parser is, as nlohmann's parser callback reports it: one frame per open object
/// or array, so that a duplicate member can be named by its JSON pointer.
class json_position {
public:
    /// Follows one parser event; input_error naming `source` and the pointer when an object
    /// names a member twice (nlohmann would keep the last silently).
    void follow(nlohmann::json::parse_event_t event, const nlohmann::json& parsed,
                std::string_view source) {
        using event_kind = nlohmann::json::parse_event_t;
        switch (event) {
        case event_kind::object_start: frames_.push_back({true, {}, {}, 0}); break;
        case event_kind::array_start: frames_.push_back({false, {}, {}, 0}); break;
        case event_kind::key: {
            frame& object = frames_.back();
            object.key = parsed.get<std::string>();
            if (std::find(object.keys.begin(), object.keys.end(), object.key) !=
                object.keys.end()) {
                throw_json_error(source, pointer(),
                                 "this member is given twice (each member may appear once)");
            }
            object.keys.push_back(object.key);
            break;
        }
        case event_kind::object_end:
        case event_kind::array_end:
            frames_.pop_back();
            count_element();
            break;
        case event_kind::value: count_element(); break;
        }
    }

private:
    struct frame {
        bool object = false;
        std::vector<std::string> keys; ///< the members so far, in order (objects are small)
        std::string key;               ///< the member being read
        std::size_t elements = 0;      ///< the elements so far (arrays)
    };

    void count_element() {
        if (!frames_.empty() && !frames_.back().object) {
            ++frames_.back().elements;
        }
    }

    [[nodiscard]] std::string pointer() const {
        std::string text;
        for (const frame& open : frames_) {
            text += "/" + (open.object ? pointer_token(open.key) : std::to_string(open.elements));
        }
        return text;
    }

    std::vector<frame> frames_;
};

/// Parses JSON text; a syntax error becomes an input_error naming the source and the byte,
/// and so do what nlohmann would take silently: a NUL character (its parser ends the text
/// there, so that the rest of the document would be lost) and a member given twice (it keeps
/// the last).
inline nlohmann::json parse_json_text(std::string_view text, std::string_view source) {
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
        throw input_error(source_prefix(source) + "invalid JSON at byte " +
                          std::to_string(nul + 1) +
                          ": a NUL character, which JSON text cannot hold (everything after it "
                          "would be lost)");
    }
    json_position position;
    try {
        return nlohmann::json::parse(
            text.begin(), text.end(),
            [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
                position.follow(event, parsed, source);
                return true;
            });
    } catch (const nlohmann::json::parse_error& failure) {
        throw input_error(source_prefix(source) + "invalid JSON at byte " +
                          std::to_string(failure.byte) + ": " +
                          without_json_exception_tag(failure.what()));
    } catch (const nlohmann::json::exception& failure) {
        throw input_error(source_prefix(source) +
                          "invalid JSON: " + without_json_exception_tag(failure.what()));
    }
}

/// Throws input_error naming `pointer` unless `text` can be written as JSON (valid UTF-8).
inline void check_writable_string(const std::string& text, const std::string& pointer) {
    try {
        static_cast<void>(nlohmann::json(text).dump());
    } catch (const nlohmann::json::exception&) {
        throw_json_error("", pointer, "the text is not valid UTF-8");
    }
}

/// Checked access to the typed fields of one document: every failure names the source and
/// the JSON pointer of the field.
class json_reader {
public:
    explicit json_reader(std::string_view source) : source_(source) {}

    [[nodiscard]] std::string_view source() const noexcept { return source_; }

    [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
        throw_json_error(source_, pointer, what);
    }

    void expect_object(const nlohmann::json& value, const std::string& pointer) const {
        if (!value.is_object()) {
            fail(pointer, "expected an object, got " + describe_json_value(value));
        }
    }

    /// Every member of `object` is among `known` (a misspelt member must not vanish).
    void expect_only_members(const nlohmann::json& object, const std::string& pointer,
                             std::initializer_list<std::string_view> known) const {
        for (const auto& [key, member_value] : object.items()) {
            if (std::find(known.begin(), known.end(), key) == known.end()) {
                fail(pointer, "unknown member \"" + key + "\"");
            }
        }
    }

    /// An object whose members are all among `known`.
    void expect_object(const nlohmann::json& value, const std::string& pointer,
                       std::initializer_list<std::string_view> known) const {
        expect_object(value, pointer);
        expect_only_members(value, pointer, known);
    }

    const nlohmann::json& member(const nlohmann::json& object, const std::string& pointer,
                                 const char* key) const {
        const nlohmann::json::const_iterator found = object.find(key);
        if (found == object.end()) {
            fail(pointer, std::string("missing member \"") + key + "\"");
        }
        return *found;
    }

    /// An array, of exactly `expected` entries unless `expected` is any_size.
    const nlohmann::json& array(const nlohmann::json& value, const std::string& pointer,
                                std::size_t expected = any_size) const {
        if (!value.is_array()) {
            fail(pointer, "expected an array, got " + describe_json_value(value));
        }
        if (expected != any_size && value.size() != expected) {
            fail(pointer, "expected " + std::to_string(expected) + " entries, got " +
                              std::to_string(value.size()));
        }
        return value;
    }

    std::string text(const nlohmann::json& value, const std::string& pointer) const {
        if (!value.is_string()) {
            fail(pointer, "expected a string, got " + describe_json_value(value));
        }
        return value.get<std::string>();
    }

    /// A finite number.
    double number(const nlohmann::json& value, const std::string& pointer) const {
        if (!value.is_number()) {
            fail(pointer, "expected a number, got " + describe_json_value(value));
        }
        const double result = value.get<double>();
        if (!std::isfinite(result)) {
            fail(pointer, "the number " + format_number(result) + " is not finite");
        }
        return result;
    }

    /// A non-negative integer (1.0 is a number, not an index).
    std::size_t index(const nlohmann::json& value, const std::string& pointer) const {
        if (!value.is_number_unsigned() &&
            !(value.is_number_integer() && value.get<long long>() >= 0)) {
            fail(pointer, "expected a non-negative integer, got " + describe_json_value(value));
        }
        return value.get<std::size_t>();
    }

    /// "format" and "version" are optional; when present they must be `format` and `version`.
    void check_header(const nlohmann::json& document, std::string_view format, int version) const {
        if (const auto name = document.find("format"); name != document.end()) {
            const std::string stated = text(*name, "/format");
            if (stated != format) {
                fail("/format", "unknown format \"" + stated + "\" (expected \"" +
                                    std::string(format) + "\")");
            }
        }
        if (const auto stated = document.find("version"); stated != document.end()) {
            if (!stated->is_number_integer()) {
                fail("/version", "expected an integer, got " + describe_json_value(*stated));
            }
            if (stated->get<long long>() != version) {
                fail("/version", "unsupported version " + stated->dump() +
                                     " (this reader knows version " + std::to_string(version) +
                                     ")");
            }
        }
    }

    static constexpr std::size_t any_size = std::numeric_limits<std::size_t>::max();

private:
    std::string_view source_;
};

} // namespace tempo::detail
