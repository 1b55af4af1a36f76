#pragma once
// A solver's body on the ranks of a parallel run, so that an error on any rank ends every rank
// instead of leaving the others waiting in a collective call. A rank that catches an error waits
// (up to `agreementSeconds`) in a non-blocking barrier for the other ranks:
//  - Every rank raised an error: the usual case, since the solvers check inputs, stability and
//    collective writes identically on every rank (per-slab checks combined with
//    Communicator::anyTrue). Rank 0 prints runMain's one line ("<app>: error: <message>"; one
//    line per distinct message, naming its ranks, if they differ), then every rank returns 1
//    through MPI_Finalize.
//  - Some rank did not arrive (an error of one rank alone: a failed local write, memory): the
//    rank prints its error with its rank number and ends the job with MPI_Abort.
// Serially (no -parallel) it is body() itself: errors reach runMain unchanged.
#include <functional>
#include <iosfwd>

#include "parallel/MpiSession.hpp"

namespace fieldkit::parallel {

inline constexpr double agreementSeconds = 5.0;
int runOnRanks(const char* application, const MpiSession& mpi, const std::function<int()>& body);

// std::cout on rank 0, a stream that discards everything on the other ranks: the Log's stream.
std::ostream& rootOutput(const Communicator& comm);

} // namespace fieldkit::parallel
