#include "parallel/OnRoot.hpp"

#include <exception>
#include <string>

#include "core/Error.hpp"

namespace fieldkit::parallel {

void onRootThenShare(const Communicator& comm, const std::function<void()>& action) {
    if (!comm.isParallel()) return action();
    std::string error;
    if (comm.isRoot()) try {
            action();
        } catch (const std::exception& e) {
            error = e.what();
            if (error.empty()) error = "unknown error";
        }
    comm.broadcast(error);
    if (!error.empty()) throw RunError(error);
}

} // namespace fieldkit::parallel
