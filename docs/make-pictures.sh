#!/usr/bin/env bash
# Regenerates the guide's pictures that a command can make headless, so they never go stale:
#   docs/make-pictures.sh [EDITOR] [SHARED]
# EDITOR is the program (default build/release/bin/phong-editor), SHARED the shared data folder
# (default ../shared): pictures of its models are skipped, with a line saying so, where it is absent.
# The window's picture runs the editor under Xvfb. Each picture is written to a temporary file
# first and moved over the old one only when it was made whole.
set -euo pipefail
cd "$(dirname "$0")/.."
editor=$(realpath "${1:-build/release/bin/phong-editor}")
shared=${2:-../shared}
work=$(mktemp -d "${TMPDIR:-/tmp}/phong-pictures-XXXXXX")
trap 'rm -rf "$work"' EXIT

render() { "$editor" --headless --render --quiet "$@"; }
# Moves a finished picture into docs/ under its name.
publish() { mv "$1" "docs/$2"; echo "docs/$2"; }

# The command line: one still, the A/B split of two presets on the default sphere.
render --primitive sphere --preset gold --compare ruby --split 0.5 --size 384x384 --out "$work/split.png"
publish "$work/split.png" command-line.png

# Fuzzing: a seed of the glTF target, as the program draws it (a corpus input is a real file).
render --model tests/fuzz/corpus/gltf/embedded.gltf --lights-rig three-point --size 384x384 --out "$work/seed.png"
publish "$work/seed.png" fuzzing.png

# For developers: the goldens of one session, replayed as the test replays them, side by side.
"$editor" --headless --replay tests/sessions/lights.json --out "$work/lights" --size 128x128 --quiet
convert "$work"/lights/*.png +append -strip "$work/goldens.png"
publish "$work/goldens.png" developers.png

# Speed: a frame as the benchmark draws it (a bunny under several lights, tests/bench/).
bunny=/usr/share/glmark2/models/bunny.obj
[ -f "$bunny" ] || bunny=$shared/models/stanford-bunny.obj
if [ -f "$bunny" ]; then
  render --model "$bunny" --preset gold --lights-rig studio --size 384x384 --out "$work/bench.png"
  publish "$work/bench.png" speed.png
else
  echo "make-pictures: no bunny (glmark2's or $shared's): docs/speed.png left as it is" >&2
fi

# Lights: Gold under each built-in rig, left to right.
for rig in default three-point studio sun-and-sky headlight; do
  render --primitive sphere --preset gold --lights-rig "$rig" --size 192x192 --out "$work/rig-$rig.png"
done
convert "$work"/rig-{default,three-point,studio,sun-and-sky,headlight}.png +append -strip "$work/rigs.png"
publish "$work/rigs.png" light-rigs.png

# Seeing the equation: Gold's lobe at 45 degrees, as --lobe draws it.
"$editor" --headless --lobe --preset gold --shading phong --incidence 45 --out "$work/lobe.png" --quiet
publish "$work/lobe.png" lobe-gold.png

# Fitting: a still of Gold fitted from the default material, the fit (right) beside Gold (left).
render --primitive sphere --preset gold --size 256x256 --out "$work/reference.png"
"$editor" --headless --fit --ref "$work/reference.png" --primitive sphere --size 256x256 --out "$work/fitted.json" --quiet >/dev/null
render --primitive sphere --preset "$work/fitted.json" --compare gold --split 0.5 --size 256x256 --out "$work/fit.png"
publish "$work/fit.png" fit-split.png

# Measured materials: a MERL material (right) and its shipped Blinn-Phong fit (left), converged.
render --primitive sphere --measured gold-metallic-paint --compare data/measured/presets/gold-metallic-paint.blinn-phong.json \
  --split 0.5 --size 256x256 --out "$work/measured.png"
publish "$work/measured.png" measured-gold.png
# Four of them, each fit left of the line, the measurement right.
for material in blue-metallic-paint gold-metallic-paint red-plastic alum-bronze; do
  render --primitive sphere --measured "$material" --compare "data/measured/presets/$material.blinn-phong.json" \
    --split 0.5 --size 256x256 --out "$work/measured-$material.png"
done
convert "$work"/measured-{blue-metallic-paint,gold-metallic-paint,red-plastic,alum-bronze}.png +append -strip "$work/four.png"
publish "$work/four.png" measured-split.png

# Gold (top, converged) and the measured gold paint (bottom) under each shared HDR, no lamps.
environments=$shared/environments
if [ -f "$environments/lebombo_1k.hdr" ]; then
  for hdr in empty_warehouse_01_1k kiara_1_dawn_1k lebombo_1k piazza_bologni_1k; do
    render --primitive sphere --preset gold --converge --lights-rig none --environment "$environments/$hdr.hdr" \
      --size 240x240 --out "$work/gold-$hdr.png"
    render --primitive sphere --measured gold-metallic-paint --lights-rig none --environment "$environments/$hdr.hdr" \
      --size 240x240 --out "$work/paint-$hdr.png"
  done
  convert \( "$work"/gold-{empty_warehouse_01_1k,kiara_1_dawn_1k,lebombo_1k,piazza_bologni_1k}.png +append \) \
    \( "$work"/paint-{empty_warehouse_01_1k,kiara_1_dawn_1k,lebombo_1k,piazza_bologni_1k}.png +append \) -append -strip "$work/hdrs.png"
  publish "$work/hdrs.png" gold-and-paint-under-the-hdrs.png
else
  echo "make-pictures: $environments is absent: docs/gold-and-paint-under-the-hdrs.png left as it is" >&2
fi

# Texture maps: pytorch3d's cow with its map_Kd.
cow=$shared/models/textured/pytorch3d-cow/cow.obj
if [ -f "$cow" ]; then
  render --model "$cow" --size 384x384 --out "$work/cow.png"
  publish "$work/cow.png" textured-cow.png
else
  echo "make-pictures: $cow is absent: docs/textured-cow.png left as it is" >&2
fi

# File formats: a scene exported as a GLB and drawn again from that file.
"$editor" --headless --export "$work/torus.glb" --primitive torus --preset gold --quiet
render --model "$work/torus.glb" --size 256x256 --out "$work/torus.png"
publish "$work/torus.png" file-formats.png

# glTF: Khronos samples under a shared HDR.
samples=$shared/models/gltf
if [ -d "$samples" ] && [ -f "$shared/environments/lebombo_1k.hdr" ]; then
  for asset in BoxTextured MetalRoughSpheresNoTextures VertexColorTest EmissiveStrengthTest GlamVelvetSofa; do
    render --model "$samples/$asset/glTF-Binary/$asset.glb" --environment "$shared/environments/lebombo_1k.hdr" \
      --tone-map agx --output srgb --size 256x256 --out "$work/$asset.png"
  done
  convert "$work"/{BoxTextured,MetalRoughSpheresNoTextures,VertexColorTest,EmissiveStrengthTest,GlamVelvetSofa}.png \
    +append -strip "$work/gltf.png"
  publish "$work/gltf.png" gltf-samples.png
else
  echo "make-pictures: $samples is absent: docs/gltf-samples.png left as it is" >&2
fi

# The editor: the window on the Cornell box, drawn under Xvfb and written by --screenshot.
if [ -f "$shared/models/cornell_box.obj" ] && command -v xvfb-run >/dev/null; then
  config=$work/config # a fresh workspace, so the picture shows the default layout
  mkdir -p "$config"
  XDG_CONFIG_HOME=$config XDG_DATA_HOME=$config XDG_STATE_HOME=$config \
    xvfb-run -a -s "-screen 0 1280x800x24" "$editor" "$shared/models/cornell_box.obj" --window-size 1280x800 \
    --screenshot "$work/editor.png" --quit-after-frames 20 >/dev/null
  publish "$work/editor.png" editor.png
else
  echo "make-pictures: no $shared/models/cornell_box.obj or no xvfb-run: docs/editor.png left as it is" >&2
fi
