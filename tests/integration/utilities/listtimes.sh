#!/usr/bin/env bash
# listTimes (foamListTimes): the stored times sorted by value, one per line, 0 only with
# -withZero; -time RANGES and -latestTime select as in the other utilities; -rm removes exactly
# the listed time directories (and nothing of postProcessing/); bad input is one clear line and
# removes nothing.
source "$(dirname "$0")/common.sh"
$py "$here/make_case.py" c --cells 3 3 2 --times 0 0.25 0.5 1 2 10
mkdir -p c/postProcessing && echo "# kept" > c/postProcessing/diagnostics.csv
expect_lines() { # expected output, then the command
  local want=$1
  shift
  local got
  got=$("$@" | tr '\n' ' ')
  [ "$got" = "$want" ] || fail "$*: printed '$got', expected '$want'"
  echo "ok: $* -> $got"
}
lt="$FIELDKIT_BIN/listTimes"
expect_lines "0.25 0.5 1 2 10 " "$lt" -case c
expect_lines "0 0.25 0.5 1 2 10 " "$lt" -case c -withZero
expect_lines "10 " "$lt" -case c -latestTime
expect_lines "0.5 1 2 " "$lt" -case c -time '0.5:2'
expect_lines "0.25 0.5 " "$lt" -case c -time ':0.5'
expect_lines "1 10 " "$lt" -case c -time '1,10'
expect_error "no time matches -time '3'" "$lt" -case c -time 3
expect_error "nowhere: no such case directory" "$lt" -case nowhere
expect_error "-time" "$lt" -case c -time '1:x' -rm
[ -d c/1 ] || fail "a refused -rm removed c/1"
# -rm removes what it lists, nothing else.
expect_lines "1 2 " "$lt" -case c -time '1:2' -rm
for t in 1 2; do [ ! -e "c/$t" ] || fail "c/$t not removed"; done
for t in 0 0.25 0.5 10; do [ -d "c/$t" ] || fail "c/$t removed"; done
[ -z "$(ls -A c | grep '^\.')" ] || fail "a hidden temporary is left: $(ls -A c)"
grep -q kept c/postProcessing/diagnostics.csv || fail "postProcessing/ changed"
expect_lines "0.25 0.5 10 " "$lt" -case c
# An empty case lists nothing and succeeds.
$py "$here/make_case.py" empty --cells 3 3 2 --times 0
expect_lines "" "$lt" -case empty
echo "listtimes: ok"
