// Catching the error an action raises, so that a test can check its message.
#pragma once

#include <string>

#include "tempo/core/error.hpp"

namespace tempo::testing {

/// The message of the input_error that `action` raises, or "no input_error".
template <class Action>
std::string input_error_message(const Action& action) {
    try {
        action();
    } catch (const tempo::input_error& error) {
        return error.what();
    }
    return "no input_error";
}

/// The message of the tempo::error other than input_error (a failed step, not bad input)
/// that `action` raises; "input_error" for bad input, "no error" when it raises nothing.
template <class Action>
std::string failure_message(const Action& action) {
    try {
        action();
    } catch (const tempo::input_error&) {
        return "input_error";
    } catch (const tempo::error& failure) {
        return failure.what();
    }
    return "no error";
}

} // namespace tempo::testing
