#!/usr/bin/env bash
# Start-up cost of `supportbench` as whole processes (`--version` <= 10 ms;
# `extract` of a 20-object pile <= 20 ms and <= 30 MB peak RSS; `groundtruth` of one scene
# loads no GL or PCL: that one is a ctest, tools_main_test).
#   bench/perf/startup_bench.sh [BINARY] [RUNS]     (default build/tools/supportbench, 21)
# BINARY is the command users run: the dispatcher (tools/supportbench/dispatch.c, libc only),
# which prints --version itself and execs a binary beside it for the rest, so the figures
# include that exec: extract runs in supportbench-core (core and scenes: FCL, CGAL; Clp only
# if an LP is solved, never for the default strategy), groundtruth in supportbench-sim
# (Bullet, KDL, TBB; no GL or PCL). Most of each figure is the dynamic loader (relocations of
# the linked libraries, FCL's the largest), not supportbench's own code. The first line,
# /bin/true, is what this harness itself adds to every figure (bash's fork and time);
# `perf stat -r 30 -e task-clock BINARY ARGS` counts from the exec and is finer.
# Per command: wall time (median and minimum over RUNS, bash's `time` around the bare
# process), CPU time (user + sys, median: less sensitive than wall time to other load on the
# machine) and peak RSS (/usr/bin/time -f %M, the largest over RUNS). The pile is generated
# once (`generate --count 1 --seed 7 --objects 20:20 --views 0`) into
# /tmp/supportbench_startup_bench/; `groundtruth` runs a third as often (it simulates).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="${1:-$root/build/tools/supportbench}"
runs="${2:-21}"
work=/tmp/supportbench_startup_bench
[[ -x "$bin" ]] || { echo "startup_bench: no executable $bin (build first)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "startup_bench: /usr/bin/time is missing (apt-get install time)" >&2; exit 2; }

# The 20-object pile, made once.
pile="$work/pile/scenes/000000/scene.json"
if [[ ! -f "$pile" ]]; then
  rm -rf "$work/pile"
  "$bin" generate --count 1 --seed 7 --objects 20:20 --views 0 --out "$work/pile" >/dev/null 2>&1
fi

# measure NAME RUNS BINARY ARGS...: prints "NAME  wall median, min  CPU median  peak RSS".
measure() {
  local name=$1 n=$2 exe=$3
  shift 3
  local wall=() cpu=() rss_max=0 t rss
  local TIMEFORMAT='%3R %3U %3S'
  for ((i = 0; i < n; ++i)); do
    t=$({ time "$exe" "$@" >/dev/null 2>&1; } 2>&1)
    read -r real user sys <<<"$t"
    wall+=("$real")
    cpu+=("$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')")
    rss=$(/usr/bin/time -f %M "$exe" "$@" 2>&1 >/dev/null | tail -n 1)
    ((rss > rss_max)) && rss_max=$rss
  done
  local cpu_median
  cpu_median=$(printf '%s\n' "${cpu[@]}" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
  printf '%s\n' "${wall[@]}" | sort -g | awk -v name="$name" -v rss="$rss_max" -v cpu="$cpu_median" '
    { v[NR] = $1 }
    END { printf "%-24s wall median %7.1f ms, min %7.1f ms   CPU median %7.1f ms   peak RSS %6.1f MB\n",
                 name, 1000 * v[int((NR + 1) / 2)], 1000 * v[1], 1000 * cpu, rss / 1024 }'
}

echo "binary: $bin ($runs runs; load average $(cut -d' ' -f1-3 /proc/loadavg))"
measure "(harness: /bin/true)" "$runs" /bin/true
measure "--version" "$runs" "$bin" --version
measure "extract (20 objects)" "$runs" "$bin" extract "$pile"
measure "groundtruth (20 objects)" "$(((runs + 2) / 3))" "$bin" groundtruth "$pile" --threads 1
