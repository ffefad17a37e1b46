#!/usr/bin/env bash
# bench smoke test: captures the Cornell box's stage queues, runs a few stage benchmarks and one
# frame with its bare-Embree replay, separately and paired, and checks the overhead table is
# printed with the paired column. Timings are not
# checked (benchmarks, not timed tests); the test fails if a stage or the capture breaks.
set -euo pipefail
bench=$1
data=$2
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$bench" "$data/scenes/cbox/cbox.xml" --benchmark_min_time=0.01 \
  --benchmark_filter='stage/(camera-rays|trace-closest|sample-lights|bsdf-diffuse|continue-paths|splat)|frame/path_mis|embree/path_mis|paired/path_mis' \
  --benchmark_color=false >"$out" 2>&1 || { cat "$out"; echo "bench failed"; exit 1; }
for name in stage/camera-rays@0/cbox stage/trace-closest@1/cbox stage/sample-lights@1/cbox stage/bsdf-diffuse@1/cbox \
            stage/continue-paths@1/cbox stage/splat@0/cbox frame/path_mis/cbox embree/path_mis/cbox paired/path_mis/cbox; do
  grep -q "^$name" "$out" || { cat "$out"; echo "missing benchmark $name"; exit 1; }
done
grep -Eq '^path_mis/cbox +[0-9.]+ +[0-9.]+ +[0-9.]+x +[0-9.]+x$' "$out" || { cat "$out"; echo "no overhead table"; exit 1; }
# A scene that does not exist is an error, not a crash.
if "$bench" /nonexistent.xml --benchmark_filter=none >"$out" 2>&1; then echo "bench accepted a missing scene"; exit 1; fi
grep -q "nonexistent.xml" "$out" || { cat "$out"; echo "error does not name the file"; exit 1; }
# --dialect is ours, checked before Google Benchmark sees the other flags: exit 2, one line.
rc=0
"$bench" --dialect=ethz --benchmark_filter=none >"$out" 2>&1 || rc=$?
[ $rc = 2 ] || { cat "$out"; echo "bench accepted --dialect=ethz"; exit 1; }
grep -q "expected nori|eth" "$out" || { cat "$out"; echo "the --dialect error does not list the choices"; exit 1; }
echo "bench_cli_test: ok"
