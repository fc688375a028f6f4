"""tools/unreachable_split.py: one-hand unreachable candidates sorted into geometry for any
robot, geometry of this hand, the arms' reach, the robot's placement and the executor, from
robot_runs.json messages; bad input exits 2 naming the path.

Environment: SUPPORTBENCH_SOURCE_DIR.
"""

import json
import os
import subprocess
import sys

SCRIPT = os.path.join(os.environ["SUPPORTBENCH_SOURCE_DIR"], "tools", "unreachable_split.py")
PREFIX = "mode naive: one hand (action check: allowed); infeasible: unreachable: "


def unreachable(stage, why):
    return {"outcome": "unreachable", "unreachable_stage": stage, "message": PREFIX + stage + ": " + why}


def write_set(root, scenes):
    for name, (tasks, runs) in scenes.items():
        d = root / "scenes" / name
        d.mkdir(parents=True)
        (d / "robot_runs.json").write_text(json.dumps({"runs": runs, "tasks": tasks}))
    return root


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *map(str, args)], capture_output=True, text=True)


def test_groups_and_reasons(tmp_path):
    tally = "; of 16 push directions: T's sweep blocked in {}, no push contact clear in {}, clear in 0"
    runs = {
        "lift:a:t|naive": unreachable("no clear pose", "lifted, a would hit b (straight up and at every tilt tried)"),
        "lift:b:t|naive": unreachable("no clear pose", "no grasp of b clear of the heap"),
        "push:c:t:+x|naive": unreachable("no clear pose", "pushed, c would hit d" + tally.format(16, 0)),
        "push:d:t:+x|naive": unreachable("no clear pose", "pushed, d would hit e" + tally.format(12, 4)),
        "push:e:t:+x|naive": unreachable("no clear pose", "no push contact of e clear of the heap" + tally.format(10, 6)),
        "push:f:t:+x|naive": unreachable("no IK", "no collision-free IK solution"),
        "push:g:t:+x|naive": unreachable("no plan", "ExecuteAction (push): left_hand vs h"),
        "push:k:t:+x|naive": unreachable(
            "no IK", "no collision-free IK solution with the left palm at push palm: in collision: "
            "left_upper_arm vs b (and 24 postures nearby)"),
        "push:l:t:+x|naive": unreachable(
            "no IK", "no collision-free IK solution with the left palm at push palm: IK: no joint "
            "configuration (no IK start reached any candidate's key pose, collisions aside: out of reach)"),
        "lift:m:t|naive": unreachable(
            "no plan", "the robot at its ready pose: hip_link vs b (the heap reaches into the robot's body)"),
        "push:h:t:+x|naive": {"outcome": "clean"},
        "push:i:t:+x|naive": unreachable("no clear pose", "pushed, i would hit j"),
    }
    tasks = [{"key": k.split("|")[0]} for k in runs] + [{"key": "lift:z:t"}]  # z: no one-hand run
    out = run(write_set(tmp_path, {"000000": (tasks, runs)}))
    assert out.returncode == 0, out.stderr
    text = out.stdout
    assert "12 candidates, 11 one-hand unreachable" in text
    assert "| **any robot** | all | **2** |" in text
    assert "| **this hand** | all | **3** |" in text
    assert "| **arm reach** | all | **1** |" in text
    assert "| **placement** | all | **1** |" in text
    assert "| **executor** | all | **3** |" in text
    assert "| executor | no plan: ExecuteAction (push) | 1 |" in text
    assert "| executor | no IK: left_upper_arm in collision | 1 |" in text
    assert "| executor | no IK: no collision-free solution found | 1 |" in text
    assert "| **unknown** | all | **1** |" in text
    assert "| this hand | push: sweep clear in 4 directions, no contact clear there | 1 |" in text
    assert "| this hand | push: sweep clear in 6 directions, no contact clear there | 1 |" in text


def test_bad_input_exits_2_naming_the_path(tmp_path):
    out = run(tmp_path / "empty")
    assert out.returncode == 2 and "empty: no scenes/*/robot_runs.json" in out.stderr
    d = tmp_path / "bad" / "scenes" / "000000"
    d.mkdir(parents=True)
    (d / "robot_runs.json").write_text("{not json")
    out = run(tmp_path / "bad")
    assert out.returncode == 2 and "000000/robot_runs.json: not a robot_runs.json" in out.stderr
    out = run()
    assert out.returncode == 2 and "usage" in out.stderr
