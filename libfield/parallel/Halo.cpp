#include "parallel/Halo.hpp"

#include <cstring>
#include <vector>

namespace fieldkit::parallel::detail {

namespace {

// One ghost plane to fill: plane `target` of rank `to` is plane `source` of rank `from`.
struct PlaneCopy {
    int to, from, target, source, tag;
};

// Every ghost plane of every rank, in one order all ranks agree on.
std::vector<PlaneCopy> ghostPlanes(int ghosts, const Grid& grid, const SlabDecomposition& slabs) {
    const int nz = grid.cells(2);
    std::vector<PlaneCopy> copies;
    for (int r = 0; r < slabs.ranks(); ++r) {
        const Box b = slabs.box(r);
        for (int side = 0; side < 2; ++side)
            for (int d = 1; d <= ghosts; ++d) {
                const int target = side == 0 ? b.lo[2] - d : b.hi[2] + d;
                int source = target;
                if (target < 0 || target >= nz) {
                    if (!grid.periodic(2)) continue; // a wall: the boundary condition's ghost
                    source = ((target % nz) + nz) % nz;
                }
                copies.push_back({r, slabs.owner(source), target, source, side * ghosts + d});
            }
    }
    return copies;
}

} // namespace

void exchangeGhostPlanes(const GhostLayout& l, const Grid& grid, const SlabDecomposition& slabs,
                         const Communicator& comm) {
    const int ghosts = l.interior.lo[2] - l.allocated.lo[2];
    const std::size_t planeBytes =
        std::size_t(l.allocated.size(0)) * std::size_t(l.allocated.size(1)) * l.elementSize;
    const std::size_t messageBytes = planeBytes * std::size_t(l.components);
    auto plane = [&](int k, int c) {
        return l.base + (std::size_t(c) * std::size_t(l.componentStride) +
                         std::size_t(k - l.allocated.lo[2]) * std::size_t(l.allocated.size(0)) *
                             std::size_t(l.allocated.size(1))) *
                            l.elementSize;
    };
    const int me = comm.rank();
    std::vector<PlaneCopy> receives, sends, locals;
    for (const PlaneCopy& p : ghostPlanes(ghosts, grid, slabs)) {
        if (p.to == me && p.from == me)
            locals.push_back(p);
        else if (p.to == me)
            receives.push_back(p);
        else if (p.from == me)
            sends.push_back(p);
    }
    std::vector<std::vector<std::byte>> inbox(receives.size()), outbox(sends.size());
    std::vector<MPI_Request> requests;
    for (std::size_t m = 0; m < receives.size(); ++m) {
        inbox[m].resize(messageBytes);
        requests.emplace_back();
        checkMpi(MPI_Irecv(inbox[m].data(), int(messageBytes), MPI_BYTE, receives[m].from,
                           receives[m].tag, comm.comm(), &requests.back()),
                 "MPI_Irecv (ghost planes)");
    }
    for (std::size_t m = 0; m < sends.size(); ++m) {
        outbox[m].resize(messageBytes);
        for (int c = 0; c < l.components; ++c)
            std::memcpy(outbox[m].data() + std::size_t(c) * planeBytes, plane(sends[m].source, c),
                        planeBytes);
        requests.emplace_back();
        checkMpi(MPI_Isend(outbox[m].data(), int(messageBytes), MPI_BYTE, sends[m].to, sends[m].tag,
                           comm.comm(), &requests.back()),
                 "MPI_Isend (ghost planes)");
    }
    for (const PlaneCopy& p : locals) // owned planes are never targets: order does not matter
        for (int c = 0; c < l.components; ++c)
            std::memcpy(plane(p.target, c), plane(p.source, c), planeBytes);
    if (!requests.empty())
        checkMpi(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE),
                 "MPI_Waitall (ghost planes)");
    for (std::size_t m = 0; m < receives.size(); ++m)
        for (int c = 0; c < l.components; ++c)
            std::memcpy(plane(receives[m].target, c), inbox[m].data() + std::size_t(c) * planeBytes,
                        planeBytes);
}

} // namespace fieldkit::parallel::detail
