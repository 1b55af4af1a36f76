#!/usr/bin/env bash
# setFields' `shape = stl` regions (issue 20): a cube written as binary STL (12 triangles, the
# unit cube placed by scale 0.5 and translate 0.25 0.3 0.2) marks the same solid cells of an
# lbm3d case as the box region it equals, and its solidDistance equals the box's exact signed
# distance to round-off (the distance to a cube's faces, edges and corners is the distance to its
# triangles); an open surface, a missing file and a file that is not STL are one error line
# naming the key region.NAME.file, with nothing written.
source "$(dirname "$0")/common.sh"
/usr/bin/python3 - "$FIELDKIT_SCRATCH" <<'PYEOF'
import struct, sys
corners = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
tris = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
def write(path, triangles):
    with open(path, "wb") as f:
        f.write(b"cube".ljust(80, b" ") + struct.pack("<I", len(triangles)))
        for t in triangles:
            f.write(struct.pack("<3f", 0, 0, 0))
            for v in t:
                f.write(struct.pack("<3f", *corners[v]))
            f.write(struct.pack("<H", 0))
write(sys.argv[1] + "/cube.stl", tris)
write(sys.argv[1] + "/open.stl", tris[:-1])
open(sys.argv[1] + "/text.stl", "w").write("not a surface\n")
PYEOF
for kind in box stl; do
  c="$FIELDKIT_SCRATCH/$kind"
  makeCase "$c" lbm3d "16 16 16" "1 1 1"
  mkdir -p "$c/constant/geometry" && cp "$FIELDKIT_SCRATCH/cube.stl" "$c/constant/geometry/"
  if [ $kind = box ]; then
    region='shape = box\nmin = 0.25 0.3 0.2\nmax = 0.75 0.8 0.7\n'
  else
    region='shape = stl\nfile = constant/geometry/cube.stl\nscale = 0.5\ntranslate = 0.25 0.3 0.2\n'
  fi
  printf "[initial]\ntype = uniform\n[region.body]\n${region}solid = true\n" > "$c/system/setFieldsDict"
  "$SETFIELDS" -case "$c" > "$c/log.setFields"
done
/usr/bin/python3 - "$FIELDKIT_SCRATCH" <<'PYEOF'
import sys, h5py, numpy as np
s = sys.argv[1]
with h5py.File(f"{s}/box/0/fields.h5") as b, h5py.File(f"{s}/stl/0/fields.h5") as t:
    same = np.array_equal(b["solid"][()], t["solid"][()])
    dd = np.max(np.abs(b["solidDistance"][()] - t["solidDistance"][()]))
    n = int(np.sum(t["solid"][()]))
print(f"stl cube: {n} solid cells, {'the same' if same else 'NOT the same'} as the box's; max |distance difference| {dd:.2e}")
sys.exit(0 if same and n > 0 and dd <= 1e-12 else 1)
PYEOF
c="$FIELDKIT_SCRATCH/stl"
rm -rf "$c/0"
cp "$FIELDKIT_SCRATCH/open.stl" "$FIELDKIT_SCRATCH/text.stl" "$c/constant/geometry/"
for bad in "open.stl:not a closed surface" "none.stl:no such file" "text.stl:is not an STL file"; do
  printf "[initial]\ntype = uniform\n[region.body]\nshape = stl\nfile = constant/geometry/${bad%%:*}\nsolid = true\n" \
    > "$c/system/setFieldsDict"
  rc=0
  "$SETFIELDS" -case "$c" > "$FIELDKIT_SCRATCH/out" 2> "$FIELDKIT_SCRATCH/err" || rc=$?
  [ $rc -eq 1 ] && [ "$(wc -l < "$FIELDKIT_SCRATCH/err")" -eq 1 ] &&
    grep -q "setFieldsDict.*region.body.file.*${bad#*:}" "$FIELDKIT_SCRATCH/err" ||
    { echo "FAIL: ${bad%%:*}: rc $rc: $(cat "$FIELDKIT_SCRATCH/err")"; exit 1; }
  [ ! -e "$c/0" ] || { echo "FAIL: ${bad%%:*} wrote 0/"; exit 1; }
  echo "ok (error as expected): $(cat "$FIELDKIT_SCRATCH/err")"
done
echo "stl_region: ok"
