add_executable(plotDiagnostics main.cpp)
target_link_libraries(plotDiagnostics PRIVATE field)
