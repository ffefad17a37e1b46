#!/usr/bin/env bash
# merge on real parts: parts rendered from a copy of the scene elsewhere match by content, a
# part of another render is refused naming the field and both values, merged images keep W and
# the sample record so they merge again, --output onto an existing partial adds to it, and
# overlaps, gaps and stopped parts are refused (with --allow-gaps / --allow-incomplete to accept).
# Usage: merge_cli_test.sh RENDER MERGE IMGDIFF PROJECT_DATA_DIR
set -uo pipefail
render=$1 merge=$2 imgdiff=$3 data=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
same() { "$imgdiff" "$1" "$2" --metric max --threshold 1e-4 > "$tmp/diff.txt" || fail "$3: $(cat "$tmp/diff.txt")"; }
cbox="$data/scenes/cbox/cbox.xml"
# The render's settings; a test that changes one gives the others itself.
size=(--resolution 36x28) spp=(--spp 8) seed=(--seed 2)
opts=("${size[@]}" "${spp[@]}" "${seed[@]}" -q)
# A copy of the scene under another path, as another machine has it.
mkdir -p "$tmp/elsewhere"
cp -r "$data/scenes/cbox/." "$tmp/elsewhere/"
copy="$tmp/elsewhere/cbox.xml"

"$render" "$cbox" "${opts[@]}" --output "$tmp/full.exr" > /dev/null || fail "full render exited $?"
for i in 1 2 3 4; do
  scene=$cbox
  [ $i = 2 ] && scene=$copy  # one part from the copy
  "$render" "$scene" "${opts[@]}" --pass $i/4 --output "$tmp/p$i.exr" > /dev/null || fail "--pass $i/4 exited $?"
done
"$merge" "$tmp"/p{1,2,3,4}.exr --output "$tmp/all.exr" > "$tmp/all.out" || fail "merge of 4 passes exited $?"
grep -q "merged 4 parts into .*all.exr (36x28): 8 samples per pixel" "$tmp/all.out" || fail "merge line: $(cat "$tmp/all.out")"
same "$tmp/all.exr" "$tmp/full.exr" "4 passes, one from a copy"

# --- Merged images merge again, and onto an existing partial --output.
"$merge" "$tmp/p1.exr" "$tmp/p2.exr" --output "$tmp/m12.exr" > "$tmp/m12.out" || fail "merge p1 p2 exited $?"
grep -q "4 samples per pixel" "$tmp/m12.out" || fail "m12: $(cat "$tmp/m12.out")"
"$merge" "$tmp/m12.exr" "$tmp/p3.exr" "$tmp/p4.exr" --output "$tmp/again.exr" > /dev/null || fail "merge of a merge exited $?"
same "$tmp/again.exr" "$tmp/full.exr" "a merge merged again"
cp "$tmp/m12.exr" "$tmp/grow.exr"
"$merge" "$tmp/p3.exr" --output "$tmp/grow.exr" > "$tmp/grow.out" || fail "adding p3 to an existing output exited $?"
grep -q "merged 2 parts into .*grow.exr (36x28): 6 samples per pixel" "$tmp/grow.out" || fail "grow: $(cat "$tmp/grow.out")"
"$merge" "$tmp/p4.exr" "$tmp/grow.exr" --output "$tmp/grow.exr" > /dev/null || fail "adding p4 (output named as a part too) exited $?"
same "$tmp/grow.exr" "$tmp/full.exr" "parts added to an existing output"

# --- Refusals: another render (by field), a sample held twice, gaps, a stopped part, no W.
refused() {
  local what=$1 pattern=$2
  shift 2
  rm -f "$tmp/refused.exr"
  "$merge" "$@" > /dev/null 2> "$tmp/refused.err" && fail "$what: merge accepted"
  grep -q -- "$pattern" "$tmp/refused.err" || fail "$what: $(cat "$tmp/refused.err")"
  [ "$(wc -l < "$tmp/refused.err")" = 1 ] || fail "$what: more than one line"
}
"$render" "$cbox" "${size[@]}" "${spp[@]}" -q --seed 3 --pass 2/4 --output "$tmp/seed3.exr" > /dev/null
refused "other seed" "seed3.exr: a part of another render: seed is '3' there but '2' in .*p1.exr" \
  "$tmp/p1.exr" "$tmp/seed3.exr" --output "$tmp/refused.exr"
"$render" "$cbox" "${opts[@]}" --integrator direct_mis --pass 2/4 --output "$tmp/direct.exr" > /dev/null
refused "other integrator" "integrator is 'direct_mis' there but 'path_mis'" "$tmp/p1.exr" "$tmp/direct.exr" --output "$tmp/refused.exr"
echo "# edited" >> "$tmp/elsewhere/meshes/floor.obj"
"$render" "$copy" "${opts[@]}" --pass 2/4 --output "$tmp/edited.exr" > /dev/null
refused "edited copy" "scene content (hash of the XML and its meshes) is '[0-9a-f]*' there but '[0-9a-f]*'" \
  "$tmp/p1.exr" "$tmp/edited.exr" --output "$tmp/refused.exr"
refused "overlap" "p1b.exr overlaps .*p1.exr: both hold samples \[0, 2) of pixels \[0, 36) x \[0, 28)" \
  "$tmp/p1.exr" "$(cp "$tmp/p1.exr" "$tmp/p1b.exr"; echo "$tmp/p1b.exr")" --output "$tmp/refused.exr"
refused "already in the output" "the existing --output has them already" "$tmp/p1.exr" --output "$tmp/m12.exr"
"$render" "$cbox" "${opts[@]}" --crop 0 0 18 28 --output "$tmp/left.exr" > /dev/null
refused "gap" "504 pixels are covered by no part (--allow-gaps to accept)" "$tmp/left.exr" --output "$tmp/refused.exr"
"$merge" "$tmp/left.exr" --allow-gaps --output "$tmp/gaps.exr" > "$tmp/gaps.out" || fail "--allow-gaps exited $?"
grep -q "8 samples per pixel, 504 pixels without any" "$tmp/gaps.out" || fail "--allow-gaps: $(cat "$tmp/gaps.out")"
"$render" "$cbox" "${opts[@]}" --crop 18 0 36 28 --output "$tmp/right.exr" > /dev/null
"$merge" "$tmp/right.exr" --output "$tmp/gaps.exr" > /dev/null || fail "filling the gaps of a merged image exited $?"
same "$tmp/gaps.exr" "$tmp/full.exr" "two crops, one added to the merge with gaps"
"$render" "$cbox" "${size[@]}" "${seed[@]}" -q --spp 20000 --pass 1/2 --time-limit 0.2 --output "$tmp/stopped.exr" > /dev/null 2>&1
refused "stopped part" "stopped.exr: holds [0-9]* of the 10080000 samples of its samples \[0, 10000) .*render --resume, or pass --allow-incomplete" \
  "$tmp/stopped.exr" --output "$tmp/refused.exr"
"$merge" "$tmp/stopped.exr" --allow-incomplete --output "$tmp/incomplete.exr" > "$tmp/incomplete.out" || fail "--allow-incomplete exited $?"
grep -q "(1 block stopped early)" "$tmp/incomplete.out" || fail "--allow-incomplete: $(cat "$tmp/incomplete.out")"
refused "output without W" "full.exr: exists but has no weight channel W" "$tmp/p1.exr" --output "$tmp/full.exr"
echo "merge_cli_test: ok"
