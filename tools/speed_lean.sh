#!/usr/bin/env bash
# Checks that a diffuse-only scene runs as fast as a build without the other BSDF kernels (within
# 3%). Builds a diffuse-only renderer (-DWF_BSDF_TYPES=diffuse: the other types' kernels are
# not compiled, see scene/compiled_bsdfs.h) and measures it against the full build on the
# diffuse-only scenes, full and lean runs interleaved so a change in the machine's load falls on
# both alike:
#   frame    bench's frame/path_mis/<scene> (1 thread, 1 spp, ~65536 paths, BVH build excluded):
#            ROUNDS rounds, each the median of REPS repetitions
#   render   the whole render process, 16 spp, 1 thread: medians of RENDER_RUNS wall-clock and
#            CPU (user + sys) times
#   size     the render binaries (file and .text), and the BSDF lane loops each one contains
# Verdict: the full build takes at most TOLERANCE longer than the lean one on every frame and
# render CPU time (rows marked *), by the median of the ratios of back-to-back pairs. Wall-clock render times are shown but left out: on a shared
# machine they measure the other tenants as much as the renderer.
# Both builds must come from the same sources (a warning says when the full build is older).
# Usage: tools/speed_lean.sh [FULL_BUILD_DIR]   (default: build; needs tools/render and tools/bench)
# Environment: LEAN_BUILD (the diffuse-only build dir, default $WORK/build-diffuse), WORK
#   (/tmp/speed-report), ROUNDS (7), REPS (3), RENDER_RUNS (5), TOLERANCE (0.03), JOBS (2).
# Exit status: 0 within the tolerance, 1 not within, 2 bad usage or a build / run failure.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "speed_lean.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
(($# <= 1)) || bad_usage "at most one argument, the full build dir"
fail() { echo "speed_lean.sh: $*" >&2; exit 2; }

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
full=${1:-$here/build}
[ -x "$full/tools/render" ] && [ -x "$full/tools/bench" ] || fail "$full/tools/{render,bench} not found (build them first)"
full=$(cd "$full" && pwd)
work=${WORK:-/tmp/speed-report}
lean=${LEAN_BUILD:-$work/build-diffuse}
rounds=${ROUNDS:-7} reps=${REPS:-3} render_runs=${RENDER_RUNS:-5} tolerance=${TOLERANCE:-0.03} jobs=${JOBS:-2}
scenes=("$here/data/bench/embree_cornell.xml" "$here/data/scenes/cbox/cbox.xml")
mkdir -p "$work" "$lean"

# shellcheck source=tools/speed_common.sh
source "$here/tools/speed_common.sh"
# The spread of the arguments: interquartile range over median, in percent.
spread() {
  printf "%s\n" "$@" | sort -g |
      awk '{ v[NR] = $1 } END { q1 = v[int((NR + 3) / 4)]; q3 = v[int((3 * NR + 3) / 4)];
                               m = v[int((NR + 1) / 2)]; print 100 * (q3 - q1) / m }'
}
# Records a timing row: label, whether the verdict counts it, then the full and lean samples
# separated by "--", paired by position (sample i of both ran back to back). The machine's load
# drifts between rounds by more than the effect sought (up to 20% here), so the verdict reads
# the median of the per-pair ratios, in which the drift cancels.
row() {
  local label=$1 counts=$2 f=() l=() ratios=() side=f x i
  shift 2
  for x in "$@"; do
    if [ "$x" = -- ]; then side=l; elif [ $side = f ]; then f+=("$x"); else l+=("$x"); fi
  done
  for i in "${!f[@]}"; do ratios+=("$(calc "${l[$i]} / ${f[$i]}")"); done
  labels+=("$label")
  t_full[$label]=$(median "${f[@]}") t_lean[$label]=$(median "${l[@]}")
  paired[$label]=$(median "${ratios[@]}") paired_iqr[$label]=$(spread "${ratios[@]}")
  [ "$counts" = 0 ] || verdict_row[$label]=1
}
# "wall cpu" seconds of a whole command (cpu: user + sys).
run_times() {
  local TIMEFORMAT='%R %U %S' t
  t=$( { time "$@" >/dev/null 2>&1; } 2>&1 ) || return 1
  awk '{ print $1, $2 + $3 }' <<<"$t"
}
name_of() { basename "$1" .xml; }

# ---- The lean build: configured once, then only rebuilt (render and bench only).
if ! grep -qx 'WF_BSDF_TYPES:STRING=diffuse' "$lean/CMakeCache.txt" 2>/dev/null; then
  echo "configuring $lean (WF_BSDF_TYPES=diffuse)" >&2
  cmake -S "$here" -B "$lean" -DCMAKE_BUILD_TYPE=Release -DWF_BSDF_TYPES=diffuse -DBUILD_TESTING=OFF >/dev/null ||
      fail "configuring $lean failed"
fi
echo "building $lean (render, bench)" >&2
cmake --build "$lean" -j"$jobs" --target render bench >"$work/lean-build.log" 2>&1 ||
    fail "building $lean failed (log: $work/lean-build.log)"

# A full build older than the sources differs from the lean one in more than WF_BSDF_TYPES.
stale=$(find "$here"/core "$here"/scene "$here"/kernels "$here"/tools \( -name '*.cpp' -o -name '*.h' \) \
        -newer "$full/tools/render" | head -3 | tr '\n' ' ')
[ -z "$stale" ] || echo "warning: sources newer than $full/tools/render (${stale% }): rebuild it first" >&2

# ---- The scenes must be diffuse-only: the full build's plan lists their BSDF types, and the
# lean build (which rejects any other type) must load them.
for s in "${scenes[@]}"; do
  bsdfs=$("$full/tools/render" "$s" --plan | sed -n -E 's/^ *bsdfs: ([^;]*);.*/\1/p')
  [ "$bsdfs" = diffuse ] || fail "$s is not diffuse-only (bsdfs: $bsdfs)"
  "$lean/tools/render" "$s" --plan >/dev/null || fail "the lean build cannot load $s"
done

# Milliseconds of each repetition of frame/path_mis/<scene> (bench's manual time).
frame_ms() {
  local out=$work/lean-bench-$$.json
  "$1/tools/bench" "$2" --benchmark_filter='^frame/path_mis/' --benchmark_repetitions="$reps" \
      --benchmark_out="$out" --benchmark_out_format=json >/dev/null 2>&1 || fail "$1/tools/bench $2 failed"
  python3 - "$out" <<'PY'
import json, sys
scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") == "iteration":
        print(b["real_time"] * scale[b["time_unit"]])
PY
  rm -f "$out"
}

# The builds in the order of round r: full first in even rounds, lean first in odd ones, so a
# trend within a round falls on both alike.
order() { if (($1 % 2)); then echo "lean full"; else echo "full lean"; fi; }

declare -A t_full t_lean paired paired_iqr verdict_row dir=([full]=$full [lean]=$lean)
labels=()
# ---- Frames: per round, REPS repetitions of each build; the round's value is their median.
for s in "${scenes[@]}"; do
  n=$(name_of "$s")
  declare -A per=([full]="" [lean]="")
  echo "bench frame/path_mis/$n: $rounds rounds x $reps repetitions" >&2
  for ((r = 0; r < rounds; ++r)); do
    for b in $(order $r); do
      out=$(frame_ms "${dir[$b]}" "$s")
      [ -n "$out" ] || fail "${dir[$b]}/tools/bench gave no frame/path_mis/$n times"
      # shellcheck disable=SC2086
      per[$b]+=" $(median $out)"
    done
  done
  # shellcheck disable=SC2086
  row "frame/path_mis/$n, 1 spp (ms) *" 1 ${per[full]} -- ${per[lean]}
done
# ---- Whole processes, paired the same way.
for s in "${scenes[@]}"; do
  n=$(name_of "$s")
  declare -A wall=([full]="" [lean]="") cpu=([full]="" [lean]="")
  echo "render $n, 16 spp, 1 thread: $render_runs runs each" >&2
  for ((r = 0; r < render_runs; ++r)); do
    for b in $(order $r); do
      out=$(run_times "${dir[$b]}/tools/render" "$s" --threads 1 --spp 16 -q --output "$work/lean-$b.exr") ||
          fail "${dir[$b]}/tools/render $s failed"
      wall[$b]+=" ${out% *}" cpu[$b]+=" ${out#* }"
    done
  done
  # shellcheck disable=SC2086
  row "render $n, 16 spp, 1 thread, wall (s)" 0 ${wall[full]} -- ${wall[lean]}
  # shellcheck disable=SC2086
  row "render $n, 16 spp, 1 thread, CPU (s) *" 1 ${cpu[full]} -- ${cpu[lean]}
done

# ---- The table.
echo "## Full build vs diffuse-only build (WF_BSDF_TYPES=diffuse); medians of interleaved runs"
[ -z "$stale" ] || echo "warning: the full build is older than its sources (${stale% }): the builds may differ"
echo "(lean/full: of the medians; paired: median of the per-round ratios, and their IQR in %)"
printf "%-52s %12s %12s %10s %8s %6s\n" "measurement" "full" "lean" "lean/full" "paired" "IQR%"
worst=-1 worst_label=""
for label in "${labels[@]}"; do
  a=${t_full[$label]} b=${t_lean[$label]}
  printf "%-52s %12.4f %12.4f %10.4f %8.4f %6.1f\n" "$label" "$a" "$b" "$(calc "$b / $a")" "${paired[$label]}" \
      "${paired_iqr[$label]}"
  [ -n "${verdict_row[$label]:-}" ] || continue
  over=$(calc "1 / ${paired[$label]} - 1")
  if [ "$(calc "($over > $worst) ? 1 : 0")" = 1 ]; then worst=$over worst_label=$label; fi
done
size_row() { printf "%-52s %12s %12s %10.4f\n" "$1" "$2" "$3" "$(calc "$3 / $2")"; }
text_of() { size -A "$1" | awk '$1 == ".text" { print $2 }'; }
size_row "render binary (bytes)" "$(stat -c %s "$full/tools/render")" "$(stat -c %s "$lean/tools/render")"
command -v size >/dev/null && size_row "render .text (bytes)" "$(text_of "$full/tools/render")" "$(text_of "$lean/tools/render")"
if command -v nm >/dev/null; then
  # One lane loop per (SIMD target, BSDF type): the kernels the lean build must not contain.
  loops() { nm -C "$1" | grep -c 'VectorsOfType<' || true; }
  printf "%-52s %12s %12s\n" "BSDF lane loops in render (targets x types)" "$(loops "$full/tools/render")" \
      "$(loops "$lean/tools/render")"
fi
pct=$(calc "100 * $worst")
if [ "$(calc "($worst <= $tolerance) ? 1 : 0")" = 1 ]; then
  printf "verdict: within %s%%: the full build is at most %+.2f%% slower than the lean one (%s)\n" \
      "$(calc "100 * $tolerance")" "$pct" "$worst_label"
  exit 0
fi
printf "verdict: NOT within %s%%: the full build is %+.2f%% slower than the lean one on %s\n" \
    "$(calc "100 * $tolerance")" "$pct" "$worst_label"
exit 1
