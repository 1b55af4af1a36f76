# Utility executables
