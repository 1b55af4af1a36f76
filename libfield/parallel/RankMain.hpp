#pragma once
// A solver's body on the ranks of a parallel run, so that an error on any rank ends every rank
// instead of leaving the others waiting in a collective call.
//  - InputError: the solvers check their inputs identically on every rank (dictionaries,
//    start files, and per-slab checks combined with Communicator::anyTrue), so every rank throws
//    it at the same point: rank 0 prints runMain's one line, then every rank (after a barrier,
//    so that mpirun does not end rank 0 before it has printed) returns 1 through MPI_Finalize.
//  - Any other error may be one rank's alone (a failed write, memory): that rank prints it and
//    ends the run with MPI_Abort.
// Serially (no -parallel) it is body() itself: errors reach runMain unchanged.
#include <functional>
#include <iosfwd>

#include "parallel/MpiSession.hpp"

namespace fieldkit::parallel {

int runOnRanks(const char* application, const MpiSession& mpi, const std::function<int()>& body);

// std::cout on rank 0, a stream that discards everything on the other ranks: the Log's stream.
std::ostream& rootOutput(const Communicator& comm);

} // namespace fieldkit::parallel
