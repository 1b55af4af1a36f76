# libFuzzer targets (clang only, not part of scripts/test): the dictionary reader and the HDF5
# field reader on arbitrary bytes. Configure with libfield instrumented too:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#     -DFIELDKIT_FUZZ=ON -DFIELDKIT_BENCHMARKS=OFF \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
#   cmake --build build-fuzz --target fuzz_dictionary fuzz_field_file
# Run (docs/RELIABILITY.md): build-fuzz/bin/fuzz_dictionary -max_total_time=600 CORPUS
#   tests/fuzz/corpus/dictionary   (a scratch CORPUS folder first keeps the committed seeds small)
foreach(target fuzz_dictionary fuzz_field_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE field)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
