add_executable(fieldDiagnostics main.cpp)
target_link_libraries(fieldDiagnostics PRIVATE field)
