#!/usr/bin/env bash
# SIGTERM/SIGINT write the current time and exit 0; 10 random SIGKILLs then a restart from the
# latest time reproduce the uninterrupted run bit for bit. Argument: the solver (lbm3d, vortex3d).
set -euo pipefail
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH"
exec /usr/bin/python3 "$FIELDKIT_SOURCE/tests/integration/reliability/signals_and_kills.py" "$1"
