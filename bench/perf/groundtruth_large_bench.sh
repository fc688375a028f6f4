#!/usr/bin/env bash
# Ground truth of large scenes (thousands of objects finish in bounded time
# and memory) through the real command line, `supportbench groundtruth`:
#   bench/perf/groundtruth_large_bench.sh [BINARY] [SIZES] [THREADS] [FULL_SIZES]
#   (defaults: build/tools/supportbench, "200 1000 5000", 1, "200")
# Each scene is n 5 cm cubes (0.2 kg, friction 0.6) in stacks of two on a grid of 0.6 m
# pitch on one static table, at rest as written: every removal of a bottom cube drops the
# top one, every removal of a top cube moves nothing, the table's removal drops everything.
# The pitch is past the removal reach of a 10 cm stack (0.46 m, sim/removal_scope.h), so a
# bounded removal simulates one stack; the grid is what makes the full removals cost n^2.
# Per n: wall time and peak RSS (/usr/bin/time -v) of the bounded removals (the default)
# and, for n in FULL_SIZES, of --full-removals, whose graph must be byte-identical.
# The scenes are written once into /tmp/supportbench_groundtruth_large_bench/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="${1:-$root/build/tools/supportbench}"
sizes="${2:-200 1000 5000}"
threads="${3:-1}"
full_sizes="${4:-200}"
work=/tmp/supportbench_groundtruth_large_bench
[[ -x "$bin" ]] || { echo "groundtruth_large_bench: no executable $bin (build first)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "groundtruth_large_bench: /usr/bin/time is missing (apt-get install time)" >&2; exit 2; }
mkdir -p "$work"

# write_scene N PATH: the grid of two-cube stacks (N even; an odd N puts one cube alone).
write_scene() {
  python3 - "$1" "$2" <<'EOF'
import json, math, sys
n, path = int(sys.argv[1]), sys.argv[2]
pitch, size = 0.6, 0.05
stacks = (n + 1) // 2
cols = math.ceil(math.sqrt(stacks))
side = cols * pitch + pitch
identity = [1, 0, 0, 0]
objects = [{"id": "table", "shape": {"type": "box", "size": [side, side, 0.1]},
            "position": [0, 0, -0.05], "orientation_wxyz": identity, "static": True}]
for i in range(n):
    s, level = divmod(i, 2)
    x = (s % cols - (cols - 1) / 2) * pitch
    y = (s // cols - (cols - 1) / 2) * pitch
    objects.append({"id": f"box{i:05d}", "shape": {"type": "box", "size": [size] * 3},
                    "position": [x, y, size / 2 + level * size], "orientation_wxyz": identity,
                    "mass": 0.2, "friction": 0.6})
scene = {"format": "supportbench.scene", "version": 1, "name": f"grid-stacks-{n}",
         "gravity": [0, 0, -9.81], "objects": objects}
with open(path, "w") as f:
    json.dump(scene, f, indent=2, sort_keys=True)
    f.write("\n")
EOF
}

# measure LABEL SCENE OUT ARGS...: one run under /usr/bin/time -v.
measure() {
  local label=$1 scene=$2 out=$3
  shift 3
  local log="$out.time"
  local rc=0
  /usr/bin/time -v "$bin" groundtruth "$scene" --threads "$threads" "$@" >"$out" 2>"$log" || rc=$?
  if ((rc != 0)); then
    echo "$label: groundtruth failed (exit $rc), see $log" >&2
    return 1
  fi
  awk -v label="$label" '
    /Elapsed \(wall clock\)/ { n = split($NF, t, ":"); wall = 0; for (i = 1; i <= n; ++i) wall = 60 * wall + t[i] }
    /Maximum resident set size/ { rss = $NF }
    END { printf "%-28s wall %8.1f s   peak RSS %7.1f MB\n", label, wall, rss / 1024 }' "$log"
}

echo "binary: $bin (--threads $threads, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg))"
for n in $sizes; do
  scene="$work/grid-stacks-$n.json"
  [[ -f "$scene" ]] || write_scene "$n" "$scene"
  measure "n=$n bounded" "$scene" "$work/bounded-$n.json"
  if [[ " $full_sizes " == *" $n "* ]]; then
    measure "n=$n --full-removals" "$scene" "$work/full-$n.json" --full-removals
    if cmp -s "$work/bounded-$n.json" "$work/full-$n.json"; then
      echo "n=$n: bounded and full graphs are byte-identical"
    else
      echo "n=$n: bounded and full graphs DIFFER ($work/{bounded,full}-$n.json)" >&2
      exit 1
    fi
  fi
done
