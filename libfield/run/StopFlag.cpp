#include "run/StopFlag.hpp"

#include "run/Signals.hpp"

namespace fieldkit {

bool stopRequestedOnAnyRank(const parallel::Communicator& comm) {
    return comm.anyTrue(stopRequested());
}

} // namespace fieldkit
