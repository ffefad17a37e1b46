#!/usr/bin/env bash
# The README's GNU parallel recipe, local form, run as written: 4 passes on 2 job slots, each
# checkpointed and resumable, then merge; the merged image equals the single render to float
# rounding. Run again, every part says it is complete and the merge is the same. Skips (exit
# 77) without GNU parallel (.ci/run installs it).
# Usage: farm_parallel_test.sh BIN_DIR PROJECT_DATA_DIR
set -uo pipefail
bin=$1 data=$2
command -v parallel > /dev/null || { echo "farm_parallel_test: skipped: GNU parallel not found (apt-get install parallel)"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
mkdir -p "$tmp/scene"
cp -r "$data/scenes/cbox/." "$tmp/scene/"
sed 's/name="width" value="256"/name="width" value="64"/; s/name="height" value="256"/name="height" value="48"/; s/name="sampleCount" value="64"/name="sampleCount" value="32"/' \
  "$tmp/scene/cbox.xml" > "$tmp/scene/scene.xml"
cd "$tmp" || fail "no temporary folder"
render=$bin/render merge=$bin/merge
"$render" -q scene/scene.xml --output ref.exr > /dev/null || fail "reference render exited $?"

# The recipe (README, "Splitting a render across machines"), with the binaries' paths.
mkdir -p parts
parallel --will-cite -j 2 "$render" -q scene/scene.xml --pass {}/4 --output parts/part-{}.exr --checkpoint 60 --resume \
  ::: 1 2 3 4 > parallel.out 2>&1 || fail "parallel exited $?: $(cat parallel.out)"
"$merge" parts/part-*.exr --output scene.exr > merge.out || fail "merge exited $?"
grep -q "merged 4 parts into scene.exr (64x48): 32 samples per pixel" merge.out || fail "merge: $(cat merge.out)"
"$bin/imgdiff" scene.exr ref.exr --metric max --threshold 1e-4 > diff.txt || fail "parallel parts differ: $(cat diff.txt)"

# Run again (as after a failure): nothing is rendered twice.
parallel --will-cite -j 2 "$render" -q scene/scene.xml --pass {}/4 --output parts/part-{}.exr --checkpoint 60 --resume \
  ::: 1 2 3 4 > again.out 2>&1 || fail "parallel again exited $?: $(cat again.out)"
[ "$(grep -c "nothing to render" again.out)" = 4 ] || fail "a complete part rendered again: $(cat again.out)"
echo "farm_parallel_test: ok"
