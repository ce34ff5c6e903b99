#!/usr/bin/env bash
# Regenerates data/measured/presets/ (a Phong and a Blinn-Phong fit of each of the 100 shipped
# measured materials) and data/measured/fits.jsonl (the fits' figures, one JSON line each), with
# the project's own command:
#   data/measured/fit-presets.sh [PHONG_EDITOR] [NGAN_FITS]
# PHONG_EDITOR defaults to build/release/bin/phong-editor; NGAN_FITS (Ngan et al.'s published
# fits, whose errors the presets then carry) to ../shared/measured/ngan_blinnphong.fit when it is
# there. Deterministic: the same build gives the same files (the figures' times aside).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-"$here/../../build/release/bin/phong-editor"}
ngan=${2:-"$here/../../../shared/measured/ngan_blinnphong.fit"}
ngan_option=()
[ -f "$ngan" ] && ngan_option=(--ngan "$ngan")
mkdir -p "$here/presets"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$editor" --headless --list-measured | while read -r name; do
  for shading in blinn-phong phong; do
    "$editor" --headless --fit-measured "$name" --shading "$shading" "${ngan_option[@]}" \
      --out "$here/presets/$name.$shading.json" >>"$log"
  done
done
# The log names the files it wrote by the path given: keep it relative to data/.
sed "s|\"out\":\"$here/|\"out\":\"measured/|" "$log" >"$here/fits.jsonl"
echo "wrote $(wc -l <"$here/fits.jsonl") fits to $here/presets and $here/fits.jsonl"
