#!/usr/bin/env bash
# Bad input as a user meets it, tool by tool: each case gives the documented exit status and one
# line in the tool's words (option values with their allowed range; files with their name and,
# for OBJ coordinates, line), and a scene that cannot show anything gets one warning, which -q
# silences. The cases are docs/testing.md's table of bad inputs.
set -uo pipefail
bin=$1
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=$tmp/out
err=$tmp/err
cases=0
fail() { echo "input_checks_cli_test: $*"; echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; exit 1; }
# expect STATUS TEXT TOOL ARGS...: the exit status, TEXT on stderr, and stderr one line long
# (STDERR_LINES=n allows n: Google Benchmark adds its own line to bench's).
expect() {
  local status=$1 text=$2 tool=$3
  shift 3
  "$bin/$tool" "$@" >"$out" 2>"$err"
  local got=$?
  ((got == status)) || fail "$tool $*: exit $got, expected $status"
  grep -qF -- "$text" "$err" || fail "$tool $*: stderr does not say '$text'"
  (($(grep -c . "$err") <= ${STDERR_LINES:-1})) || fail "$tool $*: more than ${STDERR_LINES:-1} line(s) on stderr"
  cases=$((cases + 1))
}
scene=$data/scenes/cbox/cbox.xml
small=(--spp 1 --resolution 8x8 -q)
# A scene of one quad, with the mesh and integrator given by sed.
cat >"$tmp/quad.obj" <<'EOF'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
f 1 2 3 4
EOF
make_scene() {  # make_scene FILE MESH INTEGRATOR [WIDTH]
  cat >"$1" <<EOF
<scene>
  <integrator type="$3"/>
  <camera type="perspective"><integer name="width" value="${4:-8}"/><integer name="height" value="${4:-8}"/></camera>
  <mesh type="obj"><string name="filename" value="$2"/></mesh>
</scene>
EOF
}

# --- render: option values.
expect 2 "--spp: must be an integer from 1 to 2147483647, got '0'" render "$scene" --spp 0
expect 2 "--spp: must be an integer from 1 to 2147483647, got '-1'" render "$scene" --spp -1
expect 2 "--seed: must be an integer from 0 to 18446744073709551615, got '-1'" render "$scene" --seed -1
expect 2 "--threads: must be an integer from 0 to 1024, got '-1'" render "$scene" --threads -1
expect 2 "--time-limit: must be a finite number > 0, got 'nan'" render "$scene" --time-limit nan
expect 2 "--fixed-offset: must be a finite number > 0, got 'inf'" render "$scene" --fixed-offset inf
expect 2 "--resolution: must be WxH with W and H from 1 to 1048576, got '0x5'" render "$scene" --resolution 0x5
expect 2 "--wavefront: must be an integer from 1 to 1073741824, got '1e9'" render "$scene" --wavefront 1e9
# --output names an .exr; the PNG preview goes beside it.
expect 2 "--output: must name a .exr file (the PNG preview is written beside it), got '$tmp/o.png'" \
    render "$scene" --output "$tmp/o.png"
expect 2 "got '$tmp/o.jpg'" render "$scene" --output "$tmp/o.jpg"
"$bin/render" "$scene" "${small[@]}" --output "$tmp/o.exr" >"$out" 2>"$err" || fail "render --output o.exr failed"
[ -f "$tmp/o.exr" ] && [ -f "$tmp/o.png" ] || fail "render --output o.exr did not write o.exr and o.png"
# Output places that cannot be written are usage errors, before anything renders.
touch "$tmp/file"
expect 2 "render: error: --output-dir: cannot create '$tmp/file/sub': Not a directory" \
    render "$scene" "${small[@]}" --output-dir "$tmp/file/sub"
expect 2 "directory '$tmp/missing' does not exist" render "$scene" "${small[@]}" --output "$tmp/missing/o.exr"

# --- render: scenes and meshes.
make_scene "$tmp/huge.xml" "$tmp/quad.obj" normals 200000
expect 1 "$tmp/huge.xml: the image needs 1.86 TB; this machine has" render "$tmp/huge.xml" -q
expect 1 "the image needs" render "$scene" --resolution 60000x60000 -q
make_scene "$tmp/zero.xml" /dev/zero normals
expect 1 "cannot read mesh '/dev/zero' (resolved to /dev/zero): not a regular file (a character device)" \
    render "$tmp/zero.xml" -q
printf 'v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/nan.obj"
make_scene "$tmp/nan.xml" nan.obj normals
expect 1 "cannot read mesh 'nan.obj' (resolved to $tmp/nan.obj): line 2: 'nan' in a v statement is not a number" \
    render "$tmp/nan.xml" -q
# A scene that cannot show anything: one warning (not repeated for the scene's second load), and
# none with -q.
make_scene "$tmp/dark.xml" quad.obj path_mis
"$bin/render" "$tmp/dark.xml" --spp 1 --output "$tmp/dark.exr" >"$out" 2>"$err" || fail "the dark scene failed"
grep -q "render: warning: $tmp/dark.xml: the scene has no emitter: path_mis lights the image by emitters only" "$err" ||
    fail "no warning for a scene without emitters"
(($(grep -c "warning" "$err") == 1)) || fail "the warning is not printed exactly once"
"$bin/render" "$tmp/dark.xml" --spp 1 -q --output "$tmp/dark.exr" >"$out" 2>"$err" || fail "the dark scene failed"
[ ! -s "$err" ] || fail "-q did not silence the warning"
cases=$((cases + 2))

# --- merge, imgdiff, convergence, stattest, warptest: values and files.
expect 2 "merge: parts: '$tmp/nosuch.exr' does not exist" merge "$tmp/nosuch.exr" --output "$tmp/m.exr"
expect 2 "--output: must name a .exr file" merge "$tmp/o.exr" --output "$tmp/m.png"
expect 2 "--threshold: must be a finite number, got 'nan'" imgdiff "$tmp/o.exr" "$tmp/o.exr" --threshold nan
expect 2 "--threshold: must be >= 0 for rmse" imgdiff "$tmp/o.exr" "$tmp/o.exr" --threshold -1
expect 2 "--alpha: must be a finite number in [1e-12, 0.5], got 'nan'" imgdiff "$tmp/o.exr" --against "$tmp/o.exr" --alpha nan
expect 2 "--heatmap: must name a .png file" imgdiff "$tmp/o.exr" "$tmp/o.exr" --heatmap "$tmp/h.exr"
expect 2 "--reference-spp: must be a finite number > 0, got '0'" imgdiff "$tmp/o.exr" --against "$tmp/o.exr" --reference-spp 0
expect 2 "--pairs: must be an integer from 1 to 100000, got '0'" calibrate_imgdiff --pairs 0
expect 2 "calibrate_imgdiff: The following argument was not expected: --bogus" calibrate_imgdiff --bogus
expect 2 "cannot read image '/dev/zero': not a regular file (a character device)" imgdiff /dev/zero "$tmp/o.exr"
expect 2 "cannot read image '$data/fuzz/exr/huge-data-window.exr': the header declares 65536 pixel chunks" \
    imgdiff "$data/fuzz/exr/huge-data-window.exr" "$tmp/o.exr"
expect 2 "--threads: must be an integer from 0 to 1024, got '-2'" convergence "$scene" --reference "$tmp/o.exr" --threads -2
expect 2 "--resolution: must be WxH" convergence "$scene" --reference "$tmp/o.exr" --resolution 8xnan
expect 2 "stattest: files is required" stattest
expect 2 "stattest: files: '$tmp/nosuch.xml' does not exist" stattest "$tmp/nosuch.xml"
expect 2 "--seed: must be an integer from 0 to 18446744073709551615, got '-1'" \
    stattest "$data/tests/chi2test-diffuse.xml" --seed -1
expect 2 "--param: must be a finite number in [0.0001, 10], got 'NaN'" warptest beckmann --param NaN
expect 2 "--param: must be a finite number in [0.0001, 10], got '0'" warptest beckmann --param 0
expect 2 "warp 'square' takes no --param" warptest square --param 0.5
expect 2 "--samples: must be an integer from 1 to 10000000000, got '0'" warptest square --samples 0
expect 2 "--png: must name a .png file" warptest square --png "$tmp/w.jpg"

# --- bench: its own help, unknown options, a filter that matches nothing.
"$bin/bench" --help >"$out" 2>"$err" || fail "bench --help failed"
for family in stage/ frame/ embree/ paired/ intersect_ camera_rays/ math/ rng/ SCENE.xml; do
  grep -qF "$family" "$out" || fail "bench --help does not list $family"
done
expect 2 "bench: unknown option '--bogus'" bench --bogus
STDERR_LINES=2 expect 2 "bench: no benchmark matches --benchmark_filter" bench "$scene" --benchmark_filter=no_such_benchmark
"$bin/bench" "$scene" --benchmark_filter='^rng/' --benchmark_min_time=0.001 --benchmark_color=false >"$out" 2>"$err" ||
    fail "bench rng failed"
grep -qE '^rng/uniform4/outputs:1 .* [0-9.]+[kMG]?/s$' "$out" || fail "bench's keys counter is not 'N/s'"
grep -q '/s/s' "$out" && fail "a unit is printed twice"
cases=$((cases + 4))
echo "input_checks_cli_test: ok ($cases cases)"
