#!/usr/bin/env bash
# A written fields.h5 reads with the stock HDF5 tools (h5ls, h5dump): shuffle + deflate +
# Fletcher32 filters, superblock version 3, U as (nz, ny, nx, 3) on a non-cubic grid; and the
# solver's stdout (not a terminal) is the OpenFOAM-style log with no progress-bar control
# characters, while stderr stays empty.
source "$FIELDKIT_SOURCE/tests/integration/pic3d/common.sh"
dir="$FIELDKIT_SCRATCH/case"
fail() { echo "FAIL: $*"; exit 1; }
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} # ctest sets 1; the log must report the count
new_case "$dir" "8 6 4" "1 1 1"   # nx ny nz all different: a transposed shape would show
sed -i 's/^endTime = .*/endTime = 0.2/; s/^writeInterval = .*/writeInterval = 0.1/' \
  "$dir/system/controlDict"
printf 'particlesPerCell = 1\n' > "$dir/system/pic3dDict"
printf '[initial]\ntype = taylorGreen2D\n' > "$dir/system/setFieldsDict"
setFields -case "$dir" > "$dir/log.setFields" 2> "$dir/err.setFields"
pic3d -case "$dir" > "$dir/log.pic3d" 2> "$dir/err.pic3d"
h5="$dir/0.2/fields.h5"

# h5ls -v: every dataset carries the three filters in order shuffle, deflate, Fletcher32.
h5ls -v "$h5" > "$dir/h5ls.txt"
grep -qE '^U +Dataset \{4/4, 6/6, 8/8, 3/3\}' "$dir/h5ls.txt" || fail "h5ls: U is not (4, 6, 8, 3)"
grep -qE '^Uf +Dataset \{4/4, 6/6, 8/8, 3/3\}' "$dir/h5ls.txt" || fail "h5ls: Uf is not (4, 6, 8, 3)"
grep -qE '^p +Dataset \{4/4, 6/6, 8/8\}' "$dir/h5ls.txt" || fail "h5ls: p is not (4, 6, 8)"
for f in "Filter-0: +shuffle" "Filter-1: +deflate" "Filter-2: +fletcher32"; do
  n=$(grep -cE "$f" "$dir/h5ls.txt" || true)
  [ "$n" -eq 3 ] || fail "h5ls: '$f' on $n of 3 datasets"
done
echo "h5ls: U and Uf {4,6,8,3}, p {4,6,8}; shuffle, deflate, fletcher32 on each"

# h5dump -H -B: superblock version 3 (libver v110 bounds) and the dataspaces.
h5dump -H -B "$h5" > "$dir/h5dump.txt"
grep -qE '^ +SUPERBLOCK_VERSION 3$' "$dir/h5dump.txt" || fail "h5dump: superblock is not version 3"
shape='DATASPACE  SIMPLE { ( 4, 6, 8, 3 ) / ( 4, 6, 8, 3 ) }'
grep -A2 'DATASET "U"' "$dir/h5dump.txt" | grep -qF "$shape" ||
  fail "h5dump: U dataspace is not (4, 6, 8, 3)"
echo "h5dump: SUPERBLOCK_VERSION 3, U ( 4, 6, 8, 3 )"

# The log.
log="$dir/log.pic3d"
for err in "$dir/err.setFields" "$dir/err.pic3d"; do
  [ ! -s "$err" ] || fail "stderr not empty: $(head -3 "$err")"
done
! LC_ALL=C grep -q $'[\r\033\b]' "$log" ||
  fail "progress-bar control characters in a non-terminal log"
need() { grep -qE "$1" "$log" || fail "log lacks a line matching: $1"; }
need '^  fieldkit [0-9.]+ \| pic3d$'
need "^Case   : $dir\$"
need "^nProcs : 1 rank x $OMP_NUM_THREADS threads?\$"
need '^Time = 0\.1$'
need '^Time = 0\.2$'
need '^ExecutionTime = [0-9]+(\.[0-9]+)? s  ClockTime = [0-9]+ s$'
need '^Time loop: 2 steps in [0-9.e+-]+ s \(writes [0-9.e+-]+ s\)'
[ "$(grep -v '^$' "$log" | tail -1)" = End ] || fail "the log does not end with End"
# Time lines appear exactly at the two writes, each followed by an ExecutionTime line.
[ "$(grep -c '^Time = ' "$log")" -eq 2 ] || fail "expected 2 'Time = ' lines"
[ "$(grep -c '^ExecutionTime = ' "$log")" -eq 3 ] || fail "expected 3 ExecutionTime lines"
echo "log: header, Time = 0.1 and 0.2, ExecutionTime/ClockTime, Time loop, End;" \
  "stderr empty; no control characters"
