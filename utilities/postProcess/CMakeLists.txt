add_executable(postProcess main.cpp)
target_link_libraries(postProcess PRIVATE field applications)
