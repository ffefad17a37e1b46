#!/usr/bin/env bash
# Renders the small references of our own scenes (data/references/*.exr) that the regression
# test compares against: low resolution, many samples, fixed seed. Rerun after a change that is
# meant to change the images, and commit the new references with it.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
spp=${SPP:-4096}
mkdir -p "$here/data/references"
while read -r scene res; do
  name=$(basename "$scene" .xml)
  "$here/build/tools/render" -q --seed 1234 --spp "$spp" --resolution "$res" "$here/data/scenes/$scene" \
      --output "$here/data/references/$name.exr"
  rm -f "$here/data/references/$name.png"
done < "$here/data/references/scenes.txt"
