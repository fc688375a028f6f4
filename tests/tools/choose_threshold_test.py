"""tools/choose_threshold.py: the README's threshold rule on synthetic robot-run caches; bad
input exits 2 naming the path or flag.

Environment: SUPPORTBENCH_SOURCE_DIR.
"""

import json
import os
import subprocess
import sys

SCRIPT = os.path.join(os.environ["SUPPORTBENCH_SOURCE_DIR"], "tools", "choose_threshold.py")


def write_scene(root, name, runs, closure=None, commit="abc123"):
    d = root / "scenes" / name
    d.mkdir(parents=True)
    header = {"format": "supportbench.robot_runs", "version": 13, "commit": commit}
    (d / "robot_runs.json").write_text(json.dumps({**header, "runs": runs}))
    if closure is not None:
        edges = [{"from": a, "to": b, "kind": "certain"} for a, b in closure]
        (d / "groundtruth_closure.json").write_text(json.dumps({"edges": edges}))
    return root


def task_runs(i, signal, fell):
    """One task: T = t<i>, S = s<i>; the one-hand run drops S when `fell`."""
    task = f"lift:t{i}:table"
    return {task + "|naive": {"outcome": "support fall" if fell else "clean",
                              "fallen": [f"s{i}"] if fell else []},
            task + f"|safe:s{i}": {"outcome": "clean", "detection_fraction": signal}}


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *map(str, args)], capture_output=True, text=True, timeout=60)


def test_the_rule_finds_most_supports_within_five_percent_false(tmp_path):
    # 3 supports (0.9, 0.6, 0.45) and 40 runs without: 38 at 0.00 .. 0.37, two at 0.5 and 0.55.
    runs = {}
    for i, v in enumerate([0.9, 0.6, 0.45]):
        runs.update(task_runs(i, v, True))
    for i in range(38):
        runs.update(task_runs(10 + i, i / 100, False))
    runs.update(task_runs(60, 0.5, False))
    runs.update(task_runs(61, 0.55, False))
    # Not counted: perceived runs, unexecuted runs, a run whose one-hand run was not executed.
    runs["lift:t0:table|safe:s0@perceived"] = {"outcome": "clean", "detection_fraction": 0.0}
    runs["lift:t70:table|naive"] = {"outcome": "support fall", "fallen": ["s70"]}
    runs["lift:t70:table|safe:s70"] = {"outcome": "unreachable", "detection_fraction": 0.0}
    runs["lift:t71:table|naive"] = {"outcome": "unreachable"}
    runs["lift:t71:table|safe:s71"] = {"outcome": "clean", "detection_fraction": 0.0}
    root = write_scene(tmp_path, "000000", runs, closure=[("t0", "s0"), ("t1", "s1"), ("t10", "s10")])
    out = run("--json", "--at", "0.35", root)
    assert out.returncode == 0, out.stderr
    r = json.loads(out.stdout)
    assert (r["runs"], r["supports"]) == (43, 3)
    # Two false detections (0.5, 0.55) are 5 % of 40: allowed, so all three supports are found,
    # midway between the readings 0.37 and 0.45; one more false one (0.37) would be too many.
    assert (r["found"], r["false"]) == (3, 2)
    assert abs(r["threshold"] - 0.41) < 1e-9
    assert r["at"] == [{"threshold": 0.35, "found": 3, "false": 4}]
    # 3 x 40 pairs: the 0.45 support loses to the runs at 0.5 and 0.55.
    assert abs(r["auc"] - 118 / 120) < 1e-9
    # One scene: every resample is that scene, so the interval is the AUC itself.
    assert all(abs(a - 118 / 120) < 1e-9 for a in r["auc_95"])
    assert r["removal_label"]["fell_not_in_closure"] == 1  # s2 fell, not in the closure
    assert r["removal_label"]["closure_not_fell"] == 1  # t10 -> s10 in the closure, did not fall


def test_the_midpoint_lies_between_neighbouring_readings(tmp_path):
    runs = {}
    for i, v in enumerate([0.8, 0.7]):
        runs.update(task_runs(i, v, True))
    for i in range(20):
        runs.update(task_runs(10 + i, 0.1 + i / 100, False))
    root = write_scene(tmp_path, "000000", runs)
    out = run(root)
    assert out.returncode == 0, out.stderr
    # No false detection needed: the lowest reading finding both is 0.7, its neighbour 0.29.
    assert "rule: threshold 0.4950: 2 of 2 supports found, 0 of 20 false" in out.stdout


def bad_run_file(tmp_path, name, text):
    d = tmp_path / name / "scenes" / "000000"
    d.mkdir(parents=True)
    (d / "robot_runs.json").write_text(text)
    return tmp_path / name


def test_bad_input_exits_2_naming_the_path_or_flag(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    out = run(empty)
    assert out.returncode == 2 and str(empty) in out.stderr
    header = '"format": "supportbench.robot_runs", "version": 13, "commit": "c", '
    naive = '"lift:t:table|naive": {"outcome": "support fall", "fallen": ["s"]}'
    cases = {
        "not_json": ("{not json", "robot_runs.json"),
        "a_list": ("[]", "'format'"),
        "no_format": ('{"runs": {}}', "'format'"),
        "runs_a_list": ("{" + header + '"runs": []}', "'runs'"),
        "run_not_object": ("{" + header + '"runs": {"lift:t:table|safe:s": 3}}', "lift:t:table|safe:s"),
        "signal_text": ("{" + header + '"runs": {' + naive + ', "lift:t:table|safe:s": '
                        '{"outcome": "clean", "detection_fraction": "x"}}}', "detection_fraction"),
        "signal_nan": ("{" + header + '"runs": {' + naive + ', "lift:t:table|safe:s": '
                       '{"outcome": "clean", "detection_fraction": NaN}}}', "detection_fraction"),
        "signal_bool": ("{" + header + '"runs": {' + naive + ', "lift:t:table|safe:s": '
                        '{"outcome": "clean", "detection_fraction": true}}}', "detection_fraction"),
        "fallen_null": ("{" + header + '"runs": {"lift:t:table|naive": {"outcome": "clean", "fallen": null}, '
                        '"lift:t:table|safe:s": {"outcome": "clean", "detection_fraction": 0.1}}}', "'fallen'"),
    }
    for name, (text, field) in cases.items():
        out = subprocess.run([sys.executable, SCRIPT, str(bad_run_file(tmp_path, name, text))],
                             capture_output=True, text=True, timeout=20)
        assert out.returncode == 2, (name, out.stderr)
        assert field in out.stderr and "robot_runs.json" in out.stderr, (name, out.stderr)
    good = write_scene(tmp_path / "good", "000000", task_runs(0, 0.5, True))
    out = run("--at", "0", good)
    assert out.returncode == 2 and "--at" in out.stderr
    # Caches of two builds are not pooled.
    other = write_scene(tmp_path / "other", "000000", task_runs(0, 0.5, True), commit="def456")
    out = run(good, other)
    assert out.returncode == 2 and "commit def456" in out.stderr and "commit abc123" in out.stderr
