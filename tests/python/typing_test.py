"""The type stubs (python/supportbench/*.pyi, py.typed): mypy (Debian's python3-mypy) accepts
examples/typed_example.py against the package, and refuses a call with a wrong type, so the
stubs are read and not just skipped."""

import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

pytest.importorskip("mypy")
PACKAGE_DIR = os.environ["PYTHONPATH"].split(os.pathsep)[0]


def mypy(*files, cwd):
    env = dict(os.environ, MYPYPATH=PACKAGE_DIR)
    return subprocess.run(
        [sys.executable, "-m", "mypy", "--config-file", str(SOURCE_DIR / "pyproject.toml"),
         "--cache-dir", os.path.join(str(cwd), ".mypy_cache"), *map(str, files)],
        capture_output=True, text=True, env=env, cwd=cwd, timeout=300)


def test_mypy_accepts_the_example(tmp_path):
    r = mypy(SOURCE_DIR / "examples" / "typed_example.py", cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy_refuses_a_wrong_type(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("import supportbench as sb\n"
                   "scene = sb.Scene.from_file('x.json')\n"
                   "n: int = sb.extract(scene).nodes\n"
                   "sb.extract(scene, strategy=10)\n")
    r = mypy(bad, cwd=tmp_path)
    assert r.returncode == 1, r.stdout
    assert 'Incompatible types in assignment (expression has type "List[str]"' in r.stdout
    assert 'Argument "strategy" to "extract" has incompatible type "int"' in r.stdout


def test_example_runs():
    r = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "typed_example.py")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "lift B from A:" in r.stdout
