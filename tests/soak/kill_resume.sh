#!/usr/bin/env bash
# Kill-and-resume soak (opt-in ctest label `soak`):
#   kill_resume.sh SUPPORTBENCH WORKDIR [COUNT=200] [KILLS=20] [VIEWS=3] [SEED=7]
# 1. `generate --count COUNT --views VIEWS` once without interruption (reference), and once
#    killed with SIGKILL at KILLS seeded random moments, resuming after each kill; the two
#    sets must be byte-identical (see same_tree for the two files that record their own run
#    times) and hold no temporary (*.tmp.*) files.
# 2. The same for `perceive SET` (perceived_scene.json per scene).
# 3. The same for `table SET --robot on` (robot_runs.json per scene): its kills land while
#    robot executions are written; the table and every cache must match the reference.
# The kill moments come from a seeded generator (bash $RANDOM with RANDOM=SEED) and the
# measured progress, so a failing run can be repeated closely. Exit 0 only if every
# comparison holds. SOAK_KEEP_REF=1 keeps an uninterrupted reference set from an earlier
# run of this script in WORKDIR (generated, not yet perceived) instead of generating it again.
# SOAK_ONLY=generate stops after step 1. Run a copy of this script, not this file: bash reads
# a script as it goes, so editing it under a running soak changes what the soak does.
set -euo pipefail
SB="$1"
WORK="$2"
COUNT="${3:-200}"
KILLS="${4:-20}"
VIEWS="${5:-3}"
SEED="${6:-7}"
RANDOM="$SEED"
log() { echo "soak: $*" >&2; }
keep_ref=0
if [[ "${SOAK_FROM:-}" == perceive ]]; then
  keep_ref=1
elif [[ "${SOAK_KEEP_REF:-0}" == 1 && -f "$WORK/ref_generate_ms" ]] &&
  ! compgen -G "$WORK/ref/scenes/*/perceived_scene.json" >/dev/null; then
  keep_ref=1
  rm -rf "$WORK/killed" "$WORK/ref_table.json" "$WORK/killed_table.json"
else
  rm -rf "$WORK"
fi
mkdir -p "$WORK"

# How many files match the glob pattern $1: the items a command has finished.
items_done() {
  { compgen -G "$1" || true; } | wc -l
}

# kill_loop MAX_MS GLOB TOTAL CMD...: runs CMD to completion, killing it with SIGKILL KILLS
# times, resuming after each; then runs it to the end. Kill moments follow progress, not the
# clock, so a change of machine load cannot make the runs outpace the kills: each run is
# killed once a seeded random number of further items (files matching GLOB, out of TOTAL)
# has finished, drawn so the kills spread over the whole set and at least one item per kill
# still to come is left, plus a seeded random delay of up to half an item's measured time
# (so kills land inside an item, and its writes, not only between items). MAX_MS (the
# uninterrupted run's time) gives the first item time. Fewer kills than KILLS (a run
# finished first) fail the soak: it would not show what it claims.
kill_loop() {
  local max_ms="$1" glob="$2" total="$3"
  shift 3
  ((total > 0)) || total=1
  local kills=0 ms_per_item=$((max_ms / total + 1))
  while ((kills < KILLS)); do
    local before spare target extra_ms start_ms pid
    before=$(items_done "$glob")
    spare=$((total - before - (KILLS - kills)))  # items that may finish before this kill
    ((spare >= 0)) || spare=0
    target=$((before + (RANDOM * 32768 + RANDOM) % (2 * spare / (KILLS - kills) + 1)))
    ((target <= before + spare)) || target=$((before + spare))
    extra_ms=$(((RANDOM * 32768 + RANDOM) % (ms_per_item / 2 + 1)))
    start_ms=$(($(date +%s%N) / 1000000))
    "$@" >/dev/null 2>&1 &
    pid=$!
    while kill -0 "$pid" 2>/dev/null && (($(items_done "$glob") < target)); do sleep 0.1; done
    sleep "$(printf '%d.%03d' $((extra_ms / 1000)) $((extra_ms % 1000)))"
    if ! kill -0 "$pid" 2>/dev/null; then
      wait "$pid" || { log "command failed on its own: $*"; return 1; }
      break  # finished before the kill: nothing is left to interrupt
    fi
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    kills=$((kills + 1))
    local finished=$(($(items_done "$glob") - before))
    local run_ms=$(($(date +%s%N) / 1000000 - start_ms))
    ((finished > 0)) && ms_per_item=$((run_ms / finished + 1))
  done
  log "$kills kills ($*)"
  if ((kills < KILLS)); then
    log "FAIL: only $kills of $KILLS kills landed before the command finished"
    return 1
  fi
  "$@" >/dev/null 2>&1
}

# Identical trees with no temporaries left behind: the same file names, and every file
# byte-identical except the two that record measurements of their own run, which must match
# once those are taken out: perception_report.json (its wall and CPU seconds per stage and
# the folder it was run in) and robot_runs.json (each execution's wall_s).
same_tree() {
  local a="$1" b="$2" what="$3"
  if find "$b" -name '*.tmp.*' | grep -q .; then
    log "FAIL $what: temporary files left behind:"
    find "$b" -name '*.tmp.*' | head >&2
    return 1
  fi
  if ! python3 - "$a" "$b" <<'PY'
import json, os, sys
a, b = sys.argv[1], sys.argv[2]
MEASURED = {"perception_report.json": {"scene_dir", "seconds", "stage_seconds", "stage_cpu_seconds"},
            "robot_runs.json": {"wall_s"}}
def files(root):
    return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs)
def strip(x, keys):
    if isinstance(x, dict):
        return {k: strip(v, keys) for k, v in x.items() if k not in keys}
    if isinstance(x, list):
        return [strip(v, keys) for v in x]
    return x
fa, fb = files(a), files(b)
bad = [f"only in one: {f}" for f in sorted(set(fa) ^ set(fb))]
for f in sorted(set(fa) & set(fb)):
    pa, pb = os.path.join(a, f), os.path.join(b, f)
    keys = MEASURED.get(os.path.basename(f))
    if keys is None:
        same = open(pa, "rb").read() == open(pb, "rb").read()
    else:
        same = strip(json.load(open(pa)), keys) == strip(json.load(open(pb)), keys)
    if not same:
        bad.append(f"differs: {f}")
for line in bad[:20]:
    print(line, file=sys.stderr)
sys.exit(1 if bad else 0)
PY
  then
    log "FAIL $what: differs from the uninterrupted run"
    return 1
  fi
  log "ok $what: identical (measured times aside), no temporary files"
}

# SOAK_FROM=perceive starts at step 2 on the sets in WORKDIR from an earlier run whose step 1
# passed (checked again here), e.g. with a binary rebuilt after a step 2 or 3 fix. What steps
# 2 and 3 wrote before is removed first: perceive and table would resume from it.
if [[ "${SOAK_FROM:-}" == perceive ]]; then
  for set in "$WORK/ref" "$WORK/killed"; do
    find "$set/scenes" \( -name perceived_scene.json -o -name perception_report.json -o \
      -name robot_runs.json \) -delete
  done
  rm -f "$WORK/ref_table.json" "$WORK/killed_table.json"
  same_tree "$WORK/ref" "$WORK/killed" "generate (from an earlier run)"
  skip_generate=1
else
  skip_generate=0
fi

# The time of one uninterrupted generate sets the first range of the kill moments.
if ((skip_generate)); then
  :
elif ((keep_ref)); then
  gen_ms=$(cat "$WORK/ref_generate_ms")
  log "reference generate: kept from an earlier run ($gen_ms ms)"
else
  start=$(date +%s%N)
  "$SB" generate --count "$COUNT" --seed 5000 --views "$VIEWS" --out "$WORK/ref" --threads 2 >/dev/null
  gen_ms=$((($(date +%s%N) - start) / 1000000))
  echo "$gen_ms" >"$WORK/ref_generate_ms"
  log "reference generate: $gen_ms ms"
fi
if ((!skip_generate)); then
  kill_loop "$gen_ms" "$WORK/killed/scenes/*/stats.json" "$COUNT" "$SB" generate --count "$COUNT" \
    --seed 5000 --views "$VIEWS" --out "$WORK/killed" --threads 2
  same_tree "$WORK/ref" "$WORK/killed" "generate"
fi
if [[ "${SOAK_ONLY:-}" == generate ]]; then
  exit 0
fi

# Perception of both sets (skips scenes done before a kill).
if ((VIEWS > 0)); then
  start=$(date +%s%N)
  "$SB" perceive "$WORK/ref" --threads 2 >/dev/null
  per_ms=$((($(date +%s%N) - start) / 1000000))
  log "reference perceive: $per_ms ms"
  kill_loop "$per_ms" "$WORK/killed/scenes/*/perceived_scene.json" \
    "$(items_done "$WORK/ref/scenes/*/perceived_scene.json")" "$SB" perceive "$WORK/killed" --threads 2
  same_tree "$WORK/ref" "$WORK/killed" "perceive"
fi

# Robot-scoring table: executions are cached per scene in robot_runs.json.
start=$(date +%s%N)
"$SB" table "$WORK/ref" --robot on --threads 2 --json "$WORK/ref_table.json" >/dev/null
tab_ms=$((($(date +%s%N) - start) / 1000000))
log "reference table --robot on: $tab_ms ms"
kill_loop "$tab_ms" "$WORK/killed/scenes/*/robot_runs.json" \
  "$(items_done "$WORK/ref/scenes/*/robot_runs.json")" "$SB" table "$WORK/killed" --robot on --threads 2 --json "$WORK/killed_table.json"
same_tree "$WORK/ref" "$WORK/killed" "table --robot on"
# The table names each scene's folder: the killed set's paths stand in for the reference's.
if ! sed "s#$WORK/killed#$WORK/ref#g" "$WORK/killed_table.json" | cmp -s "$WORK/ref_table.json" -; then
  log "FAIL table: the JSON table differs from the uninterrupted run"
  exit 1
fi
log "ok table: identical JSON"
