# libFuzzer targets (clang only, not part of scripts/test): the dictionary reader and the HDF5
# field reader on arbitrary bytes. Only the readers' own libfield sources are compiled here,
# instrumented (ASan + UBSan + libFuzzer coverage), into a static library of their own: building
# all of libfield instrumented takes too long on a small machine and adds nothing the readers
# reach. Configure and build (docs/RELIABILITY.md, "Fuzzing"):
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#     -DFIELDKIT_FUZZ=ON -DFIELDKIT_BENCHMARKS=OFF
#   cmake --build build-fuzz -j2 --target fuzz_dictionary fuzz_field_file
# Run one fuzzer at a time on a scratch copy of the seeds, so tests/fuzz/corpus keeps only the
# committed ones (libhdf5 keeps global state that LeakSanitizer reports, hence detect_leaks=0):
#   cp -r tests/fuzz/corpus/field_file /tmp/corpus && ASAN_OPTIONS=detect_leaks=0 \
#     build-fuzz/bin/fuzz_field_file -max_total_time=600 -print_final_stats=1 -timeout=20 \
#     /tmp/corpus
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
          "FIELDKIT_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
set(FIELDKIT_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
set(libfield ${PROJECT_SOURCE_DIR}/libfield)
add_library(fuzz_readers STATIC
  ${libfield}/case/Case.cpp
  ${libfield}/case/CommandLine.cpp
  ${libfield}/case/Dictionary.cpp
  ${libfield}/core/Error.cpp
  ${libfield}/core/Grid.cpp
  ${libfield}/io/FieldFile.cpp
  ${libfield}/io/Hdf5.cpp
  ${libfield}/io/Hdf5Attributes.cpp
  ${libfield}/io/Hdf5Inspect.cpp
  ${libfield}/io/ParallelHdf5.cpp
  ${libfield}/io/WriteFault.cpp
  ${libfield}/parallel/Communicator.cpp)
target_include_directories(fuzz_readers PUBLIC ${libfield})
target_link_libraries(fuzz_readers PUBLIC OpenMP::OpenMP_CXX MPI::MPI_CXX Eigen3::Eigen
                                          Boost::program_options HDF5::HDF5)
target_compile_options(fuzz_readers PUBLIC ${FIELDKIT_FUZZ_FLAGS})
foreach(target fuzz_dictionary fuzz_field_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fuzz_readers)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
