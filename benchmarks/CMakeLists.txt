# Google Benchmark targets: built with the project, run by hand (never by the tests).
function(fieldkit_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE field benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/benchmarks)
endfunction()

fieldkit_benchmark(bench_spectral)
fieldkit_benchmark(bench_transfer)
fieldkit_benchmark(bench_lbm)
fieldkit_benchmark(bench_vortex)
# A plain MPI program (one rank or several under mpirun), not a Google Benchmark.
add_executable(bench_pressure bench_pressure.cpp)
target_link_libraries(bench_pressure PRIVATE field)
set_target_properties(bench_pressure PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/benchmarks)
