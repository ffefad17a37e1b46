#!/usr/bin/env bash
# Renders that survive a stop: SIGTERM and SIGUSR1 end a render as SIGINT does (the image of the
# samples done, a message, exit 128 + signal), --resume renders only the samples an output lacks
# and equals the uninterrupted render to float rounding (after SIGTERM, SIGUSR1 and SIGKILL with
# --checkpoint), refuses the output of another render naming the field, and says when there is
# nothing left. Passes and crops are checked up front (exit 2 naming the limit), and a pass's
# line states the samples it rendered.
# Usage: render_resume_cli_test.sh RENDER MERGE IMGDIFF PROJECT_DATA_DIR
set -uo pipefail
render=$1 merge=$2 imgdiff=$3 data=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cbox="$data/scenes/cbox/cbox.xml"
# A render of ~1 s on 2 threads, in wavefronts small enough to stop between.
# `job` without one setting: job_but NAME prints the rest, for a test that changes NAME.
declare -A setting=([--resolution]=48x36 [--spp]=512 [--seed]=4 [--wavefront]=65536)
job_but() { local k; for k in "${!setting[@]}"; do [ "$k" = "$1" ] || printf '%s\n%s\n' "$k" "${setting[$k]}"; done; echo -q; }
mapfile -t job < <(job_but none)
# Float rounding: the merged and resumed images differ from one run by ~1e-6 at most; a pass
# counted twice or missing is off by ~1e-1.
same() { "$imgdiff" "$1" "$2" --metric max --threshold 1e-4 > "$tmp/diff.txt" || fail "$3: $(cat "$tmp/diff.txt")"; }

# --- Up front: bad passes and crops are usage errors naming the limit, before anything renders.
expect_usage() {
  local what=$1 pattern=$2
  shift 2
  "$render" "$cbox" "$@" --output "$tmp/never.exr" > /dev/null 2> "$tmp/usage.err"
  local rc=$?
  [ $rc = 2 ] || fail "$what: exit $rc, expected 2: $(cat "$tmp/usage.err")"
  grep -q -- "$pattern" "$tmp/usage.err" || fail "$what: stderr lacks '$pattern': $(cat "$tmp/usage.err")"
  [ "$(wc -l < "$tmp/usage.err")" = 1 ] || fail "$what: more than one line on stderr"
  [ -e "$tmp/never.exr" ] && fail "$what: an image was written"
  return 0
}
small=(--resolution 32x24 -q)
expect_usage "more passes than samples" "n must be at most 4" "${small[@]}" --spp 4 --pass 1/5
expect_usage "pass 3/4 of 2 spp" "n must be at most 2" "${small[@]}" --spp 2 --pass 3/4
expect_usage "pass 0/4" "1 <= i <= n" "${small[@]}" --spp 4 --pass 0/4
expect_usage "pass 5/4" "1 <= i <= n" "${small[@]}" --spp 4 --pass 5/4
expect_usage "crop beyond the width" "x1 must be at most 32" "${small[@]}" --crop 0 0 40 10
expect_usage "crop beyond the height" "y1 must be at most 24" "${small[@]}" --crop 0 0 10 30
expect_usage "empty crop" "window is empty" "${small[@]}" --crop 10 0 10 10
expect_usage "negative crop" "must be >= 0" "${small[@]}" --crop -2 0 10 10
"$render" "$cbox" "${small[@]}" --spp 4 --pass 4/4 --output "$tmp/p4.exr" > "$tmp/p4.out" || fail "--pass 4/4 of 4 spp exited $?"
grep -q "1 spp (pass 4/4: samples \[3, 4) of 4)" "$tmp/p4.out" || fail "a pass's line: $(cat "$tmp/p4.out")"

# --- The uninterrupted render every stopped one must equal once resumed (and --checkpoint
# changes no bit of a render).
"$render" "$cbox" "${job[@]}" --output "$tmp/ref.exr" > /dev/null || fail "reference render exited $?"
"$render" "$cbox" "${job[@]}" --checkpoint 0.05 --output "$tmp/cp.exr" > /dev/null || fail "--checkpoint render exited $?"
cmp -s "$tmp/ref.png" "$tmp/cp.png" || fail "--checkpoint changed the image"

# Starts a checkpointed render of `job` into $1, sends signal $2 once its first checkpoint is on
# disk (the render is then under way), and leaves its exit status in $rc.
stop_with() {
  local out=$1 sig=$2
  rm -f "$out"
  "$render" "$cbox" "${job[@]}" --checkpoint 0.05 --output "$out" > "$tmp/stop.out" 2> "$tmp/stop.err" &
  local pid=$! i
  for i in $(seq 600); do [ -e "$out" ] && break; sleep 0.05; done
  [ -e "$out" ] || fail "no checkpoint appeared within 30 s"
  kill -s "$sig" $pid
  wait $pid
  rc=$?
}
for sig in TERM USR1 KILL; do
  out="$tmp/stopped-$sig.exr"
  stop_with "$out" $sig
  case $sig in TERM) want=143 ;; USR1) want=138 ;; KILL) want=137 ;; esac
  [ $rc = $want ] || fail "SIG$sig: exit $rc, expected $want (the render may have ended before the signal): $(cat "$tmp/stop.err")"
  if [ $sig != KILL ]; then
    grep -Eq "stopped early \(SIG$sig\) after [0-9]+ of 884736 samples; the image holds those" "$tmp/stop.err" ||
      fail "SIG$sig: no stopped-early message: $(cat "$tmp/stop.err")"
    grep -Eq "stopped at [0-9]+ of 884736 samples" "$tmp/stop.out" || fail "SIG$sig: the line lacks the samples: $(cat "$tmp/stop.out")"
  fi
  # merge sees the stop in the record; --resume renders the rest.
  "$merge" "$out" --output "$tmp/m.exr" > /dev/null 2> "$tmp/merge.err" && fail "SIG$sig: merge accepted a stopped part"
  grep -q "stopped early.*render --resume" "$tmp/merge.err" || fail "SIG$sig: merge: $(cat "$tmp/merge.err")"
  "$render" "$cbox" "${job[@]}" --resume --output "$out" > "$tmp/resume.out" 2> "$tmp/resume.err" ||
    fail "SIG$sig: --resume exited $?: $(cat "$tmp/resume.err")"
  done_before=$(sed -nE 's/.*resuming .*: ([0-9]+) of 884736 samples done, rendering the other ([0-9]+)$/\1/p' "$tmp/resume.err")
  [ -n "$done_before" ] && [ "$done_before" -gt 0 ] && [ "$done_before" -lt 884736 ] ||
    fail "SIG$sig: --resume did not continue a partial: $(cat "$tmp/resume.err")"
  grep -q "resumed at $done_before of 884736 samples" "$tmp/resume.out" || fail "SIG$sig: resumed line: $(cat "$tmp/resume.out")"
  same "$out" "$tmp/ref.exr" "SIG$sig, resumed"
done

# --- Nothing left: says so, exits 0, leaves the file alone.
cp "$tmp/stopped-TERM.exr" "$tmp/before.exr"
"$render" "$cbox" "${job[@]}" --resume --output "$tmp/stopped-TERM.exr" > "$tmp/again.out" || fail "complete --resume exited $?"
grep -q "holds all 884736 samples of this render already (--resume): nothing to render" "$tmp/again.out" ||
  fail "complete --resume: $(cat "$tmp/again.out")"
cmp -s "$tmp/before.exr" "$tmp/stopped-TERM.exr" || fail "a complete --resume rewrote the file"
# No file yet: renders from scratch (the same image as without --resume).
"$render" "$cbox" "${job[@]}" --resume --output "$tmp/fresh.exr" > /dev/null || fail "--resume without a file exited $?"
cmp -s "$tmp/ref.png" "$tmp/fresh.png" || fail "--resume from scratch differs from a plain render"

# --- Another render's output is refused, naming the field and both values (exit 2, before rendering).
resume_refused() {
  local what=$1 pattern=$2 option=$3
  shift 2
  local rest
  mapfile -t rest < <(job_but "$option")
  "$render" "$cbox" "${rest[@]}" "$@" --resume --output "$tmp/stopped-USR1.exr" > /dev/null 2> "$tmp/refused.err"
  local rc=$?
  [ $rc = 2 ] || fail "resume, $what: exit $rc, expected 2"
  grep -q -- "$pattern" "$tmp/refused.err" || fail "resume, $what: $(cat "$tmp/refused.err")"
}
resume_refused "other seed" "seed is '4' in the file, '5' here" --seed 5
resume_refused "other sampler" "sampler is 'independent' in the file, 'sobol' here" --sampler sobol
resume_refused "other pass" "sample range (--spp, --pass) is \[0, 512) in the file, \[256, 512) here" --pass 2/2
resume_refused "other spp" "sample range (--spp, --pass) is \[0, 512) in the file, \[0, 256) here" --spp 256
resume_refused "other crop" "crop is '0 0 48 36' in the file, '0 0 24 36' here" --crop 0 0 24 36
resume_refused "other integrator" "integrator is 'path_mis' in the file, 'direct_mis' here" --integrator direct_mis
resume_refused "other size" "image size is '48 36' in the file, '40 30' here" --resolution 40x30
"$render" "$cbox" "${small[@]}" --spp 4 --output "$tmp/plain.exr" > /dev/null
cp "$tmp/plain.png" "$tmp/plain-copy.exr" 2>/dev/null
"$render" "$cbox" "${small[@]}" --spp 4 --resume --output "$tmp/plain-copy.exr" > /dev/null 2> "$tmp/foreign.err"
[ $? = 2 ] && grep -q "cannot read image" "$tmp/foreign.err" || fail "resume of a non-EXR: $(cat "$tmp/foreign.err")"
echo "render_resume_cli_test: ok"
