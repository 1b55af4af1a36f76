add_executable(plotSlice main.cpp)
target_link_libraries(plotSlice PRIVATE field applications)
