#!/usr/bin/env bash
# Our renderer beside three.js, a peer nobody here wrote, on the shared Khronos glTF samples under
# the shared HDRs (tests/js/side_by_side.sh draws both; tests/js/README.md), one case per run:
#   peer_cli.sh CASE PHONG_EDITOR TESTS_DIR
# Skipped (exit 77) without ../shared, Debian's chromium, or tests/js's npm packages.
. "$(dirname "$0")/cli_case.sh"
shared="$tests/../../shared"
[ -d "$shared/models/gltf" ] && [ -d "$shared/environments" ] || { echo "skipped: needs ../shared (models/gltf, environments)"; exit 77; }
command -v node >/dev/null && [ -d "$tests/js/node_modules/puppeteer-core" ] && [ -d "$tests/js/node_modules/three" ] ||
  { echo "skipped: needs node and tests/js/node_modules (npm ci --prefix tests/js)"; exit 77; }
[ -x "${CHROMIUM:-/usr/bin/chromium}" ] || { echo "skipped: needs chromium (Debian's package)"; exit 77; }
samples="$shared/models/gltf"

# compare ENVIRONMENT MODEL...: side_by_side.sh's lines into compare.txt.
compare() {
  local environment=$1; shift
  bash "$tests/js/side_by_side.sh" "$editor" images "$environment" "$@" >compare.txt 2>err.txt ||
    fail "the side-by-side did not run:\n$(cat err.txt)"
  echo "under $(basename "$environment"): NAME delta_e delta_median_L ours_median_L three_median_L"
  cat compare.txt
}
# within LIMIT: every line's colour difference (CIE76, of the mean over the model) and median
# lightness difference are at most LIMIT.
within() {
  awk -v limit="$1" '{ if ($2 > limit || $3 > limit || -$3 > limit) { print; bad = 1 } } END { exit bad }' compare.txt >over.txt ||
    fail "differs from three.js by more than $1 (delta E or median L):\n$(cat over.txt)"
}

case $case_name in
  gltf_samples_look_as_in_three_under_an_hdr)
    # What equation (7) draws of a base colour, a metal, a texture and its transform, lit by a
    # room (lebombo) and a sunny square (piazza_bologni): within 6 CIELAB units of three.js
    # (measured 0.9 to 5.5, docs/lights-and-environment.md's peer table). The samples issue 37 is about (vertex colours,
    # KHR_materials_specular's textures, the sofa's sheen and textures) are not asserted here.
    for environment in lebombo_1k piazza_bologni_1k; do
      compare "$shared/environments/$environment.hdr" "$samples/Box/glTF-Binary/Box.glb" \
        "$samples/BoxTextured/glTF-Binary/BoxTextured.glb" \
        "$samples/MetalRoughSpheresNoTextures/glTF-Binary/MetalRoughSpheresNoTextures.glb" \
        "$samples/TextureTransformTest/glTF/TextureTransformTest.gltf"
      [ "$(wc -l <compare.txt)" -eq 4 ] || fail "expected 4 comparisons:\n$(cat compare.txt)"
      within 6
    done
    ;;
  a_metal_roughness_texture_looks_as_in_three)
    # The material most real assets carry: factors at 1, metal and roughness painted in a
    # metallicRoughnessTexture (tests/js/make_metal_rough_sphere.mjs: bands of metal and paint,
    # rough to smooth), drawn per texel. Measured 2.2 / -1.7 (lebombo), 3.1 / -1.0 (piazza); with
    # the texture left out, the glTF default metallicFactor 1 made the whole sphere a mirror.
    node "$tests/js/make_metal_rough_sphere.mjs" sphere.glb || fail "could not make the sphere"
    for environment in lebombo_1k piazza_bologni_1k; do
      compare "$shared/environments/$environment.hdr" sphere.glb
      [ "$(wc -l <compare.txt)" -eq 1 ] || fail "expected 1 comparison:\n$(cat compare.txt)"
      within 6
    done
    ;;
  an_alpha_mask_cuts_as_in_three)
    # The painted sphere cut by its base colour's alpha (alphaMode MASK, alphaCutoff 0.5, both
    # sides drawn): bands of holes and, in the others, alpha from 0.3 to 1, opaque from 0.5 on.
    # three.js's alphaTest cuts where ours does: measured 1.7 / -1.7 (lebombo), 2.8 / -0.2
    # (piazza). Seen failing: drawn blended, as MASK was before, 32.6 / -25.0 and 26.7 / -15.4.
    node "$tests/js/make_metal_rough_sphere.mjs" masked.glb --masked || fail "could not make the sphere"
    for environment in lebombo_1k piazza_bologni_1k; do
      compare "$shared/environments/$environment.hdr" masked.glb
      [ "$(wc -l <compare.txt)" -eq 1 ] || fail "expected 1 comparison:\n$(cat compare.txt)"
      within 6
    done
    ;;
  vertex_colours_look_as_in_three)
    # The VertexColorTest sample: its upper row's ticks are drawn only where COLOR_0 multiplies the
    # base colour (crosses show otherwise). Within the issue's 10 (measured 9.6 / 0.8 under lebombo,
    # 3.4 / 2.5 under the piazza; 18.6 / 12.9 and 17.5 / 10.1 with the colours left out): what is
    # left is the board's blue, brighter in three by its Fresnel reflection of the room.
    for environment in lebombo_1k piazza_bologni_1k; do
      compare "$shared/environments/$environment.hdr" "$samples/VertexColorTest/glTF-Binary/VertexColorTest.glb"
      [ "$(wc -l <compare.txt)" -eq 1 ] || fail "expected 1 comparison:\n$(cat compare.txt)"
      within 10
    done
    ;;
  pbr_samples_look_as_in_three_but_for_sheen)
    # Issue 37's real assets: EmissiveStrengthTest (emissiveFactor times
    # KHR_materials_emissive_strength, lit by nothing, beside base colour textures) and
    # GlamVelvetSofa (its navy from KHR_materials_specular's specularColorFactor over a near-black
    # base, normal and occlusion textures, KHR_materials_sheen). Measured 1.1 / -2.7 and
    # 3.0 / 3.8 for the emissive cubes; the sofa 9.5 / -3.5 under the piazza and 11.3 / -6.3 under
    # lebombo. There three's sheen lobe (velvet's grazing glow, which equation (7) has no term
    # for, named once in the warnings) brightens the dark blue velvet: its median L is 10.5
    # against our 4.2, so the sofa under lebombo is held to 12, not the issue's 10. Seen failing:
    # with specularColorFactor left out the sofa is 28.4 off; with the base colour textures left
    # out the emissive cubes are 19.0.
    for environment in lebombo_1k piazza_bologni_1k; do
      compare "$shared/environments/$environment.hdr" "$samples/EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb" \
        "$samples/GlamVelvetSofa/glTF-Binary/GlamVelvetSofa.glb"
      [ "$(wc -l <compare.txt)" -eq 2 ] || fail "expected 2 comparisons:\n$(cat compare.txt)"
      cp compare.txt both.txt
      grep -v GlamVelvetSofa both.txt >compare.txt
      within 10
      grep GlamVelvetSofa both.txt >compare.txt
      if [ "$environment" = lebombo_1k ]; then within 12; else within 10; fi
    done
    ;;
  the_comparison_sees_a_diffuse_term_off_by_pi)
    # The measure is not blind: without energy normalisation our diffuse term is pi times
    # three's Lambert (base / pi), and the red box is seen to differ.
    NORMALIZE_ENERGY=false compare "$shared/environments/lebombo_1k.hdr" "$samples/Box/glTF-Binary/Box.glb"
    awk '{ exit !($2 > 15 && $3 > 10) }' compare.txt || fail "a diffuse term pi times too bright went unseen:\n$(cat compare.txt)"
    ;;
  *) fail "no case $case_name" ;;
esac
