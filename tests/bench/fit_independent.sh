#!/usr/bin/env bash
# Fits materials to references made by an independent renderer (independent_reference.py: a
# ray-traced perfect sphere, not the editor's mesh) and reports, for each, the fit's own error, the
# error of the fitted material's render against the reference, the fitted n against the true one,
# and the fit's time. A benchmark, not a test: its figures are in docs/speed.md.
#   tests/bench/fit_independent.sh [path/to/phong-editor] [size]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../../build/release/bin/phong-editor}
size=${2:-256}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo '{"format": "phong-session", "version": 2, "events": []}' >"$work/linear.json"
echo '{"format": "phong-session", "version": 2, "scene": {"output": "srgb"}, "events": []}' >"$work/srgb.json"
echo "| material | output | fit's rmse | p99 | render vs reference rmse | n true / fitted | fit ms |"
echo "|---|---|---:|---:|---:|---:|---:|"
while read -r name Od kd Os ks n output; do
  python3 "$here/independent_reference.py" "$work/ref.png" "$size" "$Od" "$kd" "$Os" "$ks" "$n" "$output"
  line=$("$editor" --headless --fit --ref "$work/ref.png" --scene "$work/$output.json" --out "$work/fit.json")
  "$editor" --headless --render --quiet --scene "$work/$output.json" --preset "$work/fit.json" --size "${size}x${size}" \
    --out "$work/back.png" 2>/dev/null || true
  python3 - "$line" "$work/ref.png" "$work/back.png" "$name" "$output" "$n" <<'PY'
import json, sys, zlib
def read_png(path):
    data = open(path, "rb").read()
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big"); kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR": width, height = int.from_bytes(body[:4], "big"), int.from_bytes(body[4:8], "big")
        if kind == b"IDAT": idat += body
        pos += 12 + length
    raw, stride, out, prev = zlib.decompress(idat), width * 3, [], bytearray(width * 3)
    for y in range(height):
        f, row = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - 3] if i >= 3 else 0; b = prev[i]; c = prev[i - 3] if i >= 3 else 0
            if f == 1: row[i] = (row[i] + a) & 255
            elif f == 2: row[i] = (row[i] + b) & 255
            elif f == 3: row[i] = (row[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += row; prev = row
    return out
fit = json.loads(sys.argv[1]); a, b = read_png(sys.argv[2]), read_png(sys.argv[3])
rmse = (sum((x - y) ** 2 for x, y in zip(a, b)) / len(a)) ** 0.5
print("| %s | %s | %.2f | %.2f | %.2f | %s / %.1f | %.0f |" % (sys.argv[4], sys.argv[5], fit["rmse"], fit["p99_error"], rmse, sys.argv[6], fit["n"], fit["ms"]))
PY
done <<'LIST'
dull 0.6,0.55,0.5 0.9 1,1,1 0.1 4 linear
glossy 0.1,0.3,0.8 0.6 1,1,1 0.7 90 linear
metal-like 0.9,0.6,0.2 0.25 1,0.75,0.3 0.9 300 srgb
tight 0.7,0.7,0.7 0.5 0.2,1,0.3 0.6 1000 srgb
LIST
