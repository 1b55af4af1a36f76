#!/usr/bin/env bash
# Exact time keeping for one solver (time_keeping.py, issue 16). Arguments: the solver, and
# for a run on ranks mpiexec and the rank count.
set -euo pipefail
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH"
exec /usr/bin/python3 "$FIELDKIT_SOURCE/tests/integration/reliability/time_keeping.py" "$@"
