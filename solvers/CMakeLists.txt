# Solver executables
