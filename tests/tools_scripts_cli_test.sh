#!/usr/bin/env bash
# Every script in tools/ answers --help (exit 0, its usage naming it, on stdout) and refuses an
# unknown option, and a bad positional argument where it takes names, with its usage on stderr
# and exit 2, before doing any work.
set -uo pipefail
tools=$1
out=$(mktemp)
err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
fail() { echo "tools_scripts_cli_test: $*"; echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; exit 1; }
# expect_usage_error SCRIPT ARGS...: exit 2, the usage on stderr.
expect_usage_error() {
  local script=$1
  shift
  bash "$script" "$@" >"$out" 2>"$err"
  local status=$?
  ((status == 2)) || fail "$(basename "$script") $*: exit $status, expected 2"
  grep -q "$(basename "$script")" "$err" || fail "$(basename "$script") $*: no usage on stderr"
  (($(wc -l <"$err") >= 2)) || fail "$(basename "$script") $*: a one-line refusal without the usage"
}
count=0
for script in "$tools"/*.sh "$tools"/quickstart "$tools"/slurm-render; do
  name=$(basename "$script")
  bash "$script" --help >"$out" 2>"$err" || fail "$name --help: exit $?"
  grep -q "$name" "$out" || fail "$name --help: the usage does not name the script"
  expect_usage_error "$script" --no-such-option
  count=$((count + 1))
done
((count >= 10)) || fail "only $count scripts found in $tools"
# Positional arguments that name things are checked too.
expect_usage_error "$tools/speed_report.sh" "$tools/.." no-such-section
expect_usage_error "$tools/compare_references.sh" /tmp no-such-scene
expect_usage_error "$tools/fuzz.sh" 0
expect_usage_error "$tools/fuzz.sh" 10 no-such-harness
expect_usage_error "$tools/quickstart" no-such-command
expect_usage_error "$tools/make_regression_refs.sh" extra-argument
echo "tools_scripts_cli_test: ok ($count scripts)"
