#pragma once
// The population halo of a slab-decomposed lattice (docs/SCALING.md, lbm3d): after each sweep
// and its link passes, the populations a rank's boundary planes stream across a slab face are
// sent to the neighbour rank that owns the nodes they stream to, and stored there in the slots
// the next step reads. Only the crossing populations travel (5 per node and face for D3Q19,
// 9 for D3Q27, fewer where a link ends on a wall or an obstacle); the slot lists are built by
// buildBoundaryLinks on both sides in the same order, so a message is just the values.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lbm/BoundaryLinks.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::lbm {

// The ranks across the slab's lower and upper z faces (-1: none, a wall face or one rank).
struct HaloPeers {
    std::array<int, 2> rank{-1, -1}; // [0] below, [1] above
};

class PopulationHalo {
public:
    PopulationHalo(const parallel::Communicator& comm, HaloPeers peers)
        : comm_(comm), peers_(peers) {}

    const HaloPeers& peers() const { return peers_; }

    // f[links.haloSend[s][n]] to the peer on side s; what arrives from it into
    // f[links.haloReceive[s][n]] (collective between neighbours).
    template <class T>
    void exchange(T* f, const BoundaryLinks& links) {
        for (int s = 0; s < 2; ++s) {
            if (peers_.rank[std::size_t(s)] < 0) continue;
            const auto& send = links.haloSend[std::size_t(s)];
            auto& out = send_[std::size_t(s)];
            out.resize(send.size() * sizeof(T));
            T* packed = reinterpret_cast<T*>(out.data());
            for (std::size_t n = 0; n < send.size(); ++n) packed[n] = f[send[n]];
            receive_[std::size_t(s)].resize(links.haloReceive[std::size_t(s)].size() * sizeof(T));
        }
        exchangeBytes();
        for (int s = 0; s < 2; ++s) {
            if (peers_.rank[std::size_t(s)] < 0) continue;
            const auto& receive = links.haloReceive[std::size_t(s)];
            const T* packed = reinterpret_cast<const T*>(receive_[std::size_t(s)].data());
            for (std::size_t n = 0; n < receive.size(); ++n) f[receive[n]] = packed[n];
        }
    }

private:
    // The buffers of send_ to the peers, receive_ filled from them (MPI_Isend/Irecv, tags by
    // direction of travel so two ranks that are each other's lower and upper peer, as on a
    // periodic z axis over 2 ranks, keep the messages apart).
    void exchangeBytes();

    parallel::Communicator comm_;
    HaloPeers peers_;
    std::array<std::vector<std::byte>, 2> send_, receive_;
};

} // namespace fieldkit::lbm
