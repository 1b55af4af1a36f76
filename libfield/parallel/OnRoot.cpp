#include "parallel/OnRoot.hpp"

#include <exception>
#include <string>

#include "core/Error.hpp"

namespace fieldkit::parallel {

void onRootThenShare(const Communicator& comm, const std::function<void()>& action) {
    if (!comm.isParallel()) return action();
    std::string error, kind;
    if (comm.isRoot()) try {
            action();
        } catch (const InputError& e) {
            error = e.what();
            kind = "input";
        } catch (const std::exception& e) {
            error = *e.what() ? e.what() : "unknown error";
            kind = "run";
        }
    comm.broadcast(kind);
    comm.broadcast(error);
    if (kind == "input") throw InputError(error);
    if (kind == "run") throw RunError(error);
}

} // namespace fieldkit::parallel
