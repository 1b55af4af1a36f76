#!/usr/bin/env bash
# A diverging run of each solver stops with exit 1 and one line naming the step and the likely
# cause, and keeps the last good time directory (blowups.py).
set -euo pipefail
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH"
exec /usr/bin/python3 "$FIELDKIT_SOURCE/tests/integration/reliability/blowups.py"
