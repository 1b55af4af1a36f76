# Reliability: bad input, signals, kills mid-write, exact restarts, blow-ups, failed writes
# (scripts in reliability/; docs/RELIABILITY.md).
fieldkit_integration_test(bad_input_rejected_with_one_line reliability/bad_input.sh TIMEOUT 120)
fieldkit_integration_test(write_failures_keep_earlier_times reliability/write_failures.sh
                          TIMEOUT 300)
fieldkit_integration_test(blowups_stop_and_keep_last_good_time reliability/blowups.sh
                          TIMEOUT 300)
fieldkit_integration_test(lbm3d_signals_and_kills reliability/signals_and_kills.sh TIMEOUT 300
                          ARGS lbm3d)
fieldkit_integration_test(vortex3d_signals_and_kills reliability/signals_and_kills.sh
                          TIMEOUT 400 ARGS vortex3d)
fieldkit_integration_test(pic3d_signals_and_kills reliability/pic3d_signals.sh TIMEOUT 300)
# fields.h5 through h5ls/h5dump (filters, superblock, shapes) and the log's lines.
fieldkit_integration_test(fields_h5_readable_by_hdf5_tools_and_log_is_openfoam_style
                          reliability/h5_tools_and_log.sh TIMEOUT 60)
fieldkit_integration_test(libhdf5_damaged_attribute_no_crash reliability/libhdf5_regressions.sh TIMEOUT 400)
# Exact time keeping (issue 16): endTime by OpenFOAM's rule (115200 steps of 1/1920 to 60),
# restarts from 150.0025 and from SIGTERM that end byte-identical to the uninterrupted run.
foreach(solver lbm3d pic3d vortex3d)
  fieldkit_integration_test(${solver}_time_keeping_end_time_and_exact_restarts
                            reliability/time_keeping.sh TIMEOUT 300 ARGS ${solver})
endforeach()
fieldkit_integration_test(log_progress_lines_when_redirected reliability/progress_log.sh TIMEOUT 60)
