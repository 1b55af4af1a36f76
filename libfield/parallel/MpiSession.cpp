#include "parallel/MpiSession.hpp"

#include <cstdlib>

#include "core/Error.hpp"

namespace fieldkit::parallel {

MpiSession::MpiSession(int& argc, char**& argv, bool parallel) {
    if (!parallel) return;
    int provided = 0;
    checkMpi(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    active_ = true;
    if (provided < MPI_THREAD_FUNNELED) {
        MPI_Finalize();
        active_ = false;
        throw RunError("MPI: the library does not support MPI_THREAD_FUNNELED (OpenMP threads "
                       "inside a rank)");
    }
    // Errors come back as codes (turned into RunError by checkMpi) instead of aborting.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    comm_ = Communicator::world();
}

MpiSession::~MpiSession() {
    if (active_) MPI_Finalize();
}

void MpiSession::abort(int code) const {
    if (active_) MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

} // namespace fieldkit::parallel
