# The post-processing utilities (issue 6): fieldDiagnostics, toVTK, plotDiagnostics, plotSlice.
fieldkit_integration_test(utilities_fieldDiagnostics_matches_pic3d
                          utilities/fielddiagnostics_pic3d.sh TIMEOUT 120)
foreach(solver lbm3d vortex3d)
  fieldkit_integration_test(utilities_fieldDiagnostics_xdmf_toVTK_agree_with_${solver}
                            utilities/solver_output.sh TIMEOUT 60 ARGS ${solver})
endforeach()
fieldkit_integration_test(utilities_fieldDiagnostics_closed_forms
                          utilities/fielddiagnostics_closed_forms.sh TIMEOUT 60)
fieldkit_integration_test(utilities_toVTK_reads_back_equal utilities/tovtk.sh TIMEOUT 60)
fieldkit_integration_test(utilities_plots utilities/plots.sh TIMEOUT 60)
fieldkit_integration_test(utilities_listTimes utilities/listtimes.sh TIMEOUT 60)
fieldkit_integration_test(utilities_function_objects_in_run_and_postProcess
                          utilities/function_objects.sh TIMEOUT 120)
fieldkit_integration_test(utilities_force_coefficients_match_forces_csv
                          utilities/force_coefficients.sh TIMEOUT 120)
