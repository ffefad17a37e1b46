#!/usr/bin/env bash
# The three path tracers on Nori's cbox, veach and table scenes at each scene's own sample
# count: render time and error against Nori's reference (veach/table: the EXR of path_ems,
# which every unbiased estimator converges to; cbox: Nori's 8-bit PNG, compared clamped).
# Usage: tools/path_tracer_report.sh [out-dir]   (needs ../shared/nori and build/)
# Exit status: 0 done, 2 bad usage.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "path_tracer_report.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
(($# <= 1)) || bad_usage "at most one argument, the output directory"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
nori=${NORI_DIR:-$here/../shared/nori}
out=${1:-$here/out/path_tracers}
bin=$here/build/tools
mkdir -p "$out"
printf "%-12s %5s %9s %12s %12s %12s\n" scene spp seconds RMSE relMSE blur8
for s in cbox/cbox veach_mi/veach table/table; do
  base=$(basename "$s")
  for est in mats ems mis; do
    scene=$nori/scenes/pa5/${s}_$est.xml
    case $base in
      cbox) ref=$nori/references/png/cbox_ems-ref.png; clamp=--clamp ;;
      *) ref=$nori/references/${base}_ems.exr; clamp= ;;
    esac
    log=$("$bin/render" -q "$scene" --output "$out/${base}_$est.exr")
    secs=$(echo "$log" | sed -E 's/.*spp, [a-z_]+: ([0-9.]+) s render.*/\1/')
    spp=$(echo "$log" | sed -E 's/.*, ([0-9]+) spp.*/\1/')
    m=$("$bin/imgdiff" "$out/${base}_$est.exr" "$ref" $clamp --blur 8)
    printf "%-12s %5s %9s %12s %12s %12s\n" "${base}_$est" "$spp" "$secs" "$(echo "$m" | awk '$1=="all"{print $3}')" \
           "$(echo "$m" | awk '$1=="all"{print $4}')" "$(echo "$m" | awk '/box filter/{print $NF}')"
  done
done
