#!/usr/bin/env bash
# Accuracy versus time on Nori's three pa5 scenes (cbox, veach_mi, table): renders a reference
# of each at a reduced resolution with path_mis (two independent halves, merged, so that the
# reference's own noise is known), runs `convergence` with path_mats, path_ems and path_mis, and
# copies the plots and the equal-time images to data/readme/. Exit status: 0 done, 2 bad usage
# or a missing build or scene folder.
#
# Usage: tools/convergence_report.sh [BUILD_DIR]      (default BUILD_DIR: build)
# Environment: BUDGET (per integrator, default 40s), CLOCK (cpu or wall, default cpu: the
#   process's CPU time, which other jobs on a shared machine do not change), REF_SPP (8192),
#   WORK (references, CSVs and summaries; default /tmp/convergence-report),
#   NORI (default ../shared/nori beside the project), THREADS (default: all cores).
# References are kept in WORK and reused when present: delete them after a change that is
# meant to change the images.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "convergence_report.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
(($# <= 1)) || bad_usage "at most one argument, the build dir"
[ -d "${1:-.}" ] || bad_usage "no build directory '$1'"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
nori=${NORI:-$here/../shared/nori}
work=${WORK:-/tmp/convergence-report}
budget=${BUDGET:-40s}
clock=${CLOCK:-cpu}
ref_spp=${REF_SPP:-8192}
threads=(); [ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")
for tool in render merge convergence; do
  [ -x "$build/tools/$tool" ] || { echo "convergence_report: $build/tools/$tool not built" >&2; exit 2; }
done
[ -d "$nori/scenes/pa5" ] || { echo "convergence_report: Nori scenes not found at $nori" >&2; exit 2; }
mkdir -p "$work" "$here/data/readme"

# name, scene, resolution (a quarter of Nori's 800x600 and 768x512, rounded for speed).
while read -r name scene res; do
  xml="$nori/scenes/pa5/$scene"
  ref="$work/$name-ref.exr"
  if [ ! -f "$ref" ]; then
    # Halves [0, n/2) and [n/2, n): independent samples, so their difference measures the noise.
    for i in 1 2; do
      "$build/tools/render" -q "${threads[@]}" --seed 1234 --spp "$ref_spp" --pass "$i/2" --resolution "$res" "$xml" \
          --output "$work/$name-ref-half$i.exr"
    done
    "$build/tools/merge" "$work/$name-ref-half1.exr" "$work/$name-ref-half2.exr" --output "$ref"
  fi
  "$build/tools/convergence" "$xml" --reference "$ref" \
      --reference-halves "$work/$name-ref-half1.exr,$work/$name-ref-half2.exr" --resolution "$res" \
      --budget "$budget" --clock "$clock" --seed 7 -q "${threads[@]}" --output-dir "$work" --name "convergence-$name" \
      | tee "$work/convergence-$name-summary.txt"
  cp "$work/convergence-$name.svg" "$work/convergence-$name-equal-time.png" "$here/data/readme/"
done <<'EOF'
cbox cbox/cbox_mis.xml 160x120
veach veach_mi/veach_mis.xml 192x128
table table/table_mis.xml 160x120
EOF
echo "convergence_report: plots and images in $here/data/readme, CSVs and summaries in $work"
