target_sources(field PRIVATE Health.cpp Log.cpp Main.cpp Signals.cpp SolverMain.cpp SolverRun.cpp StageTimes.cpp
                             StopFlag.cpp TimeControl.cpp TimeLoop.cpp)
