#!/usr/bin/env bash
# Regenerates the golden images of tests/sessions/*.json with the built phong-editor.
# Look at the new images before committing them: they are what every later render is held to.
#   tests/update-goldens.sh [path/to/phong-editor]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
editor=${1:-$here/../build/release/bin/phong-editor}
for session in "$here"/sessions/*.json; do
  name=$(basename "$session" .json)
  grep -q '"phong-session"' "$session" || continue # gold.json is a preset the sessions use
  rm -rf "$here/goldens/$name"
  "$editor" --headless --replay "$session" --out "$here/goldens/$name" --size 128x128 --quiet
  echo "goldens/$name: $(ls "$here/goldens/$name" | wc -l) images"
done
