#pragma once
// The stop flag of run/Signals.hpp under MPI: mpirun forwards SIGTERM and SIGINT to every rank,
// but not at the same instant, so each rank's own flag may change between two steps. Combining
// the flags once per step (a logical-or allreduce) makes every rank stop after the same step,
// write the same time and exit together. The serial stand-in returns the local flag.
#include "parallel/Communicator.hpp"

namespace fieldkit {

// Collective: true on every rank if any rank was asked to stop.
bool stopRequestedOnAnyRank(const parallel::Communicator& comm);

} // namespace fieldkit
