#!/usr/bin/env bash
# --export-material and --export, one case per run (ctest names each), each in its own temporary folder:
#   export_cli.sh CASE PHONG_EDITOR TESTS_DIR
# The GLSL cases compile what was written with Khronos' glslangValidator (glslang-tools, which the
# test command installs; without it they exit 77: skipped); glTF exports are checked by the Khronos
# glTF-Validator and assimp, OBJ exports by assimp, each skipped where it is not installed.
. "$(dirname "$0")/cli_case.sh"
expect_in() { grep -qF -- "$2" "$1" || fail "$1 lacks '$2':\n$(cat "$1")"; }
validate() {
  command -v glslangValidator >/dev/null || { echo "skipped: needs glslangValidator (glslang-tools)"; exit 77; }
  glslangValidator -S frag "$1" >glslang.txt 2>&1 || fail "glslangValidator refused $1:\n$(cat glslang.txt)\n$(cat -n "$1")"
}

# sample_file SAMPLES NAME: a shared Khronos sample's file, its .glb where there is one.
sample_file() {
  local file
  file=$(ls "$1/$2"/glTF-Binary/*.glb 2>/dev/null | head -1)
  [ -n "$file" ] || file=$(ls "$1/$2"/glTF/*.gltf 2>/dev/null | head -1)
  [ -n "$file" ] && echo "$file"
}

# draws_as_its_original NAME PACKING: NAME.PACKING.glb rendered as NAME.png was, within 1/255 of
# it on average (pixels on the silhouette move with quantized positions).
draws_as_its_original() {
  run 0 --headless --render --model "$1.$2.glb" --size 128x128 --out "$1.$2.png"
  # MAE prints "ABSOLUTE (NORMALISED)"; the normalised mean times 255 must be at most 1.
  local mae
  mae=$(compare -metric MAE "$1.png" "$1.$2.png" null: 2>&1 | sed -E 's/.*\(([0-9.e+-]+)\).*/\1/')
  awk -v m="$mae" 'BEGIN { exit !(m * 255 <= 1) }' || fail "$1 $2 differs from its original by $mae of 1 on average"
  echo "$1 $2: mean difference $(awk -v m="$mae" 'BEGIN { printf "%.3f", m * 255 }')/255"
}

case $case_name in
  glsl_compiles_with_the_material_as_constants)
    run 0 --headless --export-material glsl --preset gold --out gold.frag
    grep -q "wrote gold.frag" out.txt || fail "no 'wrote' line"
    validate gold.frag
    # Gold's values (core/src/builtin_materials.cpp), the seed's 1/d^2 explained, R.V for Phong.
    expect_in gold.frag 'const float n = 51.2000008;'
    expect_in gold.frag 'const float ks = 0.628280997;'
    expect_in gold.frag 'dot(reflect(-L, N), V)'
    expect_in gold.frag 'Material "Gold"'
    run 0 --headless --export-glsl --preset gold --out alias.frag # the same, by the name the seed's users look for
    cmp -s gold.frag alias.frag || fail "--export-glsl wrote another shader than --export-material glsl"
    run 2 --headless --export-glsl --export-material mtl --preset gold --out x.frag
    expect_err 'ask for two formats'
    ;;
  glsl_follows_the_scenes_shading_energy_and_output)
    cat >s.json <<'JSON'
{"format": "phong-session", "version": 3,
 "scene": {"shading": "blinn-phong", "normalize_energy": true, "output": "srgb",
           "materials": {"default": {"name": "Paint */ evil", "Od": [0.1, 0.2, 0.3], "kd": 0.5, "ks": 0.25, "n": 100}}},
 "events": [{"op": "set", "path": "materials.default.n", "value": 64}]}
JSON
    run 0 --headless --export-material glsl --scene s.json --out paint.frag
    validate paint.frag
    expect_in paint.frag 'normalize(L + V)'
    expect_in paint.frag 'encodeSrgb(colour)'
    expect_in paint.frag 'const float n = 64.0;'           # the final scene: after the session's events
    expect_in paint.frag "const float kd = 0.159154937;"   # 0.5 / pi
    expect_in paint.frag "const float ks = 0.716197252;"   # 0.25 (64 + 8) / 8 pi
    expect_in paint.frag 'Paint * / evil'                  # a name cannot end the comment
    ;;
  mtl_block_of_one_material)
    run 0 --headless --export-material mtl --preset gold --out gold.mtl
    expect_in gold.mtl 'newmtl Gold'
    expect_in gold.mtl 'Ns 51.2000008'
    expect_in gold.mtl 'Ks 0.628280997 0.555801988 0.366064996'
    ;;
  options_are_checked_before_any_work)
    run 2 --headless --export-material hlsl --preset gold --out x.frag
    expect_err 'takes glsl, mtl, three, not "hlsl"'
    run 2 --headless --export-material glsl --preset gold
    expect_err 'needs --out FILE'
    run 2 --headless --export-material glsl --preset gold --scene "$tests/sessions/lights.json" --out x.frag
    expect_err 'either one --preset P or --scene S'
    run 2 --headless --export-material glsl --preset gold --material default --out x.frag
    expect_err 'either one --preset P or --scene S'
    run 2 --headless --export-material glsl --scene "$tests/sessions/lights.json" --material nowhere --out x.frag
    expect_err 'has no material "nowhere" \(it has '
    run 2 --headless --export-material glsl --preset missing.json --out x.frag
    expect_err 'missing.json'
    cp "$tests/sessions/lights.json" own.json
    run 2 --headless --export-material glsl --scene own.json --out own.json
    expect_err 'own.json'
    cmp -s own.json "$tests/sessions/lights.json" || fail "the session was overwritten"
    [ ! -e x.frag ] || fail "x.frag was written"
    ;;
  three_json_reads_back_in_threes_material_loader)
    command -v node >/dev/null && [ -d "$tests/js/node_modules/three" ] ||
      { echo "skipped: needs node and tests/js/node_modules (npm ci --prefix tests/js)"; exit 77; }
    cat >p.json <<'JSON'
{"format": "phong-material", "version": 1, "name": "Tinted glass",
 "Oa": [0.1, 0.2, 0.3], "Od": [0.2, 0.5, 0.8], "Os": [1, 0.9, 0.8], "ka": 0.3, "kd": 0.6, "ks": 0.4, "n": 80, "d": 0.5}
JSON
    echo '{"Od": [0.2, 0.5, 0.8], "kd": 0.6, "Os": [1, 0.9, 0.8], "ks": 0.4, "n": 80, "d": 0.5}' >p.expected.json
    run 0 --headless --export-material three --preset p.json --out glass.json
    expect_err 'no ambient colour: ka Oa is kept in userData.phong'
    node "$tests/js/check_three_material.mjs" glass.json p.expected.json || fail "three's MaterialLoader disagrees"
    # Maps from an MTL: map_Kd with -s, bump with -bm; images that do not exist are named where
    # they were looked for, beside the MTL (an absolute path, however the model was named).
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nmtllib m.mtl\nusemtl brick\nf 1/1 2/2 3/3\n' >m.obj
    printf 'newmtl brick\nKd 0.7 0.3 0.2\nKs 0.1 0.1 0.1\nNs 12\nmap_Kd -s 2 3 brick.png\nbump -bm 0.25 brick_height.png\n' >m.mtl
    echo '{"format": "phong-session", "version": 3, "scene": {"model": {"obj": "m.obj"}}, "events": []}' >s.json
    run 0 --headless --export-material three --scene s.json --material brick --out brick.json
    cat >brick.expected.json <<JSON
{"Od": [1, 0.428571433, 0.285714298], "kd": 0.7, "Os": [1, 1, 1], "ks": 0.1, "n": 12, "d": 1,
 "map": {"path": "$PWD/brick.png", "repeat": [2, 3]}, "bumpScale": 0.25}
JSON
    node "$tests/js/check_three_material.mjs" brick.json brick.expected.json || fail "three's MaterialLoader disagrees"
    expect_err 'bumpMap: its image cannot be read'
    # An image that is there goes in as a data URL of its bytes (three's toJSON writes images so),
    # also when it is inside a .glb; a map_Kd of another kind is encoded as PNG, with a note.
    run 0 --headless --render --primitive sphere --size 7x5 --out brick.png
    run 0 --headless --export-material three --scene s.json --material brick --out real.json
    cat >real.expected.json <<JSON
{"Od": [1, 0.428571433, 0.285714298], "kd": 0.7, "Os": [1, 1, 1], "ks": 0.1, "n": 12, "d": 1,
 "map": {"path": "$PWD/brick.png", "repeat": [2, 3], "imageFile": "brick.png", "mimeType": "image/png"}, "bumpScale": 0.25}
JSON
    node "$tests/js/check_three_material.mjs" real.json real.expected.json || fail "three's MaterialLoader disagrees"
    run 0 --headless --export m.glb --model m.obj
    echo '{"format": "phong-session", "version": 3, "scene": {"model": {"obj": "m.glb"}}, "events": []}' >g.json
    run 0 --headless --export-material three --scene g.json --out default.json
    expect_err 'no --material: wrote "default"; the scene also has "brick" \(--material ID picks one\)'
    run 0 --headless --export-material three --scene g.json --material brick --out glb.json
    ! grep -q 'no --material' err.txt || fail "a note for a --material given:\n$(cat err.txt)"
    grep -q "\"url\": \"data:image/png;base64,$(base64 -w0 brick.png)\"" glb.json || fail "the .glb's image is not in the JSON:\n$(head -c 600 glb.json)"
    printf 'P6\n1 1\n255\nabc' >brick.png
    run 0 --headless --export-material three --scene s.json --material brick --out ppm.json
    expect_err 'map: "'"$PWD"'/brick.png" written as PNG \(browsers read PNG and JPEG\)'
    grep -q '"url": "data:image/png;base64,' ppm.json || fail "the PPM is not in the JSON as a PNG:\n$(head -c 600 ppm.json)"
    ;;
  gltf_and_glb_pass_the_khronos_validator)
    command -v node >/dev/null && [ -d "$tests/js/node_modules/gltf-validator" ] ||
      { echo "skipped: needs node and tests/js/node_modules (npm ci --prefix tests/js)"; exit 77; }
    validator="$tests/js/validate_gltf.mjs"
    # A model with three parts and materials; a session with a spot, a sun and a headlight, a
    # textured material (its image made here) and energy normalisation; a primitive.
    cp "$tests/fixtures/obj/three_materials.obj" "$tests/fixtures/obj/three_materials.mtl" .
    run 0 --headless --export parts.gltf --model three_materials.obj
    run 0 --headless --export parts.glb --model three_materials.obj
    printf 'P6\n2 2\n255\n' >grid.ppm && printf '\x10\x80\xf0\xff\x00\x00\x00\xff\x00\x00\x00\xff' >>grid.ppm
    convert grid.ppm grid.png 2>/dev/null || fail "ImageMagick's convert is needed to make the test image"
    cat >s.json <<'JSON'
{"format": "phong-session", "version": 3,
 "scene": {"model": {"primitive": "torus"}, "normalize_energy": true,
           "materials": {"default": {"Od": [0.8, 0.3, 0.2], "ks": 0.3, "n": 90, "d": 0.7,
                                     "map_Kd": {"file": "grid.png", "scale": [2, 3], "offset": [0.25, 0]}}},
           "lights": [{"id": "spot", "kind": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "inner_deg": 10, "outer_deg": 25},
                      {"id": "sun", "kind": "directional", "direction": [-1, -1, -1], "ld": [0.5, 0.4, 0.3]},
                      {"id": "head", "headlight": true, "position": [0.5, 0.5, 0]}]},
 "events": []}
JSON
    run 0 --headless --export lit.gltf --scene s.json
    run 0 --headless --export lit.glb --scene s.json
    run 0 --headless --export sphere.glb --primitive sphere --preset gold
    # A map of a kind glTF cannot hold (the PPM itself) goes in encoded as PNG, in both containers.
    sed 's/grid.png/grid.ppm/' s.json >ppm.json
    run 0 --headless --export ppm.gltf --scene ppm.json
    expect_err 'grid.ppm written as PNG'
    run 0 --headless --export ppm.glb --scene ppm.json
    grep -qE '"mimeType": ?"image/png"' ppm.gltf || fail "the PPM is not in ppm.gltf's buffer as a PNG:\n$(cat ppm.gltf)"
    exports=(parts.gltf parts.glb lit.gltf lit.glb sphere.glb ppm.gltf ppm.glb)
    # The Khronos samples beside the repository, where they are, each exported both ways.
    samples="$tests/../../shared/models/gltf"
    if [ -d "$samples" ]; then
      for f in "$samples"/Box/glTF-Binary/Box.glb "$samples"/BoxTextured/glTF-Embedded/BoxTextured.gltf \
               "$samples"/TextureTransformTest/glTF/TextureTransformTest.gltf "$samples"/SpecularTest/glTF-Binary/SpecularTest.glb; do
        name=$(basename "${f%.*}")
        run 0 --headless --export "sample_$name.glb" --model "$f"
        run 0 --headless --export "sample_$name.gltf" --model "$f"
        exports+=("sample_$name.glb" "sample_$name.gltf")
      done
    fi
    # The cow's texture has a colour profile (iCCP, cHRM), which the validator warns on: exports
    # leave those chunks out.
    cow="$tests/../../shared/models/textured/pytorch3d-cow/cow.obj"
    if [ -f "$cow" ]; then
      run 0 --headless --export cow.glb --model "$cow"
      exports+=(cow.glb)
    fi
    node "$validator" "${exports[@]}" >report.txt || fail "the validator found errors or warnings:\n$(cat report.txt)"
    [ "$(grep -c '"errors":0,"warnings":0' report.txt)" = "${#exports[@]}" ] ||
      fail "not ${#exports[@]} clean reports:\n$(cat report.txt)"
    # The validator can fail: the same file without POSITION's bounds is an error.
    node -e "const f=require('fs');const d=JSON.parse(f.readFileSync('parts.gltf'));delete d.accessors[0].min;f.writeFileSync('broken.gltf',JSON.stringify(d))"
    if node "$validator" broken.gltf >broken.txt; then fail "the validator passed a file without POSITION's min:\n$(cat broken.txt)"; fi
    grep -q 'MESH_PRIMITIVE_ACCESSOR_WITHOUT_BYTESTRIDE\|ACCESSOR_MIN_MISMATCH\|MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS' broken.txt ||
      fail "the validator said something else:\n$(cat broken.txt)"
    ;;
  exports_read_back_in_assimp)
    command -v assimp >/dev/null || { echo "skipped: needs assimp (assimp-utils)"; exit 77; }
    cp "$tests/fixtures/obj/three_materials.obj" "$tests/fixtures/obj/three_materials.mtl" .
    run 0 --headless --export back.obj --model three_materials.obj
    run 0 --headless --export back.gltf --model three_materials.obj
    # assimp's own count of what the editor reads from the fixture.
    assimp info three_materials.obj >source.txt 2>&1 || fail "assimp cannot read the fixture:\n$(cat source.txt)"
    faces=$(sed -n 's/^Faces: *//p' source.txt) meshes=$(sed -n 's/^Meshes: *//p' source.txt)
    for f in back.obj back.gltf; do
      assimp info "$f" >info.txt 2>&1 || fail "assimp cannot read $f:\n$(cat info.txt)"
      grep -qE "^Faces: +$faces\$" info.txt || fail "$f: assimp counts other faces than the source's $faces:\n$(cat info.txt)"
      grep -qE "^Meshes: +$meshes\$" info.txt || fail "$f: assimp sees other than the source's $meshes parts:\n$(cat info.txt)"
      for part in Left Middle Right Floor; do
        grep -qE "^ +[0-9]+ \($part\): " info.txt || fail "$f: assimp lacks part $part:\n$(cat info.txt)"
      done
      for m in red_paint green_paint blue_paint concrete; do
        grep -q "'$m'" info.txt || fail "$f: assimp lacks material $m:\n$(cat info.txt)"
      done
    done
    # The MTL's values as the editor's conversion says (Kd = kd Od of the fixture's red paint).
    grep -q '^Kd 0.800000012 0.100000001 0.100000001$' back.mtl || fail "back.mtl:\n$(cat back.mtl)"
    ;;
  scene_export_options_are_checked_before_any_work)
    cp "$tests/fixtures/obj/three_materials.obj" "$tests/fixtures/obj/three_materials.mtl" .
    run 2 --headless --export out.fbx --model three_materials.obj
    expect_err 'must end in .gltf, .glb or .obj'
    run 2 --headless --export out.gltf --model missing.obj
    expect_err 'missing.obj'
    [ ! -e out.gltf ] && [ ! -e out.bin ] || fail "a refused export wrote files"
    run 2 --headless --export three_materials.obj --model three_materials.obj
    expect_err 'an input of this run'
    run 2 --headless --export three_materials.gltf --model three_materials.obj --scene "$tests/sessions/lights.json"
    expect_err '--model or --scene, not both'
    mkdir folder.gltf
    run 2 --headless --export folder.gltf --primitive cube
    expect_err 'folder.gltf: not a regular file'
    cmp -s three_materials.obj "$tests/fixtures/obj/three_materials.obj" || fail "the model was overwritten"
    ;;
  broken_gltf_models_are_refused_by_name)
    printf '{"asset": {"version": "2.0"}, "buffers": [{"byteLength": 36, "uri": "gone.bin"}]}' >gone.gltf
    run 2 --headless --render --model gone.gltf --out x.png
    expect_err 'gone.gltf: not a readable glTF file: .*gone.bin'
    printf 'glTF\x02\x00\x00\x00' >short.glb
    run 2 --headless --render --model short.glb --out x.png
    expect_err 'short.glb: is shorter than a GLB header'
    mkfifo pipe.gltf
    run 2 --headless --render --model pipe.gltf --out x.png
    expect_err 'pipe.gltf.*not a regular file \(a FIFO\)'
    [ ! -e x.png ] || fail "x.png was written"
    ;;
  three_phong_difference_is_computed_from_threes_own_shader)
    command -v node >/dev/null && [ -d "$tests/js/node_modules/three" ] ||
      { echo "skipped: needs node and tests/js/node_modules (npm ci --prefix tests/js)"; exit 77; }
    # docs/command-line.md's table: the script checks its model of three against three's shader chunks first.
    node "$tests/js/three_phong_difference.mjs" >diff.txt 2>&1 || fail "the comparison refused:\n$(cat diff.txt)"
    [ "$(grep -c '"diffuse_ratio":0.3183' diff.txt)" = 4 ] || fail "three's diffuse is not 1/pi of equation (7)'s:\n$(cat diff.txt)"
    grep -q '"material":"Gold","diffuse_ratio":0.3183,"specular_peak_ratio":1.712' diff.txt || fail "Gold's figures changed:\n$(cat diff.txt)"
    ;;
  an_exported_scene_renders_as_the_scene_did)
    # Where export meets --render: the model exported and opened again draws the image it drew
    # (materials, ambient terms, lights and their places come back; only float rounding differs).
    command -v compare >/dev/null || { echo "skipped: needs ImageMagick's compare"; exit 77; }
    cp "$tests/fixtures/obj/three_materials.obj" "$tests/fixtures/obj/three_materials.mtl" .
    run 0 --headless --render --model three_materials.obj --size 160x120 --out before.png
    for f in again.glb again.gltf again.obj; do
      run 0 --headless --export "$f" --model three_materials.obj
      run 0 --headless --render --model "$f" --size 160x120 --out "$f.png"
      differ=$(compare -metric AE -fuzz 1% before.png "$f.png" diff.png 2>&1) || true
      [ "${differ%% *}" -le 10 ] || fail "$f draws $differ pixels (of 19200) more than 1% off the scene it was exported from"
    done
    ;;
  gltfpack_packed_samples_draw_as_their_originals)
    run_seconds=100 # a render of the sofa under AddressSanitizer
    # A program nobody here wrote packs the shared Khronos samples as a real pipeline does
    # (gltfpack's defaults: KHR_mesh_quantization, its texture coordinates dequantized by
    # KHR_texture_transform, meshes merged; and with -cc, EXT_meshopt_compression); each packed
    # file draws as its original within 1/255 on average (pixels on the silhouette move with the
    # quantized positions).
    command -v gltfpack >/dev/null || { echo "skipped: needs gltfpack (Debian's package)"; exit 77; }
    command -v compare >/dev/null || { echo "skipped: needs ImageMagick's compare"; exit 77; }
    samples="$tests/../../shared/models/gltf"
    [ -d "$samples" ] || { echo "skipped: needs ../shared/models/gltf"; exit 77; }
    for name in Box BoxTextured MetalRoughSpheresNoTextures TextureTransformTest SpecularTest GlamVelvetSofa; do
      original=$(sample_file "$samples" "$name") || continue
      run 0 --headless --render --model "$original" --size 128x128 --out "$name.png"
      # Quantized (the default), then compressed too (-cc: EXT_meshopt_compression).
      for packing in packed compressed; do
        flags=(); [ $packing = compressed ] && flags=(-cc)
        gltfpack -i "$original" -o "$name.$packing.glb" "${flags[@]}" >pack.txt 2>&1 || fail "gltfpack could not pack $name:\n$(cat pack.txt)"
        grep -q KHR_mesh_quantization "$name.$packing.glb" || fail "gltfpack did not quantize $name"
        [ $packing = packed ] || grep -q EXT_meshopt_compression "$name.$packing.glb" || fail "gltfpack -cc did not compress $name"
        draws_as_its_original "$name" $packing
      done
    done
    ;;
  gltf_transform_compressed_samples_draw_as_their_originals)
    run_seconds=100
    # Another pipeline nobody here wrote: @gltf-transform/cli (npm, pinned in tests/js) compresses
    # the shared samples with Draco (KHR_draco_mesh_compression, its default 14-bit positions)
    # and quantizes them (KHR_mesh_quantization); each draws as its original within 1/255 on average.
    gltf_transform="$tests/js/node_modules/.bin/gltf-transform"
    command -v node >/dev/null && [ -x "$gltf_transform" ] ||
      { echo "skipped: needs node and tests/js/node_modules (npm ci --prefix tests/js)"; exit 77; }
    command -v compare >/dev/null || { echo "skipped: needs ImageMagick's compare"; exit 77; }
    samples="$tests/../../shared/models/gltf"
    [ -d "$samples" ] || { echo "skipped: needs ../shared/models/gltf"; exit 77; }
    for name in Box BoxTextured MetalRoughSpheresNoTextures VertexColorTest SpecularTest; do
      original=$(sample_file "$samples" "$name") || continue
      run 0 --headless --render --model "$original" --size 128x128 --out "$name.png"
      for packing in draco quantize; do
        "$gltf_transform" $packing "$original" "$name.$packing.glb" >pack.txt 2>&1 ||
          fail "gltf-transform $packing could not pack $name:\n$(cat pack.txt)"
        extension=KHR_draco_mesh_compression; [ $packing = quantize ] && extension=KHR_mesh_quantization
        grep -q $extension "$name.$packing.glb" || fail "gltf-transform $packing did not write $extension for $name"
        draws_as_its_original "$name" $packing
      done
    done
    ;;
  *) fail "no such case" ;;
esac
echo "ok $case_name"
