#!/usr/bin/env bash
# The figures of docs/performance.md, measured side by side in one run (ratios within one run
# are what counts on a shared machine):
#   tutorial   Embree's own pathtracer on its Cornell box vs our render of data/bench/embree_cornell.xml
#              (whole process, 512x512, 16 spp, 8 bounces, no roulette), 1 and 2 threads
#   overhead   bench: whole 1-spp frames vs their bare Embree calls (cbox, veach, table), also paired
#   stream     paths/s against the stream size (paths per thread in flight) and queue memory
#   triangles  paths/s against triangle count (a tessellated sphere in the box, 32 .. 1M triangles)
#   knobs      the accuracy-versus-time knobs: time and relMSE against a reference on cbox, veach, table
#   math       the exact / highway / approx exp-log-sin-cos knob on the same scenes (tools/speed_math.sh)
#   lean       a diffuse-only scene in this build and in one without the other BSDF kernels
#              (tools/speed_lean.sh; builds the second configuration once, a few minutes)
# Usage: tools/speed_report.sh [BUILD_DIR] [SECTION...]   (default: build, all sections)
# Environment: NORI (../shared/nori), WORK (references and temporaries, /tmp/speed-report),
#   REF_SPP (knob references, 4096), KNOB_SPP (64), TUTORIAL_ROUNDS (5), OVERHEAD_REPS (5).
# Exit status: 0 done, 2 bad usage (an unknown option or section, no such build directory).
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "speed_report.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
all_sections=" tutorial overhead stream triangles knobs math lean "
for s in "${@:2}"; do [[ "$all_sections" == *" $s "* ]] || bad_usage "unknown section '$s'"; done
[ -d "${1:-.}" ] || bad_usage "no build directory '$1'"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
shift || true
sections=("$@")
((${#sections[@]})) || sections=(tutorial overhead stream triangles knobs math lean)
nori=${NORI:-$here/../shared/nori}
work=${WORK:-/tmp/speed-report}
ref_spp=${REF_SPP:-4096}
knob_spp=${KNOB_SPP:-64}
mkdir -p "$work"
render=$build/tools/render
scene=$here/data/bench/embree_cornell.xml

# Seconds of a whole command (wall clock).
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N); calc "$t1 - $t0"; }
# shellcheck source=tools/speed_common.sh
source "$here/tools/speed_common.sh"
# Paths per second from the render's own line.
paths_per_s() { sed -E 's/.* ([0-9.]+) M samples\/s.*/\1/'; }


tutorial() {
  local rounds=${TUTORIAL_ROUNDS:-5}
  echo "## Embree's tutorial vs ours (embree_cornell, 512x512, 8 bounces, no roulette; median of $rounds interleaved runs)"
  if ! command -v pathtracer >/dev/null; then echo "pathtracer not installed (apt-get install embree-tools)"; return; fi
  local fps=() one=() two=() k
  for ((k = 0; k < rounds; ++k)); do
    # Interleaved, so a change in the machine's load falls on all three alike.
    fps+=("$(cd "$work" && pathtracer -c /usr/share/doc/embree3/models/cornell_box.ecs --size 512 512 --spp 1 \
             --max-path-length 8 --benchmark 5 10 --legacy --threads 1 2>&1 | awk '/BENCHMARK_RENDER_AVG /{print $2}')")
    one+=("$(wall "$render" "$scene" --threads 1 --spp 16 -q --output "$work/ec1.exr")")
    two+=("$(wall "$render" "$scene" --threads 2 --spp 16 -q --output "$work/ec2.exr")")
  done
  local f t1 t2 tut ours1 ours2
  f=$(median "${fps[@]}"); t1=$(median "${one[@]}"); t2=$(median "${two[@]}")
  tut=$(calc "$f * 512 * 512 / 1000000")
  ours1=$(calc "16 * 512 * 512 / $t1 / 1000000")
  ours2=$(calc "16 * 512 * 512 / $t2 / 1000000")
  printf "%-44s %10s %8s\n" "what (1 thread unless said)" "M paths/s" "ratio"
  printf "%-44s %10.3f %8s\n" "Embree tutorial ($f fps x 512^2)" "$tut" "1.00"
  printf "%-44s %10.3f %8.2f\n" "ours, whole process, 16 spp" "$ours1" "$(calc "$ours1 / $tut")"
  printf "%-44s %10.3f %8.2f\n" "ours, 2 threads (ratio to ours 1 thread)" "$ours2" "$(calc "$ours2 / $ours1")"
}

overhead() {
  local reps=${OVERHEAD_REPS:-5}
  echo "## Whole frames vs their bare Embree calls (bench, 1 thread, 1 spp, ~65536 paths; medians of $reps interleaved repetitions, the ratio of the fastest ones, and the median ratio of frames and replays run back to back)"
  local scenes=("$scene" "$here/data/scenes/cbox/cbox.xml")
  for s in veach_mi/veach_mis.xml table/table_mis.xml; do
    [ -f "$nori/scenes/pa5/$s" ] && scenes+=("$nori/scenes/pa5/$s")
  done
  "$build/tools/bench" "${scenes[@]}" --benchmark_filter='^(frame|embree|paired)/' --benchmark_min_time=0.2 \
      --benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true --benchmark_color=false 2>/dev/null | sed -n '/^frame  /,$p'
}

stream() {
  echo "## Stream size (paths each thread carries at once): embree_cornell, 1 thread, 8 spp"
  printf "%-10s %10s %12s\n" "stream" "M paths/s" "queues MB"
  for n in 1024 4096 8192 16384 65536 262144 1048576 4194304; do
    local line
    line=$("$render" "$scene" --threads 1 --spp 8 -q --stream "$n" --wavefront $((n > 262144 ? n : 262144)) \
           --output "$work/stream.exr")
    printf "%-10s %10s %12s\n" "$n" "$(echo "$line" | paths_per_s)" "$(echo "$line" | sed -E 's/.*queues ([0-9.]+) MB.*/\1/')"
  done
}

triangles() {
  echo "## Triangle count: embree_cornell plus a tessellated sphere, 1 thread, 4 spp, 256x256"
  printf "%-10s %10s %12s\n" "triangles" "M paths/s" "build s"
  for n in 32 1024 32768 262144 1048576; do
    python3 - "$work/sphere-$n.obj" "$n" <<'PY'
import math, sys
path, n = sys.argv[1], int(sys.argv[2])
# A UV sphere with about n triangles: nu * nv quads, 2 triangles each.
nv = max(2, int(math.sqrt(n / 4))); nu = max(4, n // (2 * nv))
with open(path, "w") as f:
    for j in range(nv + 1):
        th = math.pi * j / nv
        for i in range(nu):
            ph = 2 * math.pi * i / nu
            f.write("v %.6f %.6f %.6f\n" % (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph)))
    for j in range(nv):
        for i in range(nu):
            a = j * nu + i + 1; b = j * nu + (i + 1) % nu + 1
            f.write("f %d %d %d\nf %d %d %d\n" % (a, a + nu, b, b, a + nu, b + nu))
PY
    sed -e "s|<emitter type=\"point\">|<mesh type=\"obj\"><string name=\"filename\" value=\"$work/sphere-$n.obj\"/><transform name=\"toWorld\"><scale value=\"90, 90, 90\"/><translate value=\"380, 420, 250\"/></transform><bsdf type=\"diffuse\"/></mesh>\n\t<emitter type=\"point\">|" \
        -e "s|meshes/|$here/data/bench/meshes/|g" "$scene" > "$work/tri-$n.xml"
    local line
    line=$("$render" "$work/tri-$n.xml" --threads 1 --spp 4 --resolution 256x256 -q --output "$work/tri.exr")
    printf "%-10s %10s %12s\n" "$(grep -c '^f ' "$work/sphere-$n.obj")" "$(echo "$line" | paths_per_s)" \
        "$(echo "$line" | sed -E 's/.*\(\+([0-9.]+) s build\).*/\1/')"
  done
}

knobs() {
  local rounds=${KNOB_ROUNDS:-3}
  echo "## Accuracy versus time knobs ($knob_spp spp, 2 threads; median seconds of $rounds rounds, each visiting the knobs in a rotated order; relMSE against WORK/NAME-ref.exr, path_mis, made at $ref_spp spp when missing)"
  [ -d "$nori/scenes/pa5" ] || { echo "Nori scenes not found at $nori"; return; }
  local knobs=("default:" "robust:--robust" "bvh-low:--accel-quality low" "bvh-medium:--accel-quality medium"
               "film-float:--film-float" "offset-1e-4:--fixed-offset 1e-4"
               "offset-1e-2:--fixed-offset 1e-2" "stream-1024:--stream 1024" "stream-65536:--stream 65536" "packets:--packets")
  knob_scene_table
  # Rounds in rotated orders: whichever knob runs first (cold) or in a slow minute is not always
  # the same one.
  local -A times rels
  local n=${#knobs[@]} r q
  for ((r = 0; r < rounds; ++r)); do
    for ((q = 0; q < n; ++q)); do
      local k=${knobs[$(((q + r * 3) % n))]}
      local kname=${k%%:*} args=${k#*:}
      for name in "${knob_scenes[@]}"; do
        local line
        # shellcheck disable=SC2086
        line=$("$render" -q --spp "$knob_spp" --resolution "${knob_res[$name]}" "${knob_xml[$name]}" $args --output "$work/knob.exr")
        times[$kname/$name]="${times[$kname/$name]:-}"" $(echo "$line" | sed -E 's/.*: ([0-9.]+) s render.*/\1/')"
        [ -n "${rels[$kname/$name]:-}" ] || rels[$kname/$name]=$(relmse "$work/knob.exr" "$work/$name-ref.exr")
      done
    done
  done
  printf "%-14s" "knob"
  for name in "${knob_scenes[@]}"; do printf " %10s %10s" "$name s" "relMSE"; done
  echo
  for k in "${knobs[@]}"; do
    local kname=${k%%:*}
    printf "%-14s" "$kname"
    for name in "${knob_scenes[@]}"; do
      # shellcheck disable=SC2086
      printf " %10s %10.5f" "$(median ${times[$kname/$name]})" "${rels[$kname/$name]}"
    done
    echo
  done
}

math() {
  echo "## exp/log/sin/cos in the SIMD kernels: render --math exact|highway|approx"
  WORK=$work REF_SPP=$ref_spp KNOB_SPP=$knob_spp bash "$here/tools/speed_math.sh" "$build" || true
}

lean() {
  echo "## A diffuse-only scene, this build against one compiled with only the diffuse kernel"
  WORK=$work bash "$here/tools/speed_lean.sh" "$build" || true
}

for s in "${sections[@]}"; do "$s"; echo; done
