# GoogleTest executables run under mpirun on 1, 2 and 3 ranks (label `mpi`, never `unit`, so the
# sanitizer stage and serial runs stay MPI-free). One ctest per executable and rank count.
add_library(mpi_test_main STATIC MpiTestMain.cpp)
target_link_libraries(mpi_test_main PUBLIC field GTest::gtest)

function(fieldkit_mpi_test name)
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
fieldkit_mpi_test(test_distributed_pressure) # the pressure solves on slabs (issue 17)
fieldkit_mpi_test(test_particle_slabs) # pic3d -parallel: transfers, seeding, diagnostics on slabs

# A case rewritten through the parallel layer, for the utilities to read (tests/integration/mpi.cmake).
add_executable(copy_case_parallel copy_case_parallel.cpp)
target_link_libraries(copy_case_parallel PRIVATE field)
set_target_properties(copy_case_parallel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# lbm3d with -parallel (issue 8; scripts in tests/integration/mpi): populations, rho, U and
# stress bit-identical to the serial run on 1, 2 and 3 ranks, for both streamings; a run written
# by 2 ranks restarted on 3.
foreach(streaming twoLattice inPlace)
  set(suffix "")
  if(streaming STREQUAL "inPlace")
    set(suffix "_inplace")
  endif()
  fieldkit_integration_test(mpi_lbm3d_parallel_bit_identical${suffix}
                            ../integration/mpi/lbm3d_parallel_bit_identical.sh TIMEOUT 120
                            ARGS ${MPIEXEC_EXECUTABLE} ${streaming})
  fieldkit_integration_test(mpi_lbm3d_parallel_restart_2_to_3_ranks${suffix}
                            ../integration/mpi/lbm3d_parallel_restart.sh TIMEOUT 120
                            ARGS ${MPIEXEC_EXECUTABLE} ${streaming})
  set_tests_properties(mpi_lbm3d_parallel_bit_identical${suffix}
                       mpi_lbm3d_parallel_restart_2_to_3_ranks${suffix}
                       PROPERTIES LABELS mpi PROCESSORS 2)
endforeach()
