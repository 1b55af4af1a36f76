#include "parallel/Halo.hpp"

#include <cstring>
#include <vector>

#include "parallel/Traffic.hpp"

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

// Plane addresses of a field's buffer, and this rank's part of the ghost-plane table.
struct PlaneTable {
    const GhostLayout& l;
    std::size_t planeElements, planeBytes, messageBytes;
    std::vector<PlaneCopy> receives, sends, locals; // as seen by fillGhosts

    PlaneTable(const GhostLayout& layout, const Grid& grid, const SlabDecomposition& slabs, int me)
        : l(layout), planeElements(std::size_t(layout.allocated.size(0)) *
                                   std::size_t(layout.allocated.size(1))),
          planeBytes(planeElements * layout.elementSize),
          messageBytes(planeBytes * std::size_t(layout.components)) {
        const int ghosts = l.interior.lo[2] - l.allocated.lo[2];
        for (const PlaneCopy& p : ghostPlanes(ghosts, grid, slabs)) {
            if (p.to == me && p.from == me)
                locals.push_back(p);
            else if (p.to == me)
                receives.push_back(p);
            else if (p.from == me)
                sends.push_back(p);
        }
    }
    std::byte* plane(int k, int c) const {
        return l.base + (std::size_t(c) * std::size_t(l.componentStride) +
                         std::size_t(k - l.allocated.lo[2]) * planeElements) *
                            l.elementSize;
    }
};

} // namespace

void exchangeGhostPlanes(const GhostLayout& l, const Grid& grid, const SlabDecomposition& slabs,
                         const Communicator& comm) {
    const PlaneTable t(l, grid, slabs, comm.rank());
    std::vector<std::vector<std::byte>> inbox(t.receives.size()), outbox(t.sends.size());
    std::vector<MPI_Request> requests;
    for (std::size_t m = 0; m < t.receives.size(); ++m) {
        inbox[m].resize(t.messageBytes);
        requests.emplace_back();
        checkMpi(MPI_Irecv(inbox[m].data(), int(t.messageBytes), MPI_BYTE, t.receives[m].from,
                           t.receives[m].tag, comm.comm(), &requests.back()),
                 "MPI_Irecv (ghost planes)");
    }
    for (std::size_t m = 0; m < t.sends.size(); ++m) {
        outbox[m].resize(t.messageBytes);
        for (int c = 0; c < l.components; ++c)
            std::memcpy(outbox[m].data() + std::size_t(c) * t.planeBytes,
                        t.plane(t.sends[m].source, c), t.planeBytes);
        requests.emplace_back();
        checkMpi(MPI_Isend(outbox[m].data(), int(t.messageBytes), MPI_BYTE, t.sends[m].to,
                           t.sends[m].tag, comm.comm(), &requests.back()),
                 "MPI_Isend (ghost planes)");
        countSent(Traffic::halo, t.messageBytes);
    }
    for (const PlaneCopy& p : t.locals) // owned planes are never targets: order does not matter
        for (int c = 0; c < l.components; ++c)
            std::memcpy(t.plane(p.target, c), t.plane(p.source, c), t.planeBytes);
    if (!requests.empty())
        checkMpi(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE),
                 "MPI_Waitall (ghost planes)");
    for (std::size_t m = 0; m < t.receives.size(); ++m)
        for (int c = 0; c < l.components; ++c)
            std::memcpy(t.plane(t.receives[m].target, c),
                        inbox[m].data() + std::size_t(c) * t.planeBytes, t.planeBytes);
}

void addGhostPlanesToOwners(const GhostLayout& l, const Grid& grid, const SlabDecomposition& slabs,
                            const Communicator& comm, AddElements add) {
    // fillGhosts's table read backwards: a ghost plane (`target` of rank `to`) travels to the
    // owner of the plane it images (`source` of rank `from`), which adds it.
    const PlaneTable t(l, grid, slabs, comm.rank());
    std::vector<std::vector<std::byte>> inbox(t.sends.size()), outbox(t.receives.size());
    std::vector<MPI_Request> requests;
    for (std::size_t m = 0; m < t.sends.size(); ++m) {
        inbox[m].resize(t.messageBytes);
        requests.emplace_back();
        checkMpi(MPI_Irecv(inbox[m].data(), int(t.messageBytes), MPI_BYTE, t.sends[m].to,
                           t.sends[m].tag, comm.comm(), &requests.back()),
                 "MPI_Irecv (ghost sums)");
    }
    for (std::size_t m = 0; m < t.receives.size(); ++m) {
        outbox[m].resize(t.messageBytes);
        for (int c = 0; c < l.components; ++c)
            std::memcpy(outbox[m].data() + std::size_t(c) * t.planeBytes,
                        t.plane(t.receives[m].target, c), t.planeBytes);
        requests.emplace_back();
        checkMpi(MPI_Isend(outbox[m].data(), int(t.messageBytes), MPI_BYTE, t.receives[m].from,
                           t.receives[m].tag, comm.comm(), &requests.back()),
                 "MPI_Isend (ghost sums)");
        countSent(Traffic::halo, t.messageBytes);
    }
    // Ghost planes are never sources, so local sums, sends and zeroing do not interfere.
    for (const PlaneCopy& p : t.locals)
        for (int c = 0; c < l.components; ++c)
            add(t.plane(p.source, c), t.plane(p.target, c), t.planeElements);
    if (!requests.empty())
        checkMpi(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE),
                 "MPI_Waitall (ghost sums)");
    for (std::size_t m = 0; m < t.sends.size(); ++m)
        for (int c = 0; c < l.components; ++c)
            add(t.plane(t.sends[m].source, c), inbox[m].data() + std::size_t(c) * t.planeBytes,
                t.planeElements);
    auto zero = [&](int k) {
        for (int c = 0; c < l.components; ++c) std::memset(t.plane(k, c), 0, t.planeBytes);
    };
    for (const PlaneCopy& p : t.locals) zero(p.target);
    for (const PlaneCopy& p : t.receives) zero(p.target);
}

} // namespace fieldkit::parallel::detail
