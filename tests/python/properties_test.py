"""Every property of every bound type, read twice with a garbage collection in between.

A property that hands Python a view into freed memory (a pybind11 accessor into a temporary,
stack.md pitfall 15) may read correctly once and crash or read garbage the second time:
`Scene.objects` did. Under `tools/test --sanitize` the interpreter runs with ASan preloaded
(tests/python/CMakeLists.txt), so such a read is a finding there even when it does not crash.
Each value must also be a copy: mutating it leaves the owner unchanged.
"""

import copy
import functools
import gc
import inspect

import numpy as np

import supportbench as sb


def _properties(obj):
    """Names of the properties of obj's type (pybind11 and Python ones alike)."""
    return sorted(
        name
        for name, member in inspect.getmembers(type(obj))
        if isinstance(member, (property, functools.cached_property)) and not name.startswith("_")
    )


def _same(a, b):
    if isinstance(a, np.ndarray):
        nan_ok = a.dtype.kind == "f"
        return (
            isinstance(b, np.ndarray)
            and a.dtype == b.dtype
            and np.array_equal(a, b, equal_nan=nan_ok)
        )
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(map(_same, a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (sb.Scene,)):
        return a == b
    if hasattr(a, "__dict__") and not isinstance(a, type):
        return type(a) is type(b)  # records: identity of content is checked by their own reads
    return a == b


def _read_twice(obj):
    """Reads every property twice (gc between, and the first value dropped before the second
    read); returns {name: value} of the second reads."""
    names = _properties(obj)
    assert names, f"{type(obj).__name__} has no properties to check"
    out = {}
    for name in names:
        first = getattr(obj, name)
        first_copy = copy.deepcopy(first) if not hasattr(first, "__array__") else np.copy(first)
        del first
        gc.collect()
        second = getattr(obj, name)
        gc.collect()
        third = getattr(obj, name)
        assert _same(first_copy, second), name
        assert _same(second, third), name
        out[name] = second
    return out


def _mutate(value):
    """Changes a container value in place (the owner must not see it)."""
    if isinstance(value, list) and value:
        if isinstance(value[0], dict):
            value[0]["id"] = "mutated"
        value.append("mutated")
    elif isinstance(value, dict):
        value["mutated"] = True
    elif isinstance(value, np.ndarray) and value.size and value.flags.writeable:
        value.flat[0] = value.flat[0] + 1


def _check(obj, copies=True):
    """Reads every property twice; with `copies`, also that each value is a copy (the bound
    C++ types; the Python records cache what they read, by design)."""
    values = _read_twice(obj)
    if not copies:
        return values
    kept = {}
    for name, value in values.items():
        before = copy.deepcopy(value) if not isinstance(value, np.ndarray) else value.copy()
        _mutate(value)
        gc.collect()
        assert _same(getattr(obj, name), before), f"{type(obj).__name__}.{name} is not a copy"
        kept[name] = before
    return kept


def test_scene_properties_twice(bundled):
    scene = sb.Scene.from_file(bundled / "fig3b.json")
    values = _check(scene)
    assert values["ids"] == ["table", "C", "A", "B"]
    assert [o["id"] for o in values["objects"]] == values["ids"]
    # The crash: .objects twice, and an element of a fresh read.
    assert scene.objects[0]["id"] == "table"
    assert scene.objects[2]["shape"]["type"] == scene.objects[2]["shape"]["type"]
    assert scene["A"] == scene.objects[2]


def test_graph_properties_twice(bundled):
    scene = sb.Scene.from_file(bundled / "fig3b.json")
    for strategy in ["a10N+UD", "sea"]:
        graph = sb.extract(scene, strategy=strategy)
        values = _check(graph)
        assert values["nodes"] == ["table", "C", "A", "B"]
        assert values["details"] is not None
    truth = sb.groundtruth(scene, mode="direct")
    _check(truth)


def test_set_record_and_view_properties_twice(generated_set):
    scenes = sb.load_set(generated_set)
    _check(scenes, copies=False)
    for record in scenes:
        values = _check(record, copies=False)
        assert values["scene"] == record.scene
        _check(values["scene"])
        _check(values["perceived"])
        for view in record.views():
            view_values = _check(view)
            assert view_values["depth_m"].dtype == np.float32
