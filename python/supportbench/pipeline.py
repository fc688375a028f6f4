"""The command line's subcommands from Python: generate, settle, render, perceive, table,
replay, manipulate and report, run in this process by the command line's own code
(supportbench._cli, tools/supportbench/full.h), with the GIL released.

Each function takes the subcommand's required arguments by name and any other flag as a
keyword: `views=2` is `--views 2`, `no_gt_ensemble=True` is `--no-gt-ensemble`, a list is
comma-joined, None and False leave the flag out. Files come out exactly as the command line
writes them; stdout (the Markdown table, the manipulation report) is returned or parsed. Bad
input raises ValueError (usage errors), supportbench.InputError or FileNotFoundError with the
command line's message, never SystemExit. `progress(label, done, total)` is called where the
command line shows a bar (generate, settle, perceive; from the worker threads, with the GIL).
Commands cannot be interrupted with Ctrl-C while they run.
"""

from __future__ import annotations

import dataclasses
import json
import math
import numbers
import os
import sys
import tempfile
from typing import Any, Callable, Dict, List, Optional, Sequence, Union

from ._core import Graph, Scene
from .sets import SceneSet, View, load_set, read_table, read_views

PathLike = Union[str, "os.PathLike[str]"]
Progress = Callable[[str, int, int], Any]


@dataclasses.dataclass(frozen=True)
class CommandOutput:
    """What a subcommand printed: stdout, and stderr (summaries and warnings)."""

    args: List[str]
    stdout: str
    stderr: str


def _flag_value(name: str, value: Any) -> str:
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        if not math.isfinite(value):
            raise ValueError(f"{name}: must be finite, got {value!r}")
        return repr(float(value))
    raise TypeError(f"{name} must be a str, path or number, got {type(value).__name__}")


def flags(**options: Any) -> List[str]:
    """Keyword options as command-line flags: a_b=1 -> ['--a-b', '1'], True -> the flag alone,
    None / False -> nothing, a list or tuple -> its items joined by commas. A trailing
    underscore is dropped (from_ -> --from)."""
    out: List[str] = []
    for name, value in options.items():
        if value is None or value is False:
            continue
        flag = "--" + name.rstrip("_").replace("_", "-")
        if value is True:
            out.append(flag)
        elif isinstance(value, (list, tuple)):
            out += [flag, ",".join(_flag_value(name, v) for v in value)]
        else:
            out += [flag, _flag_value(name, value)]
    return out


def run_cli(*args: Any, progress: Optional[Progress] = None) -> CommandOutput:
    """Runs `supportbench ARGS...` in this process (the command line's code, GIL released).

    Raises ValueError / InputError / FileNotFoundError with the command line's message for
    bad input (exit code 2), RuntimeError with its stderr for any other failure.
    """
    from . import _cli  # Bullet, OSMesa and PCL load on first use, not on import

    argv = [_flag_value("argument", a) for a in args]
    code, out, err = _cli.run(argv, progress)
    if code != 0:
        raise RuntimeError(f"supportbench {' '.join(argv[:1])}: exit code {code}\n{err}".rstrip())
    return CommandOutput(argv, out, err)


def _show(output: CommandOutput, verbose: bool) -> None:
    if verbose and output.stderr:
        sys.stderr.write(output.stderr)


def _scene_file(scene: Union[Scene, PathLike], folder: str) -> str:
    """A scene argument as the file the command reads: a path as given; a Scene read from a
    file it still equals, that file (errors then name it); any other Scene saved in `folder`."""
    if not isinstance(scene, Scene):
        return os.fspath(scene)
    if os.path.isfile(scene.source) and Scene.from_file(scene.source) == scene:
        return scene.source
    path = os.path.join(folder, "scene.json")
    scene.save(path)
    return path


def generate(out: PathLike, count: int, seed: int = 0, *, views: int = 0,
             progress: Optional[Progress] = None, verbose: bool = False,
             **options: Any) -> SceneSet:
    """`supportbench generate --out OUT --count N --seed S [--views K] ...`: N piles with their
    ground truth (and K rendered views each); re-runs resume. Returns the set, lazily loaded."""
    output = run_cli("generate", *flags(out=out, count=count, seed=seed, views=views, **options),
                     progress=progress)
    _show(output, verbose)
    return load_set(out)


def settle(scene: Union[Scene, PathLike], out: Optional[PathLike] = None, *,
           progress: Optional[Progress] = None, **options: Any) -> Scene:
    """`supportbench settle SCENE --out OUT`: the scene settled in the generator's Bullet world
    until at rest. Without `out` the settled file is written to a temporary folder."""
    with tempfile.TemporaryDirectory(prefix="supportbench-") as tmp:
        target = os.fspath(out) if out is not None else os.path.join(tmp, "settled.json")
        run_cli("settle", _scene_file(scene, tmp), *flags(out=target, **options),
                progress=progress)
        return Scene.from_file(target)


def groundtruth(scene: Union[Scene, PathLike], gt: str = "direct", *,
                progress: Optional[Progress] = None, **options: Any) -> Graph:
    """`supportbench groundtruth SCENE --gt MODE ...`: ground truth by removal with the
    command line's removal ensemble (edge confidences; `no_gt_ensemble=True` for the nominal
    graph alone, which supportbench.groundtruth() computes directly)."""
    with tempfile.TemporaryDirectory(prefix="supportbench-") as tmp:
        output = run_cli("groundtruth", _scene_file(scene, tmp), *flags(gt=gt, **options),
                         progress=progress)
    return Graph.from_json(output.stdout)


def render(scene: Union[Scene, PathLike], out: PathLike, *, views: int = 4,
           **options: Any) -> List[View]:
    """`supportbench render SCENE --out OUT --views K`: depth, label and colour images with
    scene_camera.json in OUT. Returns the views (with rgb and the label -> id map)."""
    with tempfile.TemporaryDirectory(prefix="supportbench-") as tmp:
        path = _scene_file(scene, tmp)
        run_cli("render", path, *flags(out=out, views=views, **options))
        ids = Scene.from_file(path).ids
    return read_views(out, label_ids=ids)


def perceive(*dirs: PathLike, progress: Optional[Progress] = None, verbose: bool = False,
             **options: Any) -> SceneSet:
    """`supportbench perceive DIR...`: primitive shapes fitted to each scene folder's depth
    images and matched to the true scene (perceived_scene.json). Returns the folders' set."""
    output = run_cli("perceive", *dirs, *flags(**options), progress=progress)
    _show(output, verbose)
    return load_set(*dirs)


@dataclasses.dataclass(frozen=True)
class Table:
    """The comparison table of `supportbench table`: `doc` is its JSON (docs/table.md, as
    --json writes it), `markdown` what it prints. frame() and robot_frame() are the tidy
    pandas DataFrames (supportbench.frames)."""

    doc: Dict[str, Any]
    markdown: str

    def frame(self):
        from .frames import table_frame

        return table_frame(self.doc)

    def robot_frame(self):
        from .frames import robot_frame

        return robot_frame(self.doc)

    def scene_frame(self):
        from .frames import scene_frame

        return scene_frame(self.doc)


def table(*dirs: PathLike, json_path: Optional[PathLike] = None,
          **options: Any) -> Table:
    """`supportbench table DIR... [--input ...] [--gt ...] [--strategies ...] [--csv F]`: the
    strategy comparison table (paper Table I). No DIR: the built-in default set."""
    with tempfile.TemporaryDirectory(prefix="supportbench-") as tmp:
        path = os.fspath(json_path) if json_path is not None else os.path.join(tmp, "table.json")
        output = run_cli("table", *dirs, *flags(json=path, **options))
        return Table(read_table(path), output.stdout)


def replay(seed: int, out: Optional[PathLike] = None, **options: Any) -> str:
    """`supportbench replay --seed S --out OUT`: one pile regenerated exactly, with images,
    graphs and report.html. Returns the output folder."""
    target = os.fspath(out) if out is not None else f"replay-{seed}"
    run_cli("replay", *flags(seed=seed, out=target, **options))
    return target


def manipulate(scene: Union[Scene, PathLike], action: str, target: str,
               from_: Optional[str] = None, **options: Any) -> Dict[str, Any]:
    """`supportbench manipulate SCENE --action lift|push --target ID [--from ID] ...`: the
    simulated two-arm robot's task; returns the manipulation report it prints (JSON)."""
    with tempfile.TemporaryDirectory(prefix="supportbench-") as tmp:
        output = run_cli("manipulate", _scene_file(scene, tmp),
                         *flags(action=action, target=target, from_=from_, **options))
    return json.loads(output.stdout)


def report(dir: PathLike, **options: Any) -> str:
    """`supportbench report DIR`: DIR/report.html (tables, precision-recall plots, worst
    scenes). Returns its path."""
    run_cli("report", dir, *flags(**options))
    return os.path.join(os.fspath(dir), "report.html")
