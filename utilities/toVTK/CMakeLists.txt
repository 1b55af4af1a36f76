add_executable(toVTK main.cpp)
target_link_libraries(toVTK PRIVATE field applications ${VTK_LIBRARIES})
