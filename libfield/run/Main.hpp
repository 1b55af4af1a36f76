#pragma once
// Every binary's main runs its body through runMain: a user's error (InputError) or a failed
// run (RunError) becomes one printable line on stderr and exit status 1, never a stack trace.
#include <functional>

namespace fieldkit {

int runMain(const char* application, const std::function<int()>& body);

} // namespace fieldkit
