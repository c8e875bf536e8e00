// The exceptions tempo throws. Bad input (files, demonstrations, intervals, names) raises
// input_error with a message that names what is wrong and where; numerical routines report a
// status instead of throwing. Nothing here may allocate on the success path of other headers.
#pragma once

#include <stdexcept>
#include <string>

namespace tempo {

/// Base of every exception tempo throws.
class error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Raised for input that violates a documented precondition: the message names the offending
/// value and its location (file, demonstration, action, field) wherever that is known.
class input_error : public error {
public:
    using error::error;
};

} // namespace tempo
