#!/usr/bin/env bash
# The command line against hostile paths and flags, one case per run (ctest names each):
#   hostile_cli.sh CASE PHONG_EDITOR TESTS_DIR
# Each case works in its own temporary folder; device nodes and FIFOs are made there (mknod needs
# root: those cases exit 77, which ctest reports as skipped). Never touches a path outside it.
. "$(dirname "$0")/cli_case.sh"
need_root() { [ "$(id -u)" -eq 0 ] || { echo "skipped: needs root for mknod"; exit 77; }; }
session=$tests/sessions/lights.json

case $case_name in
  out_device_untouched)
    need_root
    mknod null c 1 3
    run 2 --headless --render --primitive cube --size 16x16 --out null
    expect_err "null: not a regular file \(a character device\); not replaced"
    [ -c null ] || fail "the device node was replaced"
    ;;
  out_fifo_untouched)
    mkfifo pipe.png
    run 2 --headless --render --primitive cube --size 16x16 --out pipe.png
    expect_err "pipe.png: not a regular file \(a FIFO\)"
    [ -p pipe.png ] || fail "the FIFO was replaced"
    ;;
  out_folder_for_render)
    mkdir shot.png
    run 2 --headless --render --primitive cube --size 16x16 --out shot.png
    expect_err "shot.png: not a regular file \(a folder\)"
    ;;
  out_link_followed)
    mkdir real && echo old >real/shot.png && chmod 600 real/shot.png && ln -s real/shot.png link.png
    run 0 --headless --render --primitive cube --size 16x16 --out link.png
    [ -L link.png ] || fail "the link was replaced by a file"
    [ "$(head -c 4 real/shot.png | tail -c 3)" = PNG ] || fail "the link's target is not the new PNG"
    [ "$(stat -c %a real/shot.png)" = 600 ] || fail "permissions not kept: $(stat -c %a real/shot.png)"
    ;;
  replay_out_is_a_file)
    echo x >out
    run 2 --headless --replay "$session" --out out
    expect_err "out: --out: exists and is not a folder"
    ;;
  fifo_session_refused)
    mkfifo s.json
    run 2 --headless --replay s.json --out o
    expect_err "s.json: not a regular file \(a FIFO\)"
    [ ! -e o ] || fail "an output folder was made"
    ;;
  fifo_model_named_in_session)
    mkfifo m.obj
    printf '{"format":"phong-session","version":1,"events":[{"op":"load_model","model":{"obj":"m.obj"}}]}' >s.json
    run 2 --headless --replay s.json --out o
    expect_err "m.obj is not a regular file \(a FIFO\)"
    ;;
  device_model_refused)
    need_root
    mknod zero.obj c 1 5
    run 2 --headless --render --model zero.obj --size 16x16 --out x.png
    expect_err "zero.obj: not a regular file \(a character device\)"
    ;;
  fifo_preset_refused)
    mkfifo p.json
    run 2 --headless --render --preset p.json --size 16x16 --out x.png
    expect_err "p.json: not a regular file \(a FIFO\)"
    ;;
  msaa_over_the_gl_limit)
    run 2 --headless --render --msaa 200 --size 16x16 --out x.png
    expect_err "--msaa 200: more than this GL's maximum of [0-9]+ samples \(GL_MAX_SAMPLES\)"
    [ ! -e x.png ] || fail "an image was written"
    ;;
  msaa_negative)
    run 2 --headless --render --msaa -3 --size 16x16 --out x.png
    expect_err "--msaa"
    ;;
  size_over_the_gl_limit)
    run 2 --headless --render --size 16384x16384 --out x.png
    expect_err "--size 16384x16384: (larger than|needs about)"
    ;;
  max_fraction_nan)
    run 2 --headless --replay "$session" --out o --expect "$tests/goldens/lights" --max-fraction nan
    expect_err "--max-fraction: not a finite number"
    ;;
  frames_bounded)
    run 2 --headless --bench --model "$tests/fixtures/obj/cube_no_normals.obj" --frames 2147483647
    expect_err "--frames"
    ;;
  expect_folder_missing)
    run 2 --headless --replay "$session" --out o --expect missing-goldens
    expect_err "missing-goldens: --expect: no such folder"
    ;;
  out_is_expect_refused)
    cp -r "$tests/goldens/lights" goldens
    before=$(md5sum goldens/* | md5sum)
    run 2 --headless --replay "$session" --out goldens --expect ./goldens/
    expect_err "--out and --expect are the same folder"
    [ "$(md5sum goldens/* | md5sum)" = "$before" ] || fail "the goldens were changed"
    ;;
  quiet_prints_errors_only)
    printf '{"format":"phong-session","version":1,"sparkle":1,"events":[]}' >s.json
    run 0 --headless --replay s.json --out o --size 16x16
    expect_err "warning: .*sparkle: unknown key"
    run 0 --headless --replay s.json --out o --size 16x16 --quiet
    [ ! -s err.txt ] || fail "--quiet printed: $(cat err.txt)"
    ;;
  escapes_control_characters)
    printf '{"format":"phong-session","version":1,"scene":{"shading":"\\u001b[2J\\u0007evil"}}' >s.json
    run 2 --headless --replay s.json --out o
    if grep -q $'\x1b' err.txt || grep -q $'\x07' err.txt; then fail "raw control characters echoed"; fi
    expect_err '\\x1b\[2J\\x07evil'
    ;;
  escapes_file_names)
    run 2 --headless --replay $'\x1b]0;owned\x07.json' --out o
    if grep -q $'\x1b' err.txt; then fail "a file name's ESC was echoed raw"; fi
    expect_err '\\x1b\]0;owned\\x07\.json: no such file'
    ;;
  a_line_feed_in_an_outputs_name_stays_on_one_line)
    # What a script reads from stdout is one line per file written, whatever the file is called.
    run 0 --headless --export $'a\nb.gltf' --primitive sphere
    [ "$(wc -l <out.txt)" = 1 ] || fail "the export's name added a line:\n$(cat -A out.txt)"
    grep -qF 'wrote a\x0ab.gltf' out.txt || fail "not the escaped name:\n$(cat -A out.txt)"
    grep -qF '"uri": "a%0Ab.bin"' $'a\nb.gltf' || fail "the buffer's URI is not percent-encoded:\n$(cat $'a\nb.gltf')"
    run 0 --headless --render --primitive sphere --size 16x16 --out $'c\nd.png'
    [ "$(wc -l <out.txt)" = 1 ] || fail "the render's name added a line:\n$(cat -A out.txt)"
    run 0 --headless --export-material mtl --preset gold --out $'e\nf.mtl'
    [ "$(wc -l <out.txt)" = 1 ] || fail "the material export's name added a line:\n$(cat -A out.txt)"
    ;;
  long_values_cut)
    python3 -c "import json; print(json.dumps({'format':'phong-session','version':1,'scene':{'shading':'x'*1000000}}))" >s.json
    run 2 --headless --replay s.json --out o
    [ "$(wc -c <err.txt)" -lt 1000 ] || fail "a 1 MB value was echoed: $(wc -c <err.txt) bytes"
    ;;
  version_does_not_wrap)
    printf '{"format":"phong-session","version":4294967297}' >s.json
    run 2 --headless --replay s.json --out o
    expect_err "version: 4294967297 is too large"
    ;;
  deep_nesting_refused)
    python3 -c "print('{\"format\":\"phong-session\",\"version\":1,\"events\":[{\"op\":\"set\",\"path\":\"material.kd\",\"value\":' + '['*1000000 + ']'*1000000 + '}]}')" >s.json
    run 2 --headless --replay s.json --out o
    expect_err "s.json: events\[0\]\.value.*nested more than 64 deep"
    ;;
  xz_quad_is_framed)
    run 0 --headless --render --model "$tests/fixtures/obj/quad_xz.obj" --size 64x64 --out q.png
    if grep -q "no pixel of the model" err.txt; then fail "the floor quad was seen edge-on: $(cat err.txt)"; fi
    run 0 --headless --render --model "$tests/fixtures/obj/quad_xz.obj" --size 64x64 --camera front --out f.png
    expect_err "f.png: no pixel of the model is in view"
    ;;
  extreme_coordinates_framed)
    for model in huge_1e30 tiny_1e-30; do
      run 0 --headless --render --model "$tests/fixtures/obj/$model.obj" --size 64x64 --camera front --out $model.png
      if grep -q "no pixel of the model" err.txt; then fail "$model rendered blank"; fi
    done
    ;;
  camera_option_checked)
    run 2 --headless --render --primitive cube --size 16x16 --camera sideways --out x.png
    expect_err "--camera \"sideways\": expected front, three-quarter, top or eye=x,y,z"
    run 0 --headless --render --primitive cube --size 16x16 --camera eye=3,2,1 --out x.png
    run 0 --headless --render --primitive cube --size 16x16 --camera top --out x.png
    ;;
  analysis_options_checked)
    run 2 --headless --replay "$session" --out out --inspect 3x4
    expect_err "--inspect \"3x4\": expected X,Y"
    run 2 --headless --replay "$session" --out out2 --size 32x32 --inspect 32,0
    expect_err "--inspect 32,0: outside the 32x32 image"
    [ -e out2 ] && fail "an --inspect outside the image wrote a folder"
    run 2 --headless --lobe --shading phong --out lobe.csv
    expect_err "--lobe needs one --preset"
    run 2 --headless --lobe --preset missing.json --shading phong --out lobe.csv
    expect_err "missing.json"
    mkfifo fifo.json
    run 2 --headless --lobe --preset fifo.json --shading phong --out lobe.csv
    expect_err "fifo.json: not a regular file"
    run 2 --headless --lobe --preset "$tests/fuzz/corpus/preset/gold.json" --shading gouraud --out lobe.csv
    expect_err "--shading gouraud"
    run 2 --headless --render --primitive sphere --size 16x16 --compare missing.json --out s.png
    expect_err "missing.json"
    run 2 --headless --render --primitive sphere --size 16x16 --compare "$tests/fuzz/corpus/preset/gold.json" --split 1.5 --out s.png
    expect_err "--split"
    [ -e s.png ] && fail "a refused --compare wrote its image"
    ;;
  fit_options_checked)
    run 2 --headless --fit --primitive sphere --out f.json
    expect_err "--fit needs --ref REF.png"
    mkfifo ref.png
    run 2 --headless --fit --ref ref.png --primitive sphere --out f.json
    expect_err "ref.png: not a regular file \(a FIFO\)"
    run 0 --headless --render --primitive sphere --size 48x40 --out real.png
    run 2 --headless --fit --ref real.png --size 64x64 --primitive sphere --out f.json
    expect_err "the reference is 48x40, not the --size 64x64"
    run 2 --headless --fit --ref real.png --primitive sphere --material nosuch --out f.json
    expect_err "--material \"nosuch\": the scene has no such material \(it has default\)"
    mkdir f.json
    run 2 --headless --fit --ref real.png --primitive sphere --out f.json
    [ -d f.json ] || fail "the folder named by --out was replaced"
    run 0 --headless --fit --ref real.png --primitive sphere --out fitted.json
    grep -q '"rmse"' out.txt || fail "no JSON line: $(cat out.txt)"
    grep -q '"phong-material"' fitted.json || fail "the fitted preset is not a phong-material"
    ;;
  out_is_an_input_refused)
    run 0 --headless --render --primitive sphere --size 24x24 --out ref.png
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >m.obj
    cp "$tests/fuzz/corpus/preset/gold.json" p.json
    ln -s p.json alias.json
    cp ref.png mask.png
    for args in "--render --model m.obj --out m.obj" "--render --primitive sphere --preset p.json --out p.json" \
                "--render --primitive sphere --preset default=p.json --out p.json" \
                "--render --primitive sphere --compare p.json --out alias.json" "--lobe --preset p.json --shading phong --out p.json" \
                "--fit --ref ref.png --primitive sphere --out ref.png" "--fit --ref ref.png --mask mask.png --primitive sphere --out mask.png"; do
      before=$(md5sum m.obj p.json ref.png mask.png)
      # shellcheck disable=SC2086
      run 2 --headless $args
      expect_err "an input of this run"
      [ "$before" = "$(md5sum m.obj p.json ref.png mask.png)" ] || fail "an input was changed by: $args"
    done
    ;;
  outputs_never_replace_what_the_scene_reads)
    # Issue 38: every file a command writes, companions and snapshots too, against every file
    # the scene is drawn from (the model's buffers, MTL and textures, a session's model).
    run 0 --headless --render --primitive sphere --size 16x16 --out wall.png
    printf 'mtllib out.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl w\nf 1/1 2/2 3/3\n' >m.obj
    printf 'newmtl w\nKd 1 1 1\nmap_Kd wall.png\n' >out.mtl
    run 0 --headless --export Box.gltf --primitive cube
    mv Box.bin Box0.bin && sed -i 's/"Box.bin"/"Box0.bin"/' Box.gltf
    echo '{"format": "phong-session", "version": 3, "scene": {"model": {"obj": "Box.gltf"}}, "events": []}' >s.json
    echo '{"format": "phong-session", "version": 3, "scene": {"model": {"obj": "m.obj"}}, "events": [{"op": "snapshot", "name": "wall"}]}' >r.json
    for args in "--export Box0.gltf --model Box.gltf" "--render --model m.obj --size 16x16 --out wall.png" \
                "--export Box.gltf --scene s.json" "--export out.obj --model m.obj" "--replay r.json --size 16x16 --out ."; do
      before=$(md5sum wall.png m.obj out.mtl Box.gltf Box0.bin)
      # shellcheck disable=SC2086
      run 2 --headless $args
      expect_err "which the scene is drawn from; choose another output|an input of this run"
      [ "$before" = "$(md5sum wall.png m.obj out.mtl Box.gltf Box0.bin)" ] || fail "a file the scene reads was changed by: $args"
    done
    run 0 --headless --render --model Box.gltf --size 16x16 --out box.png
    run 0 --headless --replay r.json --size 16x16 --out snapshots
    [ -f snapshots/wall.png ] || fail "the snapshot elsewhere was not written"
    ;;
  builtin_presets_by_name)
    run 0 --headless --render --primitive sphere --size 32x32 --preset Ruby --out ruby.png
    run 0 --headless --render --primitive sphere --size 32x32 --preset "black plastic" --compare gold --out split.png
    run 0 --headless --lobe --preset Gold --shading phong --out lobe.csv
    run 0 --headless --fit --ref ruby.png --primitive sphere --preset Jade --out fitted.json
    run 2 --headless --render --primitive sphere --size 32x32 --preset Rubyy --out x.png
    expect_err "Rubyy: no such file, nor a built-in preset \(Brass, Bronze, "
    printf '{"format": "phong-session", "version": 3, "events": [{"op": "load_preset", "material": "default", "file": "Emerald"}, {"op": "snapshot", "name": "s"}]}' >s.json
    run 0 --headless --replay s.json --out replay --size 16x16
    ;;
  empty_and_case_options)
    run 2 --headless --fit --ref x.png --primitive sphere --material "" --out f.json
    expect_err "--material is empty"
    run 2 --headless --replay "$tests/sessions/lights.json" --out o --inspect ""
    expect_err "--inspect is empty"
    run 0 --headless --lobe --preset Gold --shading phong --out lobe.PNG
    [ "$(head -c 4 lobe.PNG | tail -c 3)" = PNG ] || fail "--out lobe.PNG is not a PNG"
    run 0 --headless --render --primitive cube --size 16x16 --split 0.3 --inspect 1,1 --out c.png
    expect_err "warning: --inspect has no meaning for --render; ignored"
    run 0 --headless --replay "$tests/sessions/lights.json" --out r --size 16x16 --split 0.3
    expect_err "warning: --split has no meaning for --replay; ignored"
    ;;
  fit_says_when_not_to_trust_it)
    run 0 --headless --render --primitive sphere --size 96x96 --preset Ruby --out ruby.png
    run 0 --headless --fit --ref ruby.png --primitive sphere --out same.json
    grep -q '"warning":null' out.txt || fail "a fit of the reference's own scene warned: $(cat out.txt)"
    run 0 --headless --fit --ref ruby.png --primitive cube --out cube.json
    grep -q '"warning":"the reference.s silhouette differs' out.txt || fail "no silhouette warning: $(cat out.txt)"
    expect_err "ruby.png: the reference's silhouette differs"
    # The right model and camera, other lights: the error is far above an 8-bit image's rounding.
    printf '{"format": "phong-session", "version": 3, "events": []}' >plain.json
    printf '{"format": "phong-session", "version": 3, "events": [{"op": "set", "path": "lights.key.ld", "value": [0.2, 0.2, 1]}]}' >blue.json
    run 0 --headless --render --scene plain.json --size 96x96 --preset Ruby --out plain.png
    run 0 --headless --fit --ref plain.png --scene blue.json --out blue-fit.json
    grep -q '"warning":"the fit.s error' out.txt || fail "no error warning: $(cat out.txt)"
    ;;
  fit_of_a_large_reference_is_bounded)
    run 0 --headless --render --primitive sphere --size 2100x2100 --preset Ruby --out big.png
    run 0 --headless --fit --ref big.png --primitive sphere --out big-fit.json
    grep -q '"scaled_by":3' out.txt || fail "not scaled: $(cat out.txt)"
    grep -q '"warning":null' out.txt || fail "a scaled fit warned: $(cat out.txt)"
    ;;
  same_named_parts_are_named_in_linear_time)
    # 40,000 primitives of one mesh on one node, so 40,000 parts of one name: " (2)" to
    # " (40000)" were found by trying every number from 2 (quadratic: over a minute), now one each.
    node -e '
      const n = 40000, bin = Buffer.alloc(48);
      [0, 0, 0, 1, 0, 0, 0, 1, 0].forEach((v, i) => bin.writeFloatLE(v, 4 * i));
      [0, 1, 2].forEach((v, i) => bin.writeUInt16LE(v, 36 + 2 * i));
      const primitive = {attributes: {POSITION: 0}, indices: 1};
      require("fs").writeFileSync("same.gltf", JSON.stringify({asset: {version: "2.0"},
        buffers: [{byteLength: 48, uri: "data:application/octet-stream;base64," + bin.toString("base64")}],
        bufferViews: [{buffer: 0, byteOffset: 0, byteLength: 36}, {buffer: 0, byteOffset: 36, byteLength: 6}],
        accessors: [{bufferView: 0, componentType: 5126, count: 3, type: "VEC3", min: [0, 0, 0], max: [1, 1, 0]},
                    {bufferView: 1, componentType: 5123, count: 3, type: "SCALAR"}],
        meshes: [{name: "m", primitives: Array(n).fill(primitive)}], nodes: [{name: "n", mesh: 0}]}));' ||
      { echo "skipped: needs node to write the file"; exit 77; }
    run 0 --headless --export same.obj --model same.gltf
    grep -q '^g .*(40000)$\|^o .*(40000)$' same.obj || fail "no part named ... (40000):\n$(grep -m3 '^[go] ' same.obj)"
    ;;
  unknown_part_assignment_warned)
    printf '{"format": "phong-session", "version": 3, "scene": {"model": {"obj": "%s"}}, "events": [{"op": "set", "path": "model.assign.Nope", "value": "default"}, {"op": "set", "path": "model.assign.Left", "value": "default"}]}' \
      "$tests/fixtures/obj/three_materials.obj" >s.json
    run 0 --headless --replay s.json --out o --size 16x16
    expect_err 'events\[0\]: model.assign names the part "Nope", which .*three_materials.obj does not have'
    grep -q '"Left"' err.txt && fail "an existing part was warned about"
    ;;
  no_display_still_is_private)
    mkdir tmp
    ln -s "$work/victim.txt" tmp/phong-editor-default-scene.png
    echo precious >victim.txt
    DISPLAY= WAYLAND_DISPLAY= TMPDIR="$work/tmp" run 3 --fresh
    [ "$(cat victim.txt)" = precious ] || fail "the planted link's target was overwritten"
    still=$(grep -o "$work/tmp/phong-editor-[A-Za-z0-9]*/default-scene.png" err.txt out.txt | head -1 | cut -d: -f2-)
    [ -n "$still" ] || still=$(ls "$work"/tmp/phong-editor-*/default-scene.png 2>/dev/null | head -1)
    [ -f "$still" ] || fail "no still written: $(cat out.txt err.txt)"
    [ "$(stat -c %a "$(dirname "$still")")" = 700 ] || fail "the still's folder is not the user's alone"
    ;;
  bad_textures_still_render)
    # A missing map, one that is no image, a FIFO and a folder as maps: the model opens and
    # renders, and each problem is one warning naming the material, the map and the file.
    mkfifo pipe.png
    mkdir folder.png
    printf 'garbage' >broken.png
    printf 'newmtl m\nKd 1 1 1\nmap_Kd nothere.png\nmap_Ks broken.png\nmap_Ka pipe.png\nmap_Ns folder.png\n' >m.mtl
    printf 'mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nusemtl m\nf 1/1 2/2 3/3\n' >t.obj
    run 0 --headless --render --model t.obj --out o.png --size 32x32
    [ -f o.png ] || fail "no image"
    expect_err 'material "m": map_Kd ".*nothere.png": no such file; drawn without it'
    expect_err 'material "m": map_Ks ".*broken.png": not a readable image'
    expect_err 'material "m": map_Ka ".*pipe.png": .*not a regular file \(a FIFO\)'
    expect_err 'material "m": map_Ns ".*folder.png": .*not a regular file'
    [ "$(grep -c nothere.png err.txt)" -eq 1 ] || fail "the missing file was reported more than once:\n$(cat err.txt)"
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "PASS $case_name"
