# Shared by the utility tests: fail with a message, run a command expecting one error line.
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SOURCE:?}" "${FIELDKIT_SCRATCH:?}"
here="$FIELDKIT_SOURCE/tests/integration/utilities"
py=/usr/bin/python3
rm -rf "$FIELDKIT_SCRATCH"
mkdir -p "$FIELDKIT_SCRATCH"
cd "$FIELDKIT_SCRATCH"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# expect_error PATTERN COMMAND...: the command exits 1 with one stderr line matching PATTERN.
expect_error() {
  local pattern=$1
  shift
  local rc=0
  "$@" >out.log 2>err.log || rc=$?
  [ "$rc" -eq 1 ] || fail "$*: exit status $rc, expected 1"
  [ "$(wc -l <err.log)" -eq 1 ] || fail "$*: expected one error line, got: $(cat err.log)"
  grep -q -- "$pattern" err.log || fail "$*: error '$(cat err.log)' does not match '$pattern'"
  echo "ok (error as expected): $(cat err.log)"
}
