#!/usr/bin/python3
"""check_png.py FILE WIDTH HEIGHT: a PNG (signature, IHDR) of that size, larger than 2 kB (a
drawn plot, not an empty canvas)."""
import struct
import sys

path, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
data = open(path, "rb").read()
ok = data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
w, h = struct.unpack(">II", data[16:24]) if ok else (0, 0)
if not ok or (w, h) != (width, height) or len(data) < 2048:
    print(f"FAIL: {path}: png {ok}, {w}x{h}, {len(data)} bytes; expected {width}x{height}")
    sys.exit(1)
print(f"check_png: {path}: {w}x{h}, {len(data)} bytes")
