#include "parallel/ParticleMigration.hpp"

#include <climits>
#include <vector>

#include "core/Error.hpp"
#include "parallel/Traffic.hpp"

namespace fieldkit::parallel {

namespace {

// The arrays of a particle in one fixed order: x, v, mass, then C and alpha when enabled.
std::vector<std::vector<double>*> arraysOf(ParticleSet& p) {
    std::vector<std::vector<double>*> arrays;
    for (auto& a : p.x) arrays.push_back(&a);
    for (auto& a : p.v) arrays.push_back(&a);
    arrays.push_back(&p.mass);
    if (p.hasAffine())
        for (auto& a : p.C) arrays.push_back(&a);
    if (p.hasCirculation())
        for (auto& a : p.alpha) arrays.push_back(&a);
    return arrays;
}

int asCount(std::size_t n) {
    if (n > std::size_t(INT_MAX))
        throw RunError("MPI: more than " + std::to_string(INT_MAX) +
                       " values to migrate from one rank; use more ranks");
    return int(n);
}

} // namespace

std::size_t migrateParticles(ParticleSet& p, const SlabDecomposition& slabs,
                             const Communicator& comm) {
    if (!comm.isParallel()) return 0;
    const int ranks = comm.size(), me = comm.rank();
    const auto arrays = arraysOf(p);
    const std::size_t width = arrays.size(), n = p.size();

    std::vector<int> owner(n);
    std::vector<int> sendCount(std::size_t(ranks), 0);
    for (std::size_t q = 0; q < n; ++q) {
        owner[q] = slabs.ownerOf(p.position(q));
        if (owner[q] != me) ++sendCount[std::size_t(owner[q])];
    }
    std::vector<int> receiveCount(std::size_t(ranks), 0);
    checkMpi(
        MPI_Alltoall(sendCount.data(), 1, MPI_INT, receiveCount.data(), 1, MPI_INT, comm.comm()),
        "MPI_Alltoall (particle counts)");

    // Packed particle by particle (width doubles each), grouped by destination rank.
    std::vector<int> sendOffset(std::size_t(ranks), 0), receiveOffset(std::size_t(ranks), 0);
    std::size_t sending = 0, receiving = 0;
    for (int r = 0; r < ranks; ++r) {
        sendOffset[std::size_t(r)] = asCount(sending * width);
        receiveOffset[std::size_t(r)] = asCount(receiving * width);
        sending += std::size_t(sendCount[std::size_t(r)]);
        receiving += std::size_t(receiveCount[std::size_t(r)]);
    }
    std::vector<double> outbox(sending * width), inbox(receiving * width);
    std::vector<int> cursor = sendOffset;
    std::size_t kept = 0;
    for (std::size_t q = 0; q < n; ++q) {
        if (owner[q] == me) { // compact the kept particles in place, order unchanged
            for (auto* a : arrays) (*a)[kept] = (*a)[q];
            ++kept;
            continue;
        }
        int& at = cursor[std::size_t(owner[q])];
        for (auto* a : arrays) outbox[std::size_t(at++)] = (*a)[q];
    }
    std::vector<int> sendValues(std::size_t(ranks), 0), receiveValues(std::size_t(ranks), 0);
    for (int r = 0; r < ranks; ++r) {
        sendValues[std::size_t(r)] = asCount(std::size_t(sendCount[std::size_t(r)]) * width);
        receiveValues[std::size_t(r)] = asCount(std::size_t(receiveCount[std::size_t(r)]) * width);
    }
    checkMpi(MPI_Alltoallv(outbox.data(), sendValues.data(), sendOffset.data(), MPI_DOUBLE,
                           inbox.data(), receiveValues.data(), receiveOffset.data(), MPI_DOUBLE,
                           comm.comm()),
             "MPI_Alltoallv (particles)");
    countSent(Traffic::particles, outbox.size() * sizeof(double));

    p.resize(kept + receiving);
    for (std::size_t q = 0; q < receiving; ++q)
        for (std::size_t a = 0; a < width; ++a) (*arrays[a])[kept + q] = inbox[q * width + a];
    return sending;
}

} // namespace fieldkit::parallel
