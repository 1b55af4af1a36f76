#pragma once
// The processes of a run and the few collective operations solvers need. One type for both
// kinds of run, so solver code has one path: Communicator::serial() is a stand-in of one
// process (rank 0, size 1) that makes no MPI call at all, so serial binaries, unit tests and
// the sanitizer build never need MPI_Init or mpirun; a Communicator from an MpiSession wraps
// MPI_COMM_WORLD. Every operation is collective: all ranks call it, in the same order.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fieldkit::parallel {

class Communicator {
public:
    static Communicator serial() { return Communicator(); }
    // MPI must be initialised (by an MpiSession) while this is used.
    static Communicator world() { return Communicator(MPI_COMM_WORLD); }
    // A communicator the caller made (e.g. by MPI_Comm_split) and frees after its last use.
    static Communicator fromHandle(MPI_Comm comm) { return Communicator(comm); }

    bool isParallel() const { return parallel_; }
    int rank() const { return rank_; }
    int size() const { return size_; }
    bool isRoot() const { return rank_ == 0; }
    // The MPI communicator (FFTW-MPI plans, MPI-IO files); only for a parallel one.
    MPI_Comm comm() const;

    void barrier() const;

    // Reductions over all ranks; every rank gets the result. Sums of doubles are
    // deterministic (MPI_Allreduce on a fixed process count and layout is reproducible in
    // Open MPI) but are not the serial sum's bits: combine per-rank partial sums only where
    // round-off is allowed.
    double sum(double local) const;
    std::int64_t sum(std::int64_t local) const;
    double max(double local) const;
    double min(double local) const;
    std::int64_t max(std::int64_t local) const;
    std::int64_t min(std::int64_t local) const;
    // In place, element by element (e.g. one call for all diagnostics).
    void sum(std::span<double> values) const;
    // Logical or: "stop" if any rank was asked to stop (the stop flag, once per step).
    bool anyTrue(bool local) const;
    bool allTrue(bool local) const;

    // Sum of `local` over the ranks before this one (0 on rank 0): a rank's offset in a
    // rank-ordered file.
    std::int64_t exclusiveScan(std::int64_t local) const;
    // `local` from every rank, in rank order.
    std::vector<std::int64_t> allGather(std::int64_t local) const;

    // Replaces `text` on every rank by root's (e.g. FFTW wisdom or a path from rank 0).
    void broadcast(std::string& text, int root = 0) const;

private:
    Communicator() = default;
    explicit Communicator(MPI_Comm comm);

    bool parallel_ = false;
    MPI_Comm comm_ = MPI_COMM_NULL;
    int rank_ = 0;
    int size_ = 1;
};

// Throws RunError "MPI: <what> failed (<MPI's message>)" for an MPI error code.
void checkMpi(int code, const char* what);

} // namespace fieldkit::parallel
