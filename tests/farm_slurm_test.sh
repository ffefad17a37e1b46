#!/usr/bin/env bash
# tools/slurm-render on a real one-node Slurm cluster started here: munged, slurmctld and slurmd
# as root, with a slurm.conf generated in a temporary folder (proctrack/linuxproc, task/none, its
# own ports, state and logs). Checks that
#   1. 4 parts and their merge equal the single-machine render to float rounding;
#   2. parts whose runs are cut by --time-limit-per-part (stopped mid-render, requeued, resumed
#      from their image) still merge to the single-machine render;
#   3. a part that fails makes --wait exit 1 naming it, and no merge runs.
# Stops the daemons it started by their pids. Skips (exit 77) when not root or when Slurm or
# munge is not installed (.ci/run installs them).
# Usage: farm_slurm_test.sh BIN_DIR PROJECT_DATA_DIR SLURM_RENDER
set -uo pipefail
bin=$1 data=$2 slurm_render=$3
skip() { echo "farm_slurm_test: skipped: $*"; exit 77; }
[ "$(id -u)" = 0 ] || skip "needs root (munged, slurmctld and slurmd run as root here)"
for c in munged slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v $c > /dev/null || skip "$c not found (apt-get install slurm-wlm munge)"
done
fail() {
  echo "FAIL: $*" >&2
  for f in "$tmp"/log/*.log "$tmp"/out/*.slurm/*.log; do [ -f "$f" ] && { echo "--- $f" >&2; tail -n 30 "$f" >&2; }; done
  exit 1
}

# --- A cluster of one node in a temporary folder (755: munged wants its socket's path searchable).
tmp=$(mktemp -d /tmp/wf-farm.XXXXXX)
chmod 755 "$tmp"
export SLURM_CONF=$tmp/slurm.conf
pids=()
stop_cluster() {
  if [ -f "$tmp/slurmctld.pid" ]; then
    scancel --quiet --user="$(id -un)" 2> /dev/null
    for _ in $(seq 30); do [ -z "$(squeue -h 2> /dev/null)" ] && break; sleep 1; done
  fi
  local f pid
  for f in slurmd slurmctld munge/munged; do
    [ -f "$tmp/$f.pid" ] || continue
    pid=$(cat "$tmp/$f.pid")
    kill "$pid" 2> /dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  done
  rm -rf "$tmp"
}
trap stop_cluster EXIT

# Two free TCP ports (not listening on this machine), for slurmctld and slurmd.
listening() {
  local sl local_address rest
  cat /proc/net/tcp /proc/net/tcp6 2> /dev/null | while read -r sl local_address _ state rest; do
    [ "$state" = 0A ] && echo $((16#${local_address##*:}))
  done
}
free_port() {
  local p
  while :; do
    p=$((20000 + RANDOM % 30000))
    listening | grep -qx "$p" || { echo $p; return; }
  done
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$slurmd_port" = "$ctld_port" ] && slurmd_port=$((ctld_port + 1))

mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/out"
chmod 755 "$tmp/munge"
head -c 1024 /dev/urandom > "$tmp/munge/munge.key"
chmod 600 "$tmp/munge/munge.key"
munged --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/log/munged.log" --seed-file="$tmp/munge/munged.seed" || fail "munged did not start"
host=$(hostname -s)
cpus=$(nproc)
# cred_expire is also how long a requeued job waits before it may start again (120 s by default).
cat > "$SLURM_CONF" <<EOF
ClusterName=wffarm
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket,cred_expire=10
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=2
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
KillWait=10
MinJobAge=600
NodeName=farmnode NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=farm Nodes=farmnode Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" -N farmnode || fail "slurmd did not start"
for _ in $(seq 60); do [ "$(sinfo -h -N -o %t 2> /dev/null)" = idle ] && break; sleep 0.5; done
[ "$(sinfo -h -N -o %t 2> /dev/null)" = idle ] || fail "the node did not come up: $(sinfo 2>&1)"
echo "farm_slurm_test: one-node cluster up (slurmctld :$ctld_port, slurmd :$slurmd_port, $cpus CPUs) (${SECONDS} s)"

# --- A small Cornell box, in a folder of its own as a cluster user would have it.
mkdir -p "$tmp/scene"
cp -r "$data/scenes/cbox/." "$tmp/scene/"
sed 's/name="width" value="256"/name="width" value="64"/; s/name="height" value="256"/name="height" value="48"/' \
  "$tmp/scene/cbox.xml" > "$tmp/scene/small.xml"
scene=$tmp/scene/small.xml
same() { "$bin/imgdiff" "$1" "$2" --metric max --threshold 1e-4 > "$tmp/diff.txt" || fail "$3: $(cat "$tmp/diff.txt")"; }
export SLURM_RENDER_POLL=1

# --- 1. Four parts and the merge.
"$bin/render" "$scene" --spp 32 -q --output "$tmp/ref1.exr" > /dev/null || fail "reference render exited $?"
"$slurm_render" "$scene" --parts 4 --spp 32 --output "$tmp/out/four.exr" --bin "$bin" --wait > "$tmp/four.out" 2>&1 ||
  fail "slurm-render --parts 4 exited $?: $(cat "$tmp/four.out")"
grep -Eq "parts: job array [0-9]+ \(tasks 1-4\)" "$tmp/four.out" || fail "no parts job id: $(cat "$tmp/four.out")"
grep -Eq "merge: job [0-9]+, after every part succeeds" "$tmp/four.out" || fail "no merge job id: $(cat "$tmp/four.out")"
for i in 1 2 3 4; do [ -f "$tmp/out/four.slurm/part-$i.exr" ] && [ -f "$tmp/out/four.slurm/part-$i.log" ] || fail "part $i's image or log missing"; done
grep -q "merged 4 parts into .*: 32 samples per pixel" "$tmp/out/four.slurm/merge.log" || fail "merge log: $(cat "$tmp/out/four.slurm/merge.log")"
same "$tmp/out/four.exr" "$tmp/ref1.exr" "4 Slurm parts"
echo "farm_slurm_test: 4 parts merged, equal to the single render (${SECONDS} s)"

# --- 2. Parts cut by the time limit per part: each run gets 20 s and stops 5 s before.
# Calibrate the samples so that a part takes ~35 s on one CPU: three runs, and at least two
# even if the machine turns 2x faster than it was while calibrating.
rate=$("$bin/render" "$scene" --spp 128 --threads 1 -q --output "$tmp/calib.exr" | sed -nE 's/.*, ([0-9.]+) M samples\/s.*/\1/p')
[ -n "$rate" ] || fail "no calibration rate"
spp=$(awk -v r="$rate" 'BEGIN { s = int(2 * 35 * r * 1e6 / (64 * 48)); print (s < 64 ? 64 : s) }')
"$bin/render" "$scene" --spp "$spp" --threads "$cpus" -q --output "$tmp/ref2.exr" > /dev/null || fail "reference render 2 exited $?"
"$slurm_render" "$scene" --parts 2 --spp "$spp" --time-limit-per-part 20 --checkpoint 3 --output "$tmp/out/cut.exr" \
  --bin "$bin" --wait > "$tmp/cut.out" 2>&1 || fail "slurm-render with a time limit exited $?: $(cat "$tmp/cut.out")"
array=$(awk '$1 == "parts" { print $2 }' "$tmp/out/cut.slurm/jobs")
for i in 1 2; do
  log=$tmp/out/cut.slurm/part-$i.log
  grep -q "part $i: this run's time is up; requeueing ${array}_$i" "$log" || fail "part $i was not stopped and requeued: $(cat "$log")"
  grep -Eq "stopped early \(SIGUSR1\) after [0-9]+ of" "$log" || fail "part $i: no stop message: $(cat "$log")"
  done_before=$(sed -nE 's/.*resuming .*: ([0-9]+) of ([0-9]+) samples done.*/\1 \2/p' "$log" | head -1)
  read -r held planned <<< "$done_before"
  [ -n "$held" ] && [ "$held" -gt 0 ] && [ "$held" -lt "$planned" ] || fail "part $i did not resume mid-render: $(cat "$log")"
  restarts=$(scontrol -o show job "${array}_$i" | grep -o 'Restarts=[0-9]*' | cut -d= -f2)
  [ "${restarts:-0}" -ge 1 ] || fail "part $i: Slurm reports $restarts restarts"
  echo "farm_slurm_test: part $i: $((restarts + 1)) runs, the first stopped at $held of $planned samples"
done
same "$tmp/out/cut.exr" "$tmp/ref2.exr" "parts cut by the time limit and resumed"
echo "farm_slurm_test: 2 parts of $spp spp stopped by the time limit, requeued and resumed: equal to the single render (${SECONDS} s)"
# --- 3. A failed part: --wait exits 1 naming it, and the merge never runs. Part 1's folder
# holds an image of another render (the first of 2 parts of $spp spp), which its --resume
# refuses (exit 2).
mkdir -p "$tmp/out/failed.slurm"
cp "$tmp/out/cut.slurm/part-1.exr" "$tmp/out/failed.slurm/part-1.exr"
"$slurm_render" "$scene" --parts 2 --spp 16 --output "$tmp/out/failed.exr" --bin "$bin" --wait > "$tmp/failed.out" 2>&1
rc=$?
[ $rc = 1 ] || fail "slurm-render with a failing part exited $rc, expected 1: $(cat "$tmp/failed.out")"
grep -q "part 1: FAILED (exit 2:0), see .*failed.slurm/part-1.log" "$tmp/failed.out" || fail "the failed part is not named: $(cat "$tmp/failed.out")"
grep -q "cannot resume: not a partial of this render: sample range" "$tmp/out/failed.slurm/part-1.log" ||
  fail "part 1's log lacks the reason: $(cat "$tmp/out/failed.slurm/part-1.log")"
[ -e "$tmp/out/failed.exr" ] && fail "a merged image despite a failed part"
echo "farm_slurm_test: a failed part: --wait exits 1 naming it, no merge (${SECONDS} s)"
echo "farm_slurm_test: ok (${SECONDS} s)"
