#include "spectral/FftwMpi.hpp"

#include <fftw3-mpi.h>

#include "spectral/Fftw.hpp"

namespace fieldkit::fftw {

MpiSession::MpiSession(const parallel::Communicator& comm) : active_(comm.isParallel()) {
    if (!active_) return;
    initThreads();
    fftw_mpi_init();
}

MpiSession::~MpiSession() {
    if (active_) fftw_mpi_cleanup();
}

} // namespace fieldkit::fftw
