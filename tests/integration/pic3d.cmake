# pic3d through setFields and the binary (scripts in pic3d/).
fieldkit_integration_test(pic3d_rotating_ball_angular_momentum pic3d/rotatingBall.sh)
fieldkit_integration_test(pic3d_restart_is_bit_identical_apic pic3d/restart.sh ARGS apic)
fieldkit_integration_test(pic3d_restart_is_bit_identical_flip pic3d/restart.sh ARGS flip)
fieldkit_integration_test(pic3d_taylor_green_viscous_decay pic3d/tgv2d.sh ARGS viscous)
fieldkit_integration_test(pic3d_taylor_green_inviscid_ordering pic3d/tgv2d.sh ARGS inviscid)
