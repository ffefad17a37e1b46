#!/usr/bin/env bash
# The sanitizer part of CI (.ci/run calls it after tools/quickstart test): builds the whole
# project with clang, AddressSanitizer and UndefinedBehaviorSanitizer (any report fatal) and
# libFuzzer's instrumentation in its own folder (WF_SANITIZE, WF_FUZZ; the SIMD kernels for this
# machine's own target), runs the fast label there (unit tests, and the replay of every kept
# fuzz case: fuzz_replay_*) and the command-line tests (*_cli_test), then fuzzes each harness
# for FUZZ_SECONDS (tools/fuzz.sh). Installs clang and its runtimes when missing, as
# tools/quickstart installs the rest.
# Usage: tools/ci_sanitizers.sh   (no arguments)
# Environment: BUILD_DIR (build-asan), FUZZ_SECONDS (30), CMAKE_CXX_COMPILER_LAUNCHER (e.g. ccache).
# Exit status: 0 all passed, 1 a test failed or the fuzzer found something, 2 bad usage or a
#   failed build.
set -euo pipefail
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }
bad_usage() { { echo "ci_sanitizers.sh: $*"; usage; } >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; -*) bad_usage "unknown option $1" ;; esac
(($# == 0)) || bad_usage "takes no arguments"

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build-asan}
seconds=${FUZZ_SECONDS:-30}
jobs=$(nproc 2>/dev/null || echo 2)

packages=(clang libclang-rt-dev llvm)  # the compiler, its sanitizer and fuzzer runtimes, llvm-symbolizer
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "ci_sanitizers: installing ${missing[*]}" >&2
  sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

t0=$(date +%s)
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWF_SANITIZE=ON -DWF_FUZZ=ON \
    >/dev/null || exit 2
cmake --build "$build" -j "$jobs" || exit 2
t1=$(date +%s)
# Leaks count too; a sanitizer report fails the test that printed it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
ctest --test-dir "$build" --output-on-failure -j "$jobs" -L fast || status=1
ctest --test-dir "$build" --output-on-failure -j "$jobs" -R '_cli_test$' -LE fast || status=1
t2=$(date +%s)
BUILD_DIR=$build "$here/tools/fuzz.sh" "$seconds" || status=1
t3=$(date +%s)
echo "ci_sanitizers: build $((t1 - t0)) s, tests $((t2 - t1)) s, fuzzing $((t3 - t2)) s; status $status"
exit "$status"
