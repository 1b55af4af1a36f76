#include "parallel/LibraryMpi.hpp"

#include <cstdlib>

#include "core/Error.hpp"

namespace fieldkit::parallel {

namespace {
void finalizeAtExit() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Finalize();
}
} // namespace

MPI_Comm libraryCommunicator(const Communicator& comm) {
    if (comm.isParallel()) return comm.comm();
    int initialized = 0;
    checkMpi(MPI_Initialized(&initialized), "MPI_Initialized");
    if (!initialized) {
        int provided = 0;
        checkMpi(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided),
                 "MPI_Init_thread");
        std::atexit(finalizeAtExit);
    }
    return MPI_COMM_SELF;
}

} // namespace fieldkit::parallel
