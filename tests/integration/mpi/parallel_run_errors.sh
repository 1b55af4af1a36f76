# Errors under mpirun: one clear line and every rank ends (parallel_run_errors.py). Args: mpiexec.
set -eu
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH"
exec /usr/bin/python3 "$FIELDKIT_SOURCE/tests/integration/mpi/parallel_run_errors.py" "$1"
