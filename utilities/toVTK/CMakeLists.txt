add_executable(toVTK main.cpp)
target_link_libraries(toVTK PRIVATE field ${VTK_LIBRARIES})
