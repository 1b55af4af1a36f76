#pragma once
// An MPI communicator for a library that only speaks MPI (hypre), on both kinds of run: the
// run's own communicator with -parallel, MPI_COMM_SELF on the serial stand-in. A serial run
// starts MPI (a singleton MPI_Init, no mpirun needed) only when the first such library object is
// made, and finalizes it at exit, so serial runs that never need it still make no MPI call.
#include <mpi.h>

#include "parallel/Communicator.hpp"

namespace fieldkit::parallel {

// RunError if MPI cannot be started. Objects holding the result must be destroyed before main
// returns (MPI_Finalize runs from std::atexit).
MPI_Comm libraryCommunicator(const Communicator& comm);

} // namespace fieldkit::parallel
