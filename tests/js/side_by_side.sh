#!/usr/bin/env bash
# Draws glTF models with our renderer and with three.js under one HDR, side by side, and compares
# them (tests/js/README.md; tests/cli/peer_cli.sh runs it):
#
#   side_by_side.sh PHONG_EDITOR OUT_DIR ENVIRONMENT.hdr MODEL.gltf|.glb...
#
# For each model, OUT_DIR gets NAME.ours.png, NAME.three.png and NAME.side.png (ours left), and
# stdout one line: NAME delta_e delta_median_L ours_median_L three_median_L (compare_renders.mjs).
# Both are lit by the environment alone (ours: --lights-rig none; three: scene.environment, the
# model's lights dropped), PBR Neutral, sRGB, over black, framed from three-quarters (+Z, azimuth
# 30, elevation 25), 256x256. Ours draws with energy normalisation on, so that a base colour is an
# albedo as glTF means it (three's Lambert is base / pi). Extra arguments to our renderer may come
# in PHONG_ARGS; SIZE overrides the image size.
set -euo pipefail
editor=$1 out=$2 environment=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
size=${SIZE:-256x256}
mkdir -p "$out"
for model in "$@"; do
  name=$(basename "$model")
  name=${name%.*}
  scene="$out/$name.scene.json"
  # A scene file (a session with no events), so the background can be black; its paths are absolute.
  node -e '
    const [model, environment, normalize, file] = process.argv.slice(1);
    require("fs").writeFileSync(file, JSON.stringify({format: "phong-session", version: 4, events: [], scene: {
      model: {obj: model}, background: [0, 0, 0], normalize_energy: normalize === "true",
      environment: {file: environment, background: "color"}, tone_map: "neutral", output: "srgb"}}));' \
    "$(realpath "$model")" "$(realpath "$environment")" "${NORMALIZE_ENERGY:-true}" "$scene"
  # shellcheck disable=SC2086
  "$editor" --headless --quiet --render --scene "$scene" --camera three-quarter --lights-rig none \
    --size "$size" --out "$out/$name.ours.png" ${PHONG_ARGS:-}
  node "$here/three_render_gltf.mjs" "$model" "$environment" "$out/$name.three.png" "$size" 2>"$out/$name.three.log" ||
    { cat "$out/$name.three.log" >&2; exit 1; }
  node "$here/compare_renders.mjs" "$out/$name.ours.png" "$out/$name.three.png" >"$out/$name.compare.json"
  if command -v convert >/dev/null; then
    convert "$out/$name.ours.png" "$out/$name.three.png" +append "$out/$name.side.png"
  fi
  node -e '
    const c = JSON.parse(require("fs").readFileSync(process.argv[2]));
    console.log([process.argv[1], c.delta_e, c.delta_median_L, c.ours.median_L, c.theirs.median_L].join(" "));' \
    "$name" "$out/$name.compare.json"
done
