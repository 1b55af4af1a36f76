# GoogleTest executables run under mpirun on 1, 2 and 3 ranks (label `mpi`, never `unit`, so the
# sanitizer stage and serial runs stay MPI-free). One ctest per executable and rank count.
add_library(mpi_test_main STATIC MpiTestMain.cpp)
target_link_libraries(mpi_test_main PUBLIC field GTest::gtest)

function(fieldkit_mpi_test name)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    return()
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE mpi_test_main ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  foreach(ranks 1 2 3)
    add_test(NAME ${name}_np${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG}
                     ${ranks} ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    set_tests_properties(${name}_np${ranks} PROPERTIES LABELS mpi TIMEOUT 120 PROCESSORS ${ranks}
                         ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
endfunction()

fieldkit_mpi_test(test_parallel_layer)
fieldkit_mpi_test(test_parallel_io)
fieldkit_mpi_test(test_distributed_spectral)

# A case rewritten through the parallel layer, for the utilities to read (tests/integration/mpi.cmake).
add_executable(copy_case_parallel copy_case_parallel.cpp)
target_link_libraries(copy_case_parallel PRIVATE field)
set_target_properties(copy_case_parallel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
