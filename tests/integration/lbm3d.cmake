# lbm3d end to end (the unit-level properties are in tests/unit/test_lbm.cpp).
fieldkit_integration_test(lbm3d_restart_bit_identical lbm3d/restart.sh TIMEOUT 120
                          ARGS twoLattice)
fieldkit_integration_test(lbm3d_restart_bit_identical_inplace lbm3d/restart.sh TIMEOUT 120
                          ARGS inPlace)
fieldkit_integration_test(lbm3d_restart_bit_identical_float_inplace lbm3d/restart.sh TIMEOUT 120
                          ARGS inPlace float)
fieldkit_integration_test(lbm3d_restart_bit_identical_bouzidi_inplace lbm3d/restart.sh TIMEOUT 120
                          ARGS inPlace double bouzidi)
fieldkit_integration_test(lbm3d_inplace_and_two_lattice_agree_bit_for_bit
                          lbm3d/streamings_agree.sh TIMEOUT 120)
fieldkit_integration_test(lbm3d_bad_input_rejected lbm3d/bad_input.sh TIMEOUT 60)
foreach(precision double float)
  fieldkit_integration_test(lbm3d_inlet_outlet_channel_is_poiseuille_${precision}
                            lbm3d/inlet_outlet_channel.sh TIMEOUT 120 ARGS ${precision})
endforeach()
fieldkit_integration_test(lbm3d_inlet_outlet_channel_is_poiseuille_double_inplace
                          lbm3d/inlet_outlet_channel.sh TIMEOUT 120 ARGS double inPlace)
# Validation runs (label long; docs/validation/lbm3d.md): the Re = 1000 cube against
# Albensoeder & Kuhlmann, sphere drag at Re = 20 and 100 against Schiller-Naumann.
fieldkit_integration_test(lbm3d_validation_cavity_re1000 lbm3d/validation_cavity_re1000.sh LONG TIMEOUT 7200)
# The sphere on the true geometry (interpolated bounce-back), FP32 storage (equal to FP64 to
# four digits); Re = 20 with the inlet 10D upstream and the blockage fit through 8, 10, 12D
# (about an hour on 2 cores), Re = 100 with the inlet 6D upstream through 3, 4, 6D (15 min).
fieldkit_integration_test(lbm3d_validation_sphere_drag_re20 lbm3d/validation_sphere_drag.sh LONG TIMEOUT 14400
  ARGS 20 ENV SPHERE_OBSTACLE=bouzidi SPHERE_PRECISION=float SPHERE_UPSTREAM=10 "SPHERE_WIDTHS=4 6 8 10 12")
fieldkit_integration_test(lbm3d_validation_sphere_drag_re100 lbm3d/validation_sphere_drag.sh LONG TIMEOUT 7200
  ARGS 100 ENV SPHERE_OBSTACLE=bouzidi SPHERE_PRECISION=float "SPHERE_WIDTHS=3 4 6")
fieldkit_integration_test(lbm3d_consistent_start_taylor_green lbm3d/tgv_consistent_start.sh TIMEOUT 120)
fieldkit_integration_test(lbm3d_mach_warning_once lbm3d/mach_warning.sh TIMEOUT 60)
# A lines function object with Ghia's centre line as its reference curve (issue 19).
fieldkit_integration_test(lbm3d_cavity2d_re100_centre_line_against_ghia lbm3d/cavity2d_ghia.sh TIMEOUT 120)
# The cylinder at Re = 100 at two blockages, St and Cd extrapolated to D/H = 0 (about 25 min).
fieldkit_integration_test(lbm3d_validation_cylinder2d_re100 lbm3d/validation_cylinder2d.sh LONG TIMEOUT 7200)
