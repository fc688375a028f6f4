"""groundtruth (python/sim_module.cc): Bullet ground truth by removal, as the command line."""

import json
import sys
import threading
import time

import pytest

import supportbench as sb
from conftest import run_cli


def test_graphs_and_details_equal_the_command_line(bundled, tmp_path):
    path = bundled / "fig3a.json"
    scene = sb.Scene.from_file(path)
    for mode in ("direct", "reduced", "closure"):
        details = tmp_path / f"{mode}.json"
        # The binding computes the nominal ground truth: the command line without its ensemble.
        _, out, _ = run_cli("groundtruth", path, "--gt", mode, "--threads", 2, "--details", details,
                            "--no-gt-ensemble")
        graph = sb.groundtruth(scene, mode=mode, threads=2)
        assert graph.to_json() == out
        assert graph.details == json.loads(details.read_text())
        assert graph.kind == "ground_truth" and graph.gt_mode == mode and graph.strategy is None
    # The board on two boxes, a box on it (paper Fig. 3a): bottom-up support only.
    direct = sb.groundtruth(path)
    assert direct.static_ids == ["table"]
    assert sb.score(sb.extract(scene), direct)["recall"] == 1.0


def test_options_match_the_command_line(bundled):
    path = bundled / "fig3a.json"
    _, out, _ = run_cli("groundtruth", path, "--t-gt", 1.0, "--move-mm", 5, "--move-deg", 3,
                        "--no-gt-ensemble")
    assert sb.groundtruth(path, t_gt=1.0, move_mm=5, move_deg=3).to_json() == out
    with pytest.raises(ValueError, match="unknown ground truth mode 'exact'"):
        sb.groundtruth(path, mode="exact")
    for kwargs in ({"t_gt": -1.0}, {"move_mm": float("nan")}, {"threads": -3}):
        with pytest.raises(ValueError):
            sb.groundtruth(path, **kwargs)
    for kwargs in ({"t_gt": "2"}, {"threads": 1.5}, {"mode": None}, {"move_deg": True}):
        with pytest.raises(TypeError):
            sb.groundtruth(path, **kwargs)


def test_a_scene_not_at_rest_raises_the_command_line_message(bundled, tmp_path):
    d = json.loads((bundled / "fig3a.json").read_text())
    d["objects"].append(
        {
            "id": "floating",
            "shape": {"type": "sphere", "radius": 0.03},
            "position": [0.3, 0.3, 0.5],
            "orientation_wxyz": [1, 0, 0, 0],
        }
    )
    path = tmp_path / "floating.json"
    path.write_text(json.dumps(d))
    code, _, err = run_cli("groundtruth", path, check=False)
    assert code == 2
    prefix = "supportbench groundtruth: error: "
    assert err.startswith(prefix) and "floating (moved" in err
    with pytest.raises(sb.InputError) as e:
        sb.groundtruth(path)
    assert str(e.value) == err[len(prefix) :].rstrip("\n")


def test_the_gil_is_released_while_bullet_runs(bundled):
    # The worker stamps the time just before and just after the C++ call. This
    # thread stamps every 0.1 ms it gets to run. If groundtruth holds the GIL,
    # this thread only runs in the switch intervals next to those stamps
    # (0.5 ms here), so it covers a few percent of the call; if it gives the GIL
    # up, this thread runs through it. Measured with a C call that holds the GIL
    # (sorted) and one that releases it (sha256): 0.6 % against 99 %. Timing
    # free: the ratio does not depend on how fast the machine is. t_gt = 20 s
    # makes the call long (~0.5 s), so the held case stays far below 10 % and
    # the released one far above it even when other tests load the cores.
    scene = sb.Scene.from_file(bundled / "vl_counterweight.json")
    result = {}

    def work():
        result["t0"] = time.perf_counter()
        result["g"] = sb.groundtruth(scene, t_gt=20.0, threads=1)
        result["t1"] = time.perf_counter()

    stamp_s = 1e-4
    old_interval = sys.getswitchinterval()
    sys.setswitchinterval(5e-4)
    try:
        worker = threading.Thread(target=work)
        stamps = []
        worker.start()
        while worker.is_alive():
            now = time.perf_counter()
            if not stamps or now - stamps[-1] > stamp_s:
                stamps.append(now)
        worker.join()
    finally:
        sys.setswitchinterval(old_interval)
    assert result["g"].kind == "ground_truth"
    call_s = result["t1"] - result["t0"]
    inside = sum(1 for t in stamps if result["t0"] < t < result["t1"])
    covered = inside * stamp_s / call_s
    assert covered > 0.1, (covered, call_s)
