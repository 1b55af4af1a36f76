target_sources(field PRIVATE Log.cpp Main.cpp Signals.cpp SolverRun.cpp StopFlag.cpp TimeControl.cpp)
