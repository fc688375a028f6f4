#!/usr/bin/env bash
# The MuJoCo removal engine beside Bullet's on a generated set, through the
# real command line:
#   bench/perf/mujoco_engine_bench.sh [--work DIR] [--no-timing] SET_DIR [BINARY] [MAX_SCENES]
#   (defaults: build/tools/supportbench, every scene of SET_DIR/scenes)
# --work DIR keeps each scene's results in DIR (created if absent) and skips the scenes already
# there, so a long run (100 heaps) resumes; --no-timing measures agreement only.
# Per scene: one `groundtruth --gt-ensemble 1 --gt-engines bullet,mujoco` per mode (direct,
# closure), whose confidences hold the nominal Bullet run ("nominal") and MuJoCo's nominal
# member (engines.mujoco), on the pairs MuJoCo votes on (objects that move in MuJoCo's rest
# check are abstained on, and counted). Prints the mean edge Jaccard of the two nominal runs
# (direct and R), the abstained share, and, on one thread, the user CPU time of one nominal
# ground truth in each engine (`--no-gt-ensemble --gt closure`; MuJoCo's exits 2 when its
# rest check sees motion, after running every removal, which is the cost counted).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="" timing=1
while [[ "${1:-}" == --* ]]; do
  case "$1" in
    --work) work="${2:?mujoco_engine_bench: --work needs a folder}"; shift 2 ;;
    --no-timing) timing=0; shift ;;
    *) echo "mujoco_engine_bench: unknown option $1" >&2; exit 2 ;;
  esac
done
set_dir="${1:?usage: mujoco_engine_bench.sh SET_DIR [BINARY] [MAX_SCENES]}"
bin="${2:-$root/build/tools/supportbench}"
max="${3:-1000000}"
[[ -x "$bin" ]] || { echo "mujoco_engine_bench: no executable $bin (build first)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "mujoco_engine_bench: /usr/bin/time is missing" >&2; exit 2; }
if [[ -z "$work" ]]; then
  work="$(mktemp -d /tmp/supportbench_mujoco_engine_bench.XXXXXX)"
  trap 'rm -rf "$work"' EXIT
else
  mkdir -p "$work"
fi
n=0
for scene in "$set_dir"/scenes/*/scene.json; do
  (( n < max )) || break
  n=$((n + 1))
  if [[ "$(cat "$work/$n.scene" 2>/dev/null)" == "$scene" ]]; then continue; fi
  for mode in direct closure; do
    "$bin" groundtruth "$scene" --gt "$mode" --gt-ensemble 1 --gt-engines bullet,mujoco \
      --threads 2 > "$work/$n.$mode.json.part"
    mv "$work/$n.$mode.json.part" "$work/$n.$mode.json"
  done
  for engine in bullet mujoco; do
    (( timing )) || break
    /usr/bin/time -f "%U" -o "$work/$n.$engine.time" "$bin" groundtruth "$scene" --gt closure \
      --no-gt-ensemble --threads 1 --engine "$engine" > /dev/null 2>&1 || true
  done
  echo "$scene" > "$work/$n.scene"
done
python3 - "$work" "$n" "$timing" <<'PY'
import json, sys
work, n, timing = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
for mode, label in (("direct", "direct"), ("closure", "R")):
    jac, abstained, pairs = [], 0, 0
    for i in range(1, n + 1):
        doc = json.load(open(f"{work}/{i}.{mode}.json"))
        both = either = 0
        for c in doc["confidence"]:
            pairs += 1
            m = c["engines"]["mujoco"]
            if m["members"] == 0:
                abstained += 1
                continue
            b, j = c["nominal"], m["holds"] == 1
            both += b and j
            either += b or j
        jac.append(both / either if either else 1.0)
    print(f"{label}: mean edge Jaccard Bullet/MuJoCo {sum(jac) / len(jac):.3f} over {n} scenes "
          f"(min {min(jac):.2f}); MuJoCo abstained on {abstained} of {pairs} pairs")
if not timing:
    sys.exit(0)
ub = [float(open(f"{work}/{i}.bullet.time").read().split()[-1]) for i in range(1, n + 1)]
um = [float(open(f"{work}/{i}.mujoco.time").read().split()[-1]) for i in range(1, n + 1)]
print(f"one nominal ground truth, 1 thread, user CPU: Bullet {sum(ub) / n:.2f} s, MuJoCo "
      f"{sum(um) / n:.2f} s per scene (x{sum(um) / max(sum(ub), 1e-9):.1f})")
PY
