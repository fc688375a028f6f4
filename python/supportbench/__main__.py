"""`python3 -m supportbench ARGS...` and the `supportbench` console script: the command line.

Runs the dispatcher binary with ARGS (tools/supportbench/command.h: it runs the binary beside
it that carries the command), replacing this process, so exit codes, stdout and stderr are the
command line's own. The binaries are in supportbench/bin/ of an installed package (setup.py)
or, in the build tree (PYTHONPATH=build/python), in build/tools/.
"""

from __future__ import annotations

import os
import sys
from typing import List, NoReturn, Optional

_HERE = os.path.dirname(os.path.abspath(__file__))
_CANDIDATES = (
    os.path.join(_HERE, "bin", "supportbench"),
    os.path.join(_HERE, os.pardir, os.pardir, "tools", "supportbench"),
)


def command_path() -> str:
    """The `supportbench` dispatcher binary this package runs; FileNotFoundError if none."""
    for path in _CANDIDATES:
        if os.access(path, os.X_OK):
            return os.path.normpath(path)
    raise FileNotFoundError(
        "cannot open the supportbench command line: none of "
        + ", ".join(os.path.normpath(p) for p in _CANDIDATES)
        + " is an executable (reinstall with `pip install --no-build-isolation .`)"
    )


def main(argv: Optional[List[str]] = None) -> NoReturn:
    args = sys.argv[1:] if argv is None else list(argv)
    try:
        path = command_path()
    except FileNotFoundError as e:
        print(f"supportbench: {e}", file=sys.stderr)
        sys.exit(1)
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(path, ["supportbench", *args])


if __name__ == "__main__":
    main()
