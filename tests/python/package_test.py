"""The package layer (python/supportbench/__init__.py): a light import, argument checks."""

import subprocess
import sys

import pytest

import supportbench as sb

PROBE = """
import sys
import supportbench as sb
maps = open('/proc/self/maps').read()
print(sorted(m for m in ('supportbench._sim', 'numpy') if m in sys.modules))
print(sorted(lib for lib in ('libOSMesa', 'libBullet', 'libpcl', 'libLLVM') if lib in maps))
{after}
"""


def probe(after=""):
    out = subprocess.run(
        [sys.executable, "-c", PROBE.format(after=after)], capture_output=True, text=True, check=True
    ).stdout
    return out.splitlines()


def test_import_loads_no_simulator_renderer_or_numpy():
    assert probe() == ["[]", "[]"]


def test_groundtruth_loads_the_simulator_on_first_use(bundled):
    lines = probe(
        f"sb.groundtruth(r'{bundled / 'fig3a.json'}', t_gt=0.5)\n"
        "maps = open('/proc/self/maps').read()\n"
        "print('supportbench._sim' in sys.modules, 'libBullet' in maps)"
    )
    assert lines[:2] == ["[]", "[]"] and lines[2] == "True True"


def test_scene_arguments(bundled):
    path = bundled / "fig3b.json"
    scene = sb.Scene.from_file(path)
    assert sb.as_scene(scene) is scene
    assert sb.as_scene(str(path)) == sb.as_scene(path) == sb.as_scene(scene.to_dict()) == scene
    with pytest.raises(TypeError, match="scene must be a supportbench.Scene, a dict or a file path"):
        sb.as_scene(scene.to_json().encode())


def test_numbers_and_bools(bundled):
    scene = sb.Scene.from_file(bundled / "fig3b.json")
    import numpy as np

    assert sb.extract(scene, contact_margin=np.float32(0.01)) == sb.extract(scene)
    assert sb.extract(scene, rs_min=1) == sb.extract(scene, rs_min=1.0)
    with pytest.raises(TypeError, match="contact_margin must be a number, got bool"):
        sb.extract(scene, contact_margin=True)
    with pytest.raises(ValueError, match="rs_min must be finite"):
        sb.extract(scene, rs_min=10**400)
    with pytest.raises(TypeError, match="threads must be an integer, got float"):
        sb.groundtruth(scene, threads=2.0)
