#!/usr/bin/env bash
# The sobol sampler against the independent one: relMSE at equal samples (4 to 1024 spp) and at
# equal CPU time on Nori's pa5 cbox, veach_mi and table and on data/scenes' diffuse Cornell box,
# each under its own integrator (path_mis). References are two sobol renders with other seeds,
# averaged (imgdiff --write-mean), so their noise floor is known and independent of the runs.
# Every scene runs `convergence --samplers independent,sobol` for each seed of SEEDS; the
# table averages the relMSE over the seeds (minus the reference's floor) and gives the ratio.
#
# Usage: tools/sampler_report.sh [BUILD_DIR]      (default BUILD_DIR: build)
# Environment: SEEDS (default "1 2 3"), BUDGET (CPU time per curve, default 90s: enough for
#   1024 spp here), REF_SPP (samples of each reference half, default 4096), WORK (default
#   /tmp/sampler-report), NORI (default ../shared/nori beside the project), THREADS.
# References are kept in WORK and reused when present.
# Exit status: 0 done, 2 bad usage or a missing build or scene folder.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "sampler_report.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
(($# <= 1)) || bad_usage "at most one argument, the build dir"
[ -d "${1:-.}" ] || bad_usage "no build directory '$1'"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
nori=${NORI:-$here/../shared/nori}
work=${WORK:-/tmp/sampler-report}
seeds=${SEEDS:-1 2 3}
budget=${BUDGET:-90s}
ref_spp=${REF_SPP:-4096}
threads=(); [ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")
for tool in render imgdiff convergence; do
  [ -x "$build/tools/$tool" ] || { echo "sampler_report: $build/tools/$tool not built" >&2; exit 2; }
done
[ -d "$nori/scenes/pa5" ] || { echo "sampler_report: Nori scenes not found at $nori" >&2; exit 2; }
mkdir -p "$work"

# name, scene, resolution.
scenes="cbox $nori/scenes/pa5/cbox/cbox_mis.xml 160x120
veach $nori/scenes/pa5/veach_mi/veach_mis.xml 192x128
table $nori/scenes/pa5/table/table_mis.xml 160x120
cornell $here/data/scenes/cbox/cbox.xml 256x256"

while read -r name xml res; do
  ref="$work/$name-ref.exr"
  if [ ! -f "$ref" ]; then
    # Two renders with other seeds: independent randomisations, so mse(A, B) / 4 is the floor.
    for i in 1 2; do
      "$build/tools/render" -q "${threads[@]}" --sampler sobol --seed $((1000 + i)) --spp "$ref_spp" \
          --resolution "$res" "$xml" --output "$work/$name-ref-half$i.exr" > /dev/null
    done
    "$build/tools/imgdiff" "$work/$name-ref-half1.exr" "$work/$name-ref-half2.exr" --write-mean "$ref" > /dev/null
  fi
  for seed in $seeds; do
    "$build/tools/convergence" "$xml" --reference "$ref" \
        --reference-halves "$work/$name-ref-half1.exr,$work/$name-ref-half2.exr" --resolution "$res" \
        --integrators path_mis --samplers independent,sobol --budget "$budget" --clock cpu --seed "$seed" -q \
        "${threads[@]}" --output-dir "$work" --name "sampler-$name-$seed" > "$work/sampler-$name-$seed-summary.txt"
  done
done <<< "$scenes"

# The table: per scene and spp, the relMSE of each sampler averaged over the seeds, minus the
# reference's floor (from the summaries), and independent / sobol; then the same at equal time.
echo "scene spp relmse_independent relmse_sobol ratio"
while read -r name xml res; do
  floor=$(awk '/reference noise floor/ {print $NF}' "$work/sampler-$name-${seeds%% *}-summary.txt")
  for seed in $seeds; do tail -n +2 "$work/sampler-$name-$seed.csv"; done | awk -F, -v n="$name" -v f="$floor" '
    { s[$9 "," $2] += $5; c[$9 "," $2]++ }
    END { for (spp = 4; spp <= 1024; spp *= 2) {
            ki = "independent," spp; ks = "sobol," spp
            if (!(ki in c) || !(ks in c)) continue
            a = s[ki] / c[ki] - f; b = s[ks] / c[ks] - f
            printf "%s %d %.4g %.4g %.2fx\n", n, spp, a, b, a / b } }'
done <<< "$scenes"
echo "scene equal_time_ratio (per seed: independent / sobol relMSE at the time both reached, minus floor)"
while read -r name xml res; do
  line="$name"
  for seed in $seeds; do
    r=$(awk '$1 == "path_mis" {i = $(NF-1)} $1 == "path_mis/sobol" {s = $(NF-1)} END {printf "%.2fx", i / s}' \
        "$work/sampler-$name-$seed-summary.txt")
    line="$line $r"
  done
  echo "$line"
done <<< "$scenes"
