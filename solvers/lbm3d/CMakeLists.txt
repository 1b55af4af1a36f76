# The steps live in a library so that the tests can drive them directly.
add_library(lbm3d_steps STATIC LbmFiles.cpp LbmOutput.cpp LbmSetup.cpp LbmSolver.cpp)
target_link_libraries(lbm3d_steps PUBLIC field applications)
target_include_directories(lbm3d_steps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(lbm3d main.cpp)
target_link_libraries(lbm3d PRIVATE lbm3d_steps)
