# Shared by the pic3d integration scripts: a fresh case directory in the scratch folder.
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SCRATCH:?}"
export PATH="$FIELDKIT_BIN:$PATH"
PY=/usr/bin/python3

# new_case DIR CELLS LENGTH: system/ with controlDict, meshDict; constant/physicalProperties.
new_case() {
  local dir=$1 cells=$2 length=$3
  rm -rf "$dir"
  mkdir -p "$dir/system" "$dir/constant"
  cat > "$dir/system/controlDict" <<CD
application = pic3d
endTime = 1
deltaT = 0.1
writeInterval = 1
fftwPlanner = estimate
CD
  printf 'cells = %s\nlength = %s\n' "$cells" "$length" > "$dir/system/meshDict"
  printf 'nu = 0\n' > "$dir/constant/physicalProperties"
}
