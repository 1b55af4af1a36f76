add_executable(listTimes main.cpp)
target_link_libraries(listTimes PRIVATE field applications)
