#!/usr/bin/env bash
# The table of malformed inputs (bad_input.py): each exits non-zero below 128 with one printable
# stderr line naming the file, key or value and what was expected, and leaves every time
# directory byte-identical. Arguments: the binaries whose rows to run (all without).
set -euo pipefail
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH"
exec /usr/bin/python3 "$FIELDKIT_SOURCE/tests/integration/reliability/bad_input.py" "$@"
