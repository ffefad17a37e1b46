#!/usr/bin/env bash
# speed_lean.sh usage test: --help, a bad option and a missing full build give the documented
# exit statuses (0, 2, 2) without building or measuring anything (the measurement itself takes
# minutes and a second build: run tools/speed_lean.sh by hand).
set -uo pipefail
script=$1
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$script" --help >"$out" 2>&1 || { cat "$out"; echo "--help failed"; exit 1; }
grep -q "WF_BSDF_TYPES=diffuse" "$out" || { cat "$out"; echo "--help does not describe the lean build"; exit 1; }
"$script" --no-such-option >"$out" 2>&1
[ $? -eq 2 ] || { cat "$out"; echo "a bad option did not exit 2"; exit 1; }
"$script" /nonexistent-build >"$out" 2>&1
[ $? -eq 2 ] || { cat "$out"; echo "a missing full build did not exit 2"; exit 1; }
grep -q "/nonexistent-build" "$out" || { cat "$out"; echo "the error does not name the build dir"; exit 1; }
echo "speed_lean_cli_test: ok"
