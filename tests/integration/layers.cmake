# The map of docs/ARCHITECTURE.md (issue 15): scripts/check-layers holds on the tree and fails on
# a planted include, solver name and absolute path.
fieldkit_integration_test(layers_check_catches_planted_include layers/planted_include.sh TIMEOUT 60)
