# Shared by the setFields integration tests: a tiny case directory writer.
set -euo pipefail
SETFIELDS="$FIELDKIT_BIN/setFields"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$FIELDKIT_SCRATCH"
mkdir -p "$FIELDKIT_SCRATCH"

# makeCase DIR APPLICATION CELLS LENGTH [BOUNDARY]: controlDict and meshDict (BOUNDARY: wall
# makes every face a wall).
makeCase() {
    local dir=$1 app=$2 cells=$3 length=$4 boundary=${5:-periodic}
    mkdir -p "$dir/system" "$dir/constant"
    cat > "$dir/system/controlDict" <<EOC
application = $app
endTime = 1
deltaT = 0.01
writeInterval = 0.5
fftwPlanner = estimate
EOC
    {
        echo "cells = $cells"
        echo "length = $length"
        if [ "$boundary" = wall ]; then
            echo "[boundary]"
            for f in xmin xmax ymin ymax zmin zmax; do echo "$f = wall"; done
        fi
    } > "$dir/system/meshDict"
}
