# lbm3d end to end (the unit-level properties are in tests/unit/test_lbm.cpp).
fieldkit_integration_test(lbm3d_restart_bit_identical lbm3d/restart.sh TIMEOUT 120)
fieldkit_integration_test(lbm3d_bad_input_rejected lbm3d/bad_input.sh TIMEOUT 60)
