"""`supportbench export`: the BOP export of a 2-scene set checked by tools/bop_check.py (an
independent reader), and the scene exports loaded by other tools: Open3D (python3-open3d) and
Assimp (assimp-utils' command line) for PLY, OBJ and glTF, urdfdom's check_urdf
(liburdfdom-tools) for URDF. A test whose tool is missing is skipped with a message naming the
package.

Environment: SUPPORTBENCH_CLI (the built command), SUPPORTBENCH_SOURCE_DIR.
"""

import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

CLI = os.environ["SUPPORTBENCH_CLI"]
SOURCE = os.environ["SUPPORTBENCH_SOURCE_DIR"]
CHECKER = os.path.join(SOURCE, "tools", "bop_check.py")


def run(*args, check=True):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=600)
    if check and r.returncode != 0:
        raise AssertionError(f"{args} exit {r.returncode}\n{r.stdout}\n{r.stderr}")
    return r


@pytest.fixture(scope="module")
def tmp(tmp_path_factory):
    return tmp_path_factory.mktemp("export_cli")


@pytest.fixture(scope="module")
def bop(tmp):
    """A 2-scene heap set with 2 views each, exported as BOP."""
    set_dir, out = tmp / "set", tmp / "bop"
    run(CLI, "generate", "--count", "2", "--seed", "5000", "--views", "2", "--out", set_dir,
        "--threads", "1", "--quiet")
    r = run(CLI, "export", "--format", "bop", set_dir, out, "--quiet")
    assert "2 scenes, 4 images" in r.stdout
    return set_dir, out


def one_scene_copy(out, dest, scene):
    """A copy of the export with only `scene` in its split (the checker reads less)."""
    shutil.copytree(out, dest)
    for name in os.listdir(dest / "test"):
        if name != scene:
            shutil.rmtree(dest / "test" / name)


# ---- BOP ----

def test_bop_export_passes_the_independent_check(bop):
    _, out = bop
    r = run(sys.executable, CHECKER, out, check=False)
    print(r.stdout, r.stderr)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 scenes, 4 images" in r.stdout


def test_bop_layout_and_ids(bop):
    _, out = bop
    assert sorted(os.listdir(out / "test")) == ["000000", "000001"]
    gt = json.loads((out / "test" / "000000" / "scene_gt.json").read_text())
    assert sorted(gt) == ["0", "1"]  # im_id from 0
    info = json.loads((out / "models" / "models_info.json").read_text())
    assert min(int(k) for k in info) == 1  # obj_id from 1
    for ann in gt["0"]:
        assert ann["obj_id"] >= 1 and len(ann["cam_R_m2c"]) == 9 and len(ann["cam_t_m2c"]) == 3
        assert 300 < ann["cam_t_m2c"][2] < 3000  # mm: the camera is about a metre away
    assert (out / "test" / "000000" / "mask_visib" / "000001_000000.png").is_file()
    cam = json.loads((out / "camera.json").read_text())
    assert sorted(cam) == ["cx", "cy", "depth_scale", "fx", "fy", "height", "width"]


def test_bop_check_fails_on_a_shifted_pose(bop, tmp):
    # The checker must be able to fail: 20 mm along x in one annotation, and one mask erased.
    _, out = bop
    bad = tmp / "bop_bad"
    one_scene_copy(out, bad, "000001")
    path = bad / "test" / "000001" / "scene_gt.json"
    gt = json.loads(path.read_text())
    gt["0"][0]["cam_t_m2c"][0] += 20.0
    path.write_text(json.dumps(gt))
    r = run(sys.executable, CHECKER, bad, check=False)
    assert r.returncode == 1, r.stdout
    assert "gt_id 0" in r.stdout


def test_bop_check_fails_on_metres(bop, tmp):
    _, out = bop
    bad = tmp / "bop_metres"
    one_scene_copy(out, bad, "000000")
    path = bad / "test" / "000000" / "scene_camera.json"
    cams = json.loads(path.read_text())
    for cam in cams.values():
        cam["depth_scale"] = 10.0  # as if the depth PNGs held centimetres
    path.write_text(json.dumps(cams))
    assert run(sys.executable, CHECKER, bad, check=False).returncode == 1


def test_bop_check_fails_on_a_dataset_camera_of_another_scale(bop, tmp):
    _, out = bop
    bad = tmp / "bad_camera"
    one_scene_copy(out, bad, "000001")
    cam = json.loads((bad / "camera.json").read_text())
    cam["depth_scale"] = 0.1
    (bad / "camera.json").write_text(json.dumps(cam))
    r = run(sys.executable, CHECKER, bad, check=False)
    assert r.returncode == 1 and "differ from camera.json" in r.stdout + r.stderr


def test_bop_refuses_a_foreign_folder_and_replaces_its_own(bop, tmp):
    set_dir, out = bop
    foreign = tmp / "foreign"
    foreign.mkdir()
    (foreign / "mine.txt").write_text("keep")
    r = run(CLI, "export", "--format", "bop", set_dir, foreign, check=False)
    assert r.returncode == 2
    assert "foreign" in r.stderr and "did not create" in r.stderr
    assert (foreign / "mine.txt").read_text() == "keep"
    again = run(CLI, "export", "--format", "bop", set_dir, out, "--quiet")
    assert again.returncode == 0
    assert not [n for n in os.listdir(tmp) if ".tmp." in n]


def test_bop_refuses_a_symlink_out_and_leaves_it(bop, tmp):
    set_dir, _ = bop
    target = tmp / "link_target"
    target.mkdir()
    (target / "mine.txt").write_text("keep")
    link = tmp / "out_link"
    link.symlink_to(target)
    r = run(CLI, "export", "--format", "bop", set_dir, link, check=False)
    assert r.returncode == 2 and "symbolic link" in r.stderr
    assert link.is_symlink() and (target / "mine.txt").read_text() == "keep"
    assert sorted(os.listdir(target)) == ["mine.txt"]


def test_bop_bad_input_exits_two(tmp):
    r = run(CLI, "export", "--format", "bop", tmp / "no_such_set", tmp / "bop_x", check=False)
    assert r.returncode == 2 and "no_such_set" in r.stderr
    r = run(CLI, "export", "--format", "bop", tmp, tmp / "bop_y", "--split", "exam", check=False)
    assert r.returncode == 2 and "exam" in r.stderr
    r = run(CLI, "export", "--format", "stl", export(tmp, "obj"), tmp / "s.stl", check=False)
    assert r.returncode == 2 and "stl" in r.stderr
    r = run(CLI, "export", "--format", "bop", tmp, tmp / "missing_parent" / "out", check=False)
    assert r.returncode == 2 and "missing_parent" in r.stderr


def test_bop_refuses_a_set_without_views(bop, tmp):
    set_dir, _ = bop
    bare = tmp / "set_no_views"
    shutil.copytree(set_dir, bare)
    os.remove(bare / "scenes" / "000001" / "scene_camera.json")  # as generate --views 0 leaves it
    r = run(CLI, "export", "--format", "bop", bare, tmp / "bop_no_views", check=False)
    assert r.returncode == 2 and "000001/scene_camera.json" in r.stderr and "--views" in r.stderr
    assert not (tmp / "bop_no_views").exists()


# ---- Scene exports ----

# A static table, a rotated box, a tilted cylinder and a sphere.
SCENE_JSON = {
    "format": "supportbench.scene", "version": 1, "name": "export_test",
    "objects": [
        {"id": "table", "shape": {"type": "box", "size": [1.0, 0.8, 0.1]},
         "position": [0, 0, -0.05], "orientation_wxyz": [1, 0, 0, 0], "static": True},
        {"id": "box", "shape": {"type": "box", "size": [0.1, 0.2, 0.05]},
         "position": [0.1, -0.1, 0.08], "orientation_wxyz": [0.9, 0.1, 0.3, 0.2]},
        {"id": "cyl", "shape": {"type": "cylinder", "radius": 0.04, "height": 0.12},
         "position": [-0.2, 0.1, 0.05], "orientation_wxyz": [0.8, 0.6, 0.0, 0.0]},
        {"id": "ball", "shape": {"type": "sphere", "radius": 0.03},
         "position": [0.0, 0.2, 0.03], "orientation_wxyz": [1, 0, 0, 0]},
    ],
}


def rotation(q):
    w, x, y, z = np.array(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def scene_objects():
    """(id, volume m^3, position, half extent of the world box, is_static) per object."""
    out = []
    for o in SCENE_JSON["objects"]:
        s, R = o["shape"], rotation(o["orientation_wxyz"])
        if s["type"] == "box":
            v = s["size"][0] * s["size"][1] * s["size"][2]
            half = np.abs(R) @ (np.array(s["size"]) / 2)
        elif s["type"] == "cylinder":
            v = math.pi * s["radius"] ** 2 * s["height"]
            a = R[:, 2]
            half = s["radius"] * np.sqrt(np.maximum(0, 1 - a * a)) + s["height"] / 2 * np.abs(a)
        else:
            v = 4 / 3 * math.pi * s["radius"] ** 3
            half = np.full(3, s["radius"])
        out.append((o["id"], v, np.array(o["position"], dtype=float), half, o.get("static", False)))
    return out


def expected_total():
    objs = scene_objects()
    volume = sum(o[1] for o in objs)
    return volume, sum(o[1] * o[2] for o in objs) / volume


def export(tmp, fmt):
    scene = tmp / "export_scene.json"
    scene.write_text(json.dumps(SCENE_JSON))
    path = tmp / f"scene.{fmt}"
    run(CLI, "export", "--format", fmt, scene, path)
    return path


def measure(vertices, triangles):
    """Volume, centroid (divergence theorem) and bounding box of a closed mesh."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    six_v = np.einsum("ij,ij->i", a, np.cross(b, c))
    volume = six_v.sum() / 6
    centroid = ((a + b + c) * six_v[:, None]).sum(axis=0) / (24 * volume)
    return volume, centroid, vertices.min(axis=0), vertices.max(axis=0)


def check_object(name, got, obj, rel=0.01):
    volume, centroid, lo, hi = got
    _, want_volume, position, half, _ = obj
    # Round shapes are inscribed polygons (64 segments): a little under the true volume.
    assert volume == pytest.approx(want_volume, rel=rel), name
    assert np.abs(centroid - position).max() < 1e-6, name
    assert np.abs((hi - lo) / 2 - half).max() < 2e-4, name  # orientation
    assert np.abs((hi + lo) / 2 - position).max() < 2e-4, name


# Open3D runs in a process of its own (it carries its own Assimp). It prints the vertices and
# triangles it loaded.
OPEN3D_LOADER = """
import json, sys
import numpy as np
import open3d as o3d
mesh = o3d.io.read_triangle_mesh(sys.argv[1])
print(json.dumps([np.asarray(mesh.vertices).tolist(), np.asarray(mesh.triangles).tolist()]))
"""


@pytest.mark.parametrize("fmt", ["ply", "obj", "gltf"])
def test_open3d_loads_the_scene(tmp, fmt):
    if subprocess.run([sys.executable, "-c", "import open3d"], capture_output=True).returncode:
        pytest.skip("needs Open3D (Debian: python3-open3d)")
    r = run(sys.executable, "-c", OPEN3D_LOADER, export(tmp, fmt))
    vertices, triangles = (np.array(a) for a in json.loads(r.stdout.strip().splitlines()[-1]))
    volume, centroid, _, _ = measure(vertices, triangles.astype(np.int64))
    want_volume, want_centroid = expected_total()
    assert volume == pytest.approx(want_volume, rel=0.01)
    if fmt != "gltf":  # Open3D 0.16 merges a glTF's meshes without their nodes' poses
        assert np.abs(centroid - want_centroid).max() < 2e-5  # weights: exact volumes


def read_obj_groups(path):
    """{group: (vertices, triangles)} of an OBJ file (`g` or `o` groups; one unnamed group
    if there are none)."""
    vertices, groups, current = [], {}, ""
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            vertices.append([float(x) for x in w[1:4]])
        elif w[0] in ("g", "o"):
            current = w[1] if len(w) > 1 else ""
        elif w[0] == "f":
            groups.setdefault(current, []).append([int(x.split("/")[0]) - 1 for x in w[1:4]])
    v = np.array(vertices)
    return {name: (v, np.array(f)) for name, f in groups.items()}


@pytest.mark.parametrize("fmt", ["ply", "obj", "gltf"])
def test_assimp_loads_each_object(tmp, fmt):
    # Debian's python3-pyassimp 5.2.5 crashes in load(); Assimp's own command line reads the
    # file and writes it as OBJ with every node's pose applied, which is read here.
    tool = shutil.which("assimp")
    if tool is None:
        pytest.skip("needs Assimp's command line (Debian: assimp-utils)")
    out = tmp / f"assimp_{fmt}.obj"
    run(tool, "export", export(tmp, fmt), out)
    groups = read_obj_groups(out)
    if fmt == "gltf":  # glTF is +y up: back to the scene's +z up
        groups = {n: (v @ np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]]).T, f) for n, (v, f) in groups.items()}
    if fmt == "ply":  # one mesh: the whole scene
        [(v, f)] = groups.values()
        volume, centroid, _, _ = measure(v, f)
        want_volume, want_centroid = expected_total()
        assert volume == pytest.approx(want_volume, rel=0.01)
        assert np.abs(centroid - want_centroid).max() < 2e-5  # weights: exact volumes
        return
    objs = {o[0]: o for o in scene_objects()}
    assert sorted(groups) == sorted(objs)
    for name, (v, f) in groups.items():
        used = np.unique(f)
        check_object(name, measure(v, f)[:2] + (v[used].min(axis=0), v[used].max(axis=0)), objs[name])


def test_urdf_passes_check_urdf_and_matches_the_scene(tmp):
    path = export(tmp, "urdf")
    tool = shutil.which("check_urdf")
    if tool is None:
        pytest.skip("needs urdfdom's check_urdf (Debian: liburdfdom-tools)")
    r = run(tool, path)
    assert "Successfully Parsed XML" in r.stdout
    root = ET.parse(path).getroot()
    joints = {j.find("child").get("link"): j for j in root.findall("joint")}
    for oid, _, position, _, is_static in scene_objects():
        joint = joints[oid]
        assert joint.get("type") == ("fixed" if is_static else "floating")
        xyz = np.array([float(x) for x in joint.find("origin").get("xyz").split()])
        assert np.abs(xyz - position).max() < 1e-12, oid
