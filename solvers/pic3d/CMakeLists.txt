# The steps live in a library so that the unit tests drive them directly.
add_library(pic3d_steps STATIC PicFiles.cpp PicSettings.cpp PicSolver.cpp PicSteps.cpp)
target_link_libraries(pic3d_steps PUBLIC field applications)
target_include_directories(pic3d_steps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(pic3d main.cpp)
target_link_libraries(pic3d PRIVATE pic3d_steps)
