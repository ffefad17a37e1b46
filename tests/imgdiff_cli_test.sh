#!/usr/bin/env bash
# imgdiff end to end on tiny renders (EXR and their PNG previews): identical images exit 0, a size
# mismatch exits 2 naming both files and sizes, a passed threshold exits 1, --heatmap writes a PNG,
# the statistical modes pass two seeds of one scene and fail two different scenes (reporting
# each check and which decided), a noisy reference is accepted as such with --reference-spp,
# renders that share random numbers are warned about, and --write-mean/--write-variance feed
# the mean-and-variance form.
# Usage: imgdiff_cli_test.sh IMGDIFF_BINARY RENDER_BINARY PROJECT_DATA_DIR
set -uo pipefail
bin=$1
render=$2
data=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cbox="$data/scenes/cbox/cbox.xml"
spheres="$data/scenes/cbox/cbox-spheres.xml"
# expect STATUS DESCRIPTION -- imgdiff arguments: runs imgdiff, output in $tmp/out and $tmp/err
expect() {
  local want=$1 what=$2
  shift 3
  "$bin" "$@" > "$tmp/out" 2> "$tmp/err"
  local got=$?
  [ "$got" = "$want" ] || fail "$what: exit $got, expected $want; stdout: $(cat "$tmp/out") stderr: $(cat "$tmp/err")"
}
is_png() { [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ]; }

# --- Inputs: two seeds of the Cornell box, one at another size, and 8 passes of each of two
# seeds of the box and of the box with spheres (the statistical modes' independent renders).
# render ARGS...: a quiet render, its log shown only on failure
run_render() { "$render" -q "$@" > "$tmp/render.log" 2>&1 || fail "render $*: $(cat "$tmp/render.log")"; }
run_render "$cbox" --resolution 24x24 --spp 16 --seed 1 --output "$tmp/a.exr"
run_render "$cbox" --resolution 24x24 --spp 16 --seed 2 --output "$tmp/b.exr"
run_render "$cbox" --resolution 32x24 --spp 4 --seed 1 --output "$tmp/wide.exr"
for i in 1 2 3 4 5 6 7 8; do
  for s in 1 2; do
    run_render "$cbox" --resolution 24x24 --spp 256 --seed $s --pass $i/8 --output "$tmp/box$s-$i.exr"
  done
  run_render "$spheres" --resolution 24x24 --spp 256 --seed 3 --pass $i/8 --output "$tmp/spheres-$i.exr"
done
run_render "$cbox" --resolution 24x24 --spp 32 --seed 9 --output "$tmp/ref32.exr"
box1=("$tmp"/box1-?.exr)
box2=("$tmp"/box2-?.exr)
spheres8=("$tmp"/spheres-?.exr)

# --- Help and bad usage.
expect 0 "--help" -- --help
for opt in --metric --threshold --heatmap --against --reference-mean --reference-variance --block --pass-fraction \
           --alpha --reference-spp --write-mean --write-variance; do
  grep -q -- "$opt" "$tmp/out" || fail "--help does not describe $opt"
done
expect 2 "unknown option" -- "$tmp/a.exr" "$tmp/b.exr" --no-such-option
expect 2 "bad --metric" -- "$tmp/a.exr" "$tmp/b.exr" --metric psnrr
expect 2 "three images without a statistical option" -- "$tmp/a.exr" "$tmp/b.exr" "$tmp/a.exr"
expect 2 "a missing file" -- "$tmp/a.exr" "$tmp/nothing.exr"
grep -q "nothing.exr" "$tmp/err" || fail "the missing file is not named: $(cat "$tmp/err")"

# --- Metrics: identical (EXR and PNG), a size mismatch, thresholds.
expect 0 "identical EXRs" -- "$tmp/a.exr" "$tmp/a.exr" --threshold 0
grep -Eq "^all +0 +0 +0 +0 +0 +inf" "$tmp/out" || fail "identical images report errors: $(cat "$tmp/out")"
expect 0 "identical PNGs" -- "$tmp/a.png" "$tmp/a.png" --threshold 0 --metric max
expect 2 "size mismatch" -- "$tmp/a.exr" "$tmp/wide.exr"
grep -q "a.exr is 24x24 but .*wide.exr is 32x24" "$tmp/err" || fail "size mismatch message: $(cat "$tmp/err")"
[ "$(wc -l < "$tmp/err")" = 1 ] || fail "the size mismatch takes more than one line: $(cat "$tmp/err")"
expect 1 "rmse above the threshold" -- "$tmp/a.exr" "$tmp/b.exr" --threshold 1e-6
grep -q "^FAIL: rmse" "$tmp/out" || fail "no FAIL line: $(cat "$tmp/out")"
expect 0 "rmse below a loose threshold" -- "$tmp/a.exr" "$tmp/b.exr" --threshold 100
expect 1 "psnr below the threshold" -- "$tmp/a.exr" "$tmp/b.exr" --metric psnr --threshold 200
expect 0 "psnr above a low threshold" -- "$tmp/a.exr" "$tmp/b.exr" --metric psnr --threshold 1

# --- Heatmaps: relative linear and absolute log, a PNG each, the mapping printed.
expect 0 "heatmap" -- "$tmp/a.exr" "$tmp/b.exr" --heatmap "$tmp/heat.png"
is_png "$tmp/heat.png" || fail "--heatmap did not write a PNG"
grep -q "heatmap: relative error .* linear 0 .. .*viridis" "$tmp/out" || fail "heatmap line: $(cat "$tmp/out")"
expect 0 "log heatmap" -- "$tmp/a.exr" "$tmp/b.exr" --heatmap "$tmp/heatlog.png" --heatmap-log \
  --heatmap-error absolute --colormap inferno
is_png "$tmp/heatlog.png" || fail "--heatmap-log did not write a PNG"
expect 2 "heatmap into a missing directory" -- "$tmp/a.exr" "$tmp/b.exr" --heatmap "$tmp/no/dir/heat.png"

# --- Statistical, two groups: two seeds of one scene pass, two scenes fail (with a heatmap).
expect 0 "two seeds of the box" -- "${box1[@]}" --against "${box2[@]}" --block 4
grep -q "^PASS" "$tmp/out" || fail "no PASS line: $(cat "$tmp/out")"
for check in "^per cell: passed" "^whole image: z = " "^windows: " "^zero variance: "; do
  grep -q "$check" "$tmp/out" || fail "no line '$check': $(cat "$tmp/out")"
done
[ ! -s "$tmp/err" ] || fail "independent renders warned about: $(cat "$tmp/err")"
expect 1 "box against box with spheres" -- "${box1[@]}" --against "${spheres8[@]}" --block 4 --heatmap "$tmp/z.png"
grep -Eq "^FAIL: .*(per cell|whole image|windows)" "$tmp/out" || fail "the FAIL line names no check: $(cat "$tmp/out")"
is_png "$tmp/z.png" || fail "the statistical --heatmap did not write a PNG"
grep -q "heatmap: signed z per block" "$tmp/out" || fail "heatmap line: $(cat "$tmp/out")"
# One render against a group: each of the 8 passes of seed 2 in turn. A correct render fails at
# most alpha = 1% of the time, so at most one of the 8 may (two or more: probability 0.3%).
failed=0
for one in "${box2[@]}"; do
  "$bin" "$one" --against "${box1[@]}" --block 4 > "$tmp/out" 2> "$tmp/err"
  case $? in 0) ;; 1) failed=$((failed + 1)) ;; *) fail "one render against a group: $(cat "$tmp/err")" ;; esac
done
[ "$failed" -le 1 ] || fail "one render against a group: $failed of 8 correct renders fail"
expect 1 "the spheres against an exact box reference" -- "${spheres8[@]}" --against "$tmp/a.exr" --block 4
expect 2 "no variance anywhere" -- "$tmp/a.exr" --against "$tmp/b.exr"
expect 2 "group size mismatch" -- "${box1[@]}" --against "$tmp/wide.exr"

# --- A noisy reference: 8 passes of 32 spp against one 32-spp render, declared as such.
expect 0 "a 32-spp reference declared noisy" -- "${box1[@]}" --against "$tmp/ref32.exr" --block 4 --reference-spp 32
grep -q "one reference render of 32 spp" "$tmp/out" || fail "the noisy reference is not described: $(cat "$tmp/out")"
expect 2 "--reference-spp against a group" -- "${box1[@]}" --against "${box2[@]}" --reference-spp 32
expect 2 "--reference-spp with tests that record no samples" -- "$tmp"/box1-[12].png --against "$tmp/ref32.exr" \
  --reference-spp 32
grep -q "box1-1.png.*records none" "$tmp/err" || fail "missing sample count message: $(cat "$tmp/err")"

# --- Renders sharing random numbers: a group against itself is one render twice (refused), a
# render of another scene with the same seed and samples as the passes is warned about (stderr).
expect 2 "a group against itself" -- "${box1[@]}" --against "${box1[@]}" --block 4
grep -q "box1-1.exr and .*box1-1.exr hold the same samples" "$tmp/err" || fail "same samples: $(cat "$tmp/err")"
run_render "$spheres" --resolution 24x24 --spp 16 --seed 1 --output "$tmp/spheres-seed1.exr"
"$bin" "${box1[@]}" --against "$tmp/spheres-seed1.exr" --block 4 > "$tmp/out" 2> "$tmp/err"  # verdict aside
grep -q "warning: .*box1-1.exr and .*spheres-seed1.exr share seed 1 (samples \[0, 32), samples \[0, 16)" "$tmp/err" ||
  fail "no warning for a shared reference: $(cat "$tmp/err")"
grep -q "assumes independent renders" "$tmp/err" || fail "no advice: $(cat "$tmp/err")"

# --- Moments, then the mean-and-variance form (per pixel).
expect 0 "write mean and variance" -- "${box1[@]}" --write-mean "$tmp/mean.exr" --write-variance "$tmp/var.exr"
[ -s "$tmp/mean.exr" ] && [ -s "$tmp/var.exr" ] || fail "moments not written"
expect 2 "moments of one render" -- "$tmp/a.exr" --write-mean "$tmp/mean1.exr"
expect 0 "one pass of another seed against mean and variance" -- "$tmp/box2-3.exr" \
  --reference-mean "$tmp/mean.exr" --reference-variance "$tmp/var.exr"
expect 1 "a pass of the spheres against mean and variance" -- "$tmp/spheres-3.exr" \
  --reference-mean "$tmp/mean.exr" --reference-variance "$tmp/var.exr"
expect 2 "--block with a variance image" -- "$tmp/box2-3.exr" --reference-mean "$tmp/mean.exr" \
  --reference-variance "$tmp/var.exr" --block 4
expect 2 "mean without variance" -- "$tmp/box2-3.exr" --reference-mean "$tmp/mean.exr"

# --- Independence: passes of one sobol render, or one render twice, are refused (naming the
# files); sobol renders of their own seeds are independent.
for i in 1 2 3 4; do
  run_render "$cbox" --resolution 24x24 --spp 64 --seed 5 --pass $i/4 --sampler sobol --output "$tmp/qmc-$i.exr"
  run_render "$cbox" --resolution 24x24 --spp 64 --seed $((10 + i)) --sampler sobol --output "$tmp/qmcseed-$i.exr"
done
expect 2 "passes of one sobol render" -- "$tmp"/qmc-?.exr --against "${box2[@]}" --block 4
grep -q "qmc-1.exr and .*qmc-2.exr are passes of one sobol render" "$tmp/err" || fail "sobol passes: $(cat "$tmp/err")"
expect 2 "variance of sobol passes" -- "$tmp"/qmc-?.exr --write-variance "$tmp/qvar.exr"
expect 2 "one render twice" -- "$tmp/box2-1.exr" "$tmp/box2-1.exr" --against "${box1[@]}" --block 4
grep -q "hold the same samples" "$tmp/err" || fail "same samples: $(cat "$tmp/err")"
expect 0 "sobol renders of their own seeds" -- "$tmp"/qmcseed-?.exr --against "${box2[@]}" --block 4
echo "imgdiff_cli_test: all checks passed"
