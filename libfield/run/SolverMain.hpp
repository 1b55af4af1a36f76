#pragma once
// A solver's whole main, once for every solver: the command line (-help, -parallel), the MPI and
// FFTW-MPI sessions, then on each rank (serially the one) the case, the solver's own settings,
// the log's header, the run's clock and the solver, handed to runTimeLoop. A solver's main.cpp
// holds its Application and its SolverSetup only.
#include <functional>
#include <memory>

#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Log.hpp"
#include "run/Solver.hpp"
#include "run/SolverRun.hpp"

namespace fieldkit {

// Makes the solver on this rank's slabs (serially the whole grid), its clock started by run.
using SolverFactory = std::function<std::unique_ptr<Solver>(
    const parallel::SlabDecomposition& slabs, SolverRun& run, Log& log)>;
// Reads the solver's own settings from the case (an InputError here comes before the log's
// header) and returns its factory; the case outlives both.
using SolverSetup = std::function<SolverFactory(const Case& c, const parallel::Communicator& comm)>;

// app.name is the solver's name (controlDict.application of the cases it runs). Returns the exit
// status: 0, or 1 with one line on stderr for bad input or a failed run (runMain).
int solverMain(int argc, char* argv[], const Application& app, const SolverSetup& setup);

} // namespace fieldkit
