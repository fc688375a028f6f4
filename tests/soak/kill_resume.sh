#!/usr/bin/env bash
# Kill-and-resume soak (issue 14, item 3; opt-in ctest label `soak`):
#   kill_resume.sh SUPPORTBENCH WORKDIR [COUNT=200] [KILLS=20] [VIEWS=3] [SEED=7]
# 1. `generate --count COUNT --views VIEWS` once without interruption (reference), and once
#    killed with SIGKILL at KILLS seeded random moments, resuming after each kill; the two
#    sets must be byte-identical and hold no temporary (*.tmp.*) files.
# 2. The same for `perceive SET` (perceived_scene.json per scene).
# 3. The same for `table SET --robot on` (robot_runs.json per scene): its kills land while
#    robot executions are written; the table and every cache must match the reference.
# The kill moments come from a seeded generator (bash $RANDOM with RANDOM=SEED), so a
# failing run can be repeated exactly. Exit 0 only if every comparison holds.
set -euo pipefail
SB="$1"
WORK="$2"
COUNT="${3:-200}"
KILLS="${4:-20}"
VIEWS="${5:-3}"
SEED="${6:-7}"
RANDOM="$SEED"
rm -rf "$WORK"
mkdir -p "$WORK"
log() { echo "soak: $*" >&2; }

# Runs "$@" to completion, killing it with SIGKILL KILLS times, each after a random delay of
# up to 1.5 MAX_MS / KILLS milliseconds (MAX_MS: the uninterrupted run's time), so that the
# kills spread over the run (their delays add up to about 3/4 of it) instead of the first
# few resumptions finishing it; then runs it to the end. Fewer kills than KILLS (the command
# finished first) fail the soak: it would not show what it claims.
kill_loop() {
  local max_ms="$1"
  shift
  local span_ms=$((3 * max_ms / (2 * KILLS) + 1))
  local kills=0 tries=0
  while ((kills < KILLS && tries < 4 * KILLS)); do
    tries=$((tries + 1))
    local delay_ms=$((200 + (RANDOM * 32768 + RANDOM) % span_ms))
    "$@" >/dev/null 2>&1 &
    local pid=$!
    sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
    if kill -0 "$pid" 2>/dev/null; then
      kill -KILL "$pid" 2>/dev/null || true
      wait "$pid" 2>/dev/null || true
      kills=$((kills + 1))
    else
      wait "$pid" || { log "command failed on its own: $*"; return 1; }
      break  # finished before the kill: the rest of the kills have nothing to interrupt
    fi
  done
  log "$kills kills ($*)"
  if ((kills < KILLS)); then
    log "FAIL: only $kills of $KILLS kills landed before the command finished"
    return 1
  fi
  "$@" >/dev/null 2>&1
}

# Byte-identical trees (file names and contents), with no temporaries left behind.
same_tree() {
  local a="$1" b="$2" what="$3"
  if find "$b" -name '*.tmp.*' | grep -q .; then
    log "FAIL $what: temporary files left behind:"
    find "$b" -name '*.tmp.*' | head >&2
    return 1
  fi
  if ! diff -r -q "$a" "$b" >&2; then
    log "FAIL $what: differs from the uninterrupted run"
    return 1
  fi
  log "ok $what: byte-identical, no temporary files"
}

# The time of one uninterrupted generate sets the range of the kill moments.
start=$(date +%s%N)
"$SB" generate --count "$COUNT" --seed 5000 --views "$VIEWS" --out "$WORK/ref" --threads 2 >/dev/null
gen_ms=$((($(date +%s%N) - start) / 1000000))
log "reference generate: $gen_ms ms"
kill_loop "$gen_ms" "$SB" generate --count "$COUNT" --seed 5000 --views "$VIEWS" \
  --out "$WORK/killed" --threads 2
same_tree "$WORK/ref" "$WORK/killed" "generate"

# Perception of both sets (skips scenes done before a kill).
if ((VIEWS > 0)); then
  start=$(date +%s%N)
  "$SB" perceive "$WORK/ref" --threads 2 >/dev/null
  per_ms=$((($(date +%s%N) - start) / 1000000))
  log "reference perceive: $per_ms ms"
  kill_loop "$per_ms" "$SB" perceive "$WORK/killed" --threads 2
  same_tree "$WORK/ref" "$WORK/killed" "perceive"
fi

# Robot-scoring table: executions are cached per scene in robot_runs.json.
start=$(date +%s%N)
"$SB" table "$WORK/ref" --robot on --threads 2 --json "$WORK/ref_table.json" >/dev/null
tab_ms=$((($(date +%s%N) - start) / 1000000))
log "reference table --robot on: $tab_ms ms"
kill_loop "$tab_ms" "$SB" table "$WORK/killed" --robot on --threads 2 --json "$WORK/killed_table.json"
same_tree "$WORK/ref" "$WORK/killed" "table --robot on"
if ! cmp -s "$WORK/ref_table.json" "$WORK/killed_table.json"; then
  log "FAIL table: the JSON table differs from the uninterrupted run"
  exit 1
fi
log "ok table: identical JSON"
