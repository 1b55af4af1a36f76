#pragma once
// FFTW-MPI's lifetime in a run given -parallel: fftw_mpi_init (after FFTW's threads, for OpenMP
// inside ranks) when made on a parallel communicator, fftw_mpi_cleanup when destroyed; nothing on
// the serial stand-in. Make it right after parallel::MpiSession, so that it ends before
// MPI_Finalize: the slab decomposition (FFTW-MPI's layout) and every distributed transform need
// it.
#include "parallel/Communicator.hpp"

namespace fieldkit::fftw {

class MpiSession {
public:
    explicit MpiSession(const parallel::Communicator& comm);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

private:
    bool active_ = false;
};

} // namespace fieldkit::fftw
