add_executable(setFields main.cpp)
target_link_libraries(setFields PRIVATE field applications)
