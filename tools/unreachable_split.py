#!/usr/bin/env python3
"""How much of a set's one-hand `unreachable` is geometry and how much the executor.

Reads SET/scenes/*/robot_runs.json (written by `supportbench table`) and sorts every candidate
task whose one-hand run is unreachable by the issue's own feasibility rule (a push or lift is
feasible only if T's swept volume is free of objects that do not ride on T, and some hand pose
is clear of the heap), from the Plan stage's messages (robot/motion_plan.cc):

  any robot      T's way is blocked: a lift hits a neighbour straight up and at every tilt
                 tried; a push's sweep is blocked in all 16 directions a task list may pick.
  this hand      T's way is clear somewhere, but no grasp or push-contact pose of this hand is
                 clear of the heap there (the candidate set and the hand's size).
  arm reach      clear poses exist, but no IK start reached any of them, collisions aside
                 (the plan says "out of reach"): the arms' kinematics, not the planner.
  placement      the robot at its ready pose already meets an object (the plan says "the heap
                 reaches into the robot's body"): the heap lies where the robot stands.
  executor       clear poses within reach, but no collision-free IK solution ("no IK") or no
                 collision-free motion to them or along the action ("no plan"): the planner's
                 share. Reasons by the failing segment or the colliding link.
  unknown        a refused push from a cache without the per-direction tally (version < 9).

Usage: unreachable_split.py SET [SET ...]   (one table per set, Markdown on stdout)
Exit 2 with a message naming the path when a set has no robot runs or a file is not one.
"""

import collections
import glob
import json
import os
import re
import sys

TALLY = re.compile(r"T's sweep blocked in (\d+), no push contact clear in (\d+), clear in (\d+)")
GROUPS = ["any robot", "this hand", "arm reach", "placement", "executor", "unknown"]
OUT_OF_REACH = "collisions aside: out of reach"
HEAP_IN_ROBOT = "the heap reaches into the robot's body"
SEGMENT = re.compile(r"(ExecuteAction \((?:approach|raise|push)\)|MoveBody \([^)]*\))")
HIT = re.compile(r"in collision: (\w+?)(?:_link\d*)? vs")


def executor_reason(stage, why):
    """The executor failure's reason: the segment of a `no plan`, the colliding link of a `no IK`."""
    if stage == "no plan":
        m = SEGMENT.search(why)
        return f"no plan: {m.group(1)}" if m else "no plan"
    m = HIT.search(why)
    return f"no IK: {m.group(1)} in collision" if m else "no IK: no collision-free solution found"


def die(message):
    print(f"unreachable_split.py: {message}", file=sys.stderr)
    sys.exit(2)


def classify(run):
    """The group and the reason (one line) of a one-hand unreachable run."""
    stage = run.get("unreachable_stage", "")
    message = run.get("message", "")
    if stage in ("no IK", "no plan"):
        if OUT_OF_REACH in message:
            return "arm reach", "no IK: every clear pose out of both arms' reach"
        if HEAP_IN_ROBOT in message:
            return "placement", "no plan: the robot at its ready pose meets the heap"
        return "executor", executor_reason(stage, message.split(stage + ": ", 1)[-1])
    why = message.split("no clear pose: ", 1)[-1]
    if why.startswith("lifted, "):
        return "any robot", "lift: T hits a neighbour straight up and at every tilt"
    if why.startswith("no grasp of "):
        return "this hand", "lift: no grasp clear of the heap"
    tally = TALLY.search(why)
    if why.startswith("pushed, ") or why.startswith("no push contact of "):
        if not tally:
            return "unknown", "push refused (no per-direction tally in this cache)"
        blocked, no_contact, _ = (int(g) for g in tally.groups())
        if blocked == 16:
            return "any robot", "push: T's sweep blocked in all 16 directions"
        return "this hand", f"push: sweep clear in {16 - blocked} directions, no contact clear there"
    return "unknown", f"{stage}: {why[:60]}"


def load(path):
    try:
        with open(path) as f:
            doc = json.load(f)
        return doc["runs"], doc["tasks"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        die(f"{path}: not a robot_runs.json ({e})")


def split(set_dir):
    """Counts per group and per reason, and the number of candidates with a one-hand run."""
    paths = sorted(glob.glob(os.path.join(set_dir, "scenes", "*", "robot_runs.json")))
    if not paths:
        die(f"{set_dir}: no scenes/*/robot_runs.json (run `table` first)")
    groups, reasons, candidates = collections.Counter(), collections.Counter(), 0
    for path in paths:
        runs, tasks = load(path)
        for t in tasks:
            run = runs.get(t["key"] + "|naive")
            if run is None:
                continue  # dropped before its one-hand run (e.g. it falls unaided)
            candidates += 1
            if run.get("outcome") != "unreachable":
                continue
            group, reason = classify(run)
            groups[group] += 1
            reasons[(group, reason)] += 1
    return candidates, groups, reasons


def main(argv):
    if len(argv) < 2:
        die("usage: unreachable_split.py SET [SET ...]")
    for set_dir in argv[1:]:
        candidates, groups, reasons = split(set_dir)
        total = sum(groups.values())
        print(f"## {set_dir}: {candidates} candidates, {total} one-hand unreachable\n")
        print("| group | reason | candidates | % of candidates |")
        print("|---|---|---|---|")
        for g in GROUPS:
            for (group, reason), n in sorted(reasons.items(), key=lambda x: -x[1]):
                if group == g:
                    print(f"| {g} | {reason} | {n} | {100 * n / max(1, candidates):.1f} |")
            if groups[g]:
                print(f"| **{g}** | all | **{groups[g]}** | "
                      f"**{100 * groups[g] / max(1, candidates):.1f}** |")
        print()


if __name__ == "__main__":
    main(sys.argv)
