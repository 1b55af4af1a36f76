# The parallel layer end to end (issue 8): output written by 2 and 3 ranks is read by the serial
# utilities unchanged. Label `mpi` (run by scripts/test's mpi stage), not `integration`.
fieldkit_integration_test(mpi_utilities_read_parallel_output
                          mpi/utilities_read_parallel_output.sh TIMEOUT 120
                          ARGS ${MPIEXEC_EXECUTABLE} ${CMAKE_BINARY_DIR}/tests/copy_case_parallel)
set_tests_properties(mpi_utilities_read_parallel_output PROPERTIES LABELS mpi PROCESSORS 2)
# vortex3d method = covector and method = vic on 1, 2 and 3 ranks against the serial run
# (round-off), a restart from 2 ranks on 3, the utilities on its output; SIGTERM under mpirun;
# the refusals.
foreach(script vortex3d_covector_parallel vortex3d_vic_parallel vortex3d_parallel_bad_input)
  fieldkit_integration_test(mpi_${script} mpi/${script}.sh TIMEOUT 180
                            ARGS ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_${script} PROPERTIES LABELS mpi PROCESSORS 2)
endforeach()
# pic3d with -parallel: FLIP (rk2, nu > 0) and APIC (euler) on 1, 2 and 3 ranks against the serial
# run (round-off; particles as a set), a restart from 2 ranks on 3, closed boxes (walls, a lid),
# obstacles by multigrid in the periodic and the closed box.
function(fieldkit_mpi_pic3d name)
  fieldkit_integration_test(mpi_pic3d_${name} mpi/pic3d_parallel.sh TIMEOUT 180
                            ARGS ${MPIEXEC_EXECUTABLE} ${ARGN})
  set_tests_properties(mpi_pic3d_${name} PROPERTIES LABELS mpi PROCESSORS 2)
endfunction()
fieldkit_mpi_pic3d(parallel_flip_rk2_matches_serial flip rk2 0.02 ranks)
fieldkit_mpi_pic3d(parallel_apic_euler_matches_serial apic euler 0 ranks)
fieldkit_mpi_pic3d(parallel_flip_reflection_matches_serial flip rk2 0.02 ranks reflection)
fieldkit_mpi_pic3d(parallel_apic_euler_reflection_matches_serial apic euler 0 ranks reflection)
fieldkit_mpi_pic3d(restart_from_2_ranks_on_3_matches_serial apic rk2 0.02 restart)
fieldkit_mpi_pic3d(parallel_walls_flip_rk2_matches_serial flip rk2 0.02 walls)
fieldkit_mpi_pic3d(parallel_walls_apic_rk3_reflection_matches_serial apic rk3 0 walls reflection)
fieldkit_mpi_pic3d(parallel_walls_obstacle_multigrid_matches_serial apic rk2 0.02 wallsObstacle)
fieldkit_mpi_pic3d(parallel_obstacle_multigrid_matches_serial apic rk2 0.02 obstacle)
# SIGTERM to one rank and to mpirun: one consistent time, every rank ends (every solver).
foreach(solver lbm3d vortex3d pic3d)
  fieldkit_integration_test(mpi_${solver}_sigterm mpi/sigterm_under_mpirun.sh TIMEOUT 180
                            ARGS ${MPIEXEC_EXECUTABLE} ${solver})
  set_tests_properties(mpi_${solver}_sigterm PROPERTIES LABELS mpi PROCESSORS 2)
endforeach()
# Errors under mpirun: injected write failures and a blow-up end every rank with one line.
fieldkit_integration_test(mpi_parallel_run_errors mpi/parallel_run_errors.sh TIMEOUT 300
                          ARGS ${MPIEXEC_EXECUTABLE})
set_tests_properties(mpi_parallel_run_errors PROPERTIES LABELS mpi PROCESSORS 2)
# Exact time keeping on 2 ranks (issue 16): the restart from 150.0025, maxCo's end, distinct names.
foreach(solver lbm3d pic3d vortex3d)
  fieldkit_integration_test(mpi_${solver}_time_keeping_exact_restarts reliability/time_keeping.sh
                            TIMEOUT 180 ARGS ${solver} ${MPIEXEC_EXECUTABLE} 2)
  set_tests_properties(mpi_${solver}_time_keeping_exact_restarts PROPERTIES LABELS mpi PROCESSORS 2)
endforeach()
# Function objects on 2 and 3 ranks against the serial run (issue 19).
fieldkit_integration_test(mpi_function_objects_match_serial mpi/function_objects_parallel.sh
                          TIMEOUT 180 ARGS ${MPIEXEC_EXECUTABLE})
set_tests_properties(mpi_function_objects_match_serial PROPERTIES LABELS mpi PROCESSORS 2)
