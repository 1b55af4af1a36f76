# vortex3d (issue 5): the tests of METHODS §5 and §7 on the solver binary.
set(dir ${CMAKE_CURRENT_SOURCE_DIR}/vortex3d)
foreach(method vic covector)
  fieldkit_integration_test(vortex3d_abcInviscid_${method} vortex3d/abcInviscid.sh TIMEOUT 300
                            ARGS ${method} 32)
  fieldkit_integration_test(vortex3d_abcInviscid64_${method} vortex3d/abcInviscid.sh LONG
                            TIMEOUT 3600 ARGS ${method} 64)
  fieldkit_integration_test(vortex3d_abcViscous_${method} vortex3d/abcViscous.sh TIMEOUT 120
                            ARGS ${method} spectral)
  fieldkit_integration_test(vortex3d_taylorGreen2D_${method} vortex3d/taylorGreen2D.sh
                            TIMEOUT 300 ARGS ${method})
  fieldkit_integration_test(vortex3d_restart_${method} vortex3d/restart.sh TIMEOUT 120
                            ARGS ${method} 2)
endforeach()
fieldkit_integration_test(vortex3d_abcViscous_vic_pse vortex3d/abcViscous.sh TIMEOUT 120
                          ARGS vic pse)
fieldkit_integration_test(vortex3d_badInput vortex3d/badInput.sh TIMEOUT 60)
# Restart under fftwPlanner = measure: the wisdom file is written, reused, and the run exact.
fieldkit_integration_test(vortex3d_restart_under_fftw_measure_is_bit_identical
                          vortex3d/restartMeasure.sh TIMEOUT 60)
# Validation runs (label long; measured cost and results in docs/validation/vortex3d.md).
# The ring at the issue's resolution: δ₀ = 3 dx, R = 8 δ₀, L = 8R: 192³.
fieldkit_integration_test(vortex3d_vortexRing_covector vortex3d/vortexRing.sh LONG TIMEOUT 14400
                          ARGS covector 192)
# δ₀ = 2 dx (128³): below the issue's 3 dx, measured −1.48 % in 14 min wall here.
fieldkit_integration_test(vortex3d_vortexRing128_covector vortex3d/vortexRing.sh LONG
                          TIMEOUT 7200 ARGS covector 128)
foreach(method vic covector)
  fieldkit_integration_test(vortex3d_taylorGreen3D64_${method} vortex3d/taylorGreen3D.sh LONG
                            TIMEOUT 7200 ARGS ${method} 64)
endforeach()
