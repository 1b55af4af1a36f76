#include "run/Signals.hpp"

#include <atomic>
#include <csignal>
#include <unistd.h>

namespace fieldkit {

namespace {
volatile std::sig_atomic_t stopFlag = 0;

extern "C" void onStopSignal(int signal) {
    if (stopFlag) {
        // Second signal: the user insists. Restore the default action and re-raise.
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    stopFlag = 1;
}
} // namespace

void installStopHandlers() {
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() { return stopFlag != 0; }

void requestStop() { stopFlag = 1; }

} // namespace fieldkit
