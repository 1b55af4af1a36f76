#include "parallel/Communicator.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/Error.hpp"

namespace fieldkit::parallel {

void checkMpi(int code, const char* what) {
    if (code == MPI_SUCCESS) return;
    char message[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, message, &length);
    throw RunError(std::string("MPI: ") + what + " failed (" + std::string(message, length) + ")");
}

Communicator::Communicator(MPI_Comm comm) : parallel_(true), comm_(comm) {
    checkMpi(MPI_Comm_rank(comm, &rank_), "MPI_Comm_rank");
    checkMpi(MPI_Comm_size(comm, &size_), "MPI_Comm_size");
}

MPI_Comm Communicator::comm() const {
    if (!parallel_) throw std::logic_error("Communicator::comm() of the serial stand-in");
    return comm_;
}

void Communicator::barrier() const {
    if (parallel_) checkMpi(MPI_Barrier(comm_), "MPI_Barrier");
}

namespace {

template <class T>
T reduce(bool parallel, MPI_Comm comm, T local, MPI_Datatype type, MPI_Op op) {
    if (!parallel) return local;
    T result{};
    checkMpi(MPI_Allreduce(&local, &result, 1, type, op, comm), "MPI_Allreduce");
    return result;
}

} // namespace

double Communicator::sum(double local) const {
    return reduce(parallel_, comm_, local, MPI_DOUBLE, MPI_SUM);
}
std::int64_t Communicator::sum(std::int64_t local) const {
    return reduce(parallel_, comm_, local, MPI_INT64_T, MPI_SUM);
}
double Communicator::max(double local) const {
    return reduce(parallel_, comm_, local, MPI_DOUBLE, MPI_MAX);
}
double Communicator::min(double local) const {
    return reduce(parallel_, comm_, local, MPI_DOUBLE, MPI_MIN);
}
std::int64_t Communicator::max(std::int64_t local) const {
    return reduce(parallel_, comm_, local, MPI_INT64_T, MPI_MAX);
}
std::int64_t Communicator::min(std::int64_t local) const {
    return reduce(parallel_, comm_, local, MPI_INT64_T, MPI_MIN);
}

void Communicator::sum(std::span<double> values) const {
    if (!parallel_ || values.empty()) return;
    checkMpi(
        MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_DOUBLE, MPI_SUM, comm_),
        "MPI_Allreduce");
}

bool Communicator::anyTrue(bool local) const {
    return reduce(parallel_, comm_, int(local), MPI_INT, MPI_LOR) != 0;
}
bool Communicator::allTrue(bool local) const {
    return reduce(parallel_, comm_, int(local), MPI_INT, MPI_LAND) != 0;
}

std::int64_t Communicator::exclusiveScan(std::int64_t local) const {
    if (!parallel_) return 0;
    std::int64_t before = 0;
    checkMpi(MPI_Exscan(&local, &before, 1, MPI_INT64_T, MPI_SUM, comm_), "MPI_Exscan");
    return rank_ == 0 ? 0 : before; // MPI leaves rank 0's result undefined
}

std::vector<std::int64_t> Communicator::allGather(std::int64_t local) const {
    std::vector<std::int64_t> all(std::size_t(size_), local);
    if (parallel_)
        checkMpi(MPI_Allgather(&local, 1, MPI_INT64_T, all.data(), 1, MPI_INT64_T, comm_),
                 "MPI_Allgather");
    return all;
}

void Communicator::broadcast(std::string& text, int root) const {
    if (!parallel_) return;
    std::int64_t length = std::int64_t(text.size());
    checkMpi(MPI_Bcast(&length, 1, MPI_INT64_T, root, comm_), "MPI_Bcast");
    text.resize(std::size_t(length));
    // MPI counts are int: send in pieces so a large wisdom or path list cannot overflow.
    constexpr std::int64_t piece = 1 << 30;
    for (std::int64_t done = 0; done < length; done += piece)
        checkMpi(MPI_Bcast(text.data() + done, int(std::min(piece, length - done)), MPI_CHAR, root,
                           comm_),
                 "MPI_Bcast");
}

} // namespace fieldkit::parallel
