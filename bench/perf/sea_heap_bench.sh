#!/usr/bin/env bash
# sea on generated heaps of 20 objects (<= 50 ms per heap on one core, every
# removal under every sample included), through bench_sea_bench:
#   bench/perf/sea_heap_bench.sh [BUILD_DIR] [COUNT] [REPEATS]   (defaults: build, 10, 5)
# The heaps (`generate --count COUNT --seed 7 --objects 20:20 --views 0`, the start-up
# bench's pile recipe) are generated once into /tmp/supportbench_sea_bench/. Prints, per
# heap, the median CPU time of the sea extraction (contacts, regions, rest LPs, every
# removal), its LP solves and simplex iterations; last line the median over heaps.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
count="${2:-10}"
repeats="${3:-5}"
work=/tmp/supportbench_sea_bench/heaps_${count}
for exe in "$build/tools/supportbench" "$build/bench/bench_sea_bench"; do
  [[ -x "$exe" ]] || { echo "sea_heap_bench: no executable $exe (build first)" >&2; exit 2; }
done
if [[ ! -f "$work/manifest.json" ]]; then
  rm -rf "$work"
  "$build/tools/supportbench" generate --count "$count" --seed 7 --objects 20:20 --views 0 \
    --out "$work" >&2
fi
"$build/bench/bench_sea_bench" "$work/scenes" --repeats "$repeats"
