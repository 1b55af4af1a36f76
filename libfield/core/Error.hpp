#pragma once
// Errors a user can fix (bad dictionaries, bad files, unstable parameters). Their message is
// one printable line naming the file, key or value and what was expected; mains print it and
// exit non-zero without a stack trace.
#include <stdexcept>
#include <string>

namespace fieldkit {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Errors found while running (non-finite values, failed writes).
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Replaces non-printable bytes so a message about garbage input stays one readable line.
std::string printable(const std::string& text, std::size_t maxLength = 120);

} // namespace fieldkit
