#!/usr/bin/env python3
"""Choose Algorithm 1's detection threshold (`--load-threshold`) on calibration sets.

Reads SET/scenes/*/robot_runs.json (written by `supportbench table SET --input oracle`) and
pools, over every set given, the executed Algorithm 1 runs on true shapes ("TASK|safe:S")
whose one-hand run ("TASK|naive") was executed too, as the table's detection figures do
(bench/robot_executor.cc ReadDetectionSamples):

  signal   the run's detection_fraction (robot/execute.cc: the larger of the wrench change
           that stays and the change along the expected hand load, over S's weight)
  label    the support existed: S is in the one-hand run's `fallen`

and applies the README's rule: the threshold that finds the most supports with at most 5 % of
the runs without a support detected, then the fewest of those, placed midway between the two
neighbouring readings. A run is detected when its signal is above the threshold. Also prints
the AUC with a 95 % interval (percentiles over 400 seeded resamples of the scenes), the counts at each --at threshold, and the same AUC with the removal ground truth as
the label (T -> S in the scene's groundtruth_closure.json: T's removal moves S), a check of
whether the one-hand label and the static support relation disagree.

Usage: choose_threshold.py [--at T ...] [--json] SET [SET ...]
Never choose on the sets you report on: the threshold is chosen on calibration scenes of
other seeds (`--at` reads a held-out set at a given threshold). Every cache pooled must come
from one build (the same robot-runs version and commit). Exit 2 with a message naming the path when a set has no executed Algorithm 1
run or a file is not a robot-runs file.
"""

import argparse
import glob
import json
import math
import os
import random
import sys

NOT_EXECUTED = ("unreachable", "error", "refused")
MAX_FALSE_SHARE = 0.05
BOOTSTRAP_RESAMPLES = 400
BOOTSTRAP_SEED = 1


def fail(message):
    print("choose_threshold.py: " + message, file=sys.stderr)
    sys.exit(2)


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: not readable JSON ({e})")


def closure_edges(scene_dir):
    """(from, to) pairs of the scene's removal closure (every edge is a removal result), empty
    without the file."""
    path = os.path.join(scene_dir, "groundtruth_closure.json")
    if not os.path.exists(path):
        return set()
    graph = load_json(path)
    edges = graph.get("edges") if isinstance(graph, dict) else None
    if not isinstance(edges, list):
        fail(f"{path}: field 'edges' is missing or not a list")
    out = set()
    for e in edges:
        if not isinstance(e, dict) or not isinstance(e.get("from"), str) or not isinstance(e.get("to"), str):
            fail(f"{path}: an entry of 'edges' is {e!r}, not an object with string 'from' and 'to'")
        out.add((e["from"], e["to"]))
    return out


def executed(run):
    return run.get("outcome") not in NOT_EXECUTED


def checked_run(path, key, run):
    """The run object, or exit 2 naming the field that is not what the table writes."""
    if not isinstance(run, dict):
        fail(f"{path}: run '{key}' is {run!r}, not an object")
    if not isinstance(run.get("outcome"), str):
        fail(f"{path}: run '{key}' field 'outcome' is {run.get('outcome')!r}, not a string")
    return run


def detection_signal(path, key, run):
    signal = run.get("detection_fraction")
    if isinstance(signal, bool) or not isinstance(signal, (int, float)) or not math.isfinite(signal):
        fail(f"{path}: run '{key}' field 'detection_fraction' is {signal!r}, not a finite number")
    return float(signal)


def fallen_list(path, key, run):
    fallen = run.get("fallen", [])
    if not isinstance(fallen, list) or not all(isinstance(f, str) for f in fallen):
        fail(f"{path}: run '{key}' field 'fallen' is {fallen!r}, not a list of object ids")
    return fallen


def read_runs(path):
    """(runs, (version, commit)) of one robot_runs.json, or exit 2 naming the field."""
    data = load_json(path)
    if not isinstance(data, dict) or data.get("format") != "supportbench.robot_runs":
        fail(f"{path}: field 'format' is not 'supportbench.robot_runs'")
    runs = data.get("runs")
    if not isinstance(runs, dict):
        fail(f"{path}: field 'runs' is missing or not an object")
    return {k: checked_run(path, k, r) for k, r in runs.items()}, (data.get("version"), data.get("commit"))


def scene_samples(path, runs):
    """(signal, fell, in_closure, run key) of one scene's executed Algorithm 1 runs."""
    closure = closure_edges(os.path.dirname(path))
    out = []
    for key, run in sorted(runs.items()):
        if "|safe:" not in key or "@perceived" in key or not executed(run):
            continue
        task, secured = key.split("|safe:", 1)
        naive = runs.get(task + "|naive")
        if naive is None or not executed(naive):
            continue
        target = task.split(":")[1] if task.count(":") >= 1 else ""
        fell = secured in fallen_list(path, task + "|naive", naive)
        out.append((detection_signal(path, key, run), fell, (target, secured) in closure, key))
    return out


def set_samples(set_dir, identity):
    """Scene folder -> its samples, for one set. All caches pooled must come from one build:
    `identity` holds the first file's (path, (version, commit)) and is filled on first use."""
    files = sorted(glob.glob(os.path.join(set_dir, "scenes", "*", "robot_runs.json")))
    by_scene = {}
    for f in files:
        runs, ident = read_runs(f)
        if not identity:
            identity.append((f, ident))
        elif identity[0][1] != ident:
            first, (version, commit) = identity[0]
            fail(f"{f}: version {ident[0]} commit {ident[1]}, but {first} has version {version} commit "
                 f"{commit}: pool caches of one build (re-run `supportbench table` with one build)")
        by_scene[os.path.dirname(f)] = scene_samples(f, runs)
    if not any(by_scene.values()):
        fail(f"{set_dir}: no executed Algorithm 1 run with its one-hand run in scenes/*/robot_runs.json "
             "(run `supportbench table SET --input oracle` first)")
    return by_scene


def auc(pos, neg):
    """P(a support's reading > a non-support's), ties half: the Mann-Whitney statistic by ranks."""
    if not pos or not neg:
        return float("nan")
    readings = sorted([(v, 1) for v in pos] + [(v, 0) for v in neg])
    rank_sum, i = 0.0, 0
    while i < len(readings):
        j = i
        while j < len(readings) and readings[j][0] == readings[i][0]:
            j += 1
        mid_rank = (i + 1 + j) / 2  # ranks i+1 .. j share their mean
        rank_sum += mid_rank * sum(flag for _, flag in readings[i:j])
        i = j
    return (rank_sum - len(pos) * (len(pos) + 1) / 2) / (len(pos) * len(neg))


def bootstrap_auc(by_scene):
    """2.5 and 97.5 percentiles of the AUC over scenes resampled with replacement (seeded)."""
    scenes = sorted(by_scene)
    rng = random.Random(BOOTSTRAP_SEED)
    values = []
    for _ in range(BOOTSTRAP_RESAMPLES):
        drawn = [s for name in (rng.choice(scenes) for _ in scenes) for s in by_scene[name]]
        a = auc([s[0] for s in drawn if s[1]], [s[0] for s in drawn if not s[1]])
        if a == a:  # a resample without supports or without others has no AUC
            values.append(a)
    if not values:
        return [float("nan"), float("nan")]
    values.sort()
    return [values[int(0.025 * (len(values) - 1))], values[int(0.975 * (len(values) - 1))]]


def rule(pos, neg):
    """(threshold, found, false) by the README's rule; detection is signal > threshold."""
    readings = sorted(set(pos) | set(neg))
    best = None
    for i, r in enumerate(readings):
        # Thresholds just below reading r detect every run reading r or more.
        found = sum(v >= r for v in pos)
        false = sum(v >= r for v in neg)
        if false > MAX_FALSE_SHARE * len(neg):
            continue
        if best is None or (found, -false) > (best[1], -best[2]):
            # Below the lowest reading: halfway to zero when it is positive, else just under it.
            below = readings[i - 1] if i else (0.0 if r > 0 else r - 1e-9)
            best = ((below + r) / 2, found, false)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sets", nargs="+", metavar="SET")
    parser.add_argument("--at", type=float, action="append", default=[], metavar="T",
                        help="also print the counts at threshold T (repeatable)")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    args = parser.parse_args()
    for t in args.at:
        if not (t > 0 and t < float("inf")):
            fail(f"--at: {t} is not a positive finite threshold")
    by_scene, identity = {}, []
    for d in args.sets:
        by_scene.update(set_samples(d, identity))
    samples = [s for scene in sorted(by_scene) for s in by_scene[scene]]
    pos = [s[0] for s in samples if s[1]]
    neg = [s[0] for s in samples if not s[1]]
    chosen = rule(pos, neg)
    gt_pos = [s[0] for s in samples if s[2]]
    gt_neg = [s[0] for s in samples if not s[2]]
    at = [{"threshold": t, "found": sum(v > t for v in pos), "false": sum(v > t for v in neg)}
          for t in args.at]
    result = {
        "version": identity[0][1][0], "commit": identity[0][1][1],
        "runs": len(samples), "supports": len(pos), "auc": auc(pos, neg),
        "auc_95": bootstrap_auc(by_scene),
        "threshold": chosen[0] if chosen else None,
        "found": chosen[1] if chosen else 0, "false": chosen[2] if chosen else 0,
        "at": at,
        "removal_label": {"supports": len(gt_pos), "auc": auc(gt_pos, gt_neg),
                          "fell_not_in_closure": sum(1 for s in samples if s[1] and not s[2]),
                          "closure_not_fell": sum(1 for s in samples if s[2] and not s[1])},
    }
    if args.json:
        print(json.dumps(result, indent=1))
        return
    lo, hi = result["auc_95"]
    print(f"robot runs of version {result['version']}, commit {result['commit']}")
    print(f"{result['runs']} executed Algorithm 1 runs, {len(pos)} supports, AUC {result['auc']:.3f} "
          f"(95 % over scenes resampled: {lo:.3f}-{hi:.3f})")
    if chosen:
        print(f"rule: threshold {chosen[0]:.4f}: {chosen[1]} of {len(pos)} supports found, "
              f"{chosen[2]} of {len(neg)} false")
    else:
        print("rule: no threshold keeps false detections within 5 %")
    for a in at:
        print(f"at {a['threshold']:g}: {a['found']} of {len(pos)} found, {a['false']} of {len(neg)} false")
    r = result["removal_label"]
    print(f"removal ground truth as the label: {r['supports']} supports, AUC {r['auc']:.3f}; "
          f"fell but not in the closure {r['fell_not_in_closure']}, in the closure but did not fall "
          f"{r['closure_not_fell']}")


if __name__ == "__main__":
    main()
