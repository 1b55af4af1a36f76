#include "parallel/StopFlag.hpp"

#include "run/Signals.hpp"

namespace fieldkit::parallel {

bool stopRequestedOnAnyRank(const Communicator& comm) { return comm.anyTrue(stopRequested()); }

} // namespace fieldkit::parallel
