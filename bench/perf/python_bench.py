#!/usr/bin/env python3
"""What Python adds over the C++ (targets):
  import       `import supportbench` in a fresh interpreter: <= 150 ms (median of RUNS, wall
               and CPU time)
  extract      sb.extract() on a 20-object heap minus the bare C++ extractor on the same scene
               in the same process (_core._extract_seconds): <= 1 ms per call
  table        sb.table() (the CLI's code in-process) against the `supportbench table`
               process on the same set: <= 5 % (the default set when no DIR is given)

    PYTHONPATH=build/python /usr/bin/python3 bench/perf/python_bench.py [--runs N] [DIR]

The 20-object heap is generated once (`generate --count 1 --seed 7 --objects 20:20`, as
bench/perf/startup_bench.sh) into /tmp/supportbench_python_bench/. Each figure is the median of
RUNS; the table runs alternate CLI and Python so that other load on the machine hits both.
The table's Python figure is taken in a warm interpreter (_cli loaded once before: about
0.1 s for Bullet, OSMesa and PCL, which a notebook pays once) and also cold (first call).
"""

import argparse
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORK = "/tmp/supportbench_python_bench"


def cli_path() -> str:
    return os.environ.get("SUPPORTBENCH_CLI", os.path.join(ROOT, "build", "tools", "supportbench"))


def import_ms(runs: int):
    """Median wall and CPU (user + sys of the interpreter: what other load on a shared machine
    does not inflate) milliseconds of `import supportbench`, each in a fresh interpreter."""
    code = ("import time; t, c = time.perf_counter(), time.process_time(); import supportbench; "
            "print((time.perf_counter() - t) * 1e3, (time.process_time() - c) * 1e3)")
    # From / (no package in the working folder), with PYTHONPATH made absolute for that.
    path = os.environ.get("PYTHONPATH", "")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(os.path.abspath(p) for p in
                                                      path.split(os.pathsep) if p))
    wall, cpu = [], []
    for _ in range(runs):
        out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                             text=True, cwd="/", env=env).stdout.split()
        wall.append(float(out[0]))
        cpu.append(float(out[1]))
    return statistics.median(wall), statistics.median(cpu)


def heap20() -> str:
    path = os.path.join(WORK, "heap20", "scenes", "000000", "scene.json")
    if not os.path.exists(path):
        subprocess.run([cli_path(), "generate", "--count", "1", "--seed", "7", "--objects",
                        "20:20", "--views", "0", "--no-gt-ensemble", "--out",
                        os.path.join(WORK, "heap20")], check=True, capture_output=True)
    return path


def extract_overhead_ms(runs: int):
    import supportbench as sb

    scene = sb.Scene.from_file(heap20())
    assert len(scene) == 21, len(scene)  # 20 objects and the table
    per_call = []
    for _ in range(runs):
        start = time.perf_counter()
        sb.extract(scene)
        per_call.append(time.perf_counter() - start)
    python_s = statistics.median(per_call)
    cpp_s = sb._core._extract_seconds(scene, "a10N+UD", runs)
    return python_s * 1e3, cpp_s * 1e3


def table_seconds(dirs, runs: int):
    import supportbench as sb

    args = ["table", *dirs]
    start = time.perf_counter()
    sb.table(*dirs)
    cold = time.perf_counter() - start
    cli, py = [], []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([cli_path(), *args], check=True, capture_output=True)
        cli.append(time.perf_counter() - start)
        start = time.perf_counter()
        sb.table(*dirs)
        py.append(time.perf_counter() - start)
    return statistics.median(cli), statistics.median(py), cold


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=11)
    parser.add_argument("dirs", nargs="*", help="set folders for table (default: the default set)")
    args = parser.parse_args()
    wall_ms, cpu_ms = import_ms(args.runs)
    print(f"import supportbench: {wall_ms:.1f} ms wall, {cpu_ms:.1f} ms CPU (medians of "
          f"{args.runs}; target <= 150 ms)")
    py_ms, cpp_ms = extract_overhead_ms(max(args.runs, 101))
    print(f"extract, 20-object heap: Python {py_ms:.3f} ms, C++ {cpp_ms:.3f} ms, overhead "
          f"{py_ms - cpp_ms:.3f} ms per call (target <= 1 ms)")
    cli_s, py_s, cold_s = table_seconds(args.dirs, args.runs)
    what = " ".join(args.dirs) or "the default set"
    print(f"table of {what}: CLI {cli_s:.3f} s, Python {py_s:.3f} s warm "
          f"({100 * (py_s / cli_s - 1):+.1f} %; target <= +5 %), {cold_s:.3f} s on the first call")


if __name__ == "__main__":
    main()
