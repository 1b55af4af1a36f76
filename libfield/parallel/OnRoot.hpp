#pragma once
// Work that rank 0 does for all (committing a time directory, rewriting the XDMF index), with
// its failure shared: every rank throws the same RunError, so all ranks stop together instead
// of rank 0 alone leaving the others in the next collective call.
#include <functional>

#include "parallel/Communicator.hpp"

namespace fieldkit::parallel {

// Collective. Runs `action` on rank 0; an exception there is thrown on every rank: an
// InputError as InputError, anything else as RunError(what).
void onRootThenShare(const Communicator& comm, const std::function<void()>& action);

} // namespace fieldkit::parallel
