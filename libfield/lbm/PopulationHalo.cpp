#include "lbm/PopulationHalo.hpp"

#include "parallel/Traffic.hpp"

namespace fieldkit::lbm {

void PopulationHalo::exchangeBytes() {
    // Tag = direction of travel: 0 downwards (sent to the peer below, received from above),
    // 1 upwards.
    std::array<MPI_Request, 4> requests{};
    int count = 0;
    for (int s = 0; s < 2; ++s) {
        const int peer = peers_.rank[std::size_t(s)];
        if (peer < 0) continue;
        auto& in = receive_[std::size_t(s)];
        parallel::checkMpi(MPI_Irecv(in.data(), int(in.size()), MPI_BYTE, peer, 1 - s, comm_.comm(),
                                     &requests[std::size_t(count++)]),
                           "MPI_Irecv (population halo)");
    }
    for (int s = 0; s < 2; ++s) {
        const int peer = peers_.rank[std::size_t(s)];
        if (peer < 0) continue;
        auto& out = send_[std::size_t(s)];
        parallel::checkMpi(MPI_Isend(out.data(), int(out.size()), MPI_BYTE, peer, s, comm_.comm(),
                                     &requests[std::size_t(count++)]),
                           "MPI_Isend (population halo)");
        parallel::countSent(parallel::Traffic::halo, out.size());
    }
    parallel::checkMpi(MPI_Waitall(count, requests.data(), MPI_STATUSES_IGNORE),
                       "MPI_Waitall (population halo)");
}

} // namespace fieldkit::lbm
