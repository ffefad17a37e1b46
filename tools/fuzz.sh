#!/usr/bin/env bash
# Fuzzes the loaders: builds the libFuzzer harnesses of tests/fuzz/ (scene_xml: the XML scene loader
# on text in memory, meshes from a small folder; obj: the OBJ loader; exr and png: the image
# readers imgdiff, merge and convergence use) with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, makes their seed corpora from data/ and ../shared/nori (read here,
# at run time; copies go only below the build folder), and runs each harness for SECONDS.
# Two harnesses run at a time (JOBS). New inputs that reach new code are kept in
# BUILD_DIR/fuzz-corpus/<harness>, so later runs start where earlier ones stopped.
# A finding (crash, sanitizer report, an exception other than wf::Error, a broken invariant, a
# timeout, more than 1 GB in one allocation) stops that harness and is saved as
# BUILD_DIR/fuzz-findings/<harness>/<kind>-<hash>: fix it, then keep the input as
# data/fuzz/<harness>/<name> (the fuzz_replay_<harness> test replays it in every build).
# Prints, per harness, the seconds run, executions, executions per second, corpus size and
# findings.
# Usage: tools/fuzz.sh [SECONDS [HARNESS...]]   (default 60 s; harnesses: scene_xml obj exr png)
# Environment: BUILD_DIR (build-asan, the sanitizer CI's folder), JOBS (2), NORI (../shared/nori),
#   CMAKE_CXX_COMPILER_LAUNCHER (e.g. ccache).
# Exit status: 0 no finding, 1 a finding, 2 bad usage or a failed build.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "fuzz.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
all_harnesses=(scene_xml obj exr png)
seconds=${1:-60}
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || bad_usage "SECONDS must be a positive whole number, got '$seconds'"
shift || true
harnesses=("$@")
((${#harnesses[@]})) || harnesses=("${all_harnesses[@]}")
for h in "${harnesses[@]}"; do
  [[ " ${all_harnesses[*]} " == *" $h "* ]] || bad_usage "unknown harness '$h' (known: ${all_harnesses[*]})"
done
jobs=${JOBS:-2}
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || bad_usage "JOBS must be a positive whole number, got '$jobs'"

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build-asan}
nori=${NORI:-$here/../shared/nori}
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-dev)" >&2; exit 2; }

# ---- Build (configures the folder on first use; an existing one is reused as it is).
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWF_SANITIZE=ON -DWF_FUZZ=ON \
      >/dev/null || exit 2
fi
grep -q '^WF_FUZZ:BOOL=ON' "$build/CMakeCache.txt" || { echo "fuzz.sh: $build is not a WF_FUZZ build" >&2; exit 2; }
targets=(render)
for h in "${harnesses[@]}"; do targets+=("${h}_fuzzer"); done
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target "${targets[@]}" >/dev/null || exit 2

# ---- Seeds, made afresh each run from the project's and Nori's files (small ones only).
seeds=$build/fuzz-seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{scene_xml,obj,exr,png}
copy_small() {  # copy_small DEST MAX_BYTES EXT DIR...: every *.EXT of at most MAX_BYTES below the DIRs
  local dest=$1 max=$2 ext=$3 dir f
  shift 3
  for dir in "$@"; do
    [ -d "$dir" ] || continue
    while IFS= read -r -d '' f; do
      cp "$f" "$dest/$(echo "${f#"$dir"/}" | tr '/' '_')"
    done < <(find "$dir" -name "*.$ext" -size -"$((max + 1))"c -print0)
  done
}
copy_small "$seeds/scene_xml" 65536 xml "$here/data" "$nori/scenes"
# The same scenes with their meshes pointed at the harness's files, so that loading goes on.
for f in "$seeds"/scene_xml/*.xml; do
  sed -E 's/(name="filename"[[:space:]]+value=")[^"]*"/\1m.obj"/g' "$f" >"${f%.xml}-meshes.xml"
done
copy_small "$seeds/obj" 65536 obj "$here/data" "$nori/scenes"
copy_small "$seeds/exr" 65536 exr "$here/data"
copy_small "$seeds/png" 131072 png "$here/data" "$nori/references"
# Small renders: every EXR compression, a partial render (weight channel, wf.* attributes) and
# the PNG previews.
seed_render() {  # the sanitizer build's own render: a report here is a finding too
  "$build/tools/render" -q "$here/data/scenes/cbox/cbox.xml" "$@" >/dev/null ||
      { echo "fuzz.sh: the seed render (render $*) failed" >&2; exit 1; }
}
for c in none rle zips zip piz; do
  seed_render --spp 1 --resolution 8x6 --exr-compression "$c" --output "$seeds/exr/render-$c.exr"
done
seed_render --spp 2 --resolution 16x12 --pass 1/2 --output "$seeds/exr/render-pass.exr"
mv "$seeds"/exr/*.png "$seeds/png/"

# ---- Runs: JOBS harnesses at a time, each for SECONDS.
corpus=$build/fuzz-corpus
findings=$build/fuzz-findings
run_harness() {
  local h=$1 dict=()
  mkdir -p "$corpus/$h" "$findings/$h" "$here/data/fuzz/$h"
  [ -f "$here/tests/fuzz/$h.dict" ] && dict=(-dict="$here/tests/fuzz/$h.dict")
  # -malloc_limit_mb: one allocation above 1 GB is a finding (our checks keep loaders far below).
  "$build/fuzz/${h}_fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 -malloc_limit_mb=1024 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/$h/" "${dict[@]}" \
      "$corpus/$h" "$seeds/$h" "$here/data/fuzz/$h" >"$build/fuzz-$h.log" 2>&1 || true
}
touch "$build/fuzz-start"  # findings of this run are the files newer than this
running=0
for h in "${harnesses[@]}"; do
  run_harness "$h" &
  running=$((running + 1))
  if ((running >= jobs)); then wait -n; running=$((running - 1)); fi
done
wait

# ---- Report.
status=0
printf "%-10s %8s %12s %10s %8s %9s  %s\n" harness seconds executions "execs/s" corpus findings log
for h in "${harnesses[@]}"; do
  log=$build/fuzz-$h.log
  stat() { awk -v k="stat::$1:" '$1 == k { print $2 }' "$log" | tail -1; }
  # slow-unit-* files are inputs slower than 10 s, not failures (a timeout is one: 20 s).
  found=$(find "$findings/$h" -type f -newer "$build/fuzz-start" ! -name 'slow-unit-*' | wc -l)
  ((found == 0)) || status=1
  printf "%-10s %8s %12s %10s %8s %9s  %s\n" "$h" "$seconds" "$(stat number_of_executed_units)" \
      "$(stat average_exec_per_sec)" "$(find "$corpus/$h" -type f | wc -l)" "$found" "$log"
done
if ((status)); then
  echo "fuzz.sh: findings under $findings (each log ends with the report)" >&2
  find "$findings" -type f -newer "$build/fuzz-start" ! -name 'slow-unit-*' >&2
fi
exit "$status"
