"""`pip install --no-build-isolation .` (pyproject.toml, setup.py): the wheel built from the
configured build folder (SUPPORTBENCH_BUILD_DIR, set by ctest: its targets are up to date, so
CMake's part is a no-op) installs into a scratch folder, offline; from another folder the
package imports from there and its `supportbench` command runs each of the four binaries."""

import os
import subprocess
import sys

import pytest

from conftest import BUNDLED, CLI_ENV, SOURCE_DIR, run_cli

BUILD_DIR = os.environ.get("SUPPORTBENCH_BUILD_DIR")


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    if not BUILD_DIR:
        pytest.skip("SUPPORTBENCH_BUILD_DIR is not set (ctest sets it)")
    target = tmp_path_factory.mktemp("target")
    # pip, CMake and the compiler are not instrumented: no sanitizer preload (conftest.CLI_ENV).
    env = dict(CLI_ENV, SUPPORTBENCH_BUILD_DIR=BUILD_DIR, PIP_NO_INPUT="1")
    r = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-deps",
         "--no-index", "--disable-pip-version-check", "--target", str(target), str(SOURCE_DIR)],
        capture_output=True, text=True, timeout=600, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    return target


def run_in(folder, target, *command):
    env = dict(os.environ, PYTHONPATH=str(target))
    return subprocess.run(list(command), cwd=folder, env=env, capture_output=True, text=True,
                          timeout=300)


def test_imports_from_the_install_in_another_folder(installed, tmp_path):
    code = ("import supportbench as sb, sys; print(sb.__file__); "
            f"print(sb.extract(sb.Scene.from_file(r'{BUNDLED / 'fig3b.json'}')).num_edges)")
    r = run_in(tmp_path, installed, sys.executable, "-c", code)
    assert r.returncode == 0, r.stderr
    path, edges = r.stdout.split()
    assert path == str(installed / "supportbench" / "__init__.py")
    assert edges == "4"
    for name in ("py.typed", "_core.pyi", "__main__.py"):
        assert (installed / "supportbench" / name).is_file(), name


def test_the_command_finds_its_binaries(installed, tmp_path):
    """--version (the dispatcher), extract (supportbench-core), groundtruth (-sim) and render
    (-full): the console script and `python3 -m supportbench` print what the build's does."""
    scene = BUNDLED / "fig3b.json"
    for command in ([str(installed / "bin" / "supportbench")],
                    [sys.executable, "-m", "supportbench"]):
        for args in (["--version"], ["extract", str(scene)],
                     ["groundtruth", str(scene), "--no-gt-ensemble"]):
            r = run_in(tmp_path, installed, *command, *args)
            assert r.returncode == 0, (command, args, r.stderr)
            assert r.stdout == run_cli(*args)[1], (command, args)
        r = run_in(tmp_path, installed, *command, "render", str(scene), "--views", "1", "--out",
                   str(tmp_path / "views"))
        assert r.returncode == 0 and "1 views" in r.stdout, r.stderr
        assert (tmp_path / "views" / "depth" / "000000.png").is_file()
        # Bad input: the command line's exit code and message.
        r = run_in(tmp_path, installed, *command, "extract", str(tmp_path / "missing.json"))
        assert r.returncode == 2
        assert r.stderr == f"supportbench extract: error: cannot open {tmp_path / 'missing.json'}: No such file or directory\n"
    binaries = sorted(os.listdir(installed / "supportbench" / "bin"))
    assert binaries == ["supportbench", "supportbench-core", "supportbench-full", "supportbench-sim"]
