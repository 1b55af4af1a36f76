#pragma once
// SIGINT and SIGTERM ask a run to stop after the current step and write the current time, as
// OpenFOAM's writeNow does; a second signal ends the process at once.
namespace fieldkit {

void installStopHandlers();
bool stopRequested();
void requestStop(); // for tests

} // namespace fieldkit
