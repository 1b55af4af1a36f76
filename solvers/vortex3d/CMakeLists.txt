add_executable(vortex3d main.cpp VortexFiles.cpp VortexSolver.cpp VortexSolverSettings.cpp)
target_link_libraries(vortex3d PRIVATE field applications)
