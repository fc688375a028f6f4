"""The data as researchers hold it (python/supportbench/frames.py): poses as numpy arrays,
graphs through networkx and back, the table JSON as tidy pandas DataFrames."""

import json
import subprocess
import sys

import numpy as np
import pytest

import supportbench as sb

from conftest import BUNDLED

pd = pytest.importorskip("pandas")
nx = pytest.importorskip("networkx")


def test_poses_as_arrays():
    scene = sb.Scene.from_file(BUNDLED / "fig3b.json")
    objects = scene.objects
    assert scene.positions.shape == (len(objects), 3)
    assert scene.quaternions_wxyz.shape == (len(objects), 4)
    assert np.array_equal(scene.positions, [o["position"] for o in objects])
    assert np.array_equal(scene.quaternions_wxyz, [o["orientation_wxyz"] for o in objects])
    assert np.allclose(np.linalg.norm(scene.quaternions_wxyz, axis=1), 1)
    assert np.array_equal(scene.sizes[0], [1.0, 1.0, 0.1])
    arrays = scene.arrays()
    assert arrays["ids"] == scene.ids and arrays["static"].tolist() == [True, False, False, False]
    # A copy each time: writing into it leaves the scene as it was.
    p = scene.positions
    p[:] = 0
    assert not np.array_equal(scene.positions, p)
    moved = scene.with_poses(p_WO=scene.positions + [0, 0, 1])
    assert np.allclose(moved.positions[:, 2], scene.positions[:, 2] + 1)
    # Quaternions as the command line reads them: a non-unit one is normalized, one too far
    # from unit (norm below 1e-3) is InputError naming the object and field.
    q = scene.quaternions_wxyz
    q[1] = [2, 0, 0, 0]
    assert np.array_equal(scene.with_poses(q_WO_wxyz=q).quaternions_wxyz[1], [1, 0, 0, 0])
    q[1] = [1e-4, 0, 0, 0]
    with pytest.raises(sb.InputError, match="orientation_wxyz"):
        scene.with_poses(q_WO_wxyz=q)
    with pytest.raises(ValueError, match=r"expected shape \(4, 3\)"):
        scene.with_poses(p_WO=np.zeros((3, 3)))


def test_shapes_extents():
    data = {"format": "supportbench.scene", "version": 1, "name": "s", "objects": [
        {"id": "t", "shape": {"type": "box", "size": [1, 1, 0.1]}, "position": [0, 0, -0.05],
         "orientation_wxyz": [1, 0, 0, 0], "static": True},
        {"id": "c", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
         "position": [0, 0, 0.06], "orientation_wxyz": [1, 0, 0, 0]},
        {"id": "s", "shape": {"type": "sphere", "radius": 0.04}, "position": [0.3, 0, 0.04],
         "orientation_wxyz": [1, 0, 0, 0]}]}
    assert sb.Scene.from_dict(data).sizes.tolist() == [
        [1, 1, 0.1], [0.06, 0.06, 0.12], [0.08, 0.08, 0.08]]


def test_graph_through_networkx_and_back():
    scene = sb.Scene.from_file(BUNDLED / "fig3b.json")
    graph = sb.extract(scene)
    g = graph.to_networkx()
    assert isinstance(g, nx.DiGraph) and list(g.nodes) == graph.nodes
    assert {(u, v): d["kind"] for u, v, d in g.edges(data=True)} == {
        (e["from"], e["to"]): e["kind"] for e in graph.edges}
    assert g.nodes["table"]["static"] and not g.nodes["A"]["static"]
    assert g.graph["strategy"] == "a10N+UD"
    back = sb.Graph.from_networkx(g)
    assert back.to_json() == graph.to_json()
    truth = sb.groundtruth(scene)
    assert sb.Graph.from_networkx(truth.to_networkx()).to_json() == truth.to_json()
    # A plain DiGraph: certain edges, a hypothesis named networkx.
    h = sb.Graph.from_networkx(nx.DiGraph([("table", "A"), ("A", "B")]))
    assert h.strategy == "networkx" and h.edge_kind("A", "B") == "certain"
    with pytest.raises(TypeError, match="networkx.DiGraph"):
        sb.Graph.from_networkx(nx.Graph())
    with pytest.raises(sb.InputError):
        sb.Graph.from_networkx(nx.DiGraph([("A", "A")]))


def test_table_frames(generated_set):
    doc = sb.read_table(generated_set.parent / "table.json")
    frame = sb.Table(doc, "").frame()
    order = doc["strategy_order"]
    assert len(frame) == 2 * len(order)  # oracle and perceived
    assert list(frame["strategy"].cat.categories) == order
    assert frame["strategy"].cat.ordered
    assert list(frame["strategy"][:len(order)]) == order
    assert set(frame["input"]) == {"oracle", "perceived"} and set(frame["gt"]) == {"direct"}
    row = frame[(frame["input"] == "oracle") & (frame["strategy"] == "a10N+UD")].iloc[0]
    summary = doc["oracle"]["strategies"]["a10N+UD"]
    assert row["micro_precision"] == summary["micro_precision"]
    assert row["micro_counts_true_positives"] == summary["micro_counts"]["true_positives"]
    assert not any(isinstance(v, dict) for v in frame.iloc[0].tolist())
    # groupby by measure works without bound rows or NaN strategies in the way.
    means = frame.groupby("input", observed=True)["mean_precision"].mean()
    assert means.notna().all()
    scenes = sb.Table(doc, "").scene_frame()
    assert len(scenes) == 2 * 2 * len(order)
    assert set(scenes["seed"]) == {7, 8}


def test_robot_frame_marks_the_bounds(tmp_path):
    doc = {"format": "supportbench.table", "version": 1, "gt": "direct",
           "strategy_order": ["a0", "a10N+UD"],
           "oracle": {"strategies": {
               "a0": {"mean_precision": 0.5, "robot": {"tasks": 2, "outcomes": {"success": 1}}},
               "a10N+UD": {"mean_precision": 0.7, "robot": {"tasks": 2, "outcomes": {"success": 2}}}},
               "robot_bounds": {"ground truth": {"tasks": 2, "outcomes": {"success": 2}}},
               "scenes": []}}
    robot = sb.Table(doc, "").robot_frame()
    assert list(robot["is_bound"]) == [False, False, True]
    assert list(robot["bound"].fillna("-")) == ["-", "-", "ground truth"]
    assert robot["strategy"].isna().tolist() == [False, False, True]
    assert robot["outcome_success"].tolist() == [1, 2, 2]
    assert "robot" not in sb.Table(doc, "").frame().columns


@pytest.mark.parametrize("module, package", [("pandas", "python3-pandas"),
                                             ("networkx", "python3-networkx")])
def test_missing_optional_module_names_the_debian_package(module, package):
    code = (f"import sys; sys.modules[{module!r}] = None\n"
            "import supportbench as sb\n"
            "g = sb.extract(sb.Scene.from_file(sys.argv[1]))\n"
            "try:\n"
            "    sb.Table({'strategy_order': []}, '').frame() if sys.argv[2] == 'pandas' else g.to_networkx()\n"
            "except ImportError as e:\n"
            "    print(e)\n")
    out = subprocess.run([sys.executable, "-c", code, str(BUNDLED / "fig3b.json"), module],
                         capture_output=True, text=True, check=True).stdout
    assert f"apt-get install {package}" in out and module in out
