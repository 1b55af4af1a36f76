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
