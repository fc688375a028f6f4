#!/usr/bin/env bash
# The robot part of the default table (issue 25: <= 60 s on 2 cores) and the median
# execution on heaps (target <= 0.5 s on one core, also BM_OneExecutionMedian in
# bench_manipulate_bench on the validation scenes):
#   bench/perf/robot_table_bench.sh [BINARY] [THREADS]   (default build/tools/supportbench, 2)
# Copies the default set (built once by `supportbench table`, $SUPPORTBENCH_DEFAULT_SET or
# ~/.cache/supportbench/default-v2) into a temporary folder without its robot caches, then
# times `table --robot off` and `table --robot on` on the copy (wall and CPU seconds); the
# difference is the robot part (every execution runs: nothing is cached). Prints the per-execution wall and simulated
# times recorded in the copies' robot_runs.json (median over executions that ran, the
# unreachable ones excepted: they stop at planning). Run it on an idle machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
sb="${1:-$root/build/tools/supportbench}"
threads="${2:-2}"
set_dir="${SUPPORTBENCH_DEFAULT_SET:-$HOME/.cache/supportbench/default-v2}"
if [[ ! -f "$set_dir/manifest.json" ]]; then
  echo "robot_table_bench: building the default set first ($sb table --robot off)" >&2
  "$sb" table --robot off >/dev/null
fi
work="$(mktemp -d /tmp/supportbench_robot_table_bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cp -r "$set_dir" "$work/set"
rm -f "$work"/set/scenes/*/robot_runs.json
timed() {  # "WALL_S CPU_S" of "$@" (CPU: user + system), output discarded; fails with it
  local TIMEFORMAT='%3R %3U %3S' t rc=0
  t="$({ time "$@" >/dev/null 2>&1; } 2>&1)" || rc=$?
  if ((rc != 0)); then
    echo "robot_table_bench: '$*' failed (exit $rc)" >&2
    return "$rc"
  fi
  awk '{ printf "%.3f %.3f\n", $1, $2 + $3 }' <<<"$t"
}
t_off="$(timed "$sb" table "$work/set" --robot off --threads "$threads")"
t_on="$(timed "$sb" table "$work/set" --robot on --threads "$threads")"
read -r off off_cpu <<<"$t_off"
read -r on on_cpu <<<"$t_on"
# CPU seconds drift less than wall seconds when other machines share the host.
awk -v off="$off" -v on="$on" -v off_cpu="$off_cpu" -v on_cpu="$on_cpu" -v t="$threads" \
  -v c="$(nproc)" 'BEGIN { printf "table --robot off: %.2f s; --robot on: %.2f s; robot part: " \
  "%.2f s wall, %.1f s CPU (%d threads, %d cores)\n", off, on, on - off, on_cpu - off_cpu, t, c }'
python3 - "$work/set" <<'EOF'
import glob, json, sys
wall, sim, control = [], [], []
for path in sorted(glob.glob(sys.argv[1] + "/scenes/*/robot_runs.json")):
    for key, run in json.load(open(path))["runs"].items():
        if key.startswith("unaided|"):
            control.append(run["wall_s"])
        elif run["outcome"] not in ("unreachable", "error"):
            wall.append(run["wall_s"])
            sim.append(run["simulated_s"])
med = lambda v: sorted(v)[len(v) // 2] if v else float("nan")
print(f"executions: {len(wall)} simulated, median {med(wall):.3f} s wall, "
      f"{med(sim):.2f} s simulated (longest {max(sim, default=0):.2f} s); "
      f"control runs: {len(control)}, median {med(control):.3f} s wall")
EOF
