"""supportbench.Scene (python/scene_bindings.cc): from a dict, JSON text or a file, and back."""

import copy
import json
import math
import pickle

import numpy as np
import pytest

import supportbench as sb
from conftest import cli_error


def fig3b_dict(bundled):
    return json.loads((bundled / "fig3b.json").read_text())


def test_the_three_sources_give_the_same_scene(bundled):
    path = bundled / "fig3b.json"
    from_file = sb.Scene.from_file(path)
    from_str_path = sb.Scene.from_file(str(path))
    from_json = sb.Scene.from_json(path.read_text())
    from_dict = sb.Scene.from_dict(fig3b_dict(bundled))
    assert from_file == from_str_path == from_json == from_dict
    assert from_file.name == "fig3b"
    assert from_file.ids == ["table", "C", "A", "B"]
    assert from_file.static_ids == ["table"]
    assert from_file.gravity == (0.0, 0.0, -9.81)
    assert from_file.seed is None
    assert len(from_file) == 4 and "A" in from_file and "Z" not in from_file
    assert from_file.source == str(path)
    assert from_dict.source == "<dict>" and from_json.source == "<json>"


def test_round_trip_is_exact_and_fills_defaults(bundled, tmp_path):
    scene = sb.Scene.from_file(bundled / "fig3b.json")
    d = scene.to_dict()
    # Defaults are written out: mass from 500 kg/m^3, centroid, friction 0.5.
    box_c = d["objects"][1]
    assert box_c["id"] == "C" and box_c["friction"] == 0.5 and box_c["static"] is False
    assert sb.Scene.from_dict(d) == scene
    assert sb.Scene.from_json(scene.to_json()).to_json() == scene.to_json()
    out = tmp_path / "sub" / "s.json"
    scene.save(out)
    assert out.read_text() == scene.to_json()
    assert sb.Scene.from_file(out) == scene
    # Every double round-trips bit for bit.
    d["objects"][2]["position"][0] = 0.1 + 0.2
    assert sb.Scene.from_dict(d).to_dict()["objects"][2]["position"][0] == 0.1 + 0.2


def test_object_access_and_pickle(bundled):
    scene = sb.Scene.from_file(bundled / "fig3b.json")
    assert scene["B"]["shape"]["type"] == "box"
    assert [o["id"] for o in scene.objects] == scene.ids
    with pytest.raises(KeyError, match='no object with id "nope"'):
        scene["nope"]
    clone = pickle.loads(pickle.dumps(scene))
    assert clone == scene and clone.source == scene.source
    assert "fig3b" in repr(scene)


def test_numpy_values_are_accepted(bundled):
    d = fig3b_dict(bundled)
    d["objects"][2]["position"] = np.array(d["objects"][2]["position"])
    d["objects"][2]["mass"] = np.float32(0.25)
    d["seed"] = np.uint64(12)
    scene = sb.Scene.from_dict(d)
    assert scene.seed == 12
    assert scene["A"]["mass"] == 0.25


@pytest.mark.parametrize(
    "edit, needle",
    [
        (lambda d: d["objects"][2].__setitem__("mass", -1), 'object "A" (index 2): field "mass"'),
        (lambda d: d["objects"][1]["shape"].__setitem__("type", "torus"), "unknown shape type"),
        (lambda d: d.__setitem__("version", 2), 'field "version"'),
        (lambda d: d["objects"][3].__setitem__("id", "A"), "duplicate id"),
        (lambda d: d["objects"][0].pop("position"), 'field "position": missing'),
        (lambda d: d.__setitem__("objects", []), 'field "objects": must be a non-empty array'),
    ],
)
def test_malformed_scenes_raise_the_command_line_message(bundled, tmp_path, edit, needle):
    d = fig3b_dict(bundled)
    edit(d)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    expected = cli_error("extract", path)
    assert needle in expected
    with pytest.raises(ValueError) as e:
        sb.Scene.from_file(path)
    assert str(e.value) == expected
    assert isinstance(e.value, sb.InputError)
    # The same error from a dict or a JSON string names <dict> / <json> instead of the file.
    with pytest.raises(sb.InputError) as e:
        sb.Scene.from_dict(d)
    assert str(e.value) == expected.replace(str(path), "<dict>")
    with pytest.raises(sb.InputError) as e:
        sb.Scene.from_json(json.dumps(d))
    assert str(e.value) == expected.replace(str(path), "<json>")


def test_truncated_json_and_missing_files(bundled, tmp_path):
    text = (bundled / "fig3b.json").read_text()
    path = tmp_path / "cut.json"
    path.write_text(text[: len(text) // 2])
    expected = cli_error("extract", path)
    with pytest.raises(sb.InputError) as e:
        sb.Scene.from_file(path)
    assert str(e.value) == expected and "not valid JSON" in expected
    missing = tmp_path / "missing.json"
    expected = cli_error("extract", missing)
    with pytest.raises(FileNotFoundError) as e:
        sb.Scene.from_file(missing)
    assert str(e.value) == expected
    with pytest.raises(sb.InputError, match="is a directory"):
        sb.Scene.from_file(tmp_path)


def test_values_json_cannot_hold(bundled):
    d = fig3b_dict(bundled)
    for bad in (math.nan, math.inf, -math.inf):
        e = copy.deepcopy(d)
        e["objects"][2]["position"][1] = bad
        with pytest.raises(ValueError, match=r"<dict>: objects\[2\]\.position\[1\]: must be finite"):
            sb.Scene.from_dict(e)
    e = copy.deepcopy(d)
    e["objects"][2]["mass"] = object()
    with pytest.raises(TypeError, match=r"objects\[2\]\.mass: cannot hold a value of type object"):
        sb.Scene.from_dict(e)
    e = copy.deepcopy(d)
    e["objects"][2][5] = 1
    with pytest.raises(TypeError, match="keys must be strings"):
        sb.Scene.from_dict(e)
    e = copy.deepcopy(d)
    e["objects"][2]["mass"] = 10**400
    with pytest.raises(ValueError, match="integer too large"):
        sb.Scene.from_dict(e)
    # A self-containing list must not exhaust the C++ stack.
    loop = []
    loop.append(loop)
    e = copy.deepcopy(d)
    e["objects"][2]["position"] = loop
    with pytest.raises(ValueError, match="nested deeper than"):
        sb.Scene.from_dict(e)


@pytest.mark.parametrize("bad", [None, 3, 2.5, ["a"], b"x", {"a": 1}.keys()])
def test_wrong_argument_types_raise_type_error(bad):
    with pytest.raises(TypeError):
        sb.Scene.from_dict(bad)
    with pytest.raises(TypeError):
        sb.Scene.from_file(bad)
    if not isinstance(bad, bytes):
        with pytest.raises(TypeError):
            sb.Scene.from_json(bad)
