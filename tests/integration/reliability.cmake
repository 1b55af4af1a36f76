# Reliability: signals, kills mid-write, exact restarts (scripts in reliability/).
if(TARGET pic3d AND TARGET setFields)
  fieldkit_integration_test(pic3d_signals_and_kills reliability/pic3d_signals.sh TIMEOUT 300)
endif()
