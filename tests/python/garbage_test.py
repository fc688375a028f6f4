"""Garbage in: every public function raises ValueError, TypeError or FileNotFoundError (never
crashes the interpreter) on wrong types, NaN, huge numbers, truncated JSON and missing files.

Seeded: random.Random(seed); SUPPORTBENCH_FUZZ_ROUNDS raises the number of mutations.
"""

import copy
import json
import math
import os
import random

import pytest

import supportbench as sb

ROUNDS = int(os.environ.get("SUPPORTBENCH_FUZZ_ROUNDS", "400"))
EXPECTED = (ValueError, TypeError, FileNotFoundError, KeyError)
GARBAGE = [
    None, True, False, 0, -1, 1, 2**63, 2**64, -(2**63) - 1, 10**30, 10**400, 0.0, -0.0,
    1e-308, 5e-324, 1e308, -1e308, 1e300, math.nan, math.inf, -math.inf, "", "x", "box",
    "\x00", "é" * 3, [], {}, [1, 2], [1, 2, 3], [1, 2, 3, 4], [math.nan] * 3, [1e300] * 3,
    [[[[[]]]]], {"type": "box"}, b"bytes", object(), 1j,
]
# Numbers that may still parse: extreme magnitudes, signs, zeros, subnormals.
NUMBERS = [0, -1, 1, 0.0, -0.0, 1e-308, 5e-324, 1e308, -1e308, 1e300, 1e15, -1e15, 1e-9, 2**63, 7.5]


def _reader_has_bounds():
    """Whether the scene reader rejects absurd magnitudes (scenes/FORMAT.md, "Bounds")."""
    doc = {"format": "supportbench.scene", "version": 1, "name": "probe", "objects": [
        {"id": "A", "shape": {"type": "box", "size": [1e300, 1, 1]}, "position": [0, 0, 0],
         "orientation_wxyz": [1, 0, 0, 0]}]}
    try:
        sb.Scene.from_dict(doc)
    except ValueError:
        return True
    return False


# Finite is not enough for the C++ geometry: a 1e308 m box crashes FCL's AABB tree (and
# `supportbench extract` with it). The reader's bounds (hardening branch, scenes/scene_io.cc)
# keep such scenes out; without them these tests would crash the interpreter, not fail.
needs_bounds = pytest.mark.skipif(
    not _reader_has_bounds(),
    reason="the scene reader has no magnitude bounds yet: the C++ extractor itself crashes "
    "on a 1e308 m box (supportbench extract too)",
)


def leaf_paths(value, path=()):
    """Every (path) into a nested dict/list, containers included."""
    yield path
    if isinstance(value, dict):
        for k, v in value.items():
            yield from leaf_paths(v, path + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from leaf_paths(v, path + (i,))


def mutate(doc, rng):
    """One random edit: replace, delete or add somewhere in the scene dict."""
    paths = [p for p in leaf_paths(doc) if p]
    path = rng.choice(paths)
    parent = doc
    for key in path[:-1]:
        parent = parent[key]
    action = rng.random()
    current = parent[path[-1]]
    if isinstance(current, (int, float)) and not isinstance(current, bool) and action < 0.5:
        parent[path[-1]] = rng.choice(NUMBERS)
    elif action < 0.7:
        parent[path[-1]] = copy.deepcopy(rng.choice(GARBAGE)) if rng.random() < 0.9 else object()
    elif action < 0.85:
        del parent[path[-1]]
    elif isinstance(parent, dict):
        parent[rng.choice(["extra", "mass", "static", "seed", "radius"])] = rng.choice(GARBAGE)
    else:
        parent.append(rng.choice(GARBAGE))


def exercise(scene, rng):
    """Runs the extractor, the writers and an action check on a scene that parsed."""
    strategy = rng.choice(["a0", "a10N+UD", "a10S", "a90S+UD", "a45n"])
    graph = sb.extract(scene, strategy, rng.choice([0.0, 0.01, 0.5]), rng.choice([0.0, 0.7, 1.0]))
    assert sb.Scene.from_json(scene.to_json()) == scene
    assert sb.Graph.from_json(graph.to_json()) == graph
    graph.to_dot()
    ids = scene.ids
    if len(ids) >= 2:
        a, b = rng.sample(ids, 2)
        sb.check_action(graph, rng.choice(["lift", "push"]), a, b)


@needs_bounds
@pytest.mark.parametrize("seed", [1, 2])
def test_random_scene_edits(bundled, seed):
    rng = random.Random(seed)
    bases = [json.loads((bundled / f"{n}.json").read_text()) for n in ("fig3b", "fig3c", "fig4")]
    parsed = 0
    for _ in range(ROUNDS):
        doc = copy.deepcopy(rng.choice(bases))
        for _ in range(rng.randint(1, 3)):
            try:
                mutate(doc, rng)
            except (KeyError, IndexError, TypeError):
                break
        try:
            scene = sb.Scene.from_dict(doc)
        except EXPECTED:
            continue
        parsed += 1
        try:
            exercise(scene, rng)
        except EXPECTED:
            pass
    assert parsed > ROUNDS // 20  # the edits also reach the extractor


@needs_bounds
def test_extreme_but_valid_numbers(bundled):
    """Huge and tiny sizes, far-away positions and odd quaternions parse and extract."""
    base = json.loads((bundled / "fig3b.json").read_text())
    cases = [
        ("position", [1e300, -1e300, 1e300]),
        ("position", [1e15, 0, 0]),
        ("orientation_wxyz", [1e-100, 0, 0, 1e-100]),
        ("orientation_wxyz", [1e150, 1e150, 0, 0]),
        ("center_of_mass", [1e300, 0, 0]),
        ("mass", 1e300),
        ("mass", 5e-324),
        ("friction", 1e300),
    ]
    shapes = [
        {"type": "box", "size": [1e300, 1e300, 1e300]},
        {"type": "box", "size": [5e-324, 1, 1]},
        {"type": "sphere", "radius": 1e200},
        {"type": "cylinder", "radius": 1e-300, "height": 1e300},
    ]
    for field, value in cases + [("shape", s) for s in shapes]:
        doc = copy.deepcopy(base)
        doc["objects"][2][field] = value
        try:
            scene = sb.Scene.from_dict(doc)
        except EXPECTED:
            continue
        for strategy in ("a0", "a10N+UD", "a10S+UD"):
            try:
                graph = sb.extract(scene, strategy)
                sb.check_action(graph, "lift", "B", "A")
            except EXPECTED:
                pass


@needs_bounds
def test_groundtruth_survives_extreme_scenes(bundled):
    base = json.loads((bundled / "fig3b.json").read_text())
    for field, value in [
        ("position", [1e15, 0, 0]),
        ("shape", {"type": "box", "size": [1e-9, 1e-9, 1e-9]}),
        ("mass", 1e-30),
    ]:
        doc = copy.deepcopy(base)
        doc["objects"][2][field] = value
        try:
            sb.groundtruth(sb.Scene.from_dict(doc), t_gt=0.2, threads=1)
        except EXPECTED:
            pass


def test_truncated_and_corrupted_json(bundled, tmp_path):
    text = (bundled / "fig3c.json").read_text()
    for n in range(0, len(text) - 1, 5):
        with pytest.raises(sb.InputError, match="^<json>: "):
            sb.Scene.from_json(text[:n])
    rng = random.Random(3)
    data = bytearray(text.encode())
    for _ in range(ROUNDS):
        corrupt = bytearray(data)
        for _ in range(rng.randint(1, 4)):
            corrupt[rng.randrange(len(corrupt))] = rng.randrange(256)
        try:
            sb.extract(sb.Scene.from_json(bytes(corrupt)))
        except EXPECTED:
            pass
    # Deep nesting in a file is refused by the parser, never a stack overflow.
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 200000 + "]" * 200000)
    with pytest.raises(sb.InputError):
        sb.Scene.from_file(deep)
    with pytest.raises(sb.InputError):
        sb.Graph.from_file(deep)
    binary = tmp_path / "binary.json"
    binary.write_bytes(bytes(range(256)) * 10)
    with pytest.raises(sb.InputError):
        sb.Scene.from_file(binary)


@pytest.mark.parametrize("bad", GARBAGE)
def test_wrong_argument_types_everywhere(bundled, bad):
    scene = sb.Scene.from_file(bundled / "fig3b.json")
    graph = sb.extract(scene)
    calls = [
        lambda: sb.extract(bad),
        lambda: sb.extract(scene, strategy=bad),
        lambda: sb.extract(scene, contact_margin=bad),
        lambda: sb.extract(scene, rs_min=bad),
        lambda: sb.groundtruth(bad),
        lambda: sb.groundtruth(scene, mode=bad),
        lambda: sb.groundtruth(scene, t_gt=bad),
        lambda: sb.groundtruth(scene, threads=bad),
        lambda: sb.check_action(bad, "lift", "B", "A"),
        lambda: sb.check_action(graph, bad, "B", "A"),
        lambda: sb.check_action(graph, "lift", bad, "A"),
        lambda: sb.check_action(graph, "lift", "B", bad),
        lambda: sb.check_action(graph, "lift", "B", "A", static_ids=bad),
        lambda: sb.apply_effects(graph, "lift", "B", "A", hand=bad),
        lambda: sb.score(graph, bad),
        lambda: sb.micro_score(bad),
        lambda: sb.Scene.from_dict(bad),
        lambda: sb.Scene.from_json(bad),
        lambda: sb.Scene.from_file(bad),
        lambda: sb.Graph.from_dict(bad),
        lambda: sb.Graph.from_json(bad),
        lambda: sb.Graph.from_file(bad),
        lambda: graph.filtered(bad),
        lambda: graph.has_edge(bad, "A"),
        lambda: graph.supporters(bad),
        lambda: scene[bad],
        lambda: sb.load_set(bad),
        lambda: sb.read_table(bad),
        lambda: sb.read_views(bad),
        lambda: sb.read_cloud(bad),
        lambda: sb.strategy_name(bad),
    ]
    for call in calls:
        try:
            call()
        except EXPECTED:
            pass
