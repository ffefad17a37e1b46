#!/usr/bin/env bash
# What splitting a render into passes costs: one render against n = 2, 4, 8, 16 parts
# (render --pass i/n, one after another, each its own process as on a farm), then the merge.
# Per n: the parts' CPU time (user + sys of the whole processes: start, scene load, BVH build,
# render, EXR and PNG writes) summed, that over the single render's, and what each part beyond
# the first adds ((sum - single) / (n - 1)). Per part, the fixed
# costs every part pays again (medians of 3 runs, CPU): the scene load (`render --plan`: start,
# XML and OBJ parsing, content hash, plan; nothing built) and the BVH build (a render of one
# pixel at 1 spp, less the load). And the merge of the n parts. Parts run with --threads
# THREADS (1: CPU time is then the work done). Prints a markdown table and, on stderr, the date
# and settings.
# Usage: tools/split_cost.sh [BUILD_DIR [SCENE [SPP]]]
#   default: build, ../shared/nori/scenes/pa5/table/table_mis.xml, the scene's spp
# Environment: PARTS ("2 4 8 16"), THREADS (1), RUNS (1: repeats of the single render and of
#   each split, the medians taken), RENDER_OPTIONS (more options for every render and part,
#   e.g. "--exr-compression none"), WORK (a temporary folder).
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "split_cost.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h | --help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
(($# <= 3)) || bad_usage "at most three arguments"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$here/build}
scene=${2:-$here/../shared/nori/scenes/pa5/table/table_mis.xml}
spp=${3:-}
fail() { echo "split_cost.sh: $*" >&2; exit 2; }
[ -x "$build/tools/render" ] && [ -x "$build/tools/merge" ] || fail "$build/tools/{render,merge} not found (build them first)"
[ -f "$scene" ] || fail "scene '$scene' not found"
render=$build/tools/render merge=$build/tools/merge
parts_list=${PARTS:-2 4 8 16} threads=${THREADS:-1} runs=${RUNS:-1}
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"
spp_option=()
[ -n "$spp" ] && spp_option=(--spp "$spp")
read -r -a extra <<< "${RENDER_OPTIONS:-}"

# cpu COMMAND...: runs it quietly; prints its user + sys CPU seconds.
cpu() {
  local t
  t=$( { TIMEFORMAT='%3U %3S'; time "$@" > /dev/null 2>&1; } 2>&1) || fail "failed: $*"
  awk '{ printf "%.3f", $1 + $2 }' <<< "$t"
}
median() { tr ' ' '\n' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }

# The fixed costs of a part: the load (render --plan), and load + build (one pixel, 1 spp).
loads=() tinies=()
for _ in 1 2 3; do
  loads+=("$(cpu "$render" "$scene" --plan -q)")
  tinies+=("$(cpu "$render" "$scene" --spp 1 --crop 0 0 1 1 --threads "$threads" -q --output "$work/tiny.exr")")
done
load=$(echo "${loads[*]}" | median)
build=$(awk -v t="$(echo "${tinies[*]}" | median)" -v l="$load" 'BEGIN { print t - l }')

# One part (or the single render): prints its CPU seconds.
part() {
  local out=$1
  shift
  cpu "$render" "$scene" "${spp_option[@]}" "${extra[@]}" --threads "$threads" -q --output "$out.exr" "$@"
}

single_runs=()
for ((r = 0; r < runs; ++r)); do single_runs+=("$(part "$work/single")"); done
single=$(echo "${single_runs[*]}" | median)
echo "# split_cost.sh $(date +%F): $(basename "$scene") ${spp:+--spp $spp }${RENDER_OPTIONS:+$RENDER_OPTIONS }--threads $threads, $(nproc) cores, RUNS=$runs" >&2

printf '| parts | parts'"'"' CPU (s) | over one render | each added part (s CPU) | per part: load (s CPU) | BVH build (s CPU) | merge (s CPU) |\n'
printf '|---|---|---|---|---|---|---|\n'
printf '| 1 | %.2f | 1.000 | - | %.3f | %.3f | - |\n' "$single" "$load" "$build"
for n in $parts_list; do
  sums=() merges=()
  for ((r = 0; r < runs; ++r)); do
    total=0
    files=()
    for ((i = 1; i <= n; ++i)); do
      total=$(awk -v a="$total" -v b="$(part "$work/part-$n-$i" --pass "$i/$n")" 'BEGIN { print a + b }')
      files+=("$work/part-$n-$i.exr")
    done
    rm -f "$work/merged-$n.exr"
    merges+=("$(cpu "$merge" "${files[@]}" --output "$work/merged-$n.exr")")
    sums+=("$total")
  done
  s=$(echo "${sums[*]}" | median)
  printf '| %d | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f |\n' "$n" "$s" "$(awk -v s="$s" -v o="$single" 'BEGIN { print s / o }')" \
    "$(awk -v s="$s" -v o="$single" -v n="$n" 'BEGIN { print (s - o) / (n - 1) }')" "$load" "$build" "$(echo "${merges[*]}" | median)"
done
