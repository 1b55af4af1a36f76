#include "io/WriteFault.hpp"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

#include "core/Error.hpp"

namespace fieldkit::io {

namespace {

// Writes left until the injected failure; 0 when disarmed.
std::atomic<long> remaining{0};
std::once_flag environmentRead;

void readEnvironmentOnce() {
    std::call_once(environmentRead, [] {
        if (const char* k = std::getenv("FIELDKIT_FAIL_WRITE")) remaining = std::atol(k);
    });
}

} // namespace

void injectWriteFailure(int k) {
    readEnvironmentOnce(); // so a later first write cannot re-arm from the environment
    remaining = k > 0 ? k : 0;
}

void beforeWrite(const std::filesystem::path& target) {
    readEnvironmentOnce();
    long left = remaining.load();
    while (left > 0 && !remaining.compare_exchange_weak(left, left - 1)) {
    }
    if (left == 1) throw RunError(target.string() + ": " + std::strerror(ENOSPC));
}

void beforeCollectiveWrite(const std::filesystem::path& target,
                           const parallel::Communicator& comm) {
    if (!comm.isParallel()) return beforeWrite(target);
    std::string failure;
    if (comm.isRoot()) try {
            beforeWrite(target);
        } catch (const RunError& e) {
            failure = e.what();
        }
    comm.broadcast(failure);
    if (!failure.empty()) throw RunError(failure);
}

} // namespace fieldkit::io
