#!/usr/bin/env bash
# --fit-measured, --list-measured and --render --measured, one case per run (ctest names each),
# each in its own temporary folder:
#   measured_cli.sh CASE PHONG_EDITOR TESTS_DIR
# MERL .binary files are made here (a table of one value, of the documented size), never read from
# outside; Ngan et al.'s fits are read from ../shared/measured where it is, else that part skips.
# A fit tabulates a network (0.5 s here, about 12 s under AddressSanitizer) before it fits.
run_seconds=100
. "$(dirname "$0")/cli_case.sh"
shared_fits="$tests/../../shared/measured/ngan_blinnphong.fit"

# merl FILE VALUE [DIMS]: a MERL file whose every bin holds VALUE (before MERL's channel scales).
merl() {
  command -v python3 >/dev/null || { echo "skipped: needs python3 to write a .binary"; exit 77; }
  local dims=${3:-"90 90 180"}
  python3 - "$1" "$2" $dims <<'PY'
import struct, sys
path, value, dims = sys.argv[1], float(sys.argv[2]), [int(d) for d in sys.argv[3:6]]
with open(path, "wb") as f:
    f.write(struct.pack("<3i", *dims))
    f.write(struct.pack("<d", value) * (3 * 90 * 90 * 180))
PY
}
json_number() { sed -E "s/.*\"$1\": ?([-0-9.e+]+|null).*/\1/" out.txt; }

case $case_name in
  fit_measured_prints_its_figures_and_writes_a_preset)
    run 0 --headless --fit-measured blue-metallic-paint --shading blinn-phong --out paint.json
    for key in '"error"' '"ngan_error":null' '"n":' '"ms":' '"tabulate_ms":' '"shading":"blinn-phong"' '"source":"blue-metallic-paint"'; do
      grep -qF -- "$key" out.txt || fail "the JSON line lacks $key:\n$(cat out.txt)"
    done
    grep -qF '"measured_fit"' paint.json || fail "paint.json has no measured_fit:\n$(cat paint.json)"
    grep -qF '"name": "blue-metallic-paint (Blinn-Phong fit)"' paint.json || fail "the preset's name:\n$(cat paint.json)"
    # The preset renders, and --render takes its look: its shading (a new scene's energy
    # normalisation is on already, so that is not said).
    run 0 --headless --render --preset paint.json --size 64x64 --out paint.png
    expect_err 'fitted to "blue-metallic-paint": blinn-phong shading, as it was fitted'
    if [ -f "$shared_fits" ]; then
      run 0 --headless --fit-measured blue-metallic-paint --shading phong --ngan "$shared_fits" --out paint-phong.json
      [ "$(json_number ngan_error)" != null ] || fail "no ngan_error with --ngan:\n$(cat out.txt)"
      grep -qF '"ngan_n":39.3' out.txt || fail "not Ngan's sharpness for blue-metallic-paint (39.3):\n$(cat out.txt)"
    fi
    ;;
  fit_measured_options_and_bad_sources_are_refused)
    run 2 --headless --fit-measured blue-metallic-paint --shading gouraud --out x.json
    expect_err 'needs --out P.json and --shading phong or blinn-phong'
    run 2 --headless --fit-measured blue-metallic-paint --shading phong
    expect_err 'needs --out P.json'
    run 2 --headless --fit-measured no-such-paint --shading phong --out x.json
    expect_err 'no shipped measured material is called "no-such-paint"'
    merl short.binary 1.0 "64 90 180"
    run 2 --headless --fit-measured short.binary --shading phong --out x.json
    expect_err 'short.binary: a MERL header says 90 90 180; this one says 64 90 180'
    printf 'abc' > tiny.binary
    run 2 --headless --fit-measured tiny.binary --shading phong --out x.json
    expect_err 'tiny.binary: shorter than a MERL header'
    mkfifo fifo.binary
    run 2 --headless --fit-measured fifo.binary --shading phong --out x.json
    expect_err 'fifo.binary: not a regular file'
    [ ! -e x.json ] || fail "a refused fit wrote x.json"
    ;;
  a_merl_file_made_here_is_fitted_as_a_lambertian)
    # Every bin 750 / pi: after MERL's scales (1, 1.15, 1.66 / 1500), a Lambertian of albedo
    # (0.5, 0.575, 0.83), which the fit must find with no highlight.
    merl grey.binary 238.73241463784302
    run 0 --headless --fit-measured grey.binary --shading phong --out grey.json
    python3 - out.txt <<'PY' || fail "not fitted as that Lambertian:\n$(cat out.txt)"
import json, sys
fit = json.loads(open(sys.argv[1]).read())
want = [0.5, 0.575, 0.83]
assert all(abs(d - w) < 1e-4 for d, w in zip(fit["diffuse"], want)), fit["diffuse"]
assert max(fit["specular"]) < 1e-4, fit["specular"]
assert fit["error"] < 1e-4, fit["error"]
PY
    run 0 --headless --render --measured grey.binary --size 48x48 --out grey.png
    ;;
  list_measured_names_the_hundred)
    run 0 --headless --list-measured
    [ "$(wc -l < out.txt)" -eq 100 ] || fail "$(wc -l < out.txt) names, not 100"
    grep -qx blue-metallic-paint out.txt || fail "no blue-metallic-paint"
    grep -qx alum-bronze out.txt || fail "no alum-bronze"
    ;;
  render_measured_refuses_what_it_cannot_draw)
    run 2 --headless --render --measured nothing-like-it --size 32x32 --out x.png
    expect_err 'no shipped measured material is called "nothing-like-it"'
    merl wrong.binary 1.0 "90 90 90"
    run 2 --headless --render --measured wrong.binary --size 32x32 --out x.png
    expect_err 'wrong.binary: a MERL header says 90 90 180; this one says 90 90 90'
    [ ! -e x.png ] || fail "a refused render wrote x.png"
    ;;
  render_measured_under_an_environment_converges)
    run_seconds=60 # a converged render takes about 17 s under AddressSanitizer
    # A measured BRDF has no prefiltered lobe: under an environment the still converges its
    # sampled light as the viewport does at rest, the same image every run, not the unlit one.
    run 0 --headless --render --measured blue-metallic-paint --environment studio --lights-rig none --size 48x48 --out a.png
    run 0 --headless --render --measured blue-metallic-paint --environment studio --lights-rig none --size 48x48 --out b.png
    cmp -s a.png b.png || fail "two converged renders differ"
    # What --converge draws (the Phong lobes sampled too: this material has none).
    run 0 --headless --render --measured blue-metallic-paint --environment studio --lights-rig none --converge --size 48x48 --out e.png
    cmp -s a.png e.png || fail "a measured material under an environment was not drawn converged"
    run 0 --headless --render --measured blue-metallic-paint --environment none --lights-rig none --size 48x48 --out dark.png
    cmp -s a.png dark.png && fail "the environment adds nothing to the measured paint"
    # With --msaa it says why the samples do not apply.
    run 0 --headless --render --measured blue-metallic-paint --environment studio --msaa 4 --size 48x48 --out c.png
    expect_err 'drawn converged, single-sampled at 16 jittered positions; --msaa does not apply'
    # --converge draws any material so; the benchmark times it only as the viewport draws.
    run 0 --headless --render --converge --environment studio --size 48x48 --out d.png
    grep -q 'no meaning' err.txt && fail "--converge is said to mean nothing:\n$(cat err.txt)"
    run 2 --headless --bench --converge --primitive sphere --model x.obj --frames 1
    expect_err '--converge times the viewport.s converged environment view: it needs --viewport'
    ;;
  *) fail "unknown case" ;;
esac
exit 0
