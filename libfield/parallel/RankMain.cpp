#include "parallel/RankMain.hpp"

#include <exception>
#include <iostream>
#include <ostream>
#include <streambuf>

#include "core/Error.hpp"

namespace fieldkit::parallel {

namespace {

class DiscardBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

} // namespace

int runOnRanks(const char* application, const MpiSession& mpi, const std::function<int()>& body) {
    if (!mpi.parallel()) return body();
    const Communicator& comm = mpi.communicator();
    try {
        return body();
    } catch (const InputError& e) {
        // Rank 0 prints runMain's line before any rank exits: mpirun kills the rest of the job
        // as soon as one rank has exited with an error.
        if (comm.isRoot()) {
            std::cout.flush();
            std::cerr << application << ": error: " << printable(e.what(), 4000) << std::endl;
        }
        comm.barrier();
        return 1;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << application << ": error on rank " << comm.rank() << ": "
                  << printable(e.what(), 4000) << std::endl;
        mpi.abort(1);
    }
}

std::ostream& rootOutput(const Communicator& comm) {
    static DiscardBuffer discard;
    static std::ostream nowhere(&discard);
    return comm.isRoot() ? std::cout : nowhere;
}

} // namespace fieldkit::parallel
