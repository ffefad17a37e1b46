#!/usr/bin/env bash
# Renders Nori's scenes that have a published reference at their own sample count, twice with
# different seeds, and compares: ours vs Nori's reference, and ours vs ours (the noise floor).
# Judged on the mean |difference| after 8x8 box filtering: the references carry no variance,
# and path-traced noise is heavy-tailed (caustics), so per-pixel z-tests mislead; blurring over
# 64 pixels shrinks noise ~8x while a real bias survives. An unbiased render gives a ratio
# (ours vs Nori) / (ours vs ours) near 1 (both pairs hold two independent noisy images).
# Usage: tools/compare_references.sh [out-dir [scene-name ...]]   (needs ../shared/nori and build/)
# scene names: table_ems table_mats veach_ems veach_mats logo-diffuse motto-diffuse (default all)
# Exit status: 0 done, 2 bad usage.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "compare_references.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
names=" table_ems table_mats veach_ems veach_mats logo-diffuse motto-diffuse "
for n in "${@:2}"; do [[ "$names" == *" $n "* ]] || bad_usage "unknown scene name '$n'"; done
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
nori=${NORI_DIR:-$here/../shared/nori}
out=${1:-$here/out/references}
bin=$here/build/tools
mkdir -p "$out"
shift || true
only=" $* "
printf "%-16s %-10s %9s %12s %12s %12s %12s %7s\n" scene integrator seconds mean mean_ref blur8_nori blur8_self ratio
for pair in pa5/table/table_ems:table_ems pa5/table/table_mats:table_mats pa5/veach_mi/veach_ems:veach_ems \
            pa5/veach_mi/veach_mats:veach_mats pa4/logo/logo-diffuse:logo-diffuse pa4/motto/motto-diffuse:motto-diffuse; do
  scene=$nori/scenes/${pair%%:*}.xml
  name=${pair##*:}
  ref=$nori/references/$name.exr
  [ "$only" = "  " ] || [[ "$only" == *" $name "* ]] || continue
  t0=$(date +%s.%N)
  "$bin/render" -q --seed 1 "$scene" --output "$out/$name.exr" > "$out/$name.log"
  t1=$(date +%s.%N)
  "$bin/render" -q --seed 2 "$scene" --output "$out/$name-seed2.exr" >> "$out/$name.log"
  vs_ref=$("$bin/imgdiff" "$out/$name.exr" "$ref" --blur 8 --side-by-side "$out/$name-compare.png")
  vs_self=$("$bin/imgdiff" "$out/$name.exr" "$out/$name-seed2.exr" --blur 8)
  mean=$(echo "$vs_ref" | awk '$1=="all"{print $8}')
  mean_ref=$(echo "$vs_ref" | awk '$1=="all"{print $9}')
  b_ref=$(echo "$vs_ref" | awk '/box filter/{print $NF}')
  b_self=$(echo "$vs_self" | awk '/box filter/{print $NF}')
  integ=$(grep -o 'integrator type="[a-z_]*"' "$scene" | head -1 | cut -d'"' -f2)
  awk -v n="$name" -v i="$integ" -v t0="$t0" -v t1="$t1" -v m="$mean" -v mr="$mean_ref" -v br="$b_ref" -v bs="$b_self" \
      'BEGIN { printf "%-16s %-10s %9.1f %12s %12s %12s %12s %7.2f\n", n, i, t1 - t0, m, mr, br, bs, br / bs }'
done
