#include "parallel/RankMain.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <iostream>
#include <ostream>
#include <streambuf>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/Error.hpp"

namespace fieldkit::parallel {

namespace {

class DiscardBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

} // namespace

namespace {

// Whether every rank reaches this point within agreementSeconds (MPI_Ibarrier, polled).
bool allRanksArrive(const Communicator& comm) {
    MPI_Request request;
    if (MPI_Ibarrier(comm.comm(), &request) != MPI_SUCCESS) return false;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(agreementSeconds);
    while (std::chrono::steady_clock::now() < deadline) {
        int done = 0;
        if (MPI_Test(&request, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS) return false;
        if (done) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false; // the request is abandoned: MPI_Abort follows
}

// Every rank's message on rank 0, in rank order (collective; all ranks are in the handler).
std::vector<std::string> gatherMessages(const Communicator& comm, const std::string& mine) {
    const int length = int(mine.size());
    std::vector<int> lengths(std::size_t(comm.size()));
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm.comm());
    std::vector<int> offsets(std::size_t(comm.size()), 0);
    int total = 0;
    for (int r = 0; r < comm.size(); ++r) {
        offsets[std::size_t(r)] = total;
        total += comm.isRoot() ? lengths[std::size_t(r)] : 0;
    }
    std::string all(std::size_t(total), '\0');
    MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                0, comm.comm());
    std::vector<std::string> messages;
    if (comm.isRoot())
        for (int r = 0; r < comm.size(); ++r)
            messages.push_back(all.substr(std::size_t(offsets[std::size_t(r)]),
                                          std::size_t(lengths[std::size_t(r)])));
    return messages;
}

// On rank 0: one line per distinct message, naming its ranks unless all ranks gave it.
void printMessages(const char* application, const std::vector<std::string>& messages) {
    std::vector<std::pair<std::string, std::vector<int>>> distinct;
    for (int r = 0; r < int(messages.size()); ++r) {
        auto it = std::find_if(distinct.begin(), distinct.end(),
                               [&](const auto& d) { return d.first == messages[std::size_t(r)]; });
        if (it == distinct.end())
            distinct.push_back({messages[std::size_t(r)], {r}});
        else
            it->second.push_back(r);
    }
    std::cout.flush();
    for (const auto& [message, ranks] : distinct) {
        std::cerr << application << ": error";
        if (distinct.size() > 1) {
            std::cerr << " on rank" << (ranks.size() > 1 ? "s" : "");
            for (std::size_t n = 0; n < ranks.size(); ++n) std::cerr << (n ? "," : " ") << ranks[n];
        }
        std::cerr << ": " << printable(message, 4000) << std::endl;
    }
}

} // namespace

int runOnRanks(const char* application, const MpiSession& mpi, const std::function<int()>& body) {
    if (!mpi.parallel()) return body();
    const Communicator& comm = mpi.communicator();
    std::string message;
    try {
        return body();
    } catch (const std::exception& e) {
        message = e.what();
        if (message.empty()) message = "unknown error";
    }
    if (allRanksArrive(comm)) {
        const auto messages = gatherMessages(comm, message);
        if (comm.isRoot()) printMessages(application, messages);
        // Rank 0 prints before any rank exits: mpirun kills the rest of the job as soon as one
        // rank has exited with an error.
        comm.barrier();
        return 1;
    }
    std::cout.flush();
    std::cerr << application << ": error on rank " << comm.rank() << ": "
              << printable(message, 4000) << std::endl;
    mpi.abort(1);
}

std::ostream& rootOutput(const Communicator& comm) {
    static DiscardBuffer discard;
    static std::ostream nowhere(&discard);
    return comm.isRoot() ? std::cout : nowhere;
}

} // namespace fieldkit::parallel
