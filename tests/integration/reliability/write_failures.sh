#!/usr/bin/env bash
# Injected ENOSPC at the k-th write, a full tmpfs and a read-only mount: one clear
# line, no partial time directory, earlier times intact (write_failures.py).
set -euo pipefail
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH"
exec /usr/bin/python3 "$FIELDKIT_SOURCE/tests/integration/reliability/write_failures.py"
