#!/usr/bin/env bash
# The "exact versus approximate exp/log/sin/cos" rows of the accuracy-versus-time tables
# (docs/performance.md):
# render --math exact|highway|approx on cbox, veach and table at KNOB_SPP spp, 2 threads, timed
# (median of REPEATS) and compared with a reference, then bench's math/* microbenchmarks.
# The renders are interleaved (mode innermost, then scene, then repeat) so a change in the
# machine's load falls on every mode alike. Same seed in every mode, so "relMSE to highway" is
# what the maths alone changes, and "relMSE" (to the reference) is the error a user sees.
# The scenes, resolutions and references are tools/speed_report.sh's knob section's:
# WORK/NAME-ref.exr, made here (path_mis, REF_SPP spp, seed 999) when missing.
# Usage: tools/speed_math.sh [BUILD_DIR]   (default: build)
# Environment: NORI (../shared/nori), WORK (/tmp/speed-report), REF_SPP (4096), KNOB_SPP (64),
#   REPEATS (3), BENCH_MIN_TIME (0.5 s per microbenchmark).
# Exit status: 0 done, 2 bad usage or missing build/scenes.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "speed_math.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
(($# <= 1)) || bad_usage "at most one argument, the build dir"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$here/build}" 2>/dev/null && pwd) || { echo "speed_math: no build directory '${1:-$here/build}'" >&2; exit 2; }
nori=${NORI:-$here/../shared/nori}
work=${WORK:-/tmp/speed-report}
ref_spp=${REF_SPP:-4096}
knob_spp=${KNOB_SPP:-64}
repeats=${REPEATS:-3}
min_time=${BENCH_MIN_TIME:-0.5}
render=$build/tools/render
for tool in render imgdiff bench; do
  [ -x "$build/tools/$tool" ] || { echo "speed_math: $build/tools/$tool not built" >&2; exit 2; }
done
[ -d "$nori/scenes/pa5" ] || { echo "speed_math: Nori scenes not found at $nori" >&2; exit 2; }
mkdir -p "$work"

# shellcheck source=tools/speed_common.sh
source "$here/tools/speed_common.sh"
knob_scene_table
scenes=("${knob_scenes[@]}")
modes=(exact highway approx)

# Renders: the render's own time (build excluded), the image kept per scene and mode.
declare -A times
for ((k = 1; k <= repeats; ++k)); do
  for s in "${scenes[@]}"; do
    for m in "${modes[@]}"; do
      line=$("$render" -q --threads 2 --spp "$knob_spp" --resolution "${knob_res[$s]}" "${knob_xml[$s]}" --math "$m" \
             --output "$work/math-$s-$m.exr")
      times[$s,$m]+="$(echo "$line" | sed -E 's/.*: ([0-9.]+) s render.*/\1/') "
    done
  done
done

echo "## SIMD maths: render --math (path_mis, $knob_spp spp, 2 threads, median of $repeats interleaved runs)"
echo "## time in s, ratio to highway, relMSE to the reference (WORK/NAME-ref.exr), relMSE to highway's image"
printf "%-8s" "mode"
for s in "${scenes[@]}"; do printf " %8s %6s %9s %9s" "$s s" "ratio" "relMSE" "to hwy"; done
echo
declare -A med
for s in "${scenes[@]}"; do
  # shellcheck disable=SC2086
  for m in "${modes[@]}"; do med[$s,$m]=$(median ${times[$s,$m]}); done
done
for m in "${modes[@]}"; do
  printf "%-8s" "$m"
  for s in "${scenes[@]}"; do
    printf " %8.3f %6.3f %9.5f %9.2e" "${med[$s,$m]}" "$(calc "${med[$s,$m]} / ${med[$s,highway]}")" \
        "$(relmse "$work/math-$s-$m.exr" "$work/$s-ref.exr")" \
        "$(relmse "$work/math-$s-$m.exr" "$work/math-$s-highway.exr")"
  done
  echo
done
echo

# Microbenchmarks: one argument scene keeps bench's stage capture small; only math/* runs.
echo "## bench math/<fn>/<mode>: 4096 inputs on full vectors, 1 thread (M evaluations/s, ratio to highway)"
# bench prints its own console table; the CSV goes to a file (--benchmark_out).
"$build/tools/bench" "$here/data/scenes/cbox/cbox.xml" --benchmark_filter='^math/' \
    --benchmark_min_time="$min_time" --benchmark_out="$work/math-bench.csv" --benchmark_out_format=csv >/dev/null 2>&1
csv=$(cat "$work/math-bench.csv")
echo "$csv" | awk -F, '
  /^"math\// { gsub(/"/, "", $1); split($1, p, "/"); col = 0
               for (i = 1; i <= NF; ++i) if (h[i] == "\"evals\"") col = i
               v[p[2], p[3]] = $col / 1e6; if (!(p[2] in seen)) { seen[p[2]] = 1; order[++n] = p[2] } }
  /^name,/ { for (i = 1; i <= NF; ++i) h[i] = $i }
  END { printf "%-8s %12s %12s %12s %10s %10s\n", "fn", "exact", "highway", "approx", "exact/hwy", "approx/hwy"
        for (k = 1; k <= n; ++k) { f = order[k]
          printf "%-8s %12.0f %12.0f %12.0f %10.3f %10.3f\n", f, v[f, "exact"], v[f, "highway"], v[f, "approx"],
                 v[f, "exact"] / v[f, "highway"], v[f, "approx"] / v[f, "highway"] } }'
