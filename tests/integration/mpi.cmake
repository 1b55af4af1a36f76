# The parallel layer end to end (issue 8): output written by 2 and 3 ranks is read by the serial
# utilities unchanged. Label `mpi` (run by scripts/test's mpi stage), not `integration`.
fieldkit_integration_test(mpi_utilities_read_parallel_output
                          mpi/utilities_read_parallel_output.sh TIMEOUT 120
                          ARGS ${MPIEXEC_EXECUTABLE} ${CMAKE_BINARY_DIR}/tests/copy_case_parallel)
set_tests_properties(mpi_utilities_read_parallel_output PROPERTIES LABELS mpi PROCESSORS 2)
