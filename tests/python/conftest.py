"""Shared fixtures of the Python binding tests (run by ctest: tests/python/CMakeLists.txt).

ctest sets PYTHONPATH to build/python, SUPPORTBENCH_CLI to the built command line (the tests
compare the bindings with it byte for byte) and SUPPORTBENCH_SOURCE_DIR to the repository.
"""

import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("SUPPORTBENCH_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BUNDLED = SOURCE_DIR / "scenes" / "bundled"
CLI = os.environ.get("SUPPORTBENCH_CLI", str(SOURCE_DIR / "build" / "tools" / "supportbench"))


def _cli_env():
    """The environment of the command lines the tests run. In the sanitizer build ctest gives
    the interpreter, and only it, the ASan runtime (LD_PRELOAD) and ":detect_leaks=0" at the
    end of ASAN_OPTIONS (CPython and numpy keep their blocks for the interpreter's life;
    tests/python/CMakeLists.txt) and says so in SUPPORTBENCH_ASAN_INTERPRETER. The command
    line is instrumented itself: it gets neither, so its leaks are reported as in the C++ tests.
    Other interpreters the tests start (sys.executable) inherit the interpreter's settings."""
    env = dict(os.environ)
    suffix = env.pop("SUPPORTBENCH_ASAN_INTERPRETER", None)
    if suffix is not None:
        env.pop("LD_PRELOAD", None)
        options = env.get("ASAN_OPTIONS", "")
        assert options.endswith(suffix), (options, suffix)
        env["ASAN_OPTIONS"] = options[: len(options) - len(suffix)]
    return env


CLI_ENV = _cli_env()


def run_cli(*args, check=True):
    """Runs `supportbench ARGS...`; returns (exit code, stdout, stderr)."""
    r = subprocess.run(
        [CLI, *map(str, args)], capture_output=True, text=True, timeout=300, env=CLI_ENV
    )
    if check and r.returncode != 0:
        raise AssertionError(f"supportbench {' '.join(map(str, args))} -> {r.returncode}\n{r.stderr}")
    return r.returncode, r.stdout, r.stderr


def cli_error(subcommand, *args):
    """The message the command line prints for bad input (exit 2), without its prefix."""
    code, _, err = run_cli(subcommand, *args, check=False)
    assert code == 2, err
    prefix = f"supportbench {subcommand}: error: "
    assert err.startswith(prefix), err
    return err[len(prefix) :].rstrip("\n")


@pytest.fixture(scope="session")
def bundled():
    return BUNDLED


@pytest.fixture(scope="session")
def generated_set(tmp_path_factory):
    """Two small rendered, perceived piles (seeds 7 and 8, 3-4 objects, one noisy view), with
    the table JSON of both inputs: the files a user's set holds."""
    root = tmp_path_factory.mktemp("set")
    out = root / "set"
    run_cli("generate", "--count", 2, "--seed", 7, "--objects", "3:4", "--views", 1, "--out", out)
    run_cli("perceive", out)
    run_cli("table", out, "--input", "both", "--robot", "off", "--json", root / "table.json")
    return out
