#!/usr/bin/env bash
# --export-material, one case per run (ctest names each), each in its own temporary folder:
#   export_cli.sh CASE PHONG_EDITOR TESTS_DIR
# The GLSL cases compile what was written with Khronos' glslangValidator (glslang-tools, which the
# test command installs; without it they exit 77: skipped).
. "$(dirname "$0")/cli_case.sh"
expect_in() { grep -qF -- "$2" "$1" || fail "$1 lacks '$2':\n$(cat "$1")"; }
validate() {
  command -v glslangValidator >/dev/null || { echo "skipped: needs glslangValidator (glslang-tools)"; exit 77; }
  glslangValidator -S frag "$1" >glslang.txt 2>&1 || fail "glslangValidator refused $1:\n$(cat glslang.txt)\n$(cat -n "$1")"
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
    # Maps from an MTL: map_Kd with -s, bump with -bm; images that do not exist keep the path as written.
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nmtllib m.mtl\nusemtl brick\nf 1/1 2/2 3/3\n' >m.obj
    printf 'newmtl brick\nKd 0.7 0.3 0.2\nKs 0.1 0.1 0.1\nNs 12\nmap_Kd -s 2 3 brick.png\nbump -bm 0.25 brick_height.png\n' >m.mtl
    echo '{"format": "phong-session", "version": 3, "scene": {"model": {"obj": "m.obj"}}, "events": []}' >s.json
    run 0 --headless --export-material three --scene s.json --material brick --out brick.json
    cat >brick.expected.json <<JSON
{"Od": [1, 0.428571433, 0.285714298], "kd": 0.7, "Os": [1, 1, 1], "ks": 0.1, "n": 12, "d": 1,
 "map": {"path": "brick.png", "repeat": [2, 3]}, "bumpScale": 0.25}
JSON
    node "$tests/js/check_three_material.mjs" brick.json brick.expected.json || fail "three's MaterialLoader disagrees"
    ;;
  *) fail "no such case" ;;
esac
echo "ok $case_name"
