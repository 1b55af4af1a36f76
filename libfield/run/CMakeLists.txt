target_sources(field PRIVATE Log.cpp Main.cpp Signals.cpp SolverRun.cpp TimeControl.cpp)
