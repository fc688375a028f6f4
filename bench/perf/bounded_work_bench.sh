#!/usr/bin/env bash
# Bounded work on a large heap through the real command line:
#   bench/perf/bounded_work_bench.sh [BINARY] [N] [TIME_LIMIT_S] [SEED] [--regular]
#   (defaults: build/tools/supportbench, 2000, 300, 1)
# The heap is bench/perf/write_box_heap.py's: N boxes in a stepped pyramid on one table, all
# one contact group (the worst case for removals); with --regular the uniform pyramid that is
# at rest as written. In order, each on one thread under /usr/bin/time -v (wall, CPU = user +
# sys, peak RSS), with the command's last stderr line:
#   1. settle the drawn heap (no time limit; --regular: not needed, skipped);
#   2. groundtruth of the settled heap, exact (bounded removals), with --time-limit: how many
#      of the N + 1 runs finish in the limit;
#   3. groundtruth --local-removals (approximate, marked in the graph), with --time-limit;
#   4. extract --strategy sea --threads 1 with --time-limit.
# Files go to /tmp/supportbench_bounded_work_bench/ (the drawn and settled heaps are reused).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="${1:-$root/build/tools/supportbench}"
n="${2:-2000}"
limit="${3:-300}"
seed="${4:-1}"
regular="${5:-}"
[[ -z "$regular" || "$regular" == --regular ]] || { echo "bounded_work_bench: 5th argument must be --regular" >&2; exit 2; }
work=/tmp/supportbench_bounded_work_bench
[[ -x "$bin" ]] || { echo "bounded_work_bench: no executable $bin (build first)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "bounded_work_bench: /usr/bin/time is missing (apt-get install time)" >&2; exit 2; }
mkdir -p "$work"
kind=$([[ -n "$regular" ]] && echo pyramid || echo heap)
drawn="$work/$kind-$n-$seed.json"
settled="$work/$kind-$n-$seed-settled.json"

# measure LABEL ARGS...: one run under /usr/bin/time -v; prints the figures, the exit code and
# the last line the command wrote to stderr (its result or why it stopped).
measure() {
  local label=$1
  shift
  local log="$work/$label.log" rc=0
  /usr/bin/time -v "$bin" "$@" >"$work/$label.out" 2>"$log" || rc=$?
  awk -v label="$label" -v rc="$rc" '
    /Elapsed \(wall clock\)/ { k = split($NF, t, ":"); wall = 0; for (i = 1; i <= k; ++i) wall = 60 * wall + t[i] }
    /User time \(seconds\)/ { cpu += $NF }
    /System time \(seconds\)/ { cpu += $NF }
    /Maximum resident set size/ { rss = $NF }
    END { printf "%-14s exit %d   wall %8.1f s   CPU %8.1f s   peak RSS %7.1f MB\n", label, rc, wall, cpu, rss / 1024 }' "$log"
  grep -v -e '^	' -e '^Command' "$log" | grep -v '^$' | tail -1 | cut -c1-400 | sed 's/^/    /'
}

echo "binary: $bin (N=$n, --time-limit $limit, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg))"
[[ -f "$drawn" ]] || python3 "$root/bench/perf/write_box_heap.py" "$n" "$seed" "$drawn" $regular
if [[ -n "$regular" ]]; then
  settled="$drawn"
elif [[ ! -f "$settled" ]]; then
  measure settle settle "$drawn" --out "$settled"
fi
[[ -f "$settled" ]] || { echo "bounded_work_bench: settle did not bring the heap to rest" >&2; exit 1; }
measure gt-exact groundtruth "$settled" --threads 1 --time-limit "$limit"
measure gt-local groundtruth "$settled" --threads 1 --local-removals --time-limit "$limit" \
  --details "$work/gt-local-details.json"
measure sea extract "$settled" --strategy sea --threads 1 --time-limit "$limit" --summary
