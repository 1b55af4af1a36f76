#!/usr/bin/env bash
# A case rewritten by 2 and by 3 ranks (collective fields.h5 and particles.h5, time directories
# committed by rank 0) holds the serial case's data exactly (every dataset bit for bit, every
# attribute by value: compare_h5.py), and fieldDiagnostics and toVTK read it unchanged, giving the serial case's files byte for byte.
# Arguments: MPIEXEC COPY_CASE_PARALLEL.
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SOURCE:?}" "${FIELDKIT_SCRATCH:?}"
mpiexec=$1
copy=$2
py=/usr/bin/python3
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
fail() { echo "FAIL: $*" >&2; exit 1; }

L=6.283185307179586
$py "$FIELDKIT_SOURCE/tests/integration/utilities/make_case.py" serial --cells 12 10 9 \
  --times 0 0.5 --extra --particles
"$FIELDKIT_BIN/fieldDiagnostics" -case serial >/dev/null
"$FIELDKIT_BIN/toVTK" -case serial >/dev/null
for ranks in 2 3; do
  case=ranks$ranks
  OMP_NUM_THREADS=1 "$mpiexec" --allow-run-as-root --oversubscribe -np "$ranks" --bind-to none \
    "$copy" serial "$case" 12 10 9 "$L"
  for t in 0 0.5; do
    for file in fields.h5 particles.h5; do
      $py "$FIELDKIT_SOURCE/tests/integration/mpi/compare_h5.py" "serial/$t/$file" "$case/$t/$file" ||
        fail "$case/$t/$file differs from the serial file"
    done
  done
  [ -z "$(find "$case" -maxdepth 1 -name '.*')" ] || fail "$case: a hidden temporary was left"
  "$FIELDKIT_BIN/fieldDiagnostics" -case "$case" >/dev/null
  for csv in serial/postProcessing/*; do
    cmp "$csv" "$case/postProcessing/$(basename "$csv")" || fail "$case: $(basename "$csv") differs"
  done
  "$FIELDKIT_BIN/toVTK" -case "$case" >/dev/null
  for vtk in serial/VTK/serial_*; do
    cmp "$vtk" "$case/VTK/${case}_${vtk#serial/VTK/serial_}" || fail "$case: toVTK's $vtk differs"
  done
  echo "ok: $case read by fieldDiagnostics and toVTK as the serial case"
done
echo "utilities_read_parallel_output: ok"
