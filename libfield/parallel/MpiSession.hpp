#pragma once
// Owns MPI's lifetime for a run given -parallel: MPI_Init_thread (MPI_THREAD_FUNNELED: OpenMP
// threads inside a rank, MPI calls from the master thread only) in the constructor, MPI_Finalize
// in the destructor. Without -parallel it does nothing and communicator() is the serial
// stand-in, so serial runs never touch MPI. FFTW-MPI has its own session (spectral/FftwMpi.hpp),
// made right after this one.
#include "parallel/Communicator.hpp"

namespace fieldkit::parallel {

class MpiSession {
public:
    // RunError if MPI cannot be initialised or gives less than MPI_THREAD_FUNNELED.
    MpiSession(int& argc, char**& argv, bool parallel);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    bool parallel() const { return active_; }
    const Communicator& communicator() const { return comm_; }

    // Ends every rank's run at once after an error on one (MPI_Abort when parallel).
    [[noreturn]] void abort(int code) const;

private:
    bool active_ = false;
    Communicator comm_ = Communicator::serial();
};

} // namespace fieldkit::parallel
