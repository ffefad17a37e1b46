#!/usr/bin/env bash
# Renders the small references of our own scenes (data/references/*.exr) that the regression
# test compares against: low resolution, many samples, fixed seed. Rerun after a change that is
# meant to change the images, and commit the new references with it. The suite counts them as
# renders of $SPP samples (RegressionSettings::referenceSpp in tools/regression_suite.h: change
# both together) and renders its own passes with other seeds (1, 2, ...; 1234 is the references'
# alone), so that test and reference never share random numbers.
# Usage: tools/make_regression_refs.sh   (no arguments; needs build/tools/render)
# Environment: SPP (4096). Exit status: 0 done, 2 bad usage.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "make_regression_refs.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
(($# == 0)) || bad_usage "takes no arguments"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
spp=${SPP:-4096}
mkdir -p "$here/data/references"
while read -r scene res; do
  name=$(basename "$scene" .xml)
  "$here/build/tools/render" -q --seed 1234 --spp "$spp" --resolution "$res" "$here/data/scenes/$scene" \
      --output "$here/data/references/$name.exr"
  rm -f "$here/data/references/$name.png"
done < "$here/data/references/scenes.txt"
