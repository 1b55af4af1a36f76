# Integration tests run the binaries on small cases (label: integration; `long` for the slow
# validation runs that scripts/test skips). Scripts get the binaries' folder as FIELDKIT_BIN
# and a scratch folder as FIELDKIT_SCRATCH.
function(fieldkit_integration_test name script)
  cmake_parse_arguments(ARG "LONG" "TIMEOUT" "ARGS;ENV" ${ARGN}) # ENV: NAME=VALUE settings for the script
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  # scripts/test runs as many integration tests at once as there are cores, so each gets one
  # thread: a second would oversubscribe the cores, and then every OpenMP barrier waits for a
  # descheduled thread (measured: a 64^2 pic3d run took 86 s instead of 1.6 s). The long
  # validation runs go one at a time and use every core.
  set(label integration)
  set(threads OMP_NUM_THREADS=1)
  if(ARG_LONG)
    set(label long)
    set(threads) # OpenMP's default: every core
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env FIELDKIT_BIN=${CMAKE_BINARY_DIR}/bin
                   FIELDKIT_SOURCE=${PROJECT_SOURCE_DIR}
                   FIELDKIT_SCRATCH=${CMAKE_BINARY_DIR}/scratch/${name} ${threads} ${ARG_ENV}
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARG_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${ARG_TIMEOUT})
endfunction()

# One file per area, owned by whoever works on it.
foreach(area pic3d setfields utilities lbm3d vortex3d reliability mpi cases layers)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
endforeach()
