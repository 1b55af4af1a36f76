# The gallery of cases (issue 6): every case's Allrun passes at its tiny size, and Allclean
# restores the committed case. Arguments: the case, then the directories it runs (default: itself).
fieldkit_integration_test(cases_taylorGreen2D_allrun_tiny cases/allrun.sh TIMEOUT 120
                          ARGS taylorGreen2D pic3d lbm3d vortex3d)
fieldkit_integration_test(cases_shearLayer_allrun_tiny cases/allrun.sh TIMEOUT 120
                          ARGS shearLayer pic flip apic)
fieldkit_integration_test(cases_rotatingBlob_allrun_tiny cases/allrun.sh TIMEOUT 120
                          ARGS rotatingBlob apic pic)
fieldkit_integration_test(cases_cavity2D_allrun_tiny cases/allrun.sh TIMEOUT 120
                          ARGS cavity2D pic3d lbm3d)
fieldkit_integration_test(cases_lidDrivenCavity_allrun_tiny cases/allrun.sh TIMEOUT 120
                          ARGS lidDrivenCavity . pic3d)
foreach(case taylorGreen3D sphereDrag cylinder2D vortexRing leapfrogRings)
  fieldkit_integration_test(cases_${case}_allrun_tiny cases/allrun.sh TIMEOUT 120 ARGS ${case})
endforeach()
