#!/usr/bin/env bash
# A real Slurm array run (opt-in ctest label `slurm`, run by tools/slurm-check):
#   slurm_array.sh SUPPORTBENCH WORKDIR [COUNT=40] [SHARDS=4] [SEED=4000] [OBJECTS=6:12]
# 1. Starts a private single-node Slurm on this machine: munged with its own key and socket,
#    slurmctld and slurmd with a slurm.conf written here (SLURM_CONF), all state, spool,
#    logs and pid files in a fresh /tmp/sb-slurm.XXXXXX, on two free TCP ports. Nothing in
#    /etc is read or changed. Waits until the node is idle.
# 2. Writes the set once unsharded, outside Slurm (--threads 2): the reference.
# 3. Submits docs/scale-out.md's array script (one task per shard, COUNT scenes, SHARDS
#    shards, --views 0) into one shared folder. Mid-shard, task 0 is requeued (scontrol
#    requeue: what preemption or a node failure does) and task 1 is cancelled (scancel);
#    both must have stopped with their shard incomplete. Task 0 must rerun and finish by
#    itself; the set must then differ from the reference (shard 1 missing).
# 4. Resubmits the cancelled shard alone (sbatch --array=1 gen.sh, as the docs say), with a
#    `table` job after it (--dependency=afterok). The set must then be byte-identical to the
#    reference (diff -r, manifest included), hold no temporaries, and both tables must match.
# The daemons (and any job process left) are stopped on exit, also on failure or interrupt;
# on failure the daemon logs and job outputs are printed. Exit 0 only if every check holds;
# 77 (ctest: skipped) when Slurm or munge is not installed or the user is not root, unless
# SB_SLURM_REQUIRED is set (tools/slurm-check sets it): then that is a failure too.
set -euo pipefail
SB="$(realpath "$1")"  # absolute: the jobs run in another folder
WORK="$(realpath -m "$2")"
COUNT="${3:-40}"
SHARDS="${4:-4}"
SEED="${5:-4000}"
OBJECTS="${6:-6:12}"
T0=$SECONDS
log() { echo "slurm: [$((SECONDS - T0))s] $*" >&2; }
die() {
  log "FAIL: $*"
  exit 1
}

skip() {
  [[ -n "${SB_SLURM_REQUIRED:-}" ]] && die "$*"
  log "SKIP: $*"
  exit 77
}
for tool in munged mungekey munge unmunge slurmctld slurmd sbatch squeue scontrol scancel sinfo flock; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool not found; tools/slurm-check installs slurm-wlm and munge"
done
[[ $(id -u) -eq 0 ]] || skip "needs root (slurmd launches the jobs; run tools/slurm-check as root)"
((SHARDS >= 2 && COUNT >= 2 * SHARDS)) || die "need SHARDS >= 2 and COUNT >= 2 * SHARDS"

# Every process this run starts carries SB_SLURM_TEST_RUN=RT in its environment: the
# daemons and the job processes (sbatch passes its environment on). slurmstepd inherits it
# from slurmd too, but overwrites its environment with its process title, so it is known
# instead by the slurmd log file (in RT) it holds open. The clean-up uses these marks to
# find, by pid, whatever is left: among the processes that are Slurm or munge daemons or
# name RT or WORKDIR on their command line (only those are looked at), the marked ones.
kill_marked() {
  local rt="$1" sig="$2" p cmd n=0
  for p in /proc/[0-9]*; do
    p="${p#/proc/}"
    [[ "$p" == "$$" || "$p" == "$BASHPID" ]] && continue  # this script, this subshell
    cmd="$(tr '\0' ' ' 2>/dev/null <"/proc/$p/cmdline")" || continue
    case "$cmd" in
      slurmstepd* | slurmctld* | slurmd* | munged* | *"$rt"* | *"$WORK"*) ;;
      *) continue ;;
    esac
    if tr '\0' '\n' 2>/dev/null <"/proc/$p/environ" | grep -qxF "SB_SLURM_TEST_RUN=$rt" ||
      [[ -n "$(find "/proc/$p/fd" -maxdepth 1 -lname "$rt/*" -print -quit 2>/dev/null)" ]]; then
      kill "-$sig" "$p" 2>/dev/null && n=$((n + 1))
    fi
  done
  echo "$n"
}

# One run per WORKDIR at a time (the lock goes with this process; daemons do not inherit it).
mkdir -p "$WORK"
exec 9>"$WORK.lock"
flock -n 9 || die "another run is using $WORK"
# A previous run killed before its clean-up (e.g. by a ctest timeout) may have left daemons.
if [[ -f "$WORK/runtime" ]]; then
  old="$(cat "$WORK/runtime")"
  if [[ "$old" == /tmp/sb-slurm.* ]]; then
    n="$(kill_marked "$old" KILL)"
    ((n == 0)) || log "killed $n processes left by an earlier run ($old)"
    rm -rf "$old"
  fi
fi
find "$WORK" -mindepth 1 -delete
RT="$(mktemp -d /tmp/sb-slurm.XXXXXX)"
chmod 755 "$RT"  # munged wants execute permission for all on its socket's folder
echo "$RT" >"$WORK/runtime"
export SB_SLURM_TEST_RUN="$RT"
export SLURM_CONF="$RT/slurm.conf"
mkdir -p "$RT/state" "$RT/spool" "$RT/log" "$WORK/logs"
MUNGED_PID="" CTLD_PID="" SLURMD_PID="" CHILD_PID=""

show_logs() {
  local f
  for f in "$RT"/log/*.log "$WORK"/logs/*; do
    [[ -f "$f" ]] || continue
    echo "----- $f (last 25 lines)" >&2
    tail -n 25 "$f" >&2
  done
  echo "----- squeue / sinfo" >&2
  timeout 10 squeue >&2 || true
  timeout 10 sinfo >&2 || true
}

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  set +e
  ((rc == 0)) || show_logs
  [[ -n "$CHILD_PID" ]] && kill -KILL "$CHILD_PID" 2>/dev/null
  if [[ -n "$CTLD_PID" ]] && kill -0 "$CTLD_PID" 2>/dev/null; then
    timeout 10 scancel --quiet --user="$(id -un)" 2>/dev/null
    local end=$((SECONDS + 30))
    while ((SECONDS < end)) && [[ -n "$(timeout 5 squeue -h -o %i 2>/dev/null)" ]]; do sleep 0.5; done
  fi
  local p
  for p in "$SLURMD_PID" "$CTLD_PID" "$MUNGED_PID"; do
    [[ -n "$p" ]] || continue
    kill -TERM "$p" 2>/dev/null
    local end=$((SECONDS + 15))
    while ((SECONDS < end)) && kill -0 "$p" 2>/dev/null; do sleep 0.2; done
    kill -KILL "$p" 2>/dev/null
    wait "$p" 2>/dev/null
  done
  local n
  n="$(kill_marked "$RT" KILL)"
  ((n == 0)) || log "killed $n leftover processes of this run"
  if [[ -n "${SB_SLURM_KEEP:-}" ]]; then
    log "kept $RT (SB_SLURM_KEEP)"
  else
    rm -rf "$RT"
  fi
  rm -f "$WORK/runtime"
  log "daemons stopped; exit $rc"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# Runs "$@" every 0.25 s until it succeeds; fails the test after SECS seconds.
wait_for() {
  local what="$1" secs="$2"
  shift 2
  local end=$((SECONDS + secs))
  until "$@"; do
    ((SECONDS < end)) || die "timed out after ${secs}s waiting for $what"
    sleep 0.25
  done
}

# --- 1. Slurm ---------------------------------------------------------------------------
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
CTLD_PORT=$((20000 + ($$ % 1000) * 4))
until port_free "$CTLD_PORT" && port_free $((CTLD_PORT + 1)); do CTLD_PORT=$((CTLD_PORT + 2)); done
# The node as slurmd sees it (name = short host name, CPUs, sockets, cores, threads,
# memory): slurmd drains a node whose configuration claims more than it finds.
NODE="$(slurmd -C | head -n 1)"
[[ "$NODE" == NodeName=* ]] || die "slurmd -C printed no node line: $NODE"
HOST="${NODE#NodeName=}"
HOST="${HOST%% *}"
CPUS="$(grep -o 'CPUs=[0-9]*' <<<"$NODE" | cut -d= -f2)"
: >"$RT/plugstack.conf"
cat >"$SLURM_CONF" <<EOF
# Written by tests/slurm/slurm_array.sh: a single-node cluster on this machine, for one run.
ClusterName=supportbench-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$((CTLD_PORT + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$RT/munge.sock
StateSaveLocation=$RT/state
SlurmdSpoolDir=$RT/spool
SlurmctldPidFile=$RT/slurmctld.pid
SlurmdPidFile=$RT/slurmd.pid
SlurmctldLogFile=$RT/log/slurmctld.log
SlurmdLogFile=$RT/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$RT/plugstack.conf
MailProg=/bin/true
# No cgroup plugins (nothing to configure, and none needed on one node): processes tracked
# by parent pid, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
# Finished jobs stay visible to scontrol for 10 min (no accounting database, so no sacct).
MinJobAge=600
KillWait=5
DependencyParameters=kill_invalid_depend
$NODE NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

mungekey --create --keyfile="$RT/munge.key"
munged --foreground --socket="$RT/munge.sock" --key-file="$RT/munge.key" \
  --pid-file="$RT/munged.pid" --seed-file="$RT/munged.seed" --log-file="$RT/log/munged.log" \
  >>"$RT/log/munged.log" 2>&1 9>&- &
MUNGED_PID=$!
munge_ok() { munge -n -S "$RT/munge.sock" 2>/dev/null | unmunge -S "$RT/munge.sock" >/dev/null 2>&1; }
wait_for "munged to answer on $RT/munge.sock" 20 munge_ok
slurmctld -D >"$RT/log/slurmctld.out" 2>&1 9>&- &
CTLD_PID=$!
ctld_up() { timeout 5 scontrol ping >/dev/null 2>&1; }
wait_for "slurmctld to answer" 30 ctld_up
slurmd -D -N "$HOST" >"$RT/log/slurmd.out" 2>&1 9>&- &
SLURMD_PID=$!
node_idle() { [[ "$(timeout 5 sinfo -h -n "$HOST" -o %t 2>/dev/null)" == idle ]]; }
wait_for "node $HOST to be idle (sinfo)" 60 node_idle
log "$(slurmctld -V) up: node $HOST, $CPUS CPUs, ports $CTLD_PORT/$((CTLD_PORT + 1)), runtime $RT"

# --- 2. The reference: one unsharded run -------------------------------------------------
REF="$WORK/reference" SET="$WORK/set"
GEN=(generate --count "$COUNT" --seed "$SEED" --objects "$OBJECTS" --views 0)
# (In the background and waited for, so that a signal to this script is handled at once.)
"$SB" "${GEN[@]}" --out "$REF" --threads 2 >"$WORK/logs/reference.out" 2>&1 9>&- &
CHILD_PID=$!
wait "$CHILD_PID" || die "unsharded generate failed (see $WORK/logs/reference.out)"
log "reference: $COUNT scenes unsharded"

# --- 3. The array, with one task requeued and one cancelled mid-shard ---------------------
# docs/scale-out.md's script, with the shard count written out: a resubmitted single task
# (--array=1) sees SLURM_ARRAY_TASK_COUNT=1, so "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
# would ask for shard 1/1.
cat >"$WORK/gen.sh" <<EOF
#!/bin/bash
#SBATCH --job-name=supportbench-gen
#SBATCH --array=0-$((SHARDS - 1))
#SBATCH --cpus-per-task=1
#SBATCH --time=00:20:00
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=$WORK/logs/gen-%A_%a.out
set -euo pipefail
echo "task \$SLURM_ARRAY_TASK_ID of job \$SLURM_ARRAY_JOB_ID on \$(hostname), restart \${SLURM_RESTART_COUNT:-0}"
exec $(printf '%q' "$SB") generate --count $COUNT --seed $SEED --objects $OBJECTS --views 0 \\
  --out $(printf '%q' "$SET") --threads "\$SLURM_CPUS_PER_TASK" --shard "\$SLURM_ARRAY_TASK_ID/$SHARDS"
EOF

# Complete scenes (scene.json is written last) of shard I, and how many it has in all.
shard_done() {
  local i="$1" s n=0 d
  for ((s = i; s < COUNT; s += SHARDS)); do
    printf -v d '%06d' "$s"
    [[ -f "$SET/scenes/$d/scene.json" ]] && n=$((n + 1))
  done
  echo "$n"
}
shard_size() { echo $(((COUNT - $1 + SHARDS - 1) / SHARDS)); }
# Shard I has a complete scene; fails the test at once if its task JOB_I ended before.
started() {
  (($(shard_done "$1") >= 1)) && return 0
  case "$(state "${JOB}_$1")" in
    "" | PENDING | CONFIGURING | RUNNING) return 1 ;;
    *) die "task ${JOB}_$1 ended $(state "${JOB}_$1") before writing a scene (see $WORK/logs/gen-${JOB}_$1.out)" ;;
  esac
}
state() { timeout 10 scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2; }
state_is() { [[ "$(state "$1")" == "$2" ]]; }
# None of the jobs JOBID... (array or not) is pending, running or completing any more.
jobs_gone() {
  local out id
  out="$(timeout 10 squeue -h -o %F 2>/dev/null)" || return 1
  for id; do grep -qxF "$id" <<<"$out" && return 1; done
  return 0
}

JOB="$(sbatch --parsable --chdir="$WORK" "$WORK/gen.sh")"
[[ "$JOB" =~ ^[0-9]+$ ]] || die "sbatch printed no job id: $JOB"
log "array job $JOB: $SHARDS tasks submitted"

wait_for "task ${JOB}_0 to write its first scene" 300 started 0
scontrol requeue "${JOB}_0"
wait_for "task ${JOB}_0 to be requeued (PENDING)" 60 state_is "${JOB}_0" PENDING
done0="$(shard_done 0)"
((done0 < $(shard_size 0))) ||
  die "shard 0 finished before its requeue landed: make its scenes slower (more objects)"
log "task ${JOB}_0 requeued with $done0/$(shard_size 0) scenes of shard 0 done"
# A requeued job may start again only after Slurm's requeue delay (~2 min); bring that down
# to 5 s. Not to `now`: slurmd refuses a launch whose credential is from the second in which
# it revoked the old one ("Job credential revoked"), and the task then ends FAILED.
scontrol update JobId="${JOB}_0" StartTime=now+5

wait_for "task ${JOB}_1 to write its first scene" 300 started 1
scancel "${JOB}_1"
wait_for "task ${JOB}_1 to be CANCELLED" 60 state_is "${JOB}_1" CANCELLED
done1="$(shard_done 1)"
((done1 < $(shard_size 1))) ||
  die "shard 1 finished before scancel landed: make its scenes slower (more objects)"
log "task ${JOB}_1 cancelled with $done1/$(shard_size 1) scenes of shard 1 done"

wait_for "array job $JOB to finish" 900 jobs_gone "$JOB"
for ((i = 0; i < SHARDS; i++)); do
  want=COMPLETED
  ((i == 1)) && want=CANCELLED
  st="$(state "${JOB}_$i")"
  [[ "$st" == "$want" ]] || die "task ${JOB}_$i ended $st, expected $want"
done
timeout 10 scontrol -o show job "${JOB}_0" | grep -q 'Restarts=1 ' || die "task ${JOB}_0 was not restarted once"
(($(shard_done 0) == $(shard_size 0))) || die "requeued shard 0 did not finish after its restart"
(($(shard_done 1) < $(shard_size 1))) || die "cancelled shard 1 is complete"
if diff -r -q "$REF" "$SET" >/dev/null 2>&1; then
  die "the set equals the reference with shard 1 cancelled: the comparison cannot see a missing shard"
fi
log "array job $JOB done: task 0 requeued and finished, task 1 cancelled, the set is incomplete"

# --- 4. Resubmit the cancelled shard; score the set after it --------------------------------
JOB2="$(sbatch --parsable --chdir="$WORK" --array=1 "$WORK/gen.sh")"
[[ "$JOB2" =~ ^[0-9]+$ ]] || die "sbatch printed no job id: $JOB2"
TABLE=("$SB" table --robot off --threads 1)
# kill_invalid_depend cancels the table job if the resubmitted shard fails. (Not sbatch
# --wait: it polls at growing intervals and returned up to 30 s after the job ended.)
JOB3="$(sbatch --parsable --chdir="$WORK" --dependency="afterok:$JOB2" --job-name=supportbench-table \
  --output="$WORK/logs/table-%j.out" \
  --wrap "$(printf '%q ' "${TABLE[@]}" "$SET" --csv "$WORK/set.csv") > $(printf '%q' "$WORK/set.md")")"
[[ "$JOB3" =~ ^[0-9]+$ ]] || die "sbatch printed no job id: $JOB3"
wait_for "shard job $JOB2 and table job $JOB3 to finish" 600 jobs_gone "$JOB2" "$JOB3"
st="$(state "${JOB2}_1")"
[[ "$st" == COMPLETED ]] || die "resubmitted task ${JOB2}_1 ended $st"
st="$(state "$JOB3")"
[[ "$st" == COMPLETED ]] || die "table job $JOB3 ended $st"
log "shard 1 resubmitted as job $JOB2, then table job $JOB3 (afterok) scored the set"

if find "$SET" -name '*.tmp.*' | grep -q .; then
  find "$SET" -name '*.tmp.*' | head >&2
  die "temporary files left in the set"
fi
diff -r "$REF" "$SET" >&2 || die "the union of the shards differs from the unsharded run"
"${TABLE[@]}" "$REF" --csv "$WORK/reference.csv" >"$WORK/reference.md" 2>"$WORK/logs/reference-table.err" &
CHILD_PID=$!
wait "$CHILD_PID" || die "table on the reference failed (see $WORK/logs/reference-table.err)"
cmp "$WORK/reference.md" "$WORK/set.md" || die "table of the sharded set differs from the reference's"
# The CSV names each scene's folder: compare it with the set folders' names taken out.
cmp <(sed "s|$REF/|SET/|" "$WORK/reference.csv") <(sed "s|$SET/|SET/|" "$WORK/set.csv") ||
  die "table CSV of the sharded set differs from the reference's (folder names aside)"
grep -q "$COUNT scenes" "$WORK/set.md" || die "the table does not score $COUNT scenes"
log "PASS: $SHARDS shards of $COUNT scenes (one requeued, one cancelled and resubmitted) are byte-identical to one unsharded run; tables match"
