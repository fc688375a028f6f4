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


def run_cli(*args, check=True):
    """Runs `supportbench ARGS...`; returns (exit code, stdout, stderr)."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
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
