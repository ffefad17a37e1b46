#!/usr/bin/env bash
# convergence end to end on a tiny render: CSV rows whose errors fall as time grows, the SVG
# plot and the equal-time PNG written, a reference of the run's own seed refused (its header
# says so), and exit status 2 with a one-line error for bad input.
# Usage: convergence_cli_test.sh CONVERGENCE_BINARY PROJECT_DATA_DIR RENDER_BINARY
set -uo pipefail
bin=$1
data=$2
render=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
scene="$data/scenes/cbox/cbox.xml"
ref="$data/references/cbox.exr"  # 64x64, 4096 spp

"$bin" --help > "$tmp/help.txt" || fail "--help exited $?"
grep -q -- "--budget" "$tmp/help.txt" || fail "--help does not describe --budget"

# A real run: 2 s per integrator at 64x64.
"$bin" "$scene" --reference "$ref" --resolution 64x64 --budget 2s --seed 7 -q --output-dir "$tmp/out" \
    --name run > "$tmp/stdout.txt" || fail "run exited $?"
csv="$tmp/out/run.csv"
[ -s "$csv" ] || fail "no CSV"
[ "$(head -1 "$csv")" = "integrator,spp,seconds,rmse,relmse,mape,wall_seconds,cpu_seconds,sampler" ] ||
  fail "CSV header: $(head -1 "$csv")"
for integ in path_mats path_ems path_mis; do
  rows=$(grep -c "^$integ," "$csv")
  [ "$rows" -ge 4 ] || fail "$integ: only $rows rows"
  # Per integrator: spp and time grow from row to row, and the last errors are well below the
  # first (at least 32x the samples: relMSE should fall about that much, RMSE by its root).
  awk -F, -v I="$integ" '
    $1 == I { n++; if (n > 1 && ($2 <= spp || $3 < sec)) bad = "spp/time not increasing at row " n;
              if ($3 != $7) bad = "seconds is not the wall clock at row " n;
              spp = $2; sec = $3; if (n == 1) { r0 = $4; m0 = $5; a0 = $6 } r1 = $4; m1 = $5; a1 = $6 }
    END { if (bad) { print I ": " bad; exit 1 }
          if (spp < 32) { print I ": only " spp " spp"; exit 1 }
          if (!(m1 < 0.1 * m0 && r1 < 0.5 * r0 && a1 < 0.5 * a0)) {
            print I ": errors did not fall: relmse " m0 " -> " m1 ", rmse " r0 " -> " r1 ", mape " a0 " -> " a1; exit 1 } }
  ' "$csv" || fail "$integ curve"
done
svg="$tmp/out/run.svg"
[ -s "$svg" ] || fail "no SVG"
head -c 4 "$svg" | grep -q "<svg" || fail "SVG does not start with <svg"
tail -1 "$svg" | grep -q "</svg>" || fail "SVG not closed"
[ "$(grep -c "<polyline" "$svg")" -ge 4 ] || fail "SVG: fewer than 4 lines (3 integrators + slope guide)"
for integ in path_mats path_ems path_mis; do grep -q ">$integ</text>" "$svg" || fail "SVG legend lacks $integ"; done
png="$tmp/out/run-equal-time.png"
[ -s "$png" ] || fail "no equal-time PNG"
[ "$(head -c 4 "$png" | tail -c 3)" = "PNG" ] || fail "equal-time file is not a PNG"
grep -q "at equal time" "$tmp/stdout.txt" || fail "no equal-time summary"

# --samplers: one curve per integrator and sampler, the sampler in the CSV's last column.
"$bin" "$scene" --reference "$ref" --resolution 64x64 --budget 1s --integrators path_mis --samplers independent,sobol \
    -q --output-dir "$tmp/out" --name samplers > "$tmp/samplers.txt" || fail "--samplers run exited $?"
for s in independent sobol; do
  grep -q "^path_mis,.*,$s\$" "$tmp/out/samplers.csv" || fail "--samplers: no $s rows"
done
grep -q "path_mis/sobol" "$tmp/samplers.txt" || fail "--samplers: summary lacks path_mis/sobol"
# A reference rendered at render's default seed: convergence's default seed differs, so it runs;
# asked for the reference's own seed it refuses (exit 2) unless told otherwise.
"$render" -q "$scene" --resolution 16x16 --spp 64 --output "$tmp/ref0.exr" > /dev/null || fail "render exited $?"
"$bin" "$scene" --reference "$tmp/ref0.exr" --resolution 16x16 --budget 0.3s --integrators path_mis -q \
    --output-dir "$tmp/seed" > /dev/null 2> "$tmp/err.txt" || fail "default seed against render's default: $(cat "$tmp/err.txt")"
"$bin" "$scene" --reference "$tmp/ref0.exr" --resolution 16x16 --budget 0.3s --integrators path_mis -q --seed 0 \
    --output-dir "$tmp/seed" > /dev/null 2> "$tmp/err.txt"
[ $? -eq 2 ] || fail "a reference of the run's seed was accepted"
grep -q "ref0.exr was rendered with seed 0 (samples \[0, 64)), this run's" "$tmp/err.txt" ||
  fail "shared seed message: $(cat "$tmp/err.txt")"
[ "$(wc -l < "$tmp/err.txt")" = 1 ] || fail "the shared seed takes more than one line: $(cat "$tmp/err.txt")"
"$bin" "$scene" --reference "$tmp/ref0.exr" --resolution 16x16 --budget 0.3s --integrators path_mis -q --seed 0 \
    --allow-correlated-reference --output-dir "$tmp/seed" > /dev/null 2> "$tmp/err.txt" ||
  fail "--allow-correlated-reference refused: $(cat "$tmp/err.txt")"
grep -q "warning: .*ref0.exr was rendered with seed 0" "$tmp/err.txt" || fail "no warning: $(cat "$tmp/err.txt")"

# Bad input: exit 2, one line on stderr naming the problem.
expect_bad() {
  local what=$1 pattern=$2
  shift 2
  "$bin" "$@" -q --output-dir "$tmp/bad" > /dev/null 2> "$tmp/err.txt"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$what: exit $rc, expected 2"
  grep -q -- "$pattern" "$tmp/err.txt" || fail "$what: stderr lacks '$pattern': $(cat "$tmp/err.txt")"
}
expect_bad "missing reference" "does not exist" "$scene" --reference "$tmp/none.exr" --budget 1s
expect_bad "size mismatch" "--resolution 64x64" "$scene" --reference "$ref" --budget 1s
expect_bad "unknown sampler" "unknown sampler 'halton'" "$scene" --reference "$ref" --resolution 64x64 --budget 1s \
    --samplers sobol,halton
expect_bad "unknown integrator" "path_foo" "$scene" --reference "$ref" --resolution 64x64 --integrators path_mis,path_foo
expect_bad "bad budget" "--budget" "$scene" --reference "$ref" --resolution 64x64 --budget soon
expect_bad "bad clock" "--clock" "$scene" --reference "$ref" --resolution 64x64 --clock sundial
expect_bad "missing scene" "scene" "$tmp/none.xml" --reference "$ref"
expect_bad "unknown dialect" "--dialect" "$scene" --reference "$ref" --resolution 64x64 --dialect ethz
expect_bad "unknown option" "--frobnicate" "$scene" --reference "$ref" --frobnicate
[ ! -e "$tmp/bad/convergence-cbox.csv" ] || fail "a failed run wrote a CSV"
echo "convergence_cli_test: ok"
