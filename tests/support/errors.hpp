// Catching the input_error an action raises, so that a test can check its message.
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

} // namespace tempo::testing
