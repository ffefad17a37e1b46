#!/usr/bin/env bash
# render batches end to end on tiny renders: a directory (test files skipped), a list file, the
# summary table, CSV and JSON reports that parse, a bad scene that fails with file:line while the
# others render (exit 1), --integrator, --stage-times, --time-limit, and exit 2 for bad usage.
# Also merge's --exr-compression on two passes of a render.
# Usage: render_cli_test.sh RENDER_BINARY PROJECT_DATA_DIR [MERGE_BINARY]
set -uo pipefail
bin=$1
data=$2
merge=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cbox="$data/scenes/cbox/cbox.xml"
small=(--resolution 32x24 --spp 2 -q)

# JSON check: python3 when present (a real parser), else the shape by grep.
json_field() {  # json_field FILE EXPR: prints the Python expression over the parsed document `d`
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"
}
have_python=0
python3 -c 'import json' 2>/dev/null && have_python=1

"$bin" --help > "$tmp/help.txt" || fail "--help exited $?"
for opt in --report --integrator --output-dir --time-limit; do
  grep -q -- "$opt" "$tmp/help.txt" || fail "--help does not describe $opt"
done

# --- A directory: two scenes (one in a subdirectory), a <test> file that is skipped, a non-XML file.
mkdir -p "$tmp/scenes/sub" "$tmp/scenes/tests"
sed "s#\"meshes/#\"$data/scenes/cbox/meshes/#" "$cbox" > "$tmp/scenes/a.xml"
sed "s#\"meshes/#\"$data/scenes/cbox/meshes/#; s#type=\"path_mis\"#type=\"direct_mis\"#" "$cbox" > "$tmp/scenes/sub/b.xml"
cp "$data/tests/chi2test-diffuse.xml" "$tmp/scenes/tests/"
echo "not a scene" > "$tmp/scenes/notes.md"
"$bin" "$tmp/scenes" "${small[@]}" --output-dir "$tmp/out" --report "$tmp/dir.json" > "$tmp/dir.out" 2> "$tmp/dir.err" ||
  fail "directory batch exited $?: $(cat "$tmp/dir.err")"
for f in a.exr a.png sub/b.exr sub/b.png; do [ -s "$tmp/out/$f" ] || fail "directory batch did not write $f"; done
grep -q "skipped" "$tmp/dir.err" || fail "no note about the skipped test file"
grep -q "^batch: 3 scenes in .*: 2 ok, 1 skipped" "$tmp/dir.out" || fail "table totals: $(cat "$tmp/dir.out")"
grep -Eq "sub/b.xml +direct_mis +2 +32x24 .* ok " "$tmp/dir.out" || fail "table row of b.xml: $(cat "$tmp/dir.out")"
[ -s "$tmp/dir.json" ] || fail "no JSON report"
if [ $have_python = 1 ]; then
  [ "$(json_field "$tmp/dir.json" "[s['status'] for s in d['scenes']]")" = "['ok', 'ok', 'skipped']" ] ||
    fail "JSON statuses: $(json_field "$tmp/dir.json" "[s['status'] for s in d['scenes']]")"
  [ "$(json_field "$tmp/dir.json" "d['scenes'][1]['samples'], d['scenes'][1]['width'], d['totals']['ok']")" = "1536 32 2" ] ||
    fail "JSON samples/width/totals"
else
  grep -q '"status": "skipped"' "$tmp/dir.json" || fail "JSON lacks the skipped row"
  grep -q '"samples": 1536' "$tmp/dir.json" || fail "JSON lacks the sample count"
fi

# --- A list file (comments, blank lines, paths relative to it) with a bad scene and a missing one,
# rendered with --integrator normals: the good scenes render, the bad ones fail naming file:line.
mkdir -p "$tmp/lists"
printf '<?xml version="1.0"?>\n<scene>\n\t<bdsf type="diffuse"/>\n</scene>\n' > "$tmp/scenes/bad.xml"
rel=$(realpath --relative-to="$tmp/lists" "$cbox")
cat > "$tmp/lists/batch.txt" <<EOF
# the default scene, by a path relative to this list
$rel

../scenes/bad.xml
../scenes/missing.xml
   ../scenes/a.xml
EOF
"$bin" "@$tmp/lists/batch.txt" "${small[@]}" --integrator normals --output-dir "$tmp/out2" --report "$tmp/list.csv" \
  > "$tmp/list.out" 2> "$tmp/list.err"
rc=$?
[ $rc = 1 ] || fail "a batch with a bad scene exited $rc, expected 1: $(cat "$tmp/list.err")"
grep -q "bad.xml:3:[0-9]*: .*bdsf" "$tmp/list.err" || fail "the bad scene's error does not name file:line: $(cat "$tmp/list.err")"
grep -q "batch.txt:5: scene .*missing.xml' does not exist" "$tmp/list.err" || fail "the missing scene is not named by list line"
grep -q "2 of 4 scenes failed" "$tmp/list.err" || fail "no failure count on stderr"
for f in cbox.exr a.exr a.png; do [ -s "$tmp/out2/$f" ] || fail "list batch did not write $f despite the bad scene"; done
[ -s "$tmp/list.csv" ] || fail "no CSV report"
[ "$(head -1 "$tmp/list.csv" | cut -d, -f1-3)" = "scene,integrator,dialect" ] || fail "CSV header: $(head -1 "$tmp/list.csv")"
[ "$(wc -l < "$tmp/list.csv")" = 5 ] || fail "CSV: expected header + 4 rows"
awk -F, 'NR > 1 { print $2 ":" $15 }' "$tmp/list.csv" | tr '\n' ' ' > "$tmp/list.status"
[ "$(cat "$tmp/list.status")" = "normals:ok :failed :failed normals:ok " ] || fail "CSV integrator:status: $(cat "$tmp/list.status")"
if [ $have_python = 1 ]; then
  python3 -c "import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); assert len(r)==4 and r[0]['samples']=='1536', r" \
    "$tmp/list.csv" || fail "CSV does not parse"
fi
# The override really changed the image: normals differ from direct_mis/path_mis.
cmp -s "$tmp/out/a.png" "$tmp/out2/a.png" && fail "--integrator normals gave the same image as path_mis"
grep -q "integrator normals" <("$bin" "$cbox" --plan --integrator normals) || fail "--plan ignores --integrator"

# --stage-times: one more line per scene naming every stage of its plan, shares adding to 100%;
# no such line without the option.
"$bin" "$cbox" "${small[@]}" --stage-times --output "$tmp/st.exr" > "$tmp/st.out" 2>&1 ||
  fail "--stage-times exited $?: $(cat "$tmp/st.out")"
line=$(grep "stage times" "$tmp/st.out") || fail "--stage-times printed no stage line: $(cat "$tmp/st.out")"
for stage in camera-rays trace-closest compact-hits resolve-hits emitter-hits classify-hits sample-lights \
  "bsdf diffuse" trace-shadow-rays continue-paths splat; do
  grep -Eq -- " $stage [0-9.]+ \([0-9.]+%\)" <<<"$line" || fail "--stage-times misses $stage: $line"
done
total=$(grep -Eo "\([0-9.]+%\)" <<<"$line" | tr -d '(%)' | awk '{s += $1} END {print s}')
awk -v t="$total" 'BEGIN { exit !(t > 99.4 && t < 100.6) }' || fail "--stage-times shares add to $total%"
"$bin" "$cbox" "${small[@]}" --output "$tmp/st2.exr" | grep -q "stage times" && fail "stage times without --stage-times"

# --- --time-limit: far more samples than fit; each scene stops cleanly with the samples done
# noted. With wavefronts of whole passes (7680 = 10 x 768 pixels) the image must equal a full
# render of the same sample count, bit for bit.
"$bin" "$cbox" "$tmp/scenes/a.xml" --resolution 32x24 --spp 200000 --time-limit 0.5 --wavefront 7680 --seed 3 -q \
  --output-dir "$tmp/out3" --report "$tmp/time.json" > "$tmp/time.out" 2> "$tmp/time.err" ||
  fail "--time-limit run exited $?: $(cat "$tmp/time.err")"
grep -q "stopped early (time limit)" "$tmp/time.err" || fail "no stopped-early message"
grep -Eq "\[stopped-early\] .*cbox.xml: [0-9]+ of 153600000 samples done \(time limit\)" "$tmp/time.out" ||
  fail "the table does not note the samples done: $(cat "$tmp/time.out")"
if [ $have_python = 1 ]; then
  json_field "$tmp/time.json" "all(s['status']=='stopped-early' and 0 < s['samples'] < s['plannedSamples'] and s['renderSeconds'] < 3 for s in d['scenes'])" |
    grep -q True || fail "JSON of the time-limited batch: $(cat "$tmp/time.json")"
fi
n=$(sed -nE 's/.*cbox.xml: stopped early \(time limit\) after ([0-9]+) of .*/\1/p' "$tmp/time.err")
[ -n "$n" ] && [ $((n % 768)) = 0 ] || fail "time-limited sample count '$n' is not whole passes"
"$bin" "$cbox" --resolution 32x24 --spp $((n / 768)) --seed 3 -q --output "$tmp/full.exr" > /dev/null ||
  fail "full render exited $?"
cmp -s "$tmp/out3/cbox.png" "$tmp/full.png" || fail "the time-limited image differs from a full render of its $n samples"

# --- Bad usage: exit 2 with a one-line error, before anything renders.
expect_usage() {
  local what=$1 pattern=$2
  shift 2
  "$bin" "$@" > /dev/null 2> "$tmp/usage.err"
  local rc=$?
  [ $rc = 2 ] || fail "$what: exit $rc, expected 2"
  grep -q -- "$pattern" "$tmp/usage.err" || fail "$what: stderr lacks '$pattern': $(cat "$tmp/usage.err")"
  [ "$(wc -l < "$tmp/usage.err")" = 1 ] || fail "$what: more than one line on stderr"
}
# --- --exr-compression: the option reaches the file (none stores every float: 32x24 pixels x 3
# channels x 4 bytes at least; zip, the default, is smaller on a render with black pixels).
"$bin" "$cbox" "${small[@]}" --exr-compression none --output "$tmp/none.exr" > /dev/null 2>&1 || fail "--exr-compression none exited $?"
"$bin" "$cbox" "${small[@]}" --output "$tmp/zip.exr" > /dev/null 2>&1 || fail "default compression exited $?"
none_size=$(wc -c < "$tmp/none.exr"); zip_size=$(wc -c < "$tmp/zip.exr")
[ "$none_size" -ge $((32 * 24 * 12)) ] || fail "--exr-compression none wrote $none_size bytes for 32x24 floats"
[ "$zip_size" -lt "$none_size" ] || fail "zip ($zip_size bytes) is not smaller than none ($none_size)"
expect_usage "lossy EXR compression" "exr-compression" "$cbox" --exr-compression b44
if [ -n "$merge" ]; then
  for i in 1 2; do
    "$bin" "$cbox" "${small[@]}" --pass $i/2 --exr-compression none --output "$tmp/pass$i.exr" > /dev/null 2>&1 || fail "--pass $i/2 exited $?"
  done
  "$merge" "$tmp/pass1.exr" "$tmp/pass2.exr" --exr-compression none --output "$tmp/merged.exr" > /dev/null 2>&1 ||
    fail "merge --exr-compression none exited $?"
  [ "$(wc -c < "$tmp/merged.exr")" -ge $((32 * 24 * 12)) ] || fail "merge --exr-compression none wrote a compressed file"
  "$merge" "$tmp/pass1.exr" "$tmp/pass2.exr" --exr-compression b44 --output "$tmp/bad.exr" > /dev/null 2>&1 &&
    fail "merge accepted a lossy compression"
  [ -e "$tmp/bad.exr" ] && fail "merge wrote an image despite a bad option"
  # Passes of one scene in two dialects are parts of different renders.
  "$bin" "$cbox" "${small[@]}" --pass 2/2 --dialect eth --output "$tmp/pass2eth.exr" > /dev/null 2>&1 || fail "--dialect eth pass exited $?"
  "$merge" "$tmp/pass1.exr" "$tmp/pass2eth.exr" --output "$tmp/mixed.exr" > /dev/null 2> "$tmp/mixed.err" &&
    fail "merge accepted parts of two dialects"
  grep -q "dialect" "$tmp/mixed.err" || fail "merge's error does not name the dialect: $(cat "$tmp/mixed.err")"
fi

# --- --dialect eth: the ETH edition's camera (a mirrored image), named in the line, the report and the EXR.
"$bin" "$cbox" "${small[@]}" --dialect eth --output "$tmp/eth.exr" --report "$tmp/eth.csv" > "$tmp/eth.out" 2>&1 ||
  fail "--dialect eth exited $?: $(cat "$tmp/eth.out")"
grep -q "path_mis (eth)" "$tmp/eth.out" || fail "the scene line does not name the dialect: $(cat "$tmp/eth.out")"
[ "$(awk -F, 'NR == 2 { print $3 }' "$tmp/eth.csv")" = eth ] || fail "CSV dialect: $(cat "$tmp/eth.csv")"
grep -aq "wf.dialect" "$tmp/eth.exr" || fail "the EXR header lacks wf.dialect"
cmp -s "$tmp/eth.png" "$tmp/zip.png" && fail "--dialect eth gave the original's image"
expect_usage "unknown dialect" "dialect" "$cbox" --dialect ethz
expect_usage "av needs its length" "--integrator av" "$cbox" --integrator av
# --- --sampler: recorded in the EXR (wf.sampler) and the report, a changed image; merge keeps
# the parts of one sampler together.
"$bin" "$cbox" "${small[@]}" --sampler sobol --output "$tmp/sobol.exr" --report "$tmp/sobol.csv" > "$tmp/sobol.out" 2>&1 ||
  fail "--sampler sobol exited $?"
grep -aq "wf.sampler.*sobol" "$tmp/sobol.exr" || fail "the EXR does not record wf.sampler sobol"
grep -aq "wf.sampler.*independent" "$tmp/zip.exr" || fail "the EXR does not record wf.sampler independent"
grep -q "sobol sampler" "$tmp/sobol.out" || fail "the scene line does not name the sobol sampler"
[ "$(head -1 "$tmp/sobol.csv" | awk -F, '{print $NF}')" = "sampler" ] || fail "CSV: no sampler column"
[ "$(tail -1 "$tmp/sobol.csv" | awk -F, '{print $NF}')" = "sobol" ] || fail "CSV: sampler not sobol"
cmp -s "$tmp/sobol.exr" "$tmp/zip.exr" && fail "--sampler sobol gave the independent image"
expect_usage "unknown sampler" "--sampler" "$cbox" --sampler halton
if [ -n "$merge" ]; then
  "$bin" "$cbox" "${small[@]}" --pass 2/2 --sampler sobol --output "$tmp/spass2.exr" > /dev/null 2>&1 || fail "sobol pass"
  "$merge" "$tmp/pass1.exr" "$tmp/spass2.exr" --output "$tmp/mixed.exr" > /dev/null 2> "$tmp/mixed.err" &&
    fail "merge accepted parts of two samplers"
  grep -q "sampler" "$tmp/mixed.err" || fail "merge's refusal does not name the sampler: $(cat "$tmp/mixed.err")"
fi

expect_usage "unknown integrator" "known: .*path_mis" "$cbox" --integrator path_tracer
expect_usage "simple needs properties" "--integrator simple" "$cbox" --integrator simple
expect_usage "report extension" ".csv or .json" "$cbox" "${small[@]}" --report "$tmp/report.txt"
expect_usage "missing scene" "nothing.xml' does not exist" "$tmp/nothing.xml"
expect_usage "missing list" "cannot read scene list" "@$tmp/nolist.txt"
expect_usage "--output with a batch" "--output needs exactly one scene" "$cbox" "$tmp/scenes/a.xml" --output "$tmp/x.exr"
expect_usage "two scenes, one output" "would both write" "$cbox" "$cbox" --output-dir "$tmp/out4"
echo "render_cli_test: ok"
